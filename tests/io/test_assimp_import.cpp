// FBX and glTF through Assimp: the skeletons SOURCES.md describes, the file's frame rate,
// and — the real check — world positions equal to Assimp's own node transforms, evaluated
// here independently at every frame time.

#include "libevo/io/assimpformat.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <gtest/gtest.h>

#include <functional>

using namespace evo;

namespace {

struct ImportFacts {
    const char* file;
    const char* take;
    int joints, endSites, frames;
    double fps;
    const char* rootName;
};

// Joint and End Site counts against SOURCES.md: 38 LimbNodes = 31 joints + 7 "_end" leaves
// (the constant Null above them is folded into the root); 58 LimbNodes = 45 bones + 13
// "_end" leaves, under the "Root" null, which has three children and so stays the root;
// 16 LimbNodes = 14 bones + 2 "_end" leaves under the "Armature" null; the Fox skin has 24.
const ImportFacts kFacts[] = {
    {"assimp_animation_with_skeleton.fbx", "", 15, 2, 21, 24.0, "Armature"},
    {"cmu_07_01_walk_blender.fbx", "", 31, 7, 317, 120.0, "Hips"},
    {"khronos_fox.glb", "Survey", 24, 0, 83, 24.0, "_rootJoint"},
    {"khronos_fox.glb", "Walk", 24, 0, 18, 24.0, "_rootJoint"},
    {"khronos_fox.glb", "Run", 24, 0, 29, 24.0, "_rootJoint"}, // 25 keys, unevenly spaced: resampled
    {"ufbx_maya_kenney_character_7700_binary.fbx", "", 46, 13, 17, 24.0, "Root"},
};

std::string caseName(const ::testing::TestParamInfo<ImportFacts>& info)
{
    const QString take = QString::fromLatin1(info.param.take);
    return (QFileInfo(QString::fromLatin1(info.param.file)).completeBaseName() + (take.isEmpty() ? QString() : QLatin1Char('_') + take))
        .toStdString();
}

void PrintTo(const ImportFacts& facts, std::ostream* os)
{
    *os << facts.file << (*facts.take ? " " : "") << facts.take;
}

class AssimpImport : public ::testing::TestWithParam<ImportFacts> {};

// Assimp's local transform of a node at `tick`: keys interpolated with Assimp's own types.
aiMatrix4x4 localAt(const aiNode* node, const aiAnimation* animation, double tick)
{
    const aiNodeAnim* channel = nullptr;
    for (unsigned c = 0; animation && c < animation->mNumChannels; ++c) {
        if (animation->mChannels[c]->mNodeName == node->mName)
            channel = animation->mChannels[c];
    }
    if (!channel)
        return node->mTransformation;
    auto vectorAt = [tick](const aiVectorKey* keys, unsigned n) {
        unsigned i = 0;
        while (i + 1 < n && keys[i + 1].mTime <= tick) ++i;
        if (i + 1 >= n || tick <= keys[0].mTime) return tick <= keys[0].mTime ? keys[0].mValue : keys[n - 1].mValue;
        const double w = (tick - keys[i].mTime) / (keys[i + 1].mTime - keys[i].mTime);
        return keys[i].mValue + (keys[i + 1].mValue - keys[i].mValue) * ai_real(w);
    };
    const aiQuatKey* q = channel->mRotationKeys;
    const unsigned nq = channel->mNumRotationKeys;
    unsigned i = 0;
    while (i + 1 < nq && q[i + 1].mTime <= tick) ++i;
    aiQuaternion rotation = q[i].mValue;
    if (i + 1 < nq && tick > q[0].mTime) {
        const double w = (tick - q[i].mTime) / (q[i + 1].mTime - q[i].mTime);
        aiQuaternion::Interpolate(rotation, q[i].mValue, q[i + 1].mValue, ai_real(w));
    }
    return aiMatrix4x4(vectorAt(channel->mScalingKeys, channel->mNumScalingKeys), rotation.Normalize(),
                       vectorAt(channel->mPositionKeys, channel->mNumPositionKeys));
}

aiVector3D worldPosition(const aiNode* node, const aiAnimation* animation, double tick)
{
    aiMatrix4x4 m;
    for (const aiNode* n = node; n; n = n->mParent)
        m = localAt(n, animation, tick) * m;
    return aiVector3D(m.a4, m.b4, m.c4);
}

} // namespace

