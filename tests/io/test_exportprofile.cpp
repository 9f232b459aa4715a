// Engine profiles (issue 15 item 3) on every shared clip: the profile's axis change and scale
// are exact, in-place leaves the hips on the spot, root-bone moves the travel onto a new root
// and leaves every joint's world path as it was.

#include "libevo/io/exportprofile.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"

#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace evo;

namespace {

class ExportProfileOnClip : public ::testing::TestWithParam<test::ClipInput> {};

ExportProfile profileNamed(const char* name, RootMotion mode)
{
    ExportProfile p = findExportProfile(QString::fromLatin1(name)).value();
    p.rootMotion = mode;
    return p;
}

// The horizontal part of p for a profile's up axis.
Eigen::Vector3d horizontal(const ExportProfile& p, Eigen::Vector3d v)
{
    v[p.axes.up.axis] = 0.0;
    return v;
}

// A clip through a profile with `mode` and through the same profile with keep, to compare.
struct Both {
    ExportProfile keep;
    ProfilePlan plan;
    Clip out, kept;
    double height = 0.0; // the body's height in the profile's units
};
std::optional<Both> throughProfile(const Clip& clip, const char* name, RootMotion mode)
{
    Both both;
    both.keep = profileNamed(name, RootMotion::Keep);
    const auto plan = planProfile(clip, profileNamed(name, mode));
    const auto keepPlan = planProfile(clip, both.keep);
    EXPECT_TRUE(plan.ok() && keepPlan.ok());
    if (!plan || !keepPlan)
        return std::nullopt;
    const auto out = applyProfile(clip, plan.value());
    const auto kept = applyProfile(clip, keepPlan.value());
    EXPECT_TRUE(out.ok()) << out.error().toString().toStdString();
    if (!out || !kept)
        return std::nullopt;
    both.plan = plan.value();
    both.out = out.value();
    both.kept = kept.value();
    both.height = both.plan.size.heightMetres / both.keep.metresPerUnit;
    return both;
}

} // namespace

TEST_P(ExportProfileOnClip, KeepIsTheAxisChangeAndScaleOfEveryWorldPosition)
{
    const Clip clip = test::loadInput(GetParam());
    const Poses before = computePoses(clip, true);
    for (const char* name : {"blender", "unity", "unreal", "maya"}) {
        SCOPED_TRACE(name);
        const ExportProfile profile = profileNamed(name, RootMotion::Keep);
        const auto plan = planProfile(clip, profile);
        ASSERT_TRUE(plan.ok()) << plan.error().toString().toStdString();
        const auto out = applyProfile(clip, plan.value());
        ASSERT_TRUE(out.ok()) << out.error().toString().toStdString();
        EXPECT_EQ(out->metresPerUnit, profile.metresPerUnit);
        EXPECT_EQ(out->axes, profile.axes);
        // A person or animal now stands along the profile's up and faces its forward (the up of
        // a body of neither kind is a guess from its shape, which turning may change).
        const BodyRoles roles = findBodyRoles(out.value());
        const double height = plan->size.heightMetres / profile.metresPerUnit; // in the profile's units
        if (roles.kind != BodyKind::Other) {
            EXPECT_EQ(roles.up, profile.axes.up);
            EXPECT_EQ(roles.forward, profile.axes.forward);
            EXPECT_NEAR(roles.height, height, 1e-6 * height);
        }

        const Poses after = computePoses(out.value(), true);
        double worst = 0.0;
        for (size_t i = 0; i < before.positions.size(); ++i) {
            const Eigen::Vector3d expected = plan->scale * (plan->rotation * before.positions[i]);
            worst = std::max(worst, (after.positions[i] - expected).norm());
        }
        EXPECT_LT(worst, 1e-6 * height);
    }
}

TEST_P(ExportProfileOnClip, InPlaceLeavesTheHipsOnTheSpot)
{
    const Clip clip = test::loadInput(GetParam());
    for (const char* name : {"blender", "unreal"}) {
        SCOPED_TRACE(name);
        const auto both = throughProfile(clip, name, RootMotion::InPlace);
        ASSERT_TRUE(both);
        const ExportProfile& keepProfile = both->keep;
        const Poses poses = computePoses(both->out);
        const Poses keptPoses = computePoses(both->kept);
        const int hips = both->plan.hips, last = poses.frameCount - 1;
        const double height = both->height;
        // Net travel from the first to the last frame, and the hips' largest distance from where
        // they start, against the input's own travel.
        const Eigen::Vector3d start = horizontal(keepProfile, poses.position(0, hips));
        EXPECT_LT((horizontal(keepProfile, poses.position(last, hips)) - start).norm(), 0.01 * height);
        double wander = 0.0, inputTravel = 0.0;
        for (int f = 0; f <= last; ++f) {
            wander = std::max(wander, (horizontal(keepProfile, poses.position(f, hips)) - start).norm());
            inputTravel = std::max(inputTravel, (horizontal(keepProfile, keptPoses.position(f, hips)) - start).norm());
        }
        // What is left is sway: within a fifth of the body's height (a walk travels several heights).
        EXPECT_LT(wander, 0.2 * height) << "input travel " << inputTravel / height << " heights";
        // The pose relative to the hips and the hips' height are untouched.
        double worst = 0.0;
        for (int f = 0; f <= last; ++f) {
            const Eigen::Vector3d shift = keptPoses.position(f, hips) - poses.position(f, hips);
            EXPECT_NEAR(shift[keepProfile.axes.up.axis], 0.0, 1e-9 * height);
            for (int j = 0; j < poses.jointCount; ++j)
                worst = std::max(worst, (keptPoses.position(f, j) - shift - poses.position(f, j)).norm());
        }
        EXPECT_LT(worst, 1e-6 * height);
    }
}

