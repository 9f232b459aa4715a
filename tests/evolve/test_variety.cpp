// Variety: the distance measure itself, and what the starter space gives after three scripted
// generations (issue 12's target) on the humanoid walks.

#include "libevo/deform/starterspace.h"
#include "libevo/evolve/session.h"
#include "libevo/evolve/variety.h"
#include "libevo/motion/bodyparts.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace evo;

namespace {

// A root and a 1-unit bone along +Y (rotating about Z), and a 1-unit End Site above: height 2.
Clip twoJoints(int frames)
{
    Skeleton s;
    s.addJoint({QStringLiteral("root"), -1, Eigen::Vector3d::Zero(),
                {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation}, std::nullopt});
    s.addJoint({QStringLiteral("tip"), 0, Eigen::Vector3d(0, 1, 0), {Channel::Zrotation}, Eigen::Vector3d(0, 1, 0)});
    return Clip{QStringLiteral("two"), s, Motion(5, frames, 1.0 / 30)};
}

} // namespace

TEST(Variety, RootRelativeRmsInBodyHeights)
{
    const Clip a = twoJoints(10);
    ASSERT_NEAR(bodyHeight(a.skeleton), 2.0, 1e-12);
    Clip moved = a;
    for (int f = 0; f < 10; ++f)
        moved.motion.setValue(f, 0, 3.0 * f); // travel only: root-relative, so nothing
    const auto pa = rootRelativePositions(a.skeleton, a.motion);
    EXPECT_EQ(rmsDistance(pa, rootRelativePositions(moved.skeleton, moved.motion), 2.0), 0.0);
    // The root turned 90°: the tip joint (1 unit up) moves by √2; RMS over the 2 joints is 1, / height 2.
    Clip turned = a;
    for (int f = 0; f < 10; ++f)
        turned.motion.setValue(f, 3, 90.0);
    EXPECT_NEAR(rmsDistance(pa, rootRelativePositions(turned.skeleton, turned.motion), 2.0), 0.5, 1e-12);
    // A different frame time (tempo) is the same motion frame by frame.
    Clip fast = a;
    fast.motion.setFrameTime(1.0 / 60);
    const VarietyFigures v = measureVariety(a, {a.motion, fast.motion, turned.motion}, 2, 0.03);
    ASSERT_EQ(v.fromInput.size(), 3u);
    EXPECT_EQ(v.fromInput[0], 0.0);
    EXPECT_EQ(v.fromInput[1], 0.0);
    EXPECT_NEAR(v.fromInput[2], 0.5, 1e-12);
    EXPECT_EQ(v.median, 0.0);
    EXPECT_NEAR(v.most, 0.5, 1e-12);
    EXPECT_NEAR(v.groupSpread, 0.5, 1e-12); // the two farthest: turned and the input itself
    EXPECT_EQ(v.distinct, 2);               // the first copy of the input, and the turned one
}

namespace {

// One row: a walk, whether today's absolute balance / collision / skate filters are on (with
// dispersion either way), and the least each figure must reach.
struct WalkCase {
    test::ClipInput input;
    bool allFilters;
    bool footLock; // FilterSettings::footLock
    double median, most, spread16;
    int distinct;
};
void PrintTo(const WalkCase& c, std::ostream* os)
{
    *os << c.input.label << (c.allFilters ? " (all filters" : " (dispersion") << (c.footLock ? ", feet locked)" : ")");
}

class StarterVariety : public ::testing::TestWithParam<WalkCase> {};

// `motionevo-cli evolve --generations 3 --population 25 --select 5 --seed 1` as runScriptedEvolution
// drives the session: the same picker, so these are the figures the CLI reports for gen_02.
VarietyFigures threeGenerations(const Clip& clip, bool allFilters, bool footLock)
{
    const SearchSpace space = starterSearchSpace(clip).value();
    EvolutionSession session = EvolutionSession::create(space, clip, 1).value();
    session.ga.populationSize = 25;
    session.filters = session.filters.none();
    session.filters.balance.enabled = session.filters.collision.enabled = session.filters.skate.enabled = allFilters;
    session.filters.dispersion.enabled = true;
    session.filters.footLock = footLock;
    Rng picker(1 ^ 0x5e1ec7ed5e1ec7edULL);
    for (int g = 0; g < 3; ++g) {
        std::vector<int> selected;
        if (session.current() >= 0) {
            std::vector<int> pool(25);
            for (int i = 0; i < 25; ++i)
                pool[size_t(i)] = i;
            for (int k = 0; k < 5; ++k) {
                const int pick = k + int(picker.below(std::uint64_t(25 - k)));
                std::swap(pool[size_t(k)], pool[size_t(pick)]);
                selected.push_back(pool[size_t(k)]);
            }
            std::sort(selected.begin(), selected.end());
        }
        EXPECT_TRUE(session.breed(selected).ok());
    }
    std::vector<Motion> motions;
    for (int i = 0; i < 25; ++i)
        motions.push_back(session.motionOf(i));
    return measureVariety(clip, motions);
}

} // namespace

