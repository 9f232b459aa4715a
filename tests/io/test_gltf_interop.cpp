// Exported glTF / GLB read by Blender (an independent reader): it makes one armature whose
// bones are our joints and End Sites, with the same number of frames, and bone heads at the
// world positions MotionEvo computes, frame by frame. Label `interop`.

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

struct Case {
    const char* label;
    const char* path; // relative to the shared motions, or absolute
    const char* take;
    bool binary;
};

const Case kCases[] = {
    {"sample_walk_glb", EVO_SAMPLE_DIR "/walk.bvh", "", true},
    {"sample_walk_gltf", EVO_SAMPLE_DIR "/walk.bvh", "", false},
    {"cmu_02_01_walk_glb", "cmu_02_01_walk.bvh", "", true},
    {"khronos_fox_Survey_glb", "khronos_fox.glb", "Survey", true},
};

class GltfInterop : public ::testing::TestWithParam<Case> {};

void PrintTo(const Case& c, std::ostream* os)
{
    *os << c.label;
}

} // namespace

TEST_P(GltfInterop, BlenderSeesTheSameBonesAndPoses)
{
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it)";
    const Case& c = GetParam();
    const Clip clip = test::loadInput({c.label, c.path, c.take});
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QString::fromLatin1(c.label) + QLatin1String(c.binary ? ".glb" : ".gltf"));
    const Status written = writeMotionFile(path, clip);
    ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();

    auto scene = test::blenderRead(path, 1.0 / clip.motion.frameTime());
    ASSERT_TRUE(scene.ok()) << scene.error().toString().toStdString();
    ASSERT_EQ(scene.value().armatures.size(), 1u);
    const test::BlenderArmature& armature = scene.value().armatures[0];
    const Poses poses = computePoses(clip, true);
    ASSERT_EQ(int(armature.positions.size()), poses.frameCount);

    const double tolerance = 1e-3 * bodyHeight(clip.skeleton);
    // Every bone is a joint or an End Site ("<joint>_end"), and every joint and End Site a bone.
    auto targets = test::matchBones(armature, clip.skeleton);
    ASSERT_TRUE(targets.ok()) << targets.error().toString().toStdString();
    int joints = 0, endSites = 0;
    double worst = 0.0;
    for (size_t b = 0; b < targets->size(); ++b) {
        const test::BoneTarget target = targets.value()[b];
        (target.endSite ? endSites : joints) += 1;
        for (int f = 0; f < poses.frameCount; ++f)
            worst = std::max(worst, (armature.positions[size_t(f)][b] - test::targetPosition(poses, target, f)).norm());
    }
    EXPECT_EQ(joints, clip.skeleton.jointCount());
    EXPECT_EQ(endSites, clip.skeleton.endSiteCount());
    EXPECT_LE(worst, tolerance) << "largest bone head difference over all frames, file units";
}

INSTANTIATE_TEST_SUITE_P(Exports, GltfInterop, ::testing::ValuesIn(kCases), test::labelName<Case>);
