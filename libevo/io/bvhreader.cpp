// The BVH reader: a hand-written scanner over the whole file (no recursion, so nesting
// depth cannot overflow the stack), then a row parser for the motion block.

#include "libevo/io/bvhformat.h"

#include "libevo/core/numbers.h"

#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <limits>
#include <cmath>
#include <string_view>

namespace evo {

namespace {

// Upper bounds that no real clip reaches; they stop hostile headers early.
constexpr int kMaxJoints = 100000;
constexpr long long kMaxFrames = 100000000;

// ASCII case-insensitive comparison (keywords may be "End Site", "END SITE", "end site").
bool equalsNoCase(std::string_view a, std::string_view b)
{
    auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                              [&](char x, char y) { return lower(x) == lower(y); });
}

QString quoted(std::string_view token)
{
    if (token.empty())
        return QStringLiteral("the end of the file");
    constexpr size_t kShown = 40;
    QString shown = QString::fromUtf8(token.data(), qsizetype(std::min(token.size(), kShown)));
    if (token.size() > kShown)
        shown += QStringLiteral("…");
    return QStringLiteral("\"%1\"").arg(shown);
}

class Scanner {
public:
    Scanner(const QByteArray& text, const QString& fileName)
        : mPos(text.constData()), mEnd(text.constData() + text.size()), mFile(fileName)
    {
        if (text.startsWith("\xEF\xBB\xBF"))
            mPos += 3; // a UTF-8 byte-order mark
    }

    int line() const { return mLine; }
    bool atEnd() { skipSpace(); return mPos == mEnd; }
    const char* position() const { return mPos; }
    size_t remaining() const { return size_t(mEnd - mPos); }

    // Skips blanks and line ends, counting lines (CR, LF and CRLF each end one line).
    void skipSpace()
    {
        while (mPos != mEnd) {
            const char c = *mPos;
            if (c == '\n') {
                ++mLine;
            } else if (c == '\r') {
                if (mPos + 1 == mEnd || mPos[1] != '\n')
                    ++mLine;
            } else if (c != ' ' && c != '\t' && c != '\f' && c != '\v') {
                return;
            }
            ++mPos;
        }
    }

    // Skips blanks on the current line only; true when a line end or the end follows.
    bool skipBlanksToLineEnd()
    {
        while (mPos != mEnd && (*mPos == ' ' || *mPos == '\t' || *mPos == '\f' || *mPos == '\v'))
            ++mPos;
        return mPos == mEnd || *mPos == '\n' || *mPos == '\r';
    }

    // The next run of non-blank characters, with ':' a token of its own ("Frames:12" is
    // three tokens); empty at the end of the text. The error line is set to where it starts.
    std::string_view token()
    {
        skipSpace();
        mTokenLine = mLine;
        const char* start = mPos;
        if (mPos != mEnd && *mPos == ':')
            return {mPos++, 1};
        while (mPos != mEnd && !isBlank(*mPos) && *mPos != ':')
            ++mPos;
        return {start, size_t(mPos - start)};
    }

    std::string_view peek()
    {
        const char* pos = mPos;
        const int line = mLine;
        const std::string_view t = token();
        mPos = pos;
        mLine = line;
        return t;
    }

    // The rest of the current line, without surrounding blanks (joint names may hold spaces).
    std::string_view restOfLine()
    {
        skipBlanksToLineEnd();
        const char* start = mPos;
        while (mPos != mEnd && *mPos != '\n' && *mPos != '\r')
            ++mPos;
        const char* end = mPos;
        while (end != start && isBlank(end[-1]))
            --end;
        return {start, size_t(end - start)};
    }

    Error error(const QString& message) const { return Error{mFile, mTokenLine, message}; }
    Error errorAtLine(int line, const QString& message) const { return Error{mFile, line, message}; }

    static bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

    // Advances over one number on the current line; false (and no advance) when the next
    // characters on the line are not a finite number.
    bool number(double& out)
    {
        skipBlanksToLineEnd();
        size_t used = 0;
        if (!parseLeadingDouble({mPos, size_t(mEnd - mPos)}, isBlank, out, used))
            return false;
        mPos += used;
        return used > 0;
    }

    // The token at the current position on this line (for an error message), unconsumed.
    std::string_view tokenHere() const
    {
        const char* end = mPos;
        while (end != mEnd && !isBlank(*end))
            ++end;
        return {mPos, size_t(end - mPos)};
    }

