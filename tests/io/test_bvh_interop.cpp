// Exported BVH read back by Blender (an independent reader): the joint positions Blender sees
// equal the ones MotionEvo computes for the phenotype, frame by frame. Label `interop`.

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include "libevo/deform/starterspace.h"
#include "libevo/io/projectfile.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// A phenotype away from the input: every gene at 80 % of its range.
Clip phenotypeOf(const Clip& input, const SearchSpace& space)
{
    Genome genome;
    for (const Gene& g : space.genes)
        genome.push_back(g.minimum + 0.8 * (g.maximum - g.minimum));
    Clip clip = input;
    clip.motion = applySearchSpace(space, genome, input).value();
    return clip;
}

void expectBlenderSeesTheSamePoses(const Clip& clip, const QString& name)
{
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it)";
    QTemporaryDir dir;
    const QString path = dir.filePath(name);
    ASSERT_TRUE(writeMotionFile(path, clip).ok());
    auto scene = test::blenderRead(path, 1.0 / clip.motion.frameTime());
    ASSERT_TRUE(scene.ok()) << scene.error().message.toStdString();
    ASSERT_EQ(scene.value().armatures.size(), 1u);
    const test::BlenderArmature& armature = scene.value().armatures[0];
    const Poses poses = computePoses(clip, false);
    ASSERT_EQ(int(armature.positions.size()), poses.frameCount);
    const double tolerance = 1e-3 * bodyHeight(clip.skeleton);
    int compared = 0;
    double worst = 0.0;
    for (int b = 0; b < armature.bones.size(); ++b) {
        const int joint = clip.skeleton.findJoint(armature.bones[b]);
        ASSERT_GE(joint, 0) << "Blender bone " << armature.bones[b].toStdString() << " is not a joint";
        for (int f = 0; f < poses.frameCount; ++f)
            worst = std::max(worst, (armature.positions[size_t(f)][size_t(b)] - poses.position(f, joint)).norm());
        ++compared;
    }
    EXPECT_EQ(compared, clip.skeleton.jointCount());
    EXPECT_LE(worst, tolerance) << "largest joint position difference, file units";
}

} // namespace

TEST(BvhInterop, BlenderReadsTheSamplePhenotype)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok());
    expectBlenderSeesTheSamePoses(phenotypeOf(project.value().input, project.value().space), QStringLiteral("sample.bvh"));
}

TEST(BvhInterop, BlenderReadsACmuWalkPhenotype)
{
    const Clip input = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    auto space = starterSearchSpace(input);
    ASSERT_TRUE(space.ok());
    expectBlenderSeesTheSamePoses(phenotypeOf(input, space.value()), QStringLiteral("cmu walk.bvh"));
}
