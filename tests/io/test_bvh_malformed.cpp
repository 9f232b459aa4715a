// Bad BVH input: every case gives one exact error naming the file and line — never a crash,
// an abort, a hang or a NaN passed on.

#include "libevo/io/bvhformat.h"
#include "tests/support/smallbvh.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// The cases below break one thing each of the small valid file.
const char* const kValid = test::kSmallBvh;

QByteArray with(const char* from, const char* to)
{
    QByteArray text(kValid);
    const qsizetype at = text.indexOf(from);
    EXPECT_GE(at, 0) << "bad test case: " << from;
    return text.replace(at, qsizetype(strlen(from)), to);
}

struct BadCase {
    const char* label;
    QByteArray text;
    const char* error;
};

std::vector<BadCase> badCases()
{
    return {
        {"empty file", "", "bad.bvh:1: expected HIERARCHY, found the end of the file"},
        {"misspelt keyword", with("HIERARCHY", "HIERARCY"), "bad.bvh:1: expected HIERARCHY, found \"HIERARCY\""},
        {"not a BVH at all", QByteArray("\x89PNG\r\n\x1a\n", 8), "bad.bvh:1: expected HIERARCHY, found \"\xEF\xBF\xBD" "PNG\""},
        {"unknown channel", with("CHANNELS 3 Zrotation", "CHANNELS 3 Zrot"),
         "bad.bvh:9: expected a channel name (Xposition, Yposition, Zposition, Xrotation, Yrotation or "
         "Zrotation), found \"Zrot\""},
        {"channel count too large", with("CHANNELS 3", "CHANNELS 7"),
         "bad.bvh:9: expected a channel count from 0 to 6, found \"7\""},
        {"channel count not a number", with("CHANNELS 3", "CHANNELS three"),
         "bad.bvh:9: expected a channel count from 0 to 6, found \"three\""},
        {"channel listed twice", with("Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Zrotation Yrotation\n\t\tEnd"),
         "bad.bvh:9: joint \"Spine\" lists Zrotation twice"},
        {"offset not a number", with("OFFSET 0 10 0", "OFFSET 0 ten 0"),
         "bad.bvh:8: expected 3 numbers after OFFSET, found \"ten\""},
        {"offset NaN", with("OFFSET 0 10 0", "OFFSET 0 nan 0"),
         "bad.bvh:8: expected 3 numbers after OFFSET, found \"nan\""},
        {"offset with two numbers", with("OFFSET 0 10 0", "OFFSET 0 10"),
         "bad.bvh:9: expected 3 numbers after OFFSET, found \"CHANNELS\""},
        {"unbalanced: missing brace", with("\t}\n}\nMOTION", "\t}\nMOTION"),
         "bad.bvh:15: expected } to close joint \"Hips\" (opened on line 3), found \"MOTION\""},
        {"unbalanced: extra brace", with("}\nMOTION", "}\n}\nMOTION"), "bad.bvh:16: expected MOTION, found \"}\""},
        {"file ends in the hierarchy", QByteArray(kValid).left(36),
         "bad.bvh:5: expected } to close joint \"Hips\" (opened on line 3), found the end of the file"},
        {"unknown keyword in joint", with("\t\tEnd Site", "\t\tBOGUS\n\t\tEnd Site"),
         "bad.bvh:10: expected OFFSET, CHANNELS, JOINT, End Site or } in joint \"Spine\", found \"BOGUS\""},
        {"joint without name", with("JOINT Spine", "JOINT"), "bad.bvh:6: expected a joint name after ROOT or JOINT"},
        {"brace inside a joint name", with("JOINT Spine", "JOINT Spi{ne"), "bad.bvh:6: the joint name \"Spi{ne\" contains a brace"},
        {"second root inside a joint", with("\tJOINT Spine", "\tROOT Spine"),
         "bad.bvh:6: a second ROOT inside joint \"Hips\"; expected }"},
        {"End Site without OFFSET", with("\t\t\tOFFSET 0 5 0\n", ""), "bad.bvh:12: expected OFFSET, found \"}\""},
        {"no channels anywhere", with("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "CHANNELS 0")
                                     .replace("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 0"),
         "bad.bvh:15: the skeleton has no channels"},
        {"missing MOTION", QByteArray(kValid).left(QByteArray(kValid).indexOf("MOTION")),
         "bad.bvh:16: expected MOTION, found the end of the file"},
        {"zero frames", with("Frames: 2", "Frames: 0"), "bad.bvh:17: expected a frame count of at least 1, found \"0\""},
        {"negative frames", with("Frames: 2", "Frames: -2"), "bad.bvh:17: expected a frame count of at least 1, found \"-2\""},
        {"frames not a number", with("Frames: 2", "Frames: two"),
         "bad.bvh:17: expected a frame count of at least 1, found \"two\""},
        {"frames larger than the file", with("Frames: 2", "Frames: 99999999"),
         "bad.bvh:17: Frames: 99999999 needs 899999991 values of 9 channels, more than the rest of the file can hold"},
        {"frames beyond any real clip", with("Frames: 2", "Frames: 200000000"),
         "bad.bvh:17: Frames: 200000000 is more than the 100000000 frames a clip may have"},
        {"sign after a plus", with("20.0000 0.0000 0.0000", "+-5 0.0000 0.0000"),
         "bad.bvh:20: frame 1, value 7: expected a number, found \"+-5\""},
        {"text after the frame time", with("Frame Time: 0.04", "Frame Time: 0.04 seconds"),
         "bad.bvh:18: expected the end of the line after the frame time, found \"seconds\""},
        {"zero frame time", with("Frame Time: 0.04", "Frame Time: 0"),
         "bad.bvh:18: expected a positive frame time in seconds, found \"0\""},
        {"negative frame time", with("Frame Time: 0.04", "Frame Time: -0.04"),
         "bad.bvh:18: expected a positive frame time in seconds, found \"-0.04\""},
        {"NaN frame time", with("Frame Time: 0.04", "Frame Time: NaN"),
         "bad.bvh:18: expected a positive frame time in seconds, found \"NaN\""},
        {"missing Frame Time", with("Frame Time: 0.04\n", ""), "bad.bvh:18: expected \"Frame Time:\", found \"0.0000\""},
        {"non-number in a row", with("0.0000 90.0000 0.0000 0.0000 0.0000", "0.0000 90.0000 0.0000 0.0000 x"),
         "bad.bvh:19: frame 0, value 5: expected a number, found \"x\""},
        {"NaN in a row", with("20.0000 0.0000 0.0000", "nan 0.0000 0.0000"),
         "bad.bvh:20: frame 1, value 7: expected a number, found \"nan\""},
        {"infinity in a row", with("20.0000 0.0000 0.0000", "1e999 0.0000 0.0000"),
         "bad.bvh:20: frame 1, value 7: expected a number, found \"1e999\""},
        {"short row", with("20.0000 0.0000 0.0000\n", "20.0000 0.0000\n"), "bad.bvh:20: frame 1 has 8 values, expected 9"},
        {"long row", with("10.0000 0.0000 0.0000\n", "10.0000 0.0000 0.0000 5\n"),
         "bad.bvh:19: frame 0 has more than 9 values"},
        {"fewer rows than Frames", with("Frames: 2", "Frames: 3"), "bad.bvh:17: Frames: 3 but the file ends after 2 rows"},
    };
}

} // namespace

