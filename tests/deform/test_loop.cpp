// Loops on every shared clip: the mocap walks (which start and stop) get a cycle whose wrap step
// is no larger than their own 95th-percentile frame step, every channel wraps as smoothly as it
// steps, and the body keeps travelling; the clips that cannot be looped (too short, in place,
// no stance on one side) are refused with the reason, and those that already loop say so.

#include "libevo/deform/loop.h"
#include "libevo/deform/starterspace.h"
#include "libevo/deform/channelref.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

using namespace evo;

namespace {

class Loop : public ::testing::TestWithParam<test::ClipInput> {};

// What each shared clip gives: a loop, or the refusal's words. "already" marks clips that loop
// as they are (game clips, the Fox's takes).
struct Expected {
    bool loops = false;
    const char* words = "";
    bool already = false;
};

const std::map<std::string, Expected>& expectations()
{
    static const std::map<std::string, Expected> table = {
        {"cmu_02_01_walk", {true}},
        {"cmu_01_01_long", {true}},
        {"mass_walk", {true}},
        {"cmu_07_01_walk_blender", {true}},
        {"mass_run", {false, "a loop needs a cycle of at least 0.80 s"}},
        {"makehuman_walk1", {false, "a loop needs a cycle of at least 0.80 s", true}},
        {"makehuman_zombieWalk1", {false, "does not travel", true}},
        {"kenney_character", {false, "a loop needs a cycle of at least 0.80 s", true}},
        {"assimp_skeleton", {false, "does not travel"}},
        {"fox_survey", {false, "does not travel", true}},
        {"fox_walk", {false, "a loop needs a cycle of at least 0.80 s", true}},
        {"fox_run", {false, "both feet on the ground in turn", true}},
    };
    return table;
}

} // namespace

TEST_P(Loop, MocapWalksLoopSeamlesslyAndTheRestSayWhyNot)
{
    const Clip clip = test::loadInput(GetParam());
    const auto it = expectations().find(GetParam().label);
    ASSERT_NE(it, expectations().end()) << "add " << GetParam().label << " to the table";
    const Expected& expected = it->second;
    auto loop = makeLoop(clip);
    double wrap = 0.0;
    EXPECT_EQ(clipLoops(clip, &wrap), expected.already) << "wrap step " << wrap;
    if (!expected.loops) {
        ASSERT_FALSE(loop.ok());
        EXPECT_TRUE(loop.error().message.contains(QString::fromUtf8(expected.words))) << qPrintable(loop.error().message);
        EXPECT_EQ(loop.error().message.contains(QStringLiteral("already loops")), expected.already) << qPrintable(loop.error().message);
        return;
    }
    ASSERT_TRUE(loop.ok()) << qPrintable(loop.error().message);
    const LoopResult& r = loop.value();
    std::printf("[ figures  ] %s: frames %d-%d, wrap step %.4f -> %.4f of body height (typical step %.4f)\n", GetParam().label, r.start,
                r.end - 1, r.wrapBefore, r.wrapAfter, r.typicalStep);
    const double dt = clip.motion.frameTime();
    EXPECT_GE(r.frames * dt, 0.8 - 1e-9);
    EXPECT_EQ(r.frames, r.end - r.start);
    EXPECT_LT(r.end, clip.motion.frameCount());
    EXPECT_EQ(r.clip.motion.frameCount(), r.frames);
    EXPECT_EQ(r.clip.motion.frameTime(), dt);
    // The target: the loop's wrap no larger than the clip's own 95th-percentile step.
    EXPECT_LE(r.wrapAfter, r.typicalStep);
    EXPECT_LT(r.wrapAfter, r.wrapBefore);
    EXPECT_TRUE(clipLoops(r.clip));

    // Channel by channel (independent of the pose metric): the wrap from the last frame to the
    // first moves each rotation no more than 1.5 × the largest step it takes inside the loop,
    // plus 0.5° (channels that barely move). Not the hips and above: their heading carries on.
    const Motion& m = r.clip.motion;
    const BodyRoles roles = findBodyRoles(clip);
    QStringList carried;
    for (int j = roles.pelvis >= 0 ? roles.pelvis : 0; j >= 0; j = clip.skeleton.joint(j).parent)
        carried << clip.skeleton.joint(j).name;
    for (int ch = 0; ch < m.channelCount(); ++ch) {
        const ChannelRef ref = channelRefAt(clip.skeleton, ch);
        if (!isRotation(ref.channel) || carried.contains(ref.joint))
            continue;
        double largest = 0.0;
        for (int k = 0; k + 1 < m.frameCount(); ++k)
            largest = std::max(largest, std::abs(std::remainder(m.value(k + 1, ch) - m.value(k, ch), 360.0)));
        const double wrapStep = std::abs(std::remainder(m.value(0, ch) - m.value(m.frameCount() - 1, ch), 360.0));
        EXPECT_LE(wrapStep, 1.5 * largest + 0.5) << qPrintable(channelRefAt(clip.skeleton, ch).label());
    }
    // The body keeps travelling: the hips cover the ground as the input did over the cycle.
    const Poses in = computePoses(clip), out = computePoses(r.clip);
    const int hips = roles.pelvis >= 0 ? roles.pelvis : 0;
    const Eigen::Vector3d up = roles.up.vector();
    auto ground = [&](const Poses& p, int f) {
        const Eigen::Vector3d x = p.position(f, hips);
        return Eigen::Vector3d(x - x.dot(up) * up);
    };
    const double travelIn = (ground(in, r.end - 1) - ground(in, r.start)).norm();
    const double travelOut = (ground(out, r.frames - 1) - ground(out, 0)).norm();
    EXPECT_GT(travelIn, 0.1 * roles.height);
    EXPECT_NEAR(travelOut, travelIn, 0.01 * travelIn);
}

