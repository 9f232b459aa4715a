// Planted feet on every shared clip: the input is left as it is; in a child bred from the
// starter space each foot, over the input's contact spans, moves as the input's foot does there
// (ankle steps of the input's length), the lock never stretches a leg past the input's own
// reach, and — the target — the independent low-foot slide (ankles and toes within 2 %
// of body height of their lowest point) of locked children is the input's within 25 %.

#include "libevo/evolve/footlock.h"
#include "libevo/evolve/evaluation.h"
#include "libevo/core/random.h"
#include "libevo/deform/loop.h"
#include "libevo/deform/starterspace.h"
#include "libevo/evolve/reproduction.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

using namespace evo;

namespace {

// Measured 2026-12-18 (8 children of each kind; slides in body heights per second, ratios to the
// input's): `variants` are children as breeding makes them (the default genome mutated with the
// default GA settings), `strong` ones have every gene drawn uniformly in its range. The target
// (issue 15): locked children slide no more than the input within 25 % wherever the lock
// applies. Figures are ratios to the input's, or body heights per second for an input that
// hardly slides (kNearlyStill). Where the lock does not apply only the figures are pinned:
// - the CMU walks' floors drift (the ankles' stance height rises 7 % of body height over
//   02_01's take), so only the first frames are within 2 % of the lowest point: the measure is
//   0 for the input, and for children it counts only what happens near the take's start
//   (0.05–0.07 body heights/s on strong children, locked or not);
// - the Kenney character's 17 frames touch the ground on two single frames: nothing to hold;
// - the Fox surveying stands still (input 1e-4) and only its right feet are found on the
//   ground (the left ones stand 8 units higher in the file): the lock cuts what children add
//   by a quarter (it lets go towards the ends of a clip that loops, as the Fox's takes do).
struct SlideRow {
    const char* label;
    bool applies;
    double input; // lowFootSlide / body height, per second
    double freeVariants, lockedVariants, freeStrong, lockedStrong;
};
const SlideRow kSlides[] = {
    {"cmu_02_01_walk", false, 0.0, 0.0, 0.0, 0.071, 0.051},
    {"cmu_01_01_long", true, 0.05680, 1.050, 0.973, 1.102, 0.665},
    {"mass_walk", true, 0.65793, 0.972, 0.993, 0.881, 1.063},
    {"mass_run", true, 0.33998, 1.106, 1.041, 1.489, 1.081},
    {"makehuman_walk1", true, 2.46693, 0.944, 0.937, 0.827, 0.835},
    {"makehuman_zombieWalk1", true, 1.58948, 0.957, 0.985, 0.774, 0.867},
    {"cmu_07_01_walk_blender", false, 0.0, 0.0, 0.0, 0.0, 0.056},
    {"kenney_character", false, 0.72448, 1.121, 1.121, 1.404, 1.376},
    {"fox_survey", false, 0.00014, 0.048, 0.034, 0.182, 0.145},
    {"fox_walk", true, 2.67442, 0.924, 1.040, 0.781, 0.941},
    {"fox_run", true, 1.58555, 0.928, 0.928, 0.758, 0.745},
};
// Pinned figures are reproduced within these: ratios within 2 % of the input's slide, absolute
// figures within 0.005 body heights per second (0.9 cm/s on a person).
constexpr double kRatioTolerance = 0.02, kAbsoluteTolerance = 0.005;
// An input sliding less than this (body heights per second) is as good as still: its figures
// are absolute, not ratios.
constexpr double kNearlyStill = 1e-3;

const SlideRow* slideRow(const char* label)
{
    for (const SlideRow& row : kSlides)
        if (std::strcmp(row.label, label) == 0)
            return &row;
    return nullptr;
}

class FootLockTest : public ::testing::TestWithParam<test::ClipInput> {};

// Genomes around the default: every gene drawn uniformly in its range (a strong child).
std::vector<Genome> strongGenomes(const SearchSpace& space, int count, std::uint64_t seed)
{
    Rng rng(seed);
    std::vector<Genome> out;
    for (int k = 0; k < count; ++k) {
        Genome g = space.defaultGenome();
        for (size_t i = 0; i < g.size(); ++i)
            g[i] = space.genes[i].minimum + rng.uniform() * (space.genes[i].maximum - space.genes[i].minimum);
        out.push_back(std::move(g));
    }
    return out;
}

// Children as breeding makes them: the default genome mutated with the default GA settings.
std::vector<Genome> variantGenomes(const SearchSpace& space, int count, std::uint64_t seed)
{
    Rng rng(seed);
    std::vector<Genome> out;
    for (int k = 0; k < count; ++k)
        out.push_back(mutate(space, space.defaultGenome(), GaSettings{}, rng));
    return out;
}

} // namespace

