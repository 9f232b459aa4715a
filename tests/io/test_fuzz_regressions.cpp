// What the fuzz targets in tests/fuzz check, re-run by the plain build on every input kept
// there: the project and Assimp fuzzers' regression inputs and seeds must each read to a
// value with the targets' round-trip properties, or give an error that says something. Each
// bug the fuzzing found also has its own test here with the exact error.

#include "libevo/io/assimpformat.h"
#include "libevo/io/bvhformat.h"
#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// The files of the fuzz folders named, e.g. {"regressions-project", "seeds-project"}.
QStringList fuzzInputs(const QStringList& folders)
{
    QStringList paths;
    for (const QString& folder : folders) {
        const QDir dir(QStringLiteral(EVO_FUZZ_DIR "/") + folder);
        for (const QString& name : dir.entryList(QDir::Files, QDir::Name))
            paths << dir.filePath(name);
    }
    return paths;
}

// The fuzz target's import: the file name points into a folder that does not exist (so
// relative references resolve to nothing), with the input's own extension.
Result<LoadedClip> importBytes(QByteArray bytes, const QString& name)
{
    QBuffer device(&bytes);
    device.open(QIODevice::ReadOnly);
    ReadOptions options;
    options.fileName = QStringLiteral("/nonexistent-fuzz-folder/") + name;
    return readThroughAssimp(device, options);
}

// Motion::operator== also compares a frame count only one constructor sets; compare what
// the motions hold.
void expectSameMotion(const Motion& a, const Motion& b)
{
    EXPECT_EQ(a.channelCount(), b.channelCount());
    EXPECT_EQ(a.frameTime(), b.frameTime());
    EXPECT_EQ(a.values(), b.values());
}

} // namespace

TEST(FuzzRegressions, ProjectInputsReadBackOrFailClearly)
{
    const QStringList inputs = fuzzInputs({QStringLiteral("regressions-project"), QStringLiteral("seeds-project")});
    ASSERT_FALSE(inputs.isEmpty());
    for (const QString& path : inputs) {
        SCOPED_TRACE(qPrintable(path));
        auto project = readProject(test::fileContents(path), path);
        if (!project) {
            EXPECT_FALSE(project.error().message.isEmpty());
            continue;
        }
        auto again = readProject(writeProject(project.value()), path);
        ASSERT_TRUE(again.ok()) << qPrintable(again.error().toString());
        EXPECT_EQ(again.value(), project.value());

        auto session = openSession(project.value());
        if (!session) {
            EXPECT_FALSE(session.error().message.isEmpty());
            continue;
        }
        Project stored = project.value();
        storeSession(session.value(), stored);
        auto reread = readProject(writeProject(stored), path);
        ASSERT_TRUE(reread.ok()) << qPrintable(reread.error().toString());
        auto reopened = openSession(reread.value());
        ASSERT_TRUE(reopened.ok()) << qPrintable(reopened.error().toString());
        EXPECT_EQ(reopened->generations(), session->generations());
        EXPECT_EQ(reopened->library(), session->library());
        EXPECT_EQ(reopened->current(), session->current());
        Project restored = reread.value();
        storeSession(reopened.value(), restored);
        EXPECT_TRUE(restored.evolution == stored.evolution);
    }
}

TEST(FuzzRegressions, HistoryLibrarySeedOpensWithItsState)
{
    // The seed the project fuzzer starts its evolution-state coverage from must really open
    // as a session with history and library, or the fuzzer would only see the error paths.
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/seeds-project/short_history_library.motionevo");
    auto project = readProject(test::fileContents(path), path);
    ASSERT_TRUE(project.ok()) << qPrintable(project.error().toString());
    auto session = openSession(project.value());
    ASSERT_TRUE(session.ok()) << qPrintable(session.error().toString());
    EXPECT_EQ(session->generations().size(), 2u);
    EXPECT_EQ(session->current(), 1);
    ASSERT_EQ(session->library().size(), 1u);
    EXPECT_EQ(session->library()[0].name, QStringLiteral("stride"));
    EXPECT_EQ(session->library()[0].motion.frameCount(), project->input.motion.frameCount());
}

