// Genotypes in one step on every shared clip: a blueprint on the legs (seed 2) and scale/offset
// genes on the spine's channels (seed 3) make all their genes at once, the default genome still
// gives the input, a gene moves the curve by its value in its unit, and a displacement curve
// mutates as one unit (one draw of the mutation probability per curve).

#include "libevo/deform/genotypes.h"
#include "libevo/deform/channelref.h"
#include "libevo/deform/starterspace.h"
#include "libevo/evolve/reproduction.h"
#include "libevo/motion/bodyroles.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

class Genotypes : public ::testing::TestWithParam<test::ClipInput> {};

// The legs' joints by role (thigh, shin, foot of both legs); for a quadruped its hind legs.
QStringList legJoints(const Clip& clip)
{
    const BodyRoles roles = findBodyRoles(clip);
    QStringList joints;
    for (const BodyRoles::Leg& leg : roles.legs)
        for (int j : {leg.thigh, leg.shin, leg.foot})
            if (j >= 0)
                joints << clip.skeleton.joint(j).name;
    return joints;
}

} // namespace

TEST_P(Genotypes, BlueprintOnTheLegsMakesEveryGeneAtOnce)
{
    const Clip clip = test::loadInput(GetParam());
    const QStringList legs = legJoints(clip);
    if (legs.isEmpty())
        GTEST_SKIP() << "no legs found";
    const SearchSpace empty;
    auto made = addBlueprintGenotype(empty, clip, legs, QStringLiteral("legs"), 3, 12.0);
    ASSERT_TRUE(made.ok()) << qPrintable(made.error().message);
    const SearchSpace& space = made.value();
    ASSERT_EQ(space.deformers.size(), 1u);
    const auto& d = std::get<DisplacementDeformer>(space.deformers[0]);
    int rotations = 0;
    for (const QString& j : legs)
        for (Channel c : clip.skeleton.joint(clip.skeleton.findJoint(j)).channels)
            rotations += isRotation(c);
    EXPECT_EQ(int(d.channels.size()), rotations);
    EXPECT_EQ(space.genes.size(), size_t(rotations * 7)); // a0, a1, b1, a2, b2, a3, b3
    for (size_t g = 0; g < space.genes.size(); ++g) {
        const Gene& gene = space.genes[g];
        const int k = (int(g) % 7 + 1) / 2;
        EXPECT_EQ(gene.unit, QStringLiteral("°"));
        EXPECT_DOUBLE_EQ(gene.maximum, 12.0 / std::max(1, k)) << qPrintable(gene.name);
        EXPECT_DOUBLE_EQ(gene.minimum, -gene.maximum);
        EXPECT_EQ(gene.defaultValue, 0.0);
    }
    // The default genome is the input; a0 of the first channel at +6° lifts that curve by 6°.
    auto same = applySearchSpace(space, space.defaultGenome(), clip);
    ASSERT_TRUE(same.ok());
    EXPECT_TRUE(same.value() == clip.motion);
    Genome lifted = space.defaultGenome();
    lifted[0] = 6.0;
    auto moved = applySearchSpace(space, lifted, clip);
    ASSERT_TRUE(moved.ok());
    const int channel = resolveChannel(clip.skeleton, d.channels[0]).value();
    for (int f = 0; f < clip.motion.frameCount(); f += std::max(1, clip.motion.frameCount() / 7))
        EXPECT_NEAR(moved->value(f, channel) - clip.motion.value(f, channel), 6.0, 1e-9) << "frame " << f;

    // Refusals name what is wrong.
    EXPECT_FALSE(addBlueprintGenotype(space, clip, legs, QStringLiteral("legs")).ok());                  // taken name
    EXPECT_FALSE(addBlueprintGenotype(empty, clip, {QStringLiteral("NoSuchJoint")}, QStringLiteral("x")).ok());
    EXPECT_FALSE(addBlueprintGenotype(empty, clip, {}, QStringLiteral("x")).ok());
}

TEST_P(Genotypes, ScaleOffsetOnTheSpineMakesTwoGenesPerChannel)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    std::vector<ChannelRef> channels;
    for (int j : roles.spine)
        for (Channel c : clip.skeleton.joint(j).channels)
            if (isRotation(c))
                channels.push_back({clip.skeleton.joint(j).name, c});
    if (channels.empty())
        GTEST_SKIP() << "no spine found";
    auto made = addScaleOffsetGenotype(SearchSpace{}, clip, channels, QStringLiteral("spine"));
    ASSERT_TRUE(made.ok()) << qPrintable(made.error().message);
    const SearchSpace& space = made.value();
    ASSERT_EQ(space.genes.size(), 2 * channels.size());
    EXPECT_EQ(space.genes[0].unit, QStringLiteral("%"));
    EXPECT_EQ(space.genes[0].defaultValue, 100.0);
    EXPECT_EQ(space.genes[1].unit, QStringLiteral("°"));
    auto same = applySearchSpace(space, space.defaultGenome(), clip);
    ASSERT_TRUE(same.ok());
    EXPECT_TRUE(same.value() == clip.motion);
    // The first channel's offset at +4°: every frame 4° higher.
    Genome offset = space.defaultGenome();
    offset[1] = 4.0;
    auto moved = applySearchSpace(space, offset, clip);
    ASSERT_TRUE(moved.ok());
    const int channel = resolveChannel(clip.skeleton, channels[0]).value();
    EXPECT_NEAR(moved->value(clip.motion.frameCount() / 2, channel) - clip.motion.value(clip.motion.frameCount() / 2, channel), 4.0,
                1e-9);
}

INSTANTIATE_TEST_SUITE_P(SharedMotions, Genotypes, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);

// A displacement curve mutates with the mutation probability as a whole: over many children of
// a blueprint, the share of channels whose curve changed is the probability (not 1 − (1 − p)^7),
// and a changed curve has every coefficient changed.
TEST(Genotypes, ADisplacementCurveMutatesAsOneCurve)
{
    const Clip clip = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    auto made = addBlueprintGenotype(SearchSpace{}, clip, legJoints(clip), QStringLiteral("legs"));
    ASSERT_TRUE(made.ok());
    const SearchSpace& space = made.value();
    const auto& d = std::get<DisplacementDeformer>(space.deformers[0]);
    const int per = d.coefficientsPerChannel();
    GaSettings ga;
    ga.mutationProbability = 0.3;
    Rng rng(7);
    const Genome parent = space.defaultGenome();
    int curves = 0, changed = 0;
    for (int child = 0; child < 400; ++child) {
        const Genome g = mutate(space, parent, ga, rng);
        for (size_t c = 0; c < d.channels.size(); ++c) {
            int moved = 0;
            for (int k = 0; k < per; ++k)
                moved += g[c * size_t(per) + size_t(k)] != parent[c * size_t(per) + size_t(k)];
            EXPECT_TRUE(moved == 0 || moved == per) << moved << " of " << per << " coefficients moved";
            changed += moved > 0;
            ++curves;
        }
    }
    const double share = double(changed) / curves;
    EXPECT_NEAR(share, 0.3, 0.03) << changed << " of " << curves; // per coefficient it would be 0.92
}