TEST_P(ExportProfileOnClip, RootBoneCarriesTheTravelAndLeavesEveryJointWhereItWas)
{
    const Clip clip = test::loadInput(GetParam());
    for (const char* name : {"blender", "unreal"}) {
        SCOPED_TRACE(name);
        const auto both = throughProfile(clip, name, RootMotion::RootBone);
        ASSERT_TRUE(both);
        const ExportProfile& keepProfile = both->keep;
        ASSERT_EQ(both->out.skeleton.jointCount(), clip.skeleton.jointCount() + 1);
        EXPECT_EQ(both->out.skeleton.joint(0).parent, -1);
        EXPECT_EQ(both->out.skeleton.joint(1).parent, 0);
        const Poses poses = computePoses(both->out);
        const Poses keptPoses = computePoses(both->kept, true);
        const double height = both->height;
        const int up = keepProfile.axes.up.axis, last = poses.frameCount - 1;
        double worst = 0.0, lowest = std::numeric_limits<double>::infinity();
        for (int f = 0; f <= last; ++f) {
            for (int j = 0; j < keptPoses.jointCount; ++j) {
                worst = std::max(worst, (poses.position(f, j + 1) - keptPoses.position(f, j)).norm());
                lowest = std::min(lowest, keptPoses.position(f, j)[up]);
            }
        }
        EXPECT_LT(worst, 1e-4 * height);
        // On the ground: at most the End Sites' reach below the lowest joint, never above it.
        for (int f = 0; f <= last; ++f) {
            EXPECT_LE(poses.position(f, 0)[up], lowest + 1e-9 * height);
            EXPECT_GT(poses.position(f, 0)[up], lowest - 0.2 * height);
        }
        // The root travels as the hips do from the first frame to the last (the smoothing keeps
        // both ends), and the hips stay above it.
        const int hips = both->plan.hips;
        const Eigen::Vector3d rootTravel = horizontal(keepProfile, poses.position(last, 0) - poses.position(0, 0));
        const Eigen::Vector3d hipsTravel = horizontal(keepProfile, keptPoses.position(last, hips) - keptPoses.position(0, hips));
        EXPECT_LT((rootTravel - hipsTravel).norm(), 0.01 * height);
        for (int f = 0; f <= last; ++f)
            EXPECT_LT(horizontal(keepProfile, poses.position(f, hips + 1) - poses.position(f, 0)).norm(), 0.2 * height);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedClips, ExportProfileOnClip, ::testing::ValuesIn(test::sharedClipInputs()),
                         test::labelName<test::ClipInput>);

TEST(CharacterSize, AClipWithoutUnitsIsAPersonOf175Metres)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    EXPECT_EQ(clip.metresPerUnit, 0.0);
    const CharacterSize size = characterSize(clip);
    EXPECT_NEAR(size.heightMetres, 1.75, 1e-12);
    EXPECT_NEAR(size.metresPerUnit * findBodyRoles(clip).height, 1.75, 1e-12);
    EXPECT_TRUE(size.note.contains(QLatin1String("1.75 m"))) << size.note.toStdString();
    const CharacterSize asked = characterSize(clip, 1.62);
    EXPECT_NEAR(asked.heightMetres, 1.62, 1e-12);
    EXPECT_TRUE(asked.note.isEmpty());
}

TEST(CharacterSize, TheFilesUnitsWhenTheyGiveAPlausibleSize)
{
    // mass_walk.bvh has no units; given 1 unit = 1 cm it is a 1.57 m person, which is kept.
    Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("mass_walk.bvh"))).clip;
    clip.metresPerUnit = 0.01;
    const CharacterSize size = characterSize(clip);
    EXPECT_EQ(size.metresPerUnit, 0.01);
    EXPECT_NEAR(size.heightMetres, 1.565, 0.01);
    EXPECT_TRUE(size.note.isEmpty());
}

TEST(CharacterSize, TheFoxIsNotSizedLikeAPerson)
{
    // The Fox's glTF metres make it 59.6 m tall; read as centimetres it is a 0.6 m animal.
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("khronos_fox.glb"))).clip;
    EXPECT_EQ(clip.metresPerUnit, 1.0);
    const CharacterSize size = characterSize(clip);
    EXPECT_EQ(size.metresPerUnit, 0.01);
    EXPECT_NEAR(size.heightMetres, 0.596, 0.005);
    EXPECT_TRUE(size.note.contains(QLatin1String("centimetres"))) << size.note.toStdString();
}

TEST(CharacterSize, TheBlenderFbxsCentimetresMakeAGiantSoItIsAPersonOf175Metres)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_07_01_walk_blender.fbx"))).clip;
    EXPECT_EQ(clip.metresPerUnit, 0.01);
    const CharacterSize size = characterSize(clip);
    EXPECT_NEAR(size.heightMetres, 1.75, 1e-12);
    EXPECT_TRUE(size.note.contains(QLatin1String("25.2 m"))) << size.note.toStdString();
}

TEST(ExportProfile, NamesAndRootMotionParse)
{
    EXPECT_EQ(exportProfileNames(),
              (QStringList{QStringLiteral("blender"), QStringLiteral("unity"), QStringLiteral("unreal"), QStringLiteral("maya")}));
    EXPECT_EQ(findExportProfile(u"Unreal")->metresPerUnit, 0.01);
    EXPECT_EQ(findExportProfile(u"unreal")->rootMotion, RootMotion::RootBone);
    EXPECT_EQ(findExportProfile(u"blender")->axes, (ClipAxes{{2, 1}, {1, -1}}));
    EXPECT_FALSE(findExportProfile(u"godot"));
    EXPECT_EQ(parseRootMotion(u"in-place"), RootMotion::InPlace);
    EXPECT_FALSE(parseRootMotion(u"inplace"));
}