    void skipLine()
    {
        while (mPos != mEnd && *mPos != '\n' && *mPos != '\r')
            ++mPos;
    }

private:
    const char* mPos;
    const char* mEnd;
    QString mFile;
    int mLine = 1;
    int mTokenLine = 1;
};

class BvhParser {
public:
    BvhParser(const QByteArray& text, const QString& fileName) : mIn(text, fileName), mFile(fileName) {}

    Result<LoadedClip> parse()
    {
        if (auto e = hierarchy())
            return *e;
        if (auto e = motionHeader())
            return *e;
        if (auto e = rows())
            return *e;
        mResult.clip.name = QFileInfo(mFile).completeBaseName();
        mResult.clip.motion = Motion(mSkeleton.channelCount(), mFrameTime, std::move(mValues));
        mResult.clip.skeleton = std::move(mSkeleton);
        if (Status s = mResult.clip.validate(); !s)
            return Error{mFile, 0, s.error().message};
        mResult.takes = QStringList{mResult.clip.name};
        return std::move(mResult);
    }

private:
    using MaybeError = std::optional<Error>;

    MaybeError expected(const QString& what, std::string_view found)
    {
        return mIn.error(QStringLiteral("expected %1, found %2").arg(what, quoted(found)));
    }

    MaybeError expectKeyword(const char* keyword)
    {
        const std::string_view t = mIn.token();
        if (!equalsNoCase(t, keyword))
            return expected(QString::fromLatin1(keyword), t);
        return std::nullopt;
    }

    MaybeError vector3(const char* what, Eigen::Vector3d& out)
    {
        for (int i = 0; i < 3; ++i) {
            const std::string_view t = mIn.token();
            if (!parseFiniteDouble(t, out[i]))
                return expected(QStringLiteral("3 numbers after %1").arg(QString::fromLatin1(what)), t);
        }
        return std::nullopt;
    }

    MaybeError channels(Joint& joint)
    {
        const std::string_view countToken = mIn.token();
        int count = -1;
        const auto [end, ec] = std::from_chars(countToken.data(), countToken.data() + countToken.size(), count);
        if (ec != std::errc() || end != countToken.data() + countToken.size() || count < 0 || count > 6)
            return expected(QStringLiteral("a channel count from 0 to 6"), countToken);
        joint.channels.clear();
        for (int i = 0; i < count; ++i) {
            const std::string_view t = mIn.token();
            const auto channel = parseChannelName(QString::fromUtf8(t.data(), qsizetype(t.size())));
            if (!channel) {
                return expected(QStringLiteral("a channel name (Xposition, Yposition, Zposition, "
                                               "Xrotation, Yrotation or Zrotation)"), t);
            }
            for (Channel c : joint.channels) {
                if (c == *channel)
                    return mIn.error(QStringLiteral("joint \"%1\" lists %2 twice").arg(joint.name, channelName(c)));
            }
            joint.channels.push_back(*channel);
        }
        return std::nullopt;
    }

    // ROOT/JOINT name, the opening brace (on the name's line or the next).
    MaybeError jointHeader(Joint& joint)
    {
        std::string_view name = mIn.restOfLine();
        bool braceOnLine = false;
        if (!name.empty() && name.back() == '{') {
            braceOnLine = true;
            name.remove_suffix(1);
            while (!name.empty() && Scanner::isBlank(name.back()))
                name.remove_suffix(1);
        }
        if (name.empty())
            return mIn.error(QStringLiteral("expected a joint name after ROOT or JOINT"));
        if (name.find_first_of("{}") != std::string_view::npos)
            return mIn.error(QStringLiteral("the joint name %1 contains a brace").arg(quoted(name)));
        // Trimmed again as text: UTF-8 decoding drops one leading byte-order mark, so every
        // leading one goes (with the blanks between them), and Unicode blanks (no-break
        // spaces) are blanks too; the name then reads back as it was written.
        joint.name = QString::fromUtf8(name.data(), qsizetype(name.size()));
        qsizetype first = 0;
        while (first < joint.name.size() && (joint.name[first] == QChar(0xFEFF) || joint.name[first].isSpace()))
            ++first;
        joint.name = joint.name.mid(first).trimmed();
        if (joint.name.isEmpty())
            return mIn.error(QStringLiteral("expected a joint name after ROOT or JOINT"));
        if (!braceOnLine) {
            if (auto e = expectKeyword("{"))
                return e;
        }
        return std::nullopt;
    }

