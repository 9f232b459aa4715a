// Atomic saves under injected faults: a save that fails at any write, at any byte, at the
// commit, at the operating system's file size limit, or whose process is killed mid-save,
// leaves the previous file byte for byte (so it loads) and no temporary file beside it. (On
// Linux QSaveFile writes an unnamed O_TMPFILE and links it at the commit, so even a kill leaves
// no temporary behind; the kill test counts them anyway.)

#include "libevo/io/atomicsave.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/projectfile.h"
#include "tests/support/faultydevice.h"
#include "tests/support/saveversions.h"
#include "tests/support/testdata.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <csignal>
#include <random>
#include <sys/resource.h>

namespace evo {
namespace {

QStringList filesIn(const QString& dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System, QDir::Name);
}

using Save = std::function<Status(const SaveFaults&)>;

SaveFaults failing(test::FaultyDevice::Plan plan, int* writes = nullptr, qint64* bytes = nullptr)
{
    return {[=](QIODevice& file) { return std::make_unique<test::FaultyDevice>(file, plan, writes, bytes); }, {}};
}

// Saves through a counting device to learn how many writes and bytes a save makes, then fails
// the save at every write and, every `byteStep` bytes (and around each multiple of 4096), at
// that byte; after each failure the file at `path` must still be `previous` and be alone.
void expectEveryFaultKeepsThePreviousFile(const QString& path, const QByteArray& previous, const Save& save,
                                          qint64 byteStep)
{
    const QString dir = QFileInfo(path).path();
    const QStringList alone = filesIn(dir);
    int writes = 0;
    qint64 bytes = 0;
    // Counts writes and bytes on a save that goes through, then puts the previous file back.
    SaveFaults counting = failing({}, &writes, &bytes);
    ASSERT_TRUE(save(counting).ok());
    const QByteArray next = test::fileContents(path);
    ASSERT_EQ(bytes, next.size());
    ASSERT_GE(writes, 1);
    {
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        ASSERT_EQ(file.write(previous), previous.size());
    }

    int faults = 0;
    auto check = [&](const SaveFaults& faults_, const QString& what) {
        const Status s = save(faults_);
        ++faults;
        ASSERT_FALSE(s.ok()) << qPrintable(what);
        EXPECT_EQ(s.error().file, path) << qPrintable(what);
        ASSERT_EQ(test::fileContents(path), previous) << qPrintable(what);
        ASSERT_EQ(filesIn(dir), alone) << qPrintable(what);
    };
    for (int k = 0; k < writes; ++k)
        check(failing({k, -1}), QStringLiteral("write %1 of %2").arg(k).arg(writes));
    std::vector<qint64> offsets;
    for (qint64 n = 0; n < bytes; n += byteStep)
        offsets.push_back(n);
    for (qint64 page = 4096; page < bytes; page += 4096)
        offsets.insert(offsets.end(), {page - 1, page, page + 1});
    offsets.push_back(bytes - 1);
    for (qint64 n : offsets)
        if (n >= 0 && n < bytes)
            check(failing({-1, n}), QStringLiteral("after %1 of %2 bytes").arg(n).arg(bytes));
    check({{}, [] { return false; }}, QStringLiteral("the commit"));
    // And with no fault the save goes through.
    ASSERT_TRUE(save({}).ok());
    EXPECT_EQ(test::fileContents(path), next);
    EXPECT_EQ(filesIn(dir), alone);
    std::printf("[ figures  ] %s: %lld bytes in %d write(s); %d faults injected\n", qPrintable(QFileInfo(path).fileName()),
                static_cast<long long>(bytes), writes, faults);
}

Project walkProject(int version)
{
    Project p = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo")).value();
    if (version == 1) {
        if (!p.evolution.settings)
            p.evolution.settings = EvolutionState::Settings{GaSettings{}, FilterSettings::defaults(p.input), Rng(1)};
        p.evolution.settings->ga.populationSize += 1;
    }
    return p;
}

TEST(AtomicSave, AProjectSaveFailingAtAnyByteOrWriteOrTheCommitLeavesThePreviousFile)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(saveProject(path, walkProject(0)).ok());
    const QByteArray previous = test::fileContents(path);
    const Project next = walkProject(1);
    // Every fourth byte (and both sides of each 4 kB page) of the sample project's 28.6 kB.
    expectEveryFaultKeepsThePreviousFile(path, previous, [&](const SaveFaults& f) { return saveProject(path, next, f); }, 4);
    // The previous file loads: it is the bytes saved, and those load.
    QFile::remove(path);
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(previous);
    out.close();
    const Result<Project> loaded = loadProject(path);
    ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
    EXPECT_EQ(loaded.value(), walkProject(0));
}

class AtomicMotionSave : public testing::TestWithParam<const char*> {};