TEST(AssimpImportFiles, EveryFbxAndGlbInTheFolderIsCovered)
{
    QStringList covered;
    for (const ImportFacts& f : kFacts)
        covered << test::sharedMotion(QString::fromLatin1(f.file));
    covered.removeDuplicates();
    EXPECT_EQ(test::sharedMotions({QStringLiteral("fbx"), QStringLiteral("glb")}), covered);
}

TEST_P(AssimpImport, SkeletonAndTiming)
{
    const ImportFacts& facts = GetParam();
    const LoadedClip loaded = test::loadOrFail(test::sharedMotion(QString::fromLatin1(facts.file)),
                                               QString::fromLatin1(facts.take));
    const Clip& clip = loaded.clip;
    EXPECT_EQ(clip.skeleton.jointCount(), facts.joints);
    EXPECT_EQ(clip.skeleton.endSiteCount(), facts.endSites);
    EXPECT_EQ(clip.motion.frameCount(), facts.frames);
    EXPECT_NEAR(1.0 / clip.motion.frameTime(), facts.fps, 1e-9);
    EXPECT_EQ(clip.skeleton.joint(0).name, QString::fromLatin1(facts.rootName));
    for (const Joint& joint : clip.skeleton.joints())
        EXPECT_FALSE(joint.name.contains(QLatin1String("$AssimpFbx$"))) << qPrintable(joint.name);
    EXPECT_TRUE(clip.validate().ok());
}

TEST_P(AssimpImport, WorldPositionsMatchAssimpsNodeTransforms)
{
    const ImportFacts& facts = GetParam();
    const QString path = test::sharedMotion(QString::fromLatin1(facts.file));
    const Clip clip = test::loadOrFail(path, QString::fromLatin1(facts.take)).clip;
    ASSERT_GT(clip.skeleton.jointCount(), 0);

    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    const aiScene* scene = importer.ReadFile(QFile::encodeName(path).constData(), 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    const aiAnimation* animation = nullptr;
    for (unsigned a = 0; a < scene->mNumAnimations; ++a) {
        if (a == 0 || QString::fromUtf8(scene->mAnimations[a]->mName.C_Str()) == QLatin1String(facts.take))
            animation = scene->mAnimations[a];
    }
    ASSERT_NE(animation, nullptr);
    double firstTick = INFINITY;
    for (unsigned c = 0; c < animation->mNumChannels; ++c)
        firstTick = std::min(firstTick, animation->mChannels[c]->mRotationKeys[0].mTime);

    const Poses poses = computePoses(clip);
    const double tolerance = 1e-4 * clip.skeleton.restSize();
    double worst = 0.0;
    for (int f = 0; f < poses.frameCount; ++f) {
        const double tick = firstTick + f * clip.motion.frameTime() * animation->mTicksPerSecond;
        for (int j = 0; j < poses.jointCount; ++j) {
            const aiNode* node = scene->mRootNode->FindNode(clip.skeleton.joint(j).name.toUtf8().constData());
            ASSERT_NE(node, nullptr);
            const aiVector3D expected = worldPosition(node, animation, tick);
            const Eigen::Vector3d& got = poses.position(f, j);
            worst = std::max(worst, (got - Eigen::Vector3d(expected.x, expected.y, expected.z)).norm());
        }
    }
    EXPECT_LE(worst, tolerance) << "rest size " << clip.skeleton.restSize();
}

INSTANTIATE_TEST_SUITE_P(Motions, AssimpImport, ::testing::ValuesIn(kFacts), caseName);

TEST(AssimpImportFiles, FoxHasThreeTakesPickedByNameOrIndex)
{
    const QString fox = test::sharedMotion(QStringLiteral("khronos_fox.glb"));
    const LoadedClip first = test::loadOrFail(fox);
    EXPECT_EQ(first.takes, (QStringList{QStringLiteral("Survey"), QStringLiteral("Walk"), QStringLiteral("Run")}));
    EXPECT_EQ(first.clip.name, QStringLiteral("Survey"));
    EXPECT_EQ(first.clip.motion.frameCount(), 83);
    const LoadedClip byIndex = test::loadOrFail(fox, QStringLiteral("2"));
    EXPECT_EQ(byIndex.clip.name, QStringLiteral("Run"));
    const LoadedClip byName = test::loadOrFail(fox, QStringLiteral("Run"));
    EXPECT_EQ(byName.clip.motion, byIndex.clip.motion);

    ReadOptions options;
    options.take = QStringLiteral("Jump");
    auto missing = readMotionFile(fox, options);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message,
              QStringLiteral("no animation \"Jump\"; the file has: Survey, Walk, Run (by name or index 0–2)"));
}

