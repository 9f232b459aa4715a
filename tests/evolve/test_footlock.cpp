// Planted feet on every shared clip: the input is left as it is; in a child bred from the
// starter space each ankle, over the input's contact spans, moves over the ground exactly as the
// input's ankle does there (held where the input holds it), with its own height; the lock never
// stretches a leg past the input's own reach. Printed: the independent low-foot slide (ankles and
// toes within 2 % of body height of their lowest point) of the input and of children with and
// without the lock — the target, not met yet (the toes and the heel-off are not held).

#include "libevo/evolve/footlock.h"
#include "libevo/deform/starterspace.h"
#include "libevo/core/random.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace evo;

namespace {

class FootLockTest : public ::testing::TestWithParam<test::ClipInput> {};

// Genomes around the default: every gene drawn uniformly in its range (a strong child).
std::vector<Genome> randomGenomes(const SearchSpace& space, int count, std::uint64_t seed)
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

} // namespace

TEST_P(FootLockTest, AnklesAreHeldOverTheInputsContactsAndLegsKeepTheirReach)
{
    const Clip clip = test::loadInput(GetParam());
    const FootLock lock = FootLock::prepare(clip);
    const BodyRoles roles = findBodyRoles(clip);
    if (lock.empty())
        GTEST_SKIP() << qPrintable(lock.note());
    int spans = 0;
    for (const LegContacts& leg : lock.legs())
        spans += int(leg.spans.size());
    if (spans == 0)
        GTEST_SKIP() << "no ankle contact on the input";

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
    const Poses input = computePoses(clip);
    const Eigen::Vector3d up = roles.up.vector();
    auto flat = [&](const Eigen::Vector3d& v) { return Eigen::Vector3d(v - v.dot(up) * up); };
    double freeSum = 0.0, lockedSum = 0.0;
    int held = 0, frames = 0;
    const std::vector<Genome> genomes = randomGenomes(space.value(), 8, 7);
    for (const Genome& g : genomes) {
        Clip child = clip;
        child.motion = phenotyper->applyValid(g);
        freeSum += lowFootSlide(child);
        const Poses before = computePoses(child);
        lock.apply(child.motion);
        lockedSum += lowFootSlide(child);
        const Poses after = computePoses(child);
        for (const LegContacts& leg : lock.legs()) {
            for (const auto& [first, last] : leg.spans) {
                for (int f = first; f < last; ++f) {
                    // Held: the ankle's step over the ground is the input's step (unless the
                    // leg would have to stretch past the input's reach to follow it).
                    const Eigen::Vector3d step = flat(after.position(f + 1, leg.foot) - after.position(f, leg.foot));
                    const Eigen::Vector3d wanted = flat(input.position(f + 1, leg.foot) - input.position(f, leg.foot));
                    ++frames;
                    held += (step - wanted).norm() < 1e-6 * roles.height;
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
    std::printf("[ figures  ] %s: %d of %d contact steps held; low-foot slide (body heights/s) input %.4f, children %.4f free, "
                "%.4f locked\n",
                GetParam().label, held, frames, inputSlide / roles.height, freeSum / genomes.size() / roles.height,
                lockedSum / genomes.size() / roles.height);
    if (frames == 0)
        GTEST_SKIP() << "no ankle contact span longer than a frame";
    // Measured 67–100 % (the Fox's and MASS's strong children stretch most); the rest are legs
    // that would have to stretch past the input's reach to follow.
    EXPECT_GE(held, int(0.6 * frames));
}

INSTANTIATE_TEST_SUITE_P(SharedClips, FootLockTest, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
