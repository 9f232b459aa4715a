#pragma once

#include <QIODevice>

#include <algorithm>

namespace evo::test {

// A write-only device that forwards to another (the QSaveFile of a save, through
// SaveFaults::through) and fails on cue, as a full disk or an I/O error would: the write with
// 0-based index `failAtWrite` fails outright, and no more than `failAfterBytes` bytes pass in
// all (the write that crosses the limit passes what fits and reports a short write). Negative:
// never. `writes` and `bytes` count what was asked and what passed.
class FaultyDevice : public QIODevice {
public:
    struct Plan {
        int failAtWrite = -1;
        qint64 failAfterBytes = -1;
    };

    FaultyDevice(QIODevice& target, Plan plan, int* writes = nullptr, qint64* bytes = nullptr)
        : mTarget(target), mPlan(plan), mWrites(writes ? writes : &mOwnWrites), mBytes(bytes ? bytes : &mOwnBytes)
    {
        *mWrites = 0;
        *mBytes = 0;
        open(QIODevice::WriteOnly | QIODevice::Unbuffered);
    }

protected:
    qint64 readData(char*, qint64) override { return -1; }
    qint64 writeData(const char* data, qint64 size) override
    {
        if ((*mWrites)++ == mPlan.failAtWrite) {
            setErrorString(QStringLiteral("injected fault: write %1 failed").arg(mPlan.failAtWrite));
            return -1;
        }
        qint64 pass = size;
        if (mPlan.failAfterBytes >= 0)
            pass = std::clamp<qint64>(mPlan.failAfterBytes - *mBytes, 0, size);
        if (pass > 0) {
            if (mTarget.write(data, pass) != pass)
                return -1;
            *mBytes += pass;
        }
        if (pass < size) {
            setErrorString(QStringLiteral("injected fault: no space left after %1 bytes").arg(mPlan.failAfterBytes));
            return pass > 0 ? pass : -1;
        }
        return size;
    }

private:
    QIODevice& mTarget;
    Plan mPlan;
    int mOwnWrites = 0;
    qint64 mOwnBytes = 0;
    int* mWrites;
    qint64* mBytes;
};

} // namespace evo::test