INSTANTIATE_TEST_SUITE_P(SharedClips, Loop, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);

TEST(LoopSpace, TheStarterSpaceMovesOntoTheCycleAndStillGivesTheLoopAtItsDefaults)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    auto loop = makeLoop(clip);
    ASSERT_TRUE(loop.ok());
    auto starter = starterSearchSpace(clip);
    ASSERT_TRUE(starter.ok());
    auto moved = spaceOnExcerpt(starter.value(), clip.motion.frameCount(), loop->start, loop->end);
    ASSERT_TRUE(moved.ok()) << qPrintable(moved.error().message);
    for (const Deformer& d : moved->deformers)
        if (const auto* lattice = std::get_if<LatticeDeformer>(&d)) {
            EXPECT_EQ(lattice->startFrame, 0.0) << qPrintable(lattice->name);
            EXPECT_EQ(lattice->endFrame, double(loop->frames - 1)) << qPrintable(lattice->name);
        }
    ASSERT_TRUE(validateSearchSpace(moved.value(), loop->clip).ok());
    auto neutral = applySearchSpace(moved.value(), moved->defaultGenome(), loop->clip);
    ASSERT_TRUE(neutral.ok());
    double largest = 0.0;
    for (int f = 0; f < loop->clip.motion.frameCount(); ++f)
        for (int ch = 0; ch < loop->clip.motion.channelCount(); ++ch)
            largest = std::max(largest, std::abs(std::remainder(neutral->value(f, ch) - loop->clip.motion.value(f, ch), 360.0)));
    EXPECT_LT(largest, 1e-6);

    // A window before the cycle cannot follow it: refused, by name.
    SearchSpace early;
    early.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("early"), {latticeChannelFor(clip, 5)}, 10, 50));
    auto refused = spaceOnExcerpt(early, clip.motion.frameCount(), loop->start, loop->end);
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().message.contains(QStringLiteral("early"))) << qPrintable(refused.error().message);
}
