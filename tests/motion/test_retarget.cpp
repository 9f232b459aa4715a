// Retargeting on every shared clip: each biped's motion onto four real skeletons (the CMU
// T-pose in ZYX, MakeHuman's Z-up XYZ rig, Kenney's Maya FBX with a root above the hips, the
// MASS HumanIK rig), each limb pointing as its source's does and the travel scaled by the legs;
// there and back gives the input. Quadrupeds go onto quadrupeds; a biped onto a quadruped, or a
// body without legs, is refused with the reason.

#include "libevo/motion/retarget.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace evo;

namespace {

class Retarget : public ::testing::TestWithParam<test::ClipInput> {};

const test::ClipInput kBipedTargets[] = {
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"makehuman_walk1", "makehuman_walk1.bvh", ""},
    {"kenney_character", "ufbx_maya_kenney_character_7700_binary.fbx", ""},
    {"mass_walk", "mass_walk.bvh", ""},
};

} // namespace

TEST_P(Retarget, LimbsPointAsTheSourcesAndThereAndBackIsTheInput)
{
    const Clip source = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(source);
    if (roles.kind == BodyKind::Other) {
        auto refused = retarget(source, source);
        ASSERT_FALSE(refused.ok());
        EXPECT_TRUE(refused.error().message.contains(QStringLiteral("not a biped or a quadruped"))) << qPrintable(refused.error().message);
        return;
    }
    std::vector<test::ClipInput> targets;
    if (roles.isBiped())
        targets.assign(std::begin(kBipedTargets), std::end(kBipedTargets));
    else
        targets = {{"fox_survey", "khronos_fox.glb", "0"}};
    for (const test::ClipInput& to : targets) {
        SCOPED_TRACE(to.label);
        const Clip target = test::loadInput(to);
        auto there = retarget(source, target);
        ASSERT_TRUE(there.ok()) << qPrintable(there.error().message);
        const Clip& onTarget = there->clip;
        ASSERT_TRUE(onTarget.validate().ok());
        EXPECT_EQ(onTarget.skeleton, target.skeleton);
        EXPECT_EQ(onTarget.motion.frameCount(), source.motion.frameCount());
        EXPECT_EQ(onTarget.motion.frameTime(), source.motion.frameTime());
        const RetargetMap map = matchByRole(source, target).value();
        const std::vector<LimbAngle> limbs = limbAngles(source, onTarget, map);
        EXPECT_EQ(limbs.size(), roles.isBiped() ? 8u : 4u);
        double worstMean = 0.0;
        for (const LimbAngle& limb : limbs) {
            EXPECT_LT(limb.meanDegrees, 3.0) << qPrintable(limb.limb);
            worstMean = std::max(worstMean, limb.meanDegrees);
        }
        // There and back: the pelvis, spine, legs and arms (every joint with one of those roles)
        // come back where they were, within 1 % of body height where both rigs have spines of the
        // same length. Through a shorter spine or neck (MakeHuman's three spine joints through
        // MASS's two, CMU's two neck joints through one) the joint in between keeps its reference
        // pose and its bend is lost: up to 2.5 % at the chest, 5.5 % at the head. Fingers and rig
        // helpers without a counterpart keep the reference pose, so they are not compared.
        auto back = retarget(onTarget, source);
        ASSERT_TRUE(back.ok()) << qPrintable(back->note);
        const Poses a = computePoses(source), b = computePoses(back->clip);
        std::vector<int> body = roles.spine;
        body.push_back(roles.pelvis);
        for (const BodyRoles::Leg& leg : roles.groundLegs())
            body.insert(body.end(), {leg.thigh, leg.shin, leg.foot});
        for (const BodyRoles::Arm& arm : roles.arms)
            if (roles.isBiped())
                body.insert(body.end(), {arm.upperArm, arm.forearm, arm.hand});
        auto worst = [&](const std::vector<int>& joints) {
            double out = 0.0;
            for (int f = 0; f < a.frameCount; ++f)
                for (int j : joints)
                    if (j >= 0)
                        out = std::max(out, (a.position(f, j) - b.position(f, j)).norm());
            return out / roles.height;
        };
        const double bodyError = worst(body), headError = worst({roles.head});
        std::printf("[ figures  ] %s -> %s: leg ratio %.4f, worst limb %.3f deg on average; there and back: body %.4f %%, "
                    "head %.4f %% of body height\n",
                    GetParam().label, to.label, there->legRatio, worstMean, 100.0 * bodyError, 100.0 * headError);
        const bool sameSpine = findBodyRoles(target).spine.size() == roles.spine.size();
        EXPECT_LT(bodyError, sameSpine ? 0.01 : 0.025);
        EXPECT_LT(headError, 0.055);
        EXPECT_NEAR(back->legRatio * there->legRatio, 1.0, 1e-9);
    }
}

TEST(RetargetRefuses, ABipedOntoFourLegs)
{
    const Clip walk = test::loadInput({"cmu", "cmu_02_01_walk.bvh", ""});
    const Clip fox = test::loadInput({"fox", "khronos_fox.glb", "1"});
    auto out = retarget(walk, fox);
    ASSERT_FALSE(out.ok());
    EXPECT_TRUE(out.error().message.contains(QStringLiteral("a biped and the target a quadruped"))) << qPrintable(out.error().message);
}

INSTANTIATE_TEST_SUITE_P(SharedClips, Retarget, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