TEST(AssimpImportFiles, ReadsFromAnyDevice)
{
    QFile file(test::sharedMotion(QStringLiteral("cmu_07_01_walk_blender.fbx")));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    QByteArray bytes = file.readAll();
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::ReadOnly);
    auto result = readThroughAssimp(buffer, ReadOptions{QStringLiteral("memory.fbx"), {}});
    ASSERT_TRUE(result.ok()) << qPrintable(result.error().toString());
    EXPECT_EQ(result->clip.skeleton.jointCount(), 31);
}

TEST(AssimpImportFiles, OldAndBrokenFbxAreRefusedClearly)
{
    auto readBytes = [](QByteArray bytes) {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::ReadOnly);
        return readThroughAssimp(buffer, ReadOptions{QStringLiteral("old.fbx"), {}});
    };
    // Binary FBX 6.1 header: magic, 0x1A 0x00, version 6100 little-endian.
    QByteArray binary("Kaydara FBX Binary  \0\x1a\0", 23);
    binary.append("\xd4\x17\0\0", 4).append(QByteArray(200, '\0'));
    auto old = readBytes(binary);
    ASSERT_FALSE(old.ok());
    EXPECT_EQ(old.error().toString(),
              QStringLiteral("old.fbx: FBX version 6.1 (FBX 2010 or older) is not supported: the importer reads "
                             "FBX 2011 (7.1) and newer. Re-export the file as FBX 2011 or later, e.g. FBX 7.4 binary."));
    auto oldAscii = readBytes("; FBX 6.1.0 project file\n; Copyright\nFBXHeaderExtension:  {\n FBXHeaderVersion: 1003\n"
                              " FBXVersion: 6100\n}\n");
    ASSERT_FALSE(oldAscii.ok());
    EXPECT_TRUE(oldAscii.error().message.startsWith(QStringLiteral("FBX version 6.1 ")));

    EXPECT_EQ(fbxVersion(QByteArray("; FBX 7.4.0 project file\n")), 7400);
    EXPECT_EQ(fbxVersion(QByteArray("hello")), std::nullopt);

    auto notFbx = readBytes("this is not an fbx file");
    ASSERT_FALSE(notFbx.ok());
    EXPECT_EQ(notFbx.error().message, QStringLiteral("not an FBX file: expected the \"Kaydara FBX Binary\" header or "
                                                     "an ASCII FBX header"));

    // A real file cut in half: Assimp's own complaint, prefixed with what we were doing.
    QFile file(test::sharedMotion(QStringLiteral("assimp_animation_with_skeleton.fbx")));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    auto cut = readBytes(file.readAll().left(5000));
    ASSERT_FALSE(cut.ok());
    EXPECT_TRUE(cut.error().toString().startsWith(QStringLiteral("old.fbx: cannot import: "))) << qPrintable(cut.error().toString());
}

TEST(AssimpImportFiles, ColladaJointsAnimationAndEndSite)
{
    // tests/data/two_bones.dae (hand-written): Root moves +1 in x per frame, Arm sits 10 up
    // and turns 45° about Z per frame, Hand is a leaf 5 along Arm's x: Arm's End Site.
    const LoadedClip loaded = test::loadOrFail(QStringLiteral(EVO_TEST_DATA "/two_bones.dae"));
    const Clip& clip = loaded.clip;
    ASSERT_EQ(clip.skeleton.jointCount(), 2);
    EXPECT_EQ(clip.skeleton.joint(0).name, QStringLiteral("Root"));
    EXPECT_EQ(clip.skeleton.joint(1).name, QStringLiteral("Arm"));
    ASSERT_TRUE(clip.skeleton.joint(1).endSite.has_value());
    EXPECT_LT((*clip.skeleton.joint(1).endSite - Eigen::Vector3d(5, 0, 0)).norm(), 1e-6);
    ASSERT_EQ(clip.motion.frameCount(), 3);
    EXPECT_NEAR(clip.motion.frameTime(), 1.0 / 30.0, 1e-12);
    const Poses poses = computePoses(clip, true);
    for (int f = 0; f < 3; ++f) {
        const double a = f * 45.0 * M_PI / 180.0;
        EXPECT_LT((poses.position(f, 1) - Eigen::Vector3d(f, 10, 0)).norm(), 1e-5) << "frame " << f;
        EXPECT_LT((poses.endSites[size_t(f) * 2 + 1] - Eigen::Vector3d(f + 5 * std::cos(a), 10 + 5 * std::sin(a), 0)).norm(),
                  1e-5) << "frame " << f;
    }
}