    MaybeError hierarchy()
    {
        if (auto e = expectKeyword("HIERARCHY"))
            return e;
        if (auto e = expectKeyword("ROOT"))
            return e;

        // Joints are appended when their header is read, which is pre-order; their body
        // (OFFSET, CHANNELS, End Site) is filled in while they are open.
        struct Open { int joint; int line; };
        std::vector<Open> open; // joints whose closing brace is still to come
        Joint root;
        if (auto e = jointHeader(root))
            return e;
        open.push_back({0, mIn.line()});
        mJoints.push_back(std::move(root));
        auto current = [&]() -> Joint& { return mJoints[size_t(open.back().joint)]; };

        while (!open.empty()) {
            const std::string_view t = mIn.token();
            if (equalsNoCase(t, "OFFSET")) {
                if (auto e = vector3("OFFSET", current().offset))
                    return e;
            } else if (equalsNoCase(t, "CHANNELS")) {
                if (auto e = channels(current()))
                    return e;
            } else if (equalsNoCase(t, "JOINT")) {
                if (mJoints.size() >= size_t(kMaxJoints))
                    return mIn.error(QStringLiteral("more than %1 joints; this is not a real skeleton").arg(kMaxJoints));
                Joint joint;
                joint.parent = open.back().joint;
                if (auto e = jointHeader(joint))
                    return e;
                open.push_back({int(mJoints.size()), mIn.line()});
                mJoints.push_back(std::move(joint));
            } else if (equalsNoCase(t, "End")) {
                if (auto e = endSite(current()))
                    return e;
            } else if (t == "}") {
                open.pop_back();
            } else if (equalsNoCase(t, "ROOT")) {
                return mIn.error(QStringLiteral("a second ROOT inside joint \"%1\"; expected }").arg(current().name));
            } else if (t.empty() || equalsNoCase(t, "MOTION")) {
                return mIn.error(QStringLiteral("expected } to close joint \"%1\" (opened on line %2), found %3")
                                     .arg(current().name).arg(open.back().line).arg(quoted(t)));
            } else {
                return expected(QStringLiteral("OFFSET, CHANNELS, JOINT, End Site or } in joint \"%1\"")
                                    .arg(current().name), t);
            }
        }
        for (Joint& joint : mJoints)
            mSkeleton.addJoint(std::move(joint));
        mJoints.clear();
        if (mSkeleton.channelCount() == 0)
            return mIn.errorAtLine(mIn.line(), QStringLiteral("the skeleton has no channels"));
        warnDuplicateNames();
        return std::nullopt;
    }

    MaybeError endSite(Joint& joint)
    {
        if (auto e = expectKeyword("Site"))
            return e;
        if (joint.endSite)
            return mIn.error(QStringLiteral("joint \"%1\" has a second End Site").arg(joint.name));
        if (auto e = expectKeyword("{"))
            return e;
        if (auto e = expectKeyword("OFFSET"))
            return e;
        Eigen::Vector3d offset;
        if (auto e = vector3("OFFSET", offset))
            return e;
        const std::string_view t = mIn.token();
        if (t != "}")
            return expected(QStringLiteral("} to close the End Site of joint \"%1\"").arg(joint.name), t);
        joint.endSite = offset;
        return std::nullopt;
    }

    void warnDuplicateNames()
    {
        for (int i = 1; i < mSkeleton.jointCount(); ++i) {
            const QString& name = mSkeleton.joint(i).name;
            if (mSkeleton.findJoint(name) != i) {
                mResult.warnings << QStringLiteral("%1: joint name \"%2\" is used more than once")
                                        .arg(mFile, name);
            }
        }
    }

    // "Frames:" or "Frame Time:"; the colon may be missing.
    MaybeError label(std::initializer_list<const char*> words)
    {
        QStringList spelled;
        for (const char* w : words)
            spelled << QString::fromLatin1(w);
        const QString what = QStringLiteral("\"%1:\"").arg(spelled.join(QLatin1Char(' ')));
        for (const char* w : words) {
            const std::string_view t = mIn.token();
            if (!equalsNoCase(t, w))
                return expected(what, t);
        }
        if (mIn.peek() == ":")
            mIn.token();
        return std::nullopt;
    }