TEST(BvhMalformed, EachCaseGivesItsExactError)
{
    const auto cases = badCases();
    ASSERT_GE(cases.size(), 15u);
    for (const BadCase& c : cases) {
        SCOPED_TRACE(c.label);
        auto result = readBvh(c.text, QStringLiteral("bad.bvh"));
        ASSERT_FALSE(result.ok());
        EXPECT_EQ(result.error().toString().toStdString(), std::string(c.error));
    }
}

TEST(BvhMalformed, TheBaseCaseIsValid)
{
    auto result = readBvh(kValid, QStringLiteral("good.bvh"));
    ASSERT_TRUE(result.ok()) << qPrintable(result.error().toString());
    EXPECT_EQ(result->clip.motion.value(1, 6), 20.0);
}

TEST(BvhMalformed, EveryTruncationOfAValidFileIsAnErrorOrAValidClip)
{
    // Cutting the file anywhere gives an error with a message, except cuts inside the last
    // row that still leave it 9 numbers (they only shorten the final value).
    const QByteArray full(kValid);
    for (qsizetype n = 0; n < full.size(); ++n) {
        auto result = readBvh(full.left(n), QStringLiteral("cut.bvh"));
        if (result.ok())
            EXPECT_GT(n, full.lastIndexOf('\n', full.size() - 2)) << "cut at " << n;
        else
            EXPECT_FALSE(result.error().message.isEmpty());
    }
}

