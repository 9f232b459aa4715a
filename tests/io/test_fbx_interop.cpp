// Exported FBX read back by Blender (an independent reader): the bone heads Blender sees equal
// the world positions MotionEvo computes, frame by frame, up to the one uniform scale the FBX
// unit factor brings (Blender turns our centimetres into metres: 0.01). Label `interop`.
//
// What Blender makes of our files: one armature; one pose bone per joint plus one per End Site
// (our "<joint>_end" leaf LimbNodes, kept as bones since "Ignore Leaf Bones" is off by default);
// keys start at frame 1 (its default animation offset) and the dump reads the action's range.

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include "libevo/io/fbxwriter.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

// The sample (ZXY), CMU (ZYX, 120 fps as .0083333 s; the long clip shows the drift of Blender
// converting key times with its whole-number scene rate, 120 for 120.0005: 2e-4 of the body
// height by frame 2,500), MASS (ZXY, root OFFSET, 21 End Sites), MakeHuman (XYZ, Z up, 24 fps),
// Blender's own CMU FBX (non-root translation curves, a skeleton 2,000 units tall) and the Fox GLB
// as our importer reads them.
const test::ClipInput kInputs[] = {
    {"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""},
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"cmu_01_01_long", "cmu_01_01_long.bvh", ""},
    {"mass_walk", "mass_walk.bvh", ""},
    {"makehuman_walk1", "makehuman_walk1.bvh", ""},
    {"cmu_07_01_walk_blender_fbx", "cmu_07_01_walk_blender.fbx", ""},
    {"khronos_fox_Walk", "khronos_fox.glb", "Walk"},
};

class FbxInterop : public ::testing::TestWithParam<test::ClipInput> {};

} // namespace

TEST_P(FbxInterop, BlenderSeesTheSameJointPositions)
{
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it)";
    const test::ClipInput& input = GetParam();
    const Clip clip = test::loadInput(input);
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QString::fromUtf8(input.label) + QStringLiteral(".fbx"));
    ASSERT_TRUE(writeMotionFile(path, clip).ok());

    const double fps = 1.0 / clip.motion.frameTime();
    auto scene = test::blenderRead(path, fps);
    ASSERT_TRUE(scene.ok()) << scene.error().message.toStdString();
    ASSERT_EQ(scene.value().armatures.size(), 1u);
    const test::BlenderArmature& armature = scene.value().armatures[0];
    // Blender sets the scene rate from the file's TimeMode / CustomFrameRate.
    EXPECT_NEAR(scene.value().fps, fps, 1e-5 * fps);
    ASSERT_EQ(int(armature.positions.size()), clip.motion.frameCount());

    // Blender's bones by name: joints, and "<joint>_end" for End Sites.
    const Skeleton& s = clip.skeleton;
    const Poses poses = computePoses(clip, true);
    auto matched = test::matchBones(armature, s);
    ASSERT_TRUE(matched.ok()) << matched.error().toString().toStdString();
    const std::vector<test::BoneTarget>& target = matched.value();
    EXPECT_EQ(armature.bones.size(), s.jointCount() + s.endSiteCount()) << "Blender dropped or added bones";

    auto ours = [&](int frame, size_t bone) -> const Eigen::Vector3d& {
        return test::targetPosition(poses, target[bone], frame);
    };
    // The one uniform scale, by least squares over every bone and frame.
    double dot = 0.0, norm = 0.0;
    for (int f = 0; f < poses.frameCount; ++f)
        for (size_t b = 0; b < target.size(); ++b) {
            dot += armature.positions[size_t(f)][b].dot(ours(f, b));
            norm += ours(f, b).squaredNorm();
        }
    ASSERT_GT(norm, 0.0);
    const double scale = dot / norm;
    const double power = std::pow(10.0, std::round(std::log10(scale)));
    EXPECT_NEAR(scale / power, 1.0, 1e-4) << "Blender's scale " << scale << " is not a power of ten";
    // The file's UnitScaleFactor is the clip's centimetres per unit (1 when its file had no units):
    // Blender reads it into metres.
    const double metresPerUnit = clip.metresPerUnit > 0.0 ? clip.metresPerUnit : 0.01;
    EXPECT_NEAR(power, metresPerUnit, 1e-12 * metresPerUnit) << "UnitScaleFactor read into Blender's metres";

    double worst = 0.0;
    for (int f = 0; f < poses.frameCount; ++f)
        for (size_t b = 0; b < target.size(); ++b)
            worst = std::max(worst, (armature.positions[size_t(f)][b] / power - ours(f, b)).norm());
    const double height = bodyHeight(s);
    EXPECT_LE(worst, 1e-3 * height) << "largest bone head difference in file units (body height " << height << ")";
    std::printf("%s: %d bones, %d frames, scale %g, worst %.3g file units = %.2g of the body height\n", input.label,
                int(armature.bones.size()), poses.frameCount, scale, worst, worst / height);
}

INSTANTIATE_TEST_SUITE_P(Shared, FbxInterop, ::testing::ValuesIn(kInputs), test::labelName<test::ClipInput>);