    MaybeError motionHeader()
    {
        if (auto e = expectKeyword("MOTION"))
            return e;
        if (auto e = label({"Frames"}))
            return e;
        const std::string_view countToken = mIn.token();
        mFramesLine = mIn.line();
        long long frames = -1;
        const auto [end, ec] = std::from_chars(countToken.data(), countToken.data() + countToken.size(), frames);
        if (ec == std::errc() && end == countToken.data() + countToken.size() && frames > kMaxFrames)
            return mIn.error(QStringLiteral("Frames: %1 is more than the %2 frames a clip may have").arg(frames).arg(kMaxFrames));
        if (ec != std::errc() || end != countToken.data() + countToken.size() || frames < 1)
            return expected(QStringLiteral("a frame count of at least 1"), countToken);
        if (auto e = label({"Frame", "Time"}))
            return e;
        const std::string_view timeToken = mIn.token();
        double frameTime = 0.0;
        if (!parseFiniteDouble(timeToken, frameTime) || !(frameTime > 0.0))
            return expected(QStringLiteral("a positive frame time in seconds"), timeToken);

        // Every value takes at least one character and one separator: refuse a count the
        // remaining text cannot hold before allocating for it.
        const int channels = mSkeleton.channelCount();
        const unsigned long long needed = static_cast<unsigned long long>(frames) * unsigned(channels);
        if (needed > (mIn.remaining() + 1) / 2 || needed > unsigned(std::numeric_limits<int>::max())) {
            return mIn.errorAtLine(mFramesLine, QStringLiteral("Frames: %1 needs %2 values of %3 channels, "
                                                               "more than the rest of the file can hold")
                                                    .arg(frames).arg(needed).arg(channels));
        }
        mFrames = int(frames);
        mFrameTime = frameTime;
        // Reserved, not filled: the rows are appended as they are parsed (no zeroing pass).
        mValues.reserve(size_t(needed));
        return std::nullopt;
    }

    MaybeError rows()
    {
        const int channels = mSkeleton.channelCount();
        if (!mIn.skipBlanksToLineEnd())
            return mIn.errorAtLine(mIn.line(), QStringLiteral("expected the end of the line after the frame time, found %1")
                                                   .arg(quoted(mIn.tokenHere())));
        for (int f = 0; f < mFrames; ++f) {
            if (mIn.atEnd()) {
                return mIn.errorAtLine(mFramesLine, QStringLiteral("Frames: %1 but the file ends after %2 rows")
                                                        .arg(mFrames).arg(f));
            }
            for (int c = 0; c < channels; ++c) {
                double value;
                if (mIn.number(value)) {
                    mValues.push_back(value);
                } else {
                    const std::string_view t = mIn.tokenHere();
                    return mIn.errorAtLine(mIn.line(), t.empty()
                        ? QStringLiteral("frame %1 has %2 values, expected %3").arg(f).arg(c).arg(channels)
                        : QStringLiteral("frame %1, value %2: expected a number, found %3").arg(f).arg(c + 1).arg(quoted(t)));
                }
            }
            if (!mIn.skipBlanksToLineEnd()) {
                return mIn.errorAtLine(mIn.line(), QStringLiteral("frame %1 has more than %2 values")
                                                       .arg(f).arg(channels));
            }
        }
        int extra = 0;
        while (!mIn.atEnd()) {
            mIn.skipLine();
            ++extra;
        }
        if (extra > 0) {
            mResult.warnings << QStringLiteral("%1:%2: Frames: %3 but the file has %4 rows; the last %5 were ignored")
                                    .arg(mFile).arg(mFramesLine).arg(mFrames).arg(mFrames + extra).arg(extra);
        }
        return std::nullopt;
    }

    Scanner mIn;
    QString mFile;
    Skeleton mSkeleton;
    std::vector<Joint> mJoints;
    LoadedClip mResult;
    int mFrames = 0;
    int mFramesLine = 0;
    double mFrameTime = 0.0;
    std::vector<double> mValues;
};

} // namespace

Result<LoadedClip> readBvh(const QByteArray& text, const QString& fileName)
{
    return BvhParser(text, fileName).parse();
}

} // namespace evo
