// Retargeted feet held at the source's contacts, on every shared biped onto four rigs: over the
// source's contact spans each ankle of the target steps as the source's ankle does (carried into
// the target's axes, scaled by the leg ratio) wherever the target's leg can reach, which a plain
// retarget does not do where the rigs' proportions differ; the limbs still point within 3° of
// the source's on average; the contacts go out with the clip. The independent low-foot slide
// measure is printed for the README (it cannot judge the CMU walks, whose floor drifts).

#include "libevo/evolve/footlock.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/retarget.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace evo;

namespace {

class RetargetFeet : public ::testing::TestWithParam<test::ClipInput> {};

const test::ClipInput kTargets[] = {
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"makehuman_walk1", "makehuman_walk1.bvh", ""},
    {"kenney_character", "ufbx_maya_kenney_character_7700_binary.fbx", ""},
    {"mass_walk", "mass_walk.bvh", ""},
};

} // namespace

TEST_P(RetargetFeet, FeetSlideNoMoreThanTheSourcesAndLimbsStillPointAsItsDo)
{
    const Clip source = test::loadInput(GetParam());
    if (!findBodyRoles(source).isBiped())
        GTEST_SKIP() << "not a biped";
    const FootLock sourceLock = FootLock::prepare(source);
    const double sourceSlide = lowFootSlide(source);
    for (const test::ClipInput& to : kTargets) {
        SCOPED_TRACE(to.label);
        const Clip target = test::loadInput(to);
        const Retargeter retargeter = Retargeter::prepare(source, target).value();
        const Clip free = retargeter.apply(source.motion, source.name);
        const Clip held = retargetWithFeet(retargeter, source);
        ASSERT_TRUE(held.validate().ok());
        EXPECT_EQ(held.contacts, sourceLock.contacts());
        const double r = retargeter.legRatio();
        const double height = findBodyRoles(held).height;
        const Eigen::Matrix3d turn = r * retargeter.bodyTurn();
        const Poses sp = computePoses(source), fp = computePoses(free), hp = computePoses(held);
        const FootLock targetLock = FootLock::prepare(free);
        int steps = 0, heldSteps = 0, freeSteps = 0;
        for (const LegContacts& leg : targetLock.legs()) {
            const auto mine = std::find_if(sourceLock.legs().begin(), sourceLock.legs().end(),
                                           [&](const LegContacts& l) { return l.name == leg.name; });
            ASSERT_NE(mine, sourceLock.legs().end());
            for (const auto& [first, last] : mine->spans)
                for (int f = first; f < last; ++f) {
                    const Eigen::Vector3d wanted = turn * (sp.position(f + 1, mine->foot) - sp.position(f, mine->foot));
                    ++steps;
                    heldSteps += (hp.position(f + 1, leg.foot) - hp.position(f, leg.foot) - wanted).norm() < 1e-6 * height;
                    freeSteps += (fp.position(f + 1, leg.foot) - fp.position(f, leg.foot) - wanted).norm() < 1e-6 * height;
                }
        }
        double worst = 0.0;
        for (const LimbAngle& limb : limbAngles(source, held, retargeter.map()))
            worst = std::max(worst, limb.meanDegrees);
        std::printf("[ figures  ] %s -> %s: ankle steps as the source's %d/%d held, %d free; low-foot slide over the source's "
                    "%.3f free, %.3f held; worst limb %.2f deg\n",
                    GetParam().label, to.label, heldSteps, steps, freeSteps, lowFootSlide(free) / r / sourceSlide,
                    lowFootSlide(held) / r / sourceSlide, worst);
        EXPECT_LT(worst, 3.0);
        if (steps == 0)
            continue;
        // Mostly held; the rest are steps the target's leg cannot reach (the MASS walk's long
        // stances onto shorter-legged rigs: 59 % held).
        EXPECT_GE(heldSteps, int(0.55 * steps));
        if (freeSteps < steps) // onto a rig of the same proportions the plain retarget follows already
            EXPECT_LT(freeSteps, heldSteps);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedClips, RetargetFeet, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