TEST(FuzzRegressions, AssimpInputsImportOrFailClearly)
{
    const QStringList inputs = fuzzInputs({QStringLiteral("regressions-assimp"), QStringLiteral("regressions-assimp-known"),
                                           QStringLiteral("seeds-assimp")});
    ASSERT_FALSE(inputs.isEmpty());
    for (const QString& path : inputs) {
        SCOPED_TRACE(qPrintable(path));
        auto result = importBytes(test::fileContents(path), QFileInfo(path).fileName());
        if (!result) {
            EXPECT_FALSE(result.error().message.isEmpty());
            continue;
        }
        ASSERT_TRUE(result->clip.validate().ok());
        // The app embeds an imported clip in its project as BVH.
        auto bvh = readBvh(writeBvh(result->clip), QStringLiteral("import.bvh"));
        ASSERT_TRUE(bvh.ok()) << qPrintable(bvh.error().toString());
        EXPECT_EQ(bvh->clip.skeleton, result->clip.skeleton);
        expectSameMotion(bvh->clip.motion, result->clip.motion);
    }
}

TEST(FuzzRegressions, GltfBufferNamingADeviceIsAnErrorNotAHang)
{
    // A glTF whose buffer URI is "/dev/zero": the importer read it with QFile::readAll(),
    // which never ends (memory grows until the process is killed). Devices, pipes and
    // folders are now not files for Assimp.
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/gltf-buffer-dev-zero.gltf");
    const QByteArray bytes = test::fileContents(path);
    ASSERT_TRUE(bytes.contains("\"uri\": \"/dev/zero\""));
    auto result = importBytes(bytes, QStringLiteral("gltf-buffer-dev-zero.gltf"));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().toString(), QStringLiteral("/nonexistent-fuzz-folder/gltf-buffer-dev-zero.gltf: cannot import: "
                                                      "GLTF: could not open referenced file \"/dev/zero\""));
}

TEST(FuzzRegressions, AnAssimpInternalCheckIsAnErrorNotAnAbort)
{
    // A mutated binary FBX fails an ai_assert deep in Assimp's FBX converter; Debian's Assimp
    // aborts there, which took the whole program down. Our aiAssertViolation turns it into an
    // import error.
    const QByteArray bytes = test::fileContents(QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/fbx-converter-assert.fbx"));
    ASSERT_TRUE(bytes.startsWith("Kaydara FBX Binary"));
    auto result = importBytes(bytes, QStringLiteral("fbx-converter-assert.fbx"));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.error().toString(), QStringLiteral("/nonexistent-fuzz-folder/fbx-converter-assert.fbx: cannot import: "
                                                      "Assimp's internal check failed: out_idx != nullptr "
                                                      "(./code/AssetLib/FBX/FBXConverter.cpp:1523)"));
}

TEST(FuzzRegressions, LoneSurrogatesInProjectStringsRoundTrip)
{
    // JSON escapes can spell half a UTF-16 pair ("\ud800"), which UTF-8 cannot hold: the
    // clip name and a settings key with one must still write and read back unchanged.
    for (const char* name : {"clip-name-lone-surrogate.motionevo", "settings-key-lone-surrogate.motionevo"}) {
        SCOPED_TRACE(name);
        const QString path = QStringLiteral(EVO_FUZZ_DIR "/regressions-project/") + QLatin1String(name);
        auto project = readProject(test::fileContents(path), path);
        ASSERT_TRUE(project.ok()) << qPrintable(project.error().toString());
        auto again = readProject(writeProject(project.value()), path);
        ASSERT_TRUE(again.ok()) << qPrintable(again.error().toString());
        EXPECT_EQ(again.value(), project.value());
    }
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/regressions-project/clip-name-lone-surrogate.motionevo");
    EXPECT_EQ(readProject(test::fileContents(path), path)->input.name, QStringLiteral("wa") + QChar(0xd800) + QStringLiteral("lk"));
}

TEST(FuzzRegressions, NumberBeyondDoubleIsAJsonError)
{
    // 1e400 in the settings: Qt's parser refuses it, so no infinity reaches a project (it
    // would be written as null and read back as something else).
    const QString path = QStringLiteral(EVO_FUZZ_DIR "/regressions-project/number-out-of-range.motionevo");
    auto project = readProject(test::fileContents(path), path);
    ASSERT_FALSE(project.ok());
    EXPECT_EQ(project.error().toString(), path + QStringLiteral(":1: invalid JSON: illegal number"));
}