TEST_P(FootLockTest, FeetAreHeldOverTheInputsContactsAndSlideAsTheInputs)
{
    const Clip clip = test::loadInput(GetParam());
    const FootLock lock = FootLock::prepare(clip);
    const BodyRoles roles = findBodyRoles(clip);
    const SlideRow* row = slideRow(GetParam().label);
    int spans = 0;
    for (const LegContacts& leg : lock.legs())
        spans += int(leg.spans.size());
    std::printf("[ figures  ] %s: %zu legs, %d spans\n", GetParam().label, lock.legs().size(), spans);
    if (lock.empty() || spans == 0) {
        if (row)
            EXPECT_TRUE(std::isnan(row->input)) << "the table expects the lock to apply";
        GTEST_SKIP() << (lock.empty() ? qPrintable(lock.note()) : "no foot contact on the input");
    }

    // The input's own feet are where they are: locking it changes nothing.
    Motion same = clip.motion;
    lock.apply(same);
    double moved = 0.0;
    for (size_t i = 0; i < same.values().size(); ++i)
        moved = std::max(moved, std::abs(std::remainder(same.values()[i] - clip.motion.values()[i], 360.0)));
    EXPECT_LT(moved, 1e-9);

    auto space = starterSearchSpace(clip);
    ASSERT_TRUE(space.ok());
    auto phenotyper = Phenotyper::prepare(space.value(), clip);
    ASSERT_TRUE(phenotyper.ok());
    const double inputSlide = lowFootSlide(clip);
    const bool loops = clipLoops(clip);
    const int blend = std::max(1, int(std::lround(0.1 / clip.motion.frameTime())));
    const Poses input = computePoses(clip);
    const Eigen::Vector3d up = roles.up.vector();
    auto flat = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(up) * up); };
    // Mean low-foot slide over children, free and locked; held contact steps; reach.
    auto measure = [&](const std::vector<Genome>& genomes, double& free, double& locked, int& held, int& steps) {
        free = locked = 0.0;
        for (const Genome& g : genomes) {
            Clip child = clip;
            child.motion = phenotyper->applyValid(g);
            free += lowFootSlide(child) / double(genomes.size());
            const Poses before = computePoses(child);
            lock.apply(child.motion);
            locked += lowFootSlide(child) / double(genomes.size());
            const Poses after = computePoses(child);
            for (const LegContacts& leg : lock.legs()) {
                for (const auto& [first, last] : leg.spans) {
                    for (int f = first; f < last; ++f) {
                        if (loops && (f < blend || f + 1 > child.motion.frameCount() - 1 - blend))
                            continue; // on a loop the lock lets go towards the ends
                        // Held: the ankle's and the toe's steps over the ground are as long as
                        // the input's (the span's placement may turn them), unless the leg
                        // would have to stretch past the input's reach to follow.
                        for (int j : {leg.foot, leg.toe}) {
                            if (j < 0)
                                continue;
                            const double step = flat(after.position(f + 1, j) - after.position(f, j)).norm();
                            const double wanted = flat(input.position(f + 1, j) - input.position(f, j)).norm();
                            ++steps;
                            held += std::abs(step - wanted) < 1e-6 * roles.height;
                        }
                    }
                }
                for (int f = 0; f < after.frameCount; ++f) {
                    const double was = (before.position(f, leg.foot) - before.position(f, leg.thigh)).norm();
                    const double now = (after.position(f, leg.foot) - after.position(f, leg.thigh)).norm();
                    if (std::abs(now - was) > 1e-9 * roles.height) // a frame the lock changed
                        EXPECT_LE(now, leg.reach * (1.0 + 1e-6)) << leg.name.toStdString() << " frame " << f;
                }
            }
        }
    };
    double freeV = 0, lockedV = 0, freeS = 0, lockedS = 0;
    int heldV = 0, stepsV = 0, heldS = 0, stepsS = 0;
    measure(variantGenomes(space.value(), 8, 11), freeV, lockedV, heldV, stepsV);
    measure(strongGenomes(space.value(), 8, 7), freeS, lockedS, heldS, stepsS);
    const double H = roles.height;
    // Ratios to the input's slide, or body heights per second where the input hardly slides.
    const bool relative = inputSlide / H >= kNearlyStill;
    auto figure = [&](double slide) { return relative ? slide / inputSlide : slide / H; };
    const double figures[4] = {figure(freeV), figure(lockedV), figure(freeS), figure(lockedS)};
    std::printf("[ figures  ] %s: input %.5f body heights/s; %s free %.3f locked %.3f (held %d/%d steps); strong free %.3f "
                "locked %.3f (held %d/%d)\n",
                GetParam().label, inputSlide / H, relative ? "ratios: variants" : "body heights/s: variants", figures[0], figures[1],
                heldV, stepsV, figures[2], figures[3], heldS, stepsS);
    ASSERT_NE(row, nullptr) << "add the clip to kSlides";
    EXPECT_NEAR(inputSlide / H, row->input, 1e-5);
    const double pinned[4] = {row->freeVariants, row->lockedVariants, row->freeStrong, row->lockedStrong};
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(figures[i], pinned[i], relative ? kRatioTolerance : kAbsoluteTolerance) << "figure " << i;
    if (row->applies) {
        EXPECT_TRUE(relative);
        EXPECT_LE(figures[1], 1.25) << "locked variants slide more than the input within 25 %";
        EXPECT_LE(figures[3], 1.25) << "locked strong children slide more than the input within 25 %";
    }
    // Mostly held; the rest are legs that would have to stretch past the input's reach.
    EXPECT_GE(heldV, int(0.6 * stepsV));
    EXPECT_GE(heldS, int(0.6 * stepsS));
}

