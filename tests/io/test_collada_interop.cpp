// Exported Collada read back by our own importer (Assimp) and by Blender 3.4 (an independent
// reader, OpenCOLLADA): the same skeleton, frame count and frame rate, and joint positions equal
// to what MotionEvo computes, frame by frame, within 1e-3 of the body height. Label `interop`.
//
// What Blender makes of our files: one armature whose bones are the skin's joints, i.e. our
// joints and End Sites ("<joint>_end"); the anchor triangle is a mesh object bound to it. Key
// times are seconds; Blender turns them into frames of the scene rate the dump sets (the clip's).

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace evo;

namespace {

// The sample (ZXY, 30 fps), CMU (ZYX, 120 fps as .0083333 s, zero offsets), MASS (ZXY, root
// OFFSET, 21 End Sites), Blender's own CMU FBX (non-root translation curves, a skeleton 2,000
// units tall) and the Khronos Fox GLB (a glTF skin, 24 fps, not a biped) as our importer reads them.
const test::ClipInput kInputs[] = {
    {"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""},
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"mass_walk", "mass_walk.bvh", ""},
    {"cmu_07_01_walk_blender_fbx", "cmu_07_01_walk_blender.fbx", ""},
    {"khronos_fox_Survey", "khronos_fox.glb", "Survey"},
};

class ColladaInterop : public ::testing::TestWithParam<test::ClipInput> {
protected:
    // Loads the input and writes it as "<label>.dae" in a temporary folder.
    void SetUp() override
    {
        const test::ClipInput& input = GetParam();
        mClip = test::loadInput(input);
        ASSERT_GT(mClip.skeleton.jointCount(), 0);
        mPath = mDir.filePath(QString::fromUtf8(input.label) + QStringLiteral(".dae"));
        const Status written = writeMotionFile(mPath, mClip);
        ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();
    }

    Clip mClip;
    QTemporaryDir mDir;
    QString mPath;
};

} // namespace

TEST_P(ColladaInterop, OurImporterReadsBackTheSamePoses)
{
    const LoadedClip back = test::loadOrFail(mPath);
    const Skeleton& s = mClip.skeleton;
    ASSERT_EQ(back.clip.skeleton.jointCount(), s.jointCount());
    for (int j = 0; j < s.jointCount(); ++j) {
        EXPECT_EQ(back.clip.skeleton.joint(j).name, s.joint(j).name);
        EXPECT_EQ(back.clip.skeleton.joint(j).parent, s.joint(j).parent);
        EXPECT_EQ(back.clip.skeleton.joint(j).endSite.has_value(), s.joint(j).endSite.has_value()) << s.joint(j).name.toStdString();
    }
    ASSERT_EQ(back.clip.motion.frameCount(), mClip.motion.frameCount());
    EXPECT_NEAR(back.clip.motion.frameTime(), mClip.motion.frameTime(), 1e-6);
    EXPECT_EQ(back.clip.name, mClip.name);

    const Poses a = computePoses(mClip, true), b = computePoses(back.clip, true);
    double worst = 0.0;
    for (int f = 0; f < a.frameCount; ++f) {
        for (int j = 0; j < a.jointCount; ++j) {
            const size_t i = size_t(f) * size_t(a.jointCount) + size_t(j);
            worst = std::max(worst, (a.positions[i] - b.positions[i]).norm());
            if (!std::isnan(a.endSites[i].x()))
                worst = std::max(worst, (a.endSites[i] - b.endSites[i]).norm());
        }
    }
    const double height = bodyHeight(s);
    EXPECT_LE(worst, 1e-3 * height) << "largest world position difference over all frames, joints and End Sites";
    std::printf("%s (ours): %d joints, %d frames, worst %.3g file units = %.2g of the body height\n", GetParam().label,
                s.jointCount(), a.frameCount, worst, worst / height);
}

TEST_P(ColladaInterop, BlenderSeesTheSameBonesAndPoses)
{
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it)";
    const double fps = 1.0 / mClip.motion.frameTime();
    auto scene = test::blenderRead(mPath, fps);
    ASSERT_TRUE(scene.ok()) << scene.error().toString().toStdString();
    ASSERT_EQ(scene.value().armatures.size(), 1u);
    const test::BlenderArmature& armature = scene.value().armatures[0];
    const Poses poses = computePoses(mClip, true);
    ASSERT_EQ(int(armature.positions.size()), poses.frameCount) << "Blender's action spans another number of frames";

    const Skeleton& s = mClip.skeleton;
    // Every bone is a joint or an End Site ("<joint>_end"), and every joint and End Site a bone.
    auto targets = test::matchBones(armature, s);
    ASSERT_TRUE(targets.ok()) << targets.error().toString().toStdString();
    int joints = 0, endSites = 0;
    double worst = 0.0;
    for (size_t b = 0; b < targets->size(); ++b) {
        const test::BoneTarget target = targets.value()[b];
        (target.endSite ? endSites : joints) += 1;
        for (int f = 0; f < poses.frameCount; ++f)
            worst = std::max(worst, (armature.positions[size_t(f)][b] - test::targetPosition(poses, target, f)).norm());
    }
    EXPECT_EQ(joints, s.jointCount());
    EXPECT_EQ(endSites, s.endSiteCount());
    const double height = bodyHeight(s);
    EXPECT_LE(worst, 1e-3 * height) << "largest bone head difference over all frames, file units";
    std::printf("%s (Blender): %d bones, %d frames, worst %.3g file units = %.2g of the body height\n", GetParam().label,
                int(armature.bones.size()), poses.frameCount, worst, worst / height);
}

INSTANTIATE_TEST_SUITE_P(Exports, ColladaInterop, ::testing::ValuesIn(kInputs), test::labelName<test::ClipInput>);
