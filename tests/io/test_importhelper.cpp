// The import helper (libevo/io/importhelper.h): Assimp runs in motionevo-import, and what
// comes back must be exactly what an import in this process gives; a file that crashes
// Assimp, or needs more memory than an import may use, is an error and nothing more.

#include "libevo/io/assimpformat.h"
#include "libevo/io/importhelper.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <gtest/gtest.h>

using namespace evo;

namespace {

ReadOptions optionsFor(const QString& path, const QString& take = {})
{
    ReadOptions options;
    options.fileName = path;
    options.take = take;
    return options;
}

// readThroughAssimp, which uses the helper when there is one.
Result<LoadedClip> readThroughFormat(const QByteArray& bytes, const ReadOptions& options)
{
    QByteArray copy = bytes;
    QBuffer device(&copy);
    device.open(QIODevice::ReadOnly);
    return readThroughAssimp(device, options);
}

void expectSameLoad(const LoadedClip& a, const LoadedClip& b)
{
    EXPECT_EQ(a.clip.name, b.clip.name);
    EXPECT_EQ(a.clip.skeleton, b.clip.skeleton);
    EXPECT_EQ(a.clip.motion, b.clip.motion); // every double bit for bit
    EXPECT_EQ(a.warnings, b.warnings);
    EXPECT_EQ(a.takes, b.takes);
}

const QString kCrashingGltf = QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/gltf-null-dereference-in-assimp.glb");

// Sets an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const QByteArray& value) : mName(name), mWasSet(qEnvironmentVariableIsSet(name)), mOld(qgetenv(name))
    {
        qputenv(name, value);
    }
    ~ScopedEnv()
    {
        if (mWasSet)
            qputenv(mName, mOld);
        else
            qunsetenv(mName);
    }

private:
    const char* mName;
    bool mWasSet;
    QByteArray mOld;
};

} // namespace

TEST(ImportHelper, IsFoundInTheBuildTree)
{
    const QString helper = importHelperPath();
    ASSERT_FALSE(helper.isEmpty());
    EXPECT_EQ(QFileInfo(helper).fileName(), QStringLiteral("motionevo-import"));
    EXPECT_TRUE(QFileInfo(helper).isExecutable());
}

TEST(ImportHelper, GivesExactlyWhatAnImportInThisProcessGives)
{
    for (const auto& [file, take] : std::vector<std::pair<QString, QString>>{
             {QStringLiteral("khronos_fox.glb"), QString()},
             {QStringLiteral("khronos_fox.glb"), QStringLiteral("Run")},
             {QStringLiteral("cmu_07_01_walk_blender.fbx"), QString()},
             {QStringLiteral("assimp_animation_with_skeleton.fbx"), QString()},
             {QStringLiteral("ufbx_maya_kenney_character_7700_binary.fbx"), QString()}}) {
        SCOPED_TRACE(qPrintable(file + QLatin1Char(' ') + take));
        const QString path = test::sharedMotion(file);
        const QByteArray bytes = test::fileContents(path);
        ASSERT_FALSE(bytes.isEmpty());
        auto here = readWithAssimp(bytes, optionsFor(path, take));
        ASSERT_TRUE(here.ok()) << qPrintable(here.error().toString());
        auto helped = importInHelper(importHelperPath(), bytes, optionsFor(path, take));
        ASSERT_TRUE(helped.ok()) << qPrintable(helped.error().toString());
        expectSameLoad(helped.value(), here.value());
    }
    // The helper's take is the one asked for.
    auto run = readMotionFile(test::sharedMotion(QStringLiteral("khronos_fox.glb")), optionsFor({}, QStringLiteral("2")));
    ASSERT_TRUE(run.ok());
    EXPECT_EQ(run->clip.name, QStringLiteral("Run"));
}

TEST(ImportHelper, PassesTheImportErrorOnUnchanged)
{
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/fbx-converter-assert.fbx");
    const QByteArray bytes = test::fileContents(path);
    auto here = readWithAssimp(bytes, optionsFor(path));
    auto helped = importInHelper(importHelperPath(), bytes, optionsFor(path));
    ASSERT_FALSE(here.ok());
    ASSERT_FALSE(helped.ok());
    EXPECT_EQ(helped.error().toString(), here.error().toString());
    EXPECT_TRUE(helped.error().message.startsWith(QStringLiteral("cannot import: Assimp's internal check failed")));

    auto missingTake = readMotionFile(test::sharedMotion(QStringLiteral("khronos_fox.glb")), optionsFor({}, QStringLiteral("Jump")));
    ASSERT_FALSE(missingTake.ok());
    EXPECT_EQ(missingTake.error().message,
              QStringLiteral("no animation \"Jump\"; the file has: Survey, Walk, Run (by name or index 0–2)"));
}

TEST(ImportHelper, AFileThatCrashesAssimpIsAnError)
{
    // Found by fuzz_assimp: a GLB whose JSON chunk length was changed makes Assimp 5.2.5's
    // glTF importer read through a null pointer. In this process that was a segmentation
    // fault of the whole program (motionevo-cli info: exit 139).
    const QByteArray bytes = test::fileContents(kCrashingGltf);
    ASSERT_TRUE(bytes.startsWith("glTF"));
    auto result = readThroughFormat(bytes, optionsFor(kCrashingGltf));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().file, kCrashingGltf);
    EXPECT_EQ(result.error().message,
              QStringLiteral("cannot import: the importer (Assimp) crashed on this file (Segmentation fault); the file is "
                             "damaged or uses something Assimp cannot read. MotionEvo itself was not affected."));
    // The next import works as before.
    auto fox = readMotionFile(test::sharedMotion(QStringLiteral("khronos_fox.glb")));
    ASSERT_TRUE(fox.ok());
    EXPECT_EQ(fox->clip.skeleton.jointCount(), 24);
}

