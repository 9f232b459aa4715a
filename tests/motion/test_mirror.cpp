// Mirroring on every shared clip: left and right trade places by role (the thighs, feet and
// hands swap; the spine and head keep their joints), mirroring twice gives the input within
// 1e-6 of body height, and once mirrored each foot and hand stands where its counterpart's
// mirror image stood, as far as the rig itself is symmetric.

#include "libevo/motion/mirror.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace evo;

namespace {

class Mirror : public ::testing::TestWithParam<test::ClipInput> {};

double largestDistance(const Poses& a, const Poses& b)
{
    double out = 0.0;
    for (size_t i = 0; i < a.positions.size(); ++i)
        out = std::max(out, (a.positions[i] - b.positions[i]).norm());
    return out;
}

} // namespace

TEST_P(Mirror, SwapsSidesByRoleAndKeepsTheMidline)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    auto map = mirrorJointMap(clip);
    if (roles.kind == BodyKind::Other) { // no sides: refused, and the message says why
        ASSERT_FALSE(map.ok());
        EXPECT_TRUE(map.error().message.contains(QStringLiteral("no left and right"))) << qPrintable(map.error().message);
        return;
    }
    ASSERT_TRUE(map.ok()) << qPrintable(map.error().message);
    const std::vector<int>& m = map.value();
    for (int j = 0; j < clip.skeleton.jointCount(); ++j)
        EXPECT_EQ(m[size_t(m[size_t(j)])], j) << "the map is its own inverse at " << qPrintable(clip.skeleton.joint(j).name);
    for (int side = 0; side < 2; ++side) {
        const BodyRoles::Leg& leg = roles.legs[side];
        const BodyRoles::Leg& other = roles.legs[1 - side];
        EXPECT_EQ(m[size_t(leg.thigh)], other.thigh);
        EXPECT_EQ(m[size_t(leg.foot)], other.foot);
        if (roles.arms[side].hand >= 0)
            EXPECT_EQ(m[size_t(roles.arms[side].hand)], roles.arms[1 - side].hand);
    }
    EXPECT_EQ(m[size_t(roles.pelvis)], roles.pelvis);
    for (int j : roles.spine)
        EXPECT_EQ(m[size_t(j)], j);
    if (roles.head >= 0)
        EXPECT_EQ(m[size_t(roles.head)], roles.head);
}

TEST_P(Mirror, TwiceIsTheInputAndOnceStandsOnTheOtherSide)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    if (roles.kind == BodyKind::Other)
        GTEST_SKIP() << "no sides to swap (the map test checks the refusal)";
    auto once = mirrorClip(clip);
    ASSERT_TRUE(once.ok()) << qPrintable(once.error().message);
    // The mirrored clip pairs the same joints, so mirroring it again undoes the mirror.
    auto mapOnce = mirrorJointMap(once.value());
    ASSERT_TRUE(mapOnce.ok());
    EXPECT_EQ(mapOnce.value(), mirrorJointMap(clip).value());
    auto twice = mirrorClip(once.value());
    ASSERT_TRUE(twice.ok()) << qPrintable(twice.error().message);
    const Poses input = computePoses(clip), back = computePoses(twice.value()), mirrored = computePoses(once.value());
    const double height = roles.height;
    ASSERT_GT(height, 0.0);
    EXPECT_LT(largestDistance(input, back), 1e-6 * height);
    EXPECT_EQ(once->motion.frameCount(), clip.motion.frameCount());
    EXPECT_EQ(once->motion.frameTime(), clip.motion.frameTime());
    // The root's path is reflected exactly; each foot and hand stands at its counterpart's
    // mirror image up to the rig's own asymmetry (bone lengths and rest angles that differ
    // between the sides: a few % of body height on the shared rigs).
    const Eigen::Matrix3d r = mirrorReflection(clip);
    const std::vector<int> map = mirrorJointMap(clip).value();
    double rootError = 0.0, limbError = 0.0;
    std::vector<int> ends;
    for (const BodyRoles::Leg& leg : roles.groundLegs())
        ends.push_back(leg.foot);
    for (const BodyRoles::Arm& arm : roles.arms)
        if (arm.hand >= 0)
            ends.push_back(arm.hand);
    for (int f = 0; f < clip.motion.frameCount(); ++f) {
        rootError = std::max(rootError, (mirrored.position(f, 0) - r * input.position(f, 0)).norm());
        for (int j : ends)
            limbError = std::max(limbError, (mirrored.position(f, map[size_t(j)]) - r * input.position(f, j)).norm());
    }
    EXPECT_LT(rootError, 1e-9 * (1.0 + height));
    std::printf("[ figures  ] %s: feet and hands within %.2f %% of body height of the mirror image\n", GetParam().label,
                100.0 * limbError / height);
    if (!ends.empty())
        EXPECT_LT(limbError, 0.05 * height);
}

INSTANTIATE_TEST_SUITE_P(SharedClips, Mirror, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