INSTANTIATE_TEST_SUITE_P(SharedClips, FootLockTest, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);

// A mirrored child (the mirror gene on) has its feet held over the mirrored input's contacts:
// its left foot plants where the input's right foot did. Held by the input's own spans instead,
// the wrong foot would be pinned at the wrong times and slide. On the MASS walk, where the lock
// applies and the slide measure judges it.
TEST(FootLockMirrored, AMirroredChildIsHeldOverTheMirroredInputsContacts)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("mass_walk.bvh"))).clip;
    StarterOptions options;
    options.mirror = true;
    const SearchSpace space = starterSearchSpace(clip, options).value();
    const Phenotyper phenotyper = Phenotyper::prepare(space, clip).value();
    const IndividualEvaluator evaluator = IndividualEvaluator::prepare(phenotyper).value();
    Genome genome = space.defaultGenome();
    genome.back() = 1.0; // the mirror gene
    ASSERT_TRUE(phenotyper.mirrored(genome));
    const FootLock& lock = evaluator.footLockFor(genome);
    EXPECT_EQ(&lock, &evaluator.mirroredFootLock());
    // The mirrored lock's left foot has the input's right foot's spans.
    const std::vector<FootContacts> input = evaluator.footLock().contacts(), mirrored = lock.contacts();
    ASSERT_EQ(input.size(), 2u);
    ASSERT_EQ(mirrored.size(), 2u);
    EXPECT_EQ(mirrored[0].foot, QStringLiteral("leftFoot"));
    EXPECT_EQ(input[1].foot, QStringLiteral("rightFoot"));
    EXPECT_EQ(mirrored[0].spans, input[1].spans);
    EXPECT_EQ(mirrored[1].spans, input[0].spans);
    // At its defaults the child is the mirror image of the input, which is what the mirrored lock
    // was prepared on: that lock leaves it as it is, the input's would drag each foot through the
    // other's stance.
    FilterSettings settings = FilterSettings::defaults(clip);
    settings.footLock = true;
    Clip free = clip, held = clip, wrong = clip;
    free.motion = phenotyper.applyValid(genome);
    held.motion = evaluator.phenotype(genome, settings);
    wrong.motion = free.motion;
    evaluator.footLock().apply(wrong.motion);
    const double height = findBodyRoles(clip).height;
    const double heldMoved = test::maxPositionDifference(held, free) / height, wrongMoved = test::maxPositionDifference(wrong, free) / height;
    std::printf("[ figures  ] mirrored MASS walk: the lock moves a joint by at most %.2f %% of body height with the mirrored "
                "spans, %.2f %% with the input's\n",
                100.0 * heldMoved, 100.0 * wrongMoved);
    EXPECT_LT(heldMoved, 1e-6);
    EXPECT_GT(wrongMoved, 0.05);
    EXPECT_LE(lowFootSlide(held), 1.25 * lowFootSlide(clip));
}