TEST(ImportHelper, AFileNeedingMoreMemoryThanAllowedIsAnError)
{
#if defined(__SANITIZE_ADDRESS__) || (defined(__has_feature) && __has_feature(address_sanitizer))
    GTEST_SKIP() << "under AddressSanitizer the helper sets no memory limit (the sanitizer reserves terabytes)";
#endif
    // 256 MiB through a helper allowed 128 MiB in all (it needs 60–100 MiB to read the Fox):
    // reading its input already fails.
    const ScopedEnv limit("MOTIONEVO_IMPORT_MEMORY_MB", "128");
    QByteArray big("glTF");
    big.append(QByteArray((256 << 20) - 4, '\0'));
    auto result = importInHelper(importHelperPath(), big, optionsFor(QStringLiteral("huge.glb")));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().toString(), QStringLiteral("huge.glb: cannot import: the file needs more memory than an import "
                                                        "may use (128 MiB); it is probably damaged"));
}

TEST(ImportHelper, WithoutTheHelperImportsHereAndSaysSo)
{
    const ScopedEnv none("MOTIONEVO_IMPORT_HELPER", QByteArray());
    EXPECT_EQ(importHelperPath(), QString());
    const LoadedClip fox = test::loadOrFail(test::sharedMotion(QStringLiteral("khronos_fox.glb")));
    EXPECT_EQ(fox.clip.skeleton.jointCount(), 24);
    EXPECT_EQ(fox.warnings, QStringList{QStringLiteral("imported inside MotionEvo itself: the import helper "
                                                       "(motionevo-import) was not found, so a fault in Assimp would "
                                                       "have closed the program")});
}

TEST(ImportHelper, AHelperThatCannotStartIsAnError)
{
    auto result = importInHelper(QStringLiteral("/nonexistent/motionevo-import"), QByteArray("glTF"), optionsFor(QStringLiteral("a.glb")));
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.error().message.startsWith(
        QStringLiteral("cannot import: the import helper /nonexistent/motionevo-import did not start: ")))
        << qPrintable(result.error().message);
}

TEST(ImportHelper, ACancelledImportEndsTheHelper)
{
    const QString path = test::sharedMotion(QStringLiteral("ufbx_maya_kenney_character_7700_binary.fbx"));
    ReadOptions options = optionsFor(path);
    auto cancel = std::make_shared<std::atomic<bool>>(true);
    options.cancel = cancel;
    auto result = importInHelper(importHelperPath(), test::fileContents(path), options);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().toString(), path + QStringLiteral(": cannot import: cancelled"));
    // Through readMotionFile, and not cancelled: the clip.
    *cancel = false;
    auto read = readMotionFile(path, options);
    ASSERT_TRUE(read.ok()) << qPrintable(read.error().toString());
    EXPECT_GT(read->clip.skeleton.jointCount(), 1);
}

TEST(ImportHelperAnswer, RoundTripsAClipAndAnError)
{
    const QString path = test::sharedMotion(QStringLiteral("khronos_fox.glb"));
    auto loaded = readWithAssimp(test::fileContents(path), optionsFor(path));
    ASSERT_TRUE(loaded.ok());
    loaded->warnings << QStringLiteral("a warning with ünïcödé");
    auto back = decodeImport(encodeImport(loaded), path);
    ASSERT_TRUE(back.ok()) << qPrintable(back.error().toString());
    expectSameLoad(back.value(), loaded.value());

    const Result<LoadedClip> error = Error{QStringLiteral("ignored"), 12, QStringLiteral("cannot import: because")};
    auto errorBack = decodeImport(encodeImport(error), QStringLiteral("mine.fbx"));
    ASSERT_FALSE(errorBack.ok());
    EXPECT_EQ(errorBack.error().toString(), QStringLiteral("mine.fbx:12: cannot import: because"));
}

TEST(ImportHelperAnswer, EveryTruncationAndACorruptChannelAreErrors)
{
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/seeds-assimp/two_bones.dae");
    auto loaded = readWithAssimp(test::fileContents(path), optionsFor(path));
    ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
    const QByteArray answer = encodeImport(loaded);
    for (qsizetype length = 0; length < answer.size(); ++length) {
        auto cut = decodeImport(answer.left(length), QStringLiteral("cut.dae"));
        ASSERT_FALSE(cut.ok()) << length;
        EXPECT_EQ(cut.error().file, QStringLiteral("cut.dae"));
        EXPECT_TRUE(cut.error().message.startsWith(QStringLiteral("cannot import: the import helper's answer is unreadable (")))
            << qPrintable(cut.error().message);
    }
    EXPECT_FALSE(decodeImport(answer + QByteArray(1, '\0'), QStringLiteral("long.dae")).ok());

    // The first joint's first channel byte, set to a seventh channel.
    Result<LoadedClip> one = loaded;
    const QByteArray plain = encodeImport(one);
    const Joint& root = loaded->clip.skeleton.joint(0);
    ASSERT_FALSE(root.channels.empty());
    // magic 4 + version 2 + ok 1 + name (4 + 2n) + joint count 4 + joint name (4 + 2n) + parent 4 + offset 24 + count 1
    const qsizetype at = 4 + 2 + 1 + 4 + 2 * loaded->clip.name.size() + 4 + 4 + 2 * root.name.size() + 4 + 24 + 1;
    ASSERT_EQ(quint8(plain[at]), quint8(root.channels[0]));
    QByteArray corrupt = plain;
    corrupt[at] = char(6);
    auto bad = decodeImport(corrupt, QStringLiteral("bad.dae"));
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, QStringLiteral("cannot import: the import helper's answer is unreadable (channel 6 of joint 0)"));
}