TEST(BvhMalformed, TheFormatInterfaceNamesTheFile)
{
    QByteArray text = with("Frames: 2", "Frames: 0");
    QBuffer buffer(&text);
    buffer.open(QIODevice::ReadOnly);
    BvhFormat format;
    auto result = format.read(buffer, ReadOptions{QStringLiteral("/tmp/clip.bvh"), {}});
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().file, QStringLiteral("/tmp/clip.bvh"));
    EXPECT_EQ(result.error().line, 17);
}

TEST(BvhMalformed, MissingFileAndUnknownExtensionAreClearErrors)
{
    auto missing = readMotionFile(QStringLiteral("/nonexistent/walk.bvh"));
    ASSERT_FALSE(missing.ok());
    EXPECT_TRUE(missing.error().toString().startsWith(QStringLiteral("/nonexistent/walk.bvh: cannot open: ")));
    auto unknown = readMotionFile(QStringLiteral("/tmp/walk.xyz"));
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().toString(),
              QStringLiteral("/tmp/walk.xyz: unknown motion file type \"xyz\"; expected one of: bvh, fbx, glb, gltf, dae"));
}

TEST(BvhMalformed, FuzzFindingsStayFixed)
{
    // Every input the fuzzer once broke the reader with (tests/fuzz/regressions): each must
    // read to a clip that writes and reads back identically, or give an error.
    const QDir dir(QStringLiteral(EVO_FUZZ_REGRESSIONS));
    const QStringList files = dir.entryList(QDir::Files);
    ASSERT_FALSE(files.isEmpty());
    for (const QString& name : files) {
        SCOPED_TRACE(qPrintable(name));
        QFile file(dir.filePath(name));
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        auto result = readBvh(file.readAll(), name);
        if (!result) {
            EXPECT_FALSE(result.error().message.isEmpty());
            continue;
        }
        auto again = readBvh(writeBvh(result->clip), name);
        ASSERT_TRUE(again.ok()) << qPrintable(again.error().toString());
        EXPECT_EQ(again->clip.skeleton, result->clip.skeleton);
        EXPECT_EQ(again->clip.motion, result->clip.motion);
    }
}

TEST(BvhMalformed, ByteOrderMarksBeforeAJointNameAreDropped)
{
    // Found by fuzz_bvh: "ROOT\t<BOM><BOM> A" read as "<BOM> A" (UTF-8 decoding drops only one
    // mark), was written so, and read back as "A". Every leading mark goes, and the blanks
    // between them.
    QFile file(QStringLiteral(EVO_FUZZ_REGRESSIONS "/name-with-two-byte-order-marks.bvh"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    auto result = readBvh(file.readAll(), QStringLiteral("name-with-two-byte-order-marks.bvh"));
    ASSERT_TRUE(result.ok()) << qPrintable(result.error().toString());
    ASSERT_EQ(result->clip.skeleton.jointCount(), 2);
    EXPECT_EQ(result->clip.skeleton.joint(0).name, QStringLiteral("A"));
    EXPECT_EQ(result->clip.skeleton.joint(1).name, QStringLiteral("B"));

    const QByteArray inner = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n"
                             " JOINT \xEF\xBB\xBF" "Spine\xEF\xBB\xBF" "Top\n {\n  OFFSET 0 1 0\n"
                             "  CHANNELS 1 Zrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
                             "MOTION\nFrames: 1\nFrame Time: 0.04\n1 2\n";
    auto kept = readBvh(inner, QStringLiteral("inner.bvh"));
    ASSERT_TRUE(kept.ok()) << qPrintable(kept.error().toString());
    EXPECT_EQ(kept->clip.skeleton.joint(1).name, QString::fromUtf8("Spine\xEF\xBB\xBFTop")); // a mark inside stays
}