TEST_P(AtomicMotionSave, FailingAtAnyWriteOrTheCommitLeavesThePreviousFile)
{
    const Clip walk = readMotionFile(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).value().clip;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.") + QLatin1String(GetParam()));
    ASSERT_TRUE(writeMotionFile(path, test::clipVersion(walk, 0)).ok());
    const QByteArray previous = test::fileContents(path);
    const Clip next = test::clipVersion(walk, 1);
    expectEveryFaultKeepsThePreviousFile(path, previous, [&](const SaveFaults& f) { return writeMotionFile(path, next, f); }, 97);
    // The bytes kept are the previous clip's.
    QFile::remove(path);
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(previous);
    out.close();
    const Result<LoadedClip> loaded = readMotionFile(path);
    ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
    EXPECT_LT(test::maxPositionDifference(loaded->clip, walk), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Formats, AtomicMotionSave, testing::Values("bvh", "fbx", "glb"));

// The real thing below the seam: the kernel refuses writes past RLIMIT_FSIZE (EFBIG, as a full
// disk gives ENOSPC), so QSaveFile's own writes fail part-way at each offset tried.
TEST(AtomicSave, TheFileSizeLimitHitAtAnyOffsetLeavesThePreviousFile)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(saveProject(path, walkProject(0)).ok());
    const QByteArray previous = test::fileContents(path);
    const Project next = walkProject(1);
    const qint64 size = writeProject(next).size();
    rlimit original{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &original), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    int tried = 0;
    for (qint64 limit = 0; limit < size; limit += 509) {
        rlimit capped = original;
        capped.rlim_cur = rlim_t(limit);
        ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &capped), 0);
        const Status s = saveProject(path, next);
        ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &original), 0);
        ++tried;
        ASSERT_FALSE(s.ok()) << limit;
        ASSERT_EQ(test::fileContents(path), previous) << limit;
        ASSERT_EQ(filesIn(dir.path()), QStringList{QStringLiteral("walk.motionevo")}) << limit;
    }
    std::signal(SIGXFSZ, oldHandler);
    std::printf("[ figures  ] file size limits tried: %d over %lld bytes\n", tried, static_cast<long long>(size));
    ASSERT_TRUE(saveProject(path, next).ok());
    EXPECT_EQ(loadProject(path).value(), next);
}

// Out of process: evo_savehelper saves two versions in turn until it is SIGKILLed after a
// random delay (seeded) spread over two saves; the file is then one complete version.
class KilledSave : public testing::TestWithParam<const char*> {};

TEST_P(KilledSave, LeavesOneCompleteVersion)
{
    const QString mode = QLatin1String(GetParam());
    const QString clipPath = test::sharedMotion(QStringLiteral("cmu_01_01_long.bvh"));
    const Clip clip = test::longClip(clipPath);
    ASSERT_GT(clip.motion.frameCount(), 0);
    QTemporaryDir dir;
    const QString suffix = mode == QLatin1String("project") ? QStringLiteral("motionevo") : mode;
    const QString path = dir.filePath(QStringLiteral("out.") + suffix);
    // The two complete files, saved here by the same code.
    QByteArray expected[2];
    for (int v = 0; v < 2; ++v) {
        const QString p = dir.filePath(QStringLiteral("v%1.").arg(v) + suffix);
        const Status s = mode == QLatin1String("project") ? saveProject(p, test::projectVersion(clip, v))
                                                          : writeMotionFile(p, test::clipVersion(clip, v));
        ASSERT_TRUE(s.ok());
        expected[v] = test::fileContents(p);
        QFile::remove(p);
    }
    ASSERT_NE(expected[0], expected[1]);
    {
        QFile file(path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(expected[0]);
    }

    std::mt19937 random(8); // seeded: the same delays every run
    int seen[2] = {0, 0};
    int leftovers = 0;
    qint64 saveMs = 0;
    QElapsedTimer total;
    total.start();
    for (int run = 0; run < 20; ++run) {
        QProcess helper;
        helper.start(QStringLiteral(EVO_SAVEHELPER_PATH), {mode, path, clipPath});
        ASSERT_TRUE(helper.waitForStarted(10000));
        ASSERT_TRUE(helper.waitForReadyRead(60000)) << qPrintable(QString::fromUtf8(helper.readAllStandardError()));
        const QByteArray line = helper.readLine().trimmed();
        ASSERT_TRUE(line.startsWith("saved ")) << line.constData();
        saveMs = line.mid(6).toLongLong();
        // Kills land anywhere in the next two saves (each at least a millisecond).
        std::uniform_int_distribution<qint64> delayUs(0, 2 * 1000 * std::max<qint64>(saveMs, 1));
        QThread::usleep(static_cast<unsigned long>(delayUs(random)));
        helper.kill(); // SIGKILL
        ASSERT_TRUE(helper.waitForFinished(10000));
        ASSERT_EQ(helper.exitStatus(), QProcess::CrashExit) << "the helper stopped before it was killed";

        const QByteArray now = test::fileContents(path);
        const int version = now == expected[0] ? 0 : now == expected[1] ? 1 : -1;
        ASSERT_NE(version, -1) << "run " << run << ": a partial file of " << now.size() << " bytes";
        // Byte for byte a complete version; that it loads is checked once per version.
        if (seen[version]++ == 0) {
            if (mode == QLatin1String("project")) {
                const Result<Project> loaded = loadProject(path);
                ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
                ASSERT_TRUE(loaded->evolution.settings.has_value()) << qPrintable(loaded->evolutionProblem);
                EXPECT_EQ(loaded->evolution.settings->ga.populationSize, 10 + version); // test::projectVersion's mark
            } else {
                const Result<LoadedClip> loaded = readMotionFile(path);
                ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
                EXPECT_EQ(loaded->clip.motion.frameCount(), clip.motion.frameCount());
            }
        }
        // A kill mid-save leaves QSaveFile's temporary; count and clear it.
        for (const QString& name : filesIn(dir.path()))
            if (name != QFileInfo(path).fileName()) {
                ++leftovers;
                QFile::remove(dir.filePath(name));
            }
    }
    std::printf("[ figures  ] %s: %lld bytes, one save %lld ms; 20 kills: %d left version 0, %d version 1, "
                "%d temporary files left; %lld ms in all\n",
                qPrintable(mode), static_cast<long long>(expected[1].size()), static_cast<long long>(saveMs), seen[0],
                seen[1], leftovers, static_cast<long long>(total.elapsed()));
    // The kills were spread: both versions were found.
    EXPECT_GT(seen[0], 0);
    EXPECT_GT(seen[1], 0);
}

INSTANTIATE_TEST_SUITE_P(Formats, KilledSave, testing::Values("project", "bvh", "fbx", "glb"));

} // namespace
} // namespace evo