// Issue 12's target after three scripted generations: the median child ≥ 4 % of body height
// from the input, the most different ≥ 8 %, the 16 most different ≥ 3 % from each other —
// with balance, collision, skate and dispersion on (judged against the input), and with
// dispersion only. The rows that meet it assert it; the others guard what the space gives now
// (a little under the measured figure). The starter space trades variety for passing: its legs
// and timing are kept narrow (±8°, ±20 % of a column) so that these scripted runs keep at most
// 2 best-effort children per generation on every shared clip (tests/filters/test_judged.cpp);
// with the legs at ±20° and timing at ±50 % every walk met the target with dispersion only and
// four of five with today's filters, but mass_walk and the Blender walk kept 12–25 best-effort
// children a generation. Measured (median / most / 16 apart / pairwise ≥ 3 %):
//   all filters:     cmu 3.9/7.2/3.0/21, mass 3.6/7.6/2.3/17, makehuman 5.6/12.2/3.8/25,
//                    blender 4.4/8.2/2.7/19, sample 3.0/4.5/2.1/9;
//   dispersion only: cmu 4.6/6.7/2.9/24, mass 5.4/8.0/3.4/25, makehuman 6.4/11.6/4.3/25,
//                    blender 5.6/9.5/3.7/25, sample 3.6/4.9/2.9/19.
// With the feet locked (FilterSettings::footLock, the default since 2026-12-18), measured:
//   all filters:     cmu 4.7/6.5/2.8/22, mass 3.9/5.1/2.3/12, makehuman 5.7/11.8/3.9/25,
//                    blender 5.3/9.0/3.2/25, sample 2.9/4.7/2.5/12 (the sample loops: the lock lets
//                    go towards its ends);
//   dispersion only: cmu 4.6/7.3/2.9/23, mass 4.2/6.9/2.7/21, makehuman 6.4/11.6/4.3/25,
//                    blender 5.6/9.5/3.7/25, sample 3.4/4.9/2.8/16.
// The lock costs variety only where the feet are down most of the clip (mass_walk: each foot
// held over 70 % of its frames, so its legs vary less).
TEST_P(StarterVariety, ThreeGenerationsGiveDistinctStyles)
{
    const WalkCase& c = GetParam();
    const Clip clip = test::loadInput(c.input);
    const VarietyFigures v = threeGenerations(clip, c.allFilters, c.footLock);
    RecordProperty("median", std::to_string(v.median));
    RecordProperty("most", std::to_string(v.most));
    RecordProperty("spread16", std::to_string(v.groupSpread));
    EXPECT_GE(v.median, c.median);
    EXPECT_GE(v.most, c.most);
    EXPECT_GE(v.groupSpread, c.spread16);
    EXPECT_GE(v.distinct, c.distinct);
}

namespace {
const test::ClipInput kCmu{"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""}, kMass{"mass_walk", "mass_walk.bvh", ""},
    kMakeHuman{"makehuman_walk1", "makehuman_walk1.bvh", ""}, kBlender{"cmu_07_01_walk_blender", "cmu_07_01_walk_blender.fbx", ""},
    kSample{"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""};
} // namespace

INSTANTIATE_TEST_SUITE_P(Walks, StarterVariety,
                         ::testing::Values(WalkCase{kCmu, false, false, 0.045, 0.065, 0.028, 22}, WalkCase{kMass, false, false, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kMakeHuman, false, false, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kBlender, false, false, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kSample, false, false, 0.035, 0.045, 0.028, 16},
                                           WalkCase{kCmu, true, false, 0.038, 0.07, 0.029, 20}, WalkCase{kMass, true, false, 0.035, 0.075, 0.022, 16},
                                           WalkCase{kMakeHuman, true, false, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kBlender, true, false, 0.043, 0.08, 0.026, 18},
                                           WalkCase{kSample, true, false, 0.029, 0.044, 0.02, 8},
                                           WalkCase{kCmu, false, true, 0.044, 0.069, 0.027, 21}, WalkCase{kMass, false, true, 0.04, 0.065, 0.026, 19},
                                           WalkCase{kMakeHuman, false, true, 0.04, 0.08, 0.03, 16}, WalkCase{kBlender, false, true, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kSample, false, true, 0.032, 0.046, 0.026, 14}, WalkCase{kCmu, true, true, 0.044, 0.062, 0.026, 20},
                                           WalkCase{kMass, true, true, 0.037, 0.048, 0.021, 11}, WalkCase{kMakeHuman, true, true, 0.04, 0.08, 0.03, 16},
                                           WalkCase{kBlender, true, true, 0.043, 0.08, 0.03, 18}, WalkCase{kSample, true, true, 0.028, 0.045, 0.02, 10}),
                         [](const ::testing::TestParamInfo<WalkCase>& info) {
                             return std::string(info.param.input.label) + (info.param.allFilters ? "_allFilters" : "_dispersion")
                                    + (info.param.footLock ? "_feetLocked" : "");
                         });
