// Seed 2's pro-active control (figure 2): joints switched off for mutation. Which genes a
// frozen joint stops, that frozen genes keep their parent's values while everything else
// stays as it would have been, breeding whole generations, and the project file.

#include "libevo/deform/starterspace.h"
#include "libevo/evolve/breeding.h"
#include "libevo/evolve/reproduction.h"
#include "libevo/evolve/session.h"
#include "libevo/io/sessionfile.h"
#include "libevo/motion/bodyroles.h"
#include "tests/support/testdata.h"

#include <QJsonArray>
#include <gtest/gtest.h>

using namespace evo;

namespace {

Project loadOrFailProject(const QString& path)
{
    auto p = loadProject(path);
    EXPECT_TRUE(p.ok()) << qPrintable(p.error().toString());
    return p.ok() ? p.value() : Project{};
}

// The bundled sample: 14 lattice genes on leftArm (genes 0–2: LeftArm, LeftForeArm),
// rightArm (3–5), leftLeg (6–7: LeftUpLeg, LeftLeg, LeftFoot), rightLeg (8–9), spine (10–11)
// and head (12–13).
Project sampleProject()
{
    return loadOrFailProject(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"));
}

EvolutionSession sessionFor(const Project& project, std::uint64_t seed = 7)
{
    auto s = evo::openSession(project, seed);
    EXPECT_TRUE(s.ok()) << qPrintable(s.error().toString());
    return std::move(s.value());
}

const QStringList kLeftArm{QStringLiteral("LeftArm"), QStringLiteral("LeftForeArm")};

// Flags with `true` at these indices.
std::vector<bool> flags(size_t n, std::initializer_list<int> on)
{
    std::vector<bool> out(n, false);
    for (int i : on)
        out[size_t(i)] = true;
    return out;
}

// A genome 30% of the way up every gene's range (not the default, so "kept" is visible).
Genome offCentre(const SearchSpace& space)
{
    Genome g;
    for (const Gene& gene : space.genes)
        g.push_back(gene.minimum + 0.3 * (gene.maximum - gene.minimum));
    return g;
}

} // namespace

TEST(Reproduction, FrozenGenesOfTheSampleAreExactlyTheFrozenLattices)
{
    const SearchSpace space = sampleProject().space;
    ASSERT_EQ(space.genes.size(), 14u);
    EXPECT_EQ(frozenGenes(space, {}), std::vector<bool>(14, false));
    EXPECT_EQ(frozenGenes(space, kLeftArm), flags(14, {0, 1, 2}));
    // A frozen joint never changes: the leftArm lattice also deforms LeftForeArm, so the elbow
    // alone freezes all of it (it used to freeze nothing and let the lattice move the elbow).
    EXPECT_EQ(frozenGenes(space, {QStringLiteral("LeftForeArm")}), flags(14, {0, 1, 2}));
    EXPECT_EQ(
        frozenGenes(space, kLeftArm + QStringList{QStringLiteral("LeftUpLeg"), QStringLiteral("LeftLeg"), QStringLiteral("LeftFoot")}),
        flags(14, {0, 1, 2, 6, 7}));
    // Names that match no channel (Hips is deformed by no lattice here) freeze nothing more.
    EXPECT_EQ(frozenGenes(space, {QStringLiteral("Hips"), QStringLiteral("Spine"), QStringLiteral("Chest")}),
              flags(14, {10, 11}));
}

// The version-1 fixture has one deformer of each kind: the per-channel layouts of
// scale–offset ("<label>.s", "<label>.o") and displacement ("<label>.a0" … "<label>.bH").
TEST(Reproduction, FrozenGenesFollowEachDeformersAttributeLayout)
{
    const SearchSpace space = loadOrFailProject(QStringLiteral(EVO_TEST_DATA "/projects/v1_walk.motionevo")).space;
    ASSERT_EQ(space.genes.size(), 4u); // arm offset, arm scale (lattice), Hips.Yposition.o, Spine.Zrotation.a1
    EXPECT_EQ(frozenGenes(space, kLeftArm), flags(4, {0, 1}));
    EXPECT_EQ(frozenGenes(space, {QStringLiteral("Hips")}), flags(4, {2}));
    EXPECT_EQ(frozenGenes(space, {QStringLiteral("Spine")}), flags(4, {3})); // not bob's Spine.Xrotation gene
    EXPECT_EQ(frozenGenes(space, {QStringLiteral("Chest"), QStringLiteral("Neck")}), flags(4, {}));

    // Every attribute of a two-channel scale–offset and a two-channel, one-harmonic displacement.
    SearchSpace s;
    const ChannelRef a{QStringLiteral("A"), Channel::Xrotation}, b{QStringLiteral("B"), Channel::Zrotation};
    s.deformers.emplace_back(ScaleOffsetDeformer::create(QStringLiteral("so"), {{a, 0.0}, {b, 0.0}}));
    s.deformers.emplace_back(DisplacementDeformer::create(QStringLiteral("d"), {a, b}, 1));
    s.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("empty"), {}, 0, 10)); // deforms nothing
    for (int d = 0; d < 2; ++d)
        for (const QString& name : attributeNames(s.deformers[size_t(d)]))
            s.genes.push_back({name, d, name, -5, 5, 0});
    s.genes.push_back({QStringLiteral("shift"), 2, QStringLiteral("shift"), -5, 5, 0});
    s.genes.push_back({QStringLiteral("gone"), 0, QStringLiteral("C.Xrotation.s"), -5, 5, 0}); // no such attribute
    ASSERT_EQ(s.genes.size(), 4u + 6u + 2u);
    // A.s A.o B.s B.o | A.a0 A.a1 A.b1 B.a0 B.a1 B.b1 | shift | gone
    EXPECT_EQ(frozenGenes(s, {QStringLiteral("A")}), flags(12, {0, 1, 4, 5, 6}));
    EXPECT_EQ(frozenGenes(s, {QStringLiteral("B")}), flags(12, {2, 3, 7, 8, 9}));
    EXPECT_EQ(frozenGenes(s, {QStringLiteral("A"), QStringLiteral("B")}), flags(12, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST(Reproduction, FrozenGenesKeepTheParentAndChangeNothingElse)
{
    const SearchSpace space = sampleProject().space;
    const auto units = crossoverUnits(space);
    const Genome parent = offCentre(space);
    GaSettings free;
    free.mutationProbability = 0.5;
    GaSettings frozen = free;
    frozen.frozenJoints = kLeftArm;
    const std::vector<bool> mask = frozenGenes(space, frozen.frozenJoints);
    int frozenWouldHaveMutated = 0, othersMutated = 0;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        Rng r0(seed), r1(seed), r2(seed);
        const Genome unfrozenChild = makeChild(space, units, {&parent}, free, r0);
        const Genome child = makeChild(space, units, {&parent}, frozen, r1, nullptr, &mask);
        EXPECT_EQ(makeChild(space, units, {&parent}, frozen, r2), child); // mask computed from the settings
        EXPECT_EQ(r1, r0) << "the same draws whatever is frozen";
        EXPECT_EQ(r2, r0);
        for (size_t g = 0; g < parent.size(); ++g) {
            if (mask[g]) {
                EXPECT_EQ(child[g], parent[g]) << "gene " << g;
                frozenWouldHaveMutated += unfrozenChild[g] != parent[g];
            } else {
                EXPECT_EQ(child[g], unfrozenChild[g]) << "gene " << g;
                othersMutated += child[g] != parent[g];
            }
        }
    }
    // 50 children × 3 frozen genes at 50%: about 75 would have mutated; 11 others: about 275.
    EXPECT_GT(frozenWouldHaveMutated, 50);
    EXPECT_GT(othersMutated, 200);

    // Two parents: frozen genes still cross over (each is one parent's value), never mutate.
    const Genome other = space.defaultGenome();
    frozen.mutationProbability = free.mutationProbability = 1.0;
    frozen.crossoverProbability = free.crossoverProbability = 0.5;
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        Rng r0(seed), r1(seed);
        std::vector<int> chosen0, chosen1;
        const Genome unfrozenChild = makeChild(space, units, {&parent, &other}, free, r0, &chosen0);
        const Genome child = makeChild(space, units, {&parent, &other}, frozen, r1, &chosen1, &mask);
        EXPECT_EQ(chosen1, chosen0);
        for (size_t g = 0; g < parent.size(); ++g) {
            if (mask[g])
                EXPECT_TRUE(child[g] == parent[g] || child[g] == other[g]) << "gene " << g;
            else
                EXPECT_EQ(child[g], unfrozenChild[g]) << "gene " << g;
        }
    }
}

TEST(Session, ABredGenerationNeverMutatesFrozenJoints)
{
    const Project project = sampleProject();
    EvolutionSession s = sessionFor(project);
    const std::vector<Parent> parents{{offCentre(project.space), QStringLiteral("p")}};
    const Genome& parent = parents[0].genome;
    const std::vector<bool> mask = flags(14, {0, 1, 2});
    GaSettings free;
    GaSettings ga = free;
    ga.frozenJoints = kLeftArm;
    Rng r0(99), r1(99);
    const Generation unfrozen = breedGeneration(s.evaluator(), parents, free, s.filters.none(), r0).value();
    const Generation g = breedGeneration(s.evaluator(), parents, ga, s.filters.none(), r1).value();
    EXPECT_EQ(g.ga.frozenJoints, kLeftArm);
    ASSERT_EQ(g.individuals.size(), 25u);
    ASSERT_EQ(unfrozen.individuals.size(), 25u);
    std::vector<int> changed(14, 0);
    for (size_t i = 0; i < g.individuals.size(); ++i) {
        const Genome& child = g.individuals[i].genome;
        for (size_t k = 0; k < child.size(); ++k) {
            if (mask[k])
                EXPECT_EQ(child[k], parent[k]) << "child " << i << ", gene " << k;
            else
                EXPECT_EQ(child[k], unfrozen.individuals[i].genome[k]) << "child " << i << ", gene " << k;
            changed[k] += child[k] != parent[k];
        }
    }
    for (size_t k = 3; k < 14; ++k)
        EXPECT_GE(changed[k], 1) << "gene " << k; // 25 children at 30%: about 7 each

    // Dispersion's extra children and the first generation (mutated clones of the default).
    FilterSettings dispersing = s.filters.none();
    dispersing.dispersion.enabled = true;
    dispersing.dispersion.level = 1.0;
    Rng r2(5);
    const Generation spread = breedGeneration(s.evaluator(), parents, ga, dispersing, r2).value();
    EXPECT_EQ(spread.dispersed, 25);
    s.ga = ga;
    s.filters = s.filters.none();
    ASSERT_EQ(s.breed({}).value(), 0);
    const Genome defaults = project.space.defaultGenome();
    for (const Generation* gen : {&spread, &s.currentGeneration()}) {
        const Genome& from = gen == &spread ? parent : defaults;
        for (const Individual& ind : gen->individuals)
            for (int k : {0, 1, 2})
                EXPECT_EQ(ind.genome[size_t(k)], from[size_t(k)]);
    }
}

TEST(Session, AFrozenJointTheSkeletonLacksIsRefused)
{
    EvolutionSession s = sessionFor(sampleProject());
    s.ga.frozenJoints = {QStringLiteral("LeftArm"), QStringLiteral("LeftElbow")};
    auto job = s.makeJob({});
    ASSERT_FALSE(job.ok());
    EXPECT_EQ(job.error().message, QStringLiteral("no joint named \"LeftElbow\" to freeze"));
    s.ga.frozenJoints = kLeftArm;
    EXPECT_TRUE(s.makeJob({}).ok());
}

TEST(Session, FrozenJointsSurviveTheProjectFile)
{
    Project project = sampleProject();
    EvolutionSession s = sessionFor(project, 3);
    ASSERT_TRUE(s.breed({}).ok()); // generation 0: nothing frozen
    s.ga.frozenJoints = {QStringLiteral("RightForeArm"), QStringLiteral("RightArm")};
    ASSERT_TRUE(s.breed({1, 4}).ok());
    storeSession(s, project);
    // Written only when set: generation 0's "ga" and a session without frozen joints are as before.
    EvolutionJson json = writeEvolution(project.evolution, project.input);
    EXPECT_EQ(json.settings[QStringLiteral("ga")].toObject()[QStringLiteral("frozenJoints")].toArray(),
              QJsonArray({QStringLiteral("RightForeArm"), QStringLiteral("RightArm")}));
    const QJsonArray gens = json.history[QStringLiteral("generations")].toArray();
    EXPECT_FALSE(gens[0].toObject()[QStringLiteral("ga")].toObject().contains(QStringLiteral("frozenJoints")));
    EXPECT_TRUE(gens[1].toObject()[QStringLiteral("ga")].toObject().contains(QStringLiteral("frozenJoints")));

    auto read = readProject(writeProject(project), QStringLiteral("frozen.motionevo"));
    ASSERT_TRUE(read.ok()) << qPrintable(read.error().toString());
    EvolutionSession back = sessionFor(read.value());
    EXPECT_EQ(back.ga, s.ga);
    EXPECT_EQ(back.ga.frozenJoints, s.ga.frozenJoints);
    EXPECT_EQ(back.generations(), s.generations());
    EXPECT_TRUE(back.generations()[0].ga.frozenJoints.isEmpty());
    ASSERT_TRUE(s.breed({2}).ok());
    ASSERT_TRUE(back.breed({2}).ok());
    EXPECT_EQ(back.currentGeneration(), s.currentGeneration());

    // Cleared again: the key goes, and a file without it reads as nothing frozen.
    s.ga.frozenJoints.clear();
    storeSession(s, project);
    json = writeEvolution(project.evolution, project.input);
    EXPECT_FALSE(json.settings[QStringLiteral("ga")].toObject().contains(QStringLiteral("frozenJoints")));
    EXPECT_TRUE(sessionFor(project).ga.frozenJoints.isEmpty());
}

TEST(Session, ABadFrozenJointNamesItsJsonPath)
{
    Project project = sampleProject();
    EvolutionSession s = sessionFor(project);
    s.ga.frozenJoints = kLeftArm;
    ASSERT_TRUE(s.breed({}).ok());
    storeSession(s, project);

    // The JSON is checked where it is read: with the project file.
    auto errorFor = [&project](const EvolutionJson& json) {
        auto read = readEvolution(json, project.input);
        return read.ok() ? QStringLiteral("(read)") : read.error().message;
    };
    const EvolutionJson good = writeEvolution(project.evolution, project.input);
    EvolutionJson bad = good;
    QJsonObject ga = bad.settings[QStringLiteral("ga")].toObject();
    ga[QStringLiteral("frozenJoints")] = QJsonArray{QStringLiteral("LeftArm"), 3};
    bad.settings[QStringLiteral("ga")] = ga;
    EXPECT_EQ(errorFor(bad), QStringLiteral("settings.ga.frozenJoints[1]: expected a string, found 3"));
    ga[QStringLiteral("frozenJoints")] = QStringLiteral("LeftArm");
    bad.settings[QStringLiteral("ga")] = ga;
    EXPECT_EQ(errorFor(bad), QStringLiteral("settings.ga.frozenJoints: expected an array, found a string"));

    bad = good;
    QJsonArray gens = bad.history[QStringLiteral("generations")].toArray();
    QJsonObject g0 = gens[0].toObject();
    QJsonObject g0ga = g0[QStringLiteral("ga")].toObject();
    g0ga[QStringLiteral("frozenJoints")] = QJsonArray{QJsonValue::Null};
    g0[QStringLiteral("ga")] = g0ga;
    gens[0] = g0;
    bad.history[QStringLiteral("generations")] = gens;
    EXPECT_EQ(errorFor(bad), QStringLiteral("history.generations[0].ga.frozenJoints[0]: expected a string, found null"));
}

namespace {

class MutateOnlyOneJoint : public ::testing::TestWithParam<test::ClipInput> {};

} // namespace

// Seed 2's figure 2 on the starter space: "Mutate Only LeftForeArm" (every other joint frozen)
// changes that joint's channels and nothing else — no shoulder, no timing, no tempo.
TEST_P(MutateOnlyOneJoint, OnlyTheLeftForearmMoves)
{
    const Clip clip = test::loadInput(GetParam());
    const int forearm = findBodyRoles(clip).arms[0].forearm;
    ASSERT_GE(forearm, 0);
    const SearchSpace space = starterSearchSpace(clip).value();
    EvolutionSession s = EvolutionSession::create(space, clip, 11).value();
    s.filters = s.filters.none();
    for (const Joint& j : clip.skeleton.joints()) {
        if (j.name != clip.skeleton.joint(forearm).name)
            s.ga.frozenJoints << j.name;
    }
    const std::vector<bool> frozen = frozenGenes(space, s.ga.frozenJoints);
    EXPECT_EQ(std::count(frozen.begin(), frozen.end(), false), 3); // leftForearm.swing, .pitch, .bend
    ASSERT_TRUE(s.breed({}).ok());
    ASSERT_TRUE(s.breed({0, 1, 2}).ok());
    const int first = clip.skeleton.firstChannel(forearm);
    const int last = first + int(clip.skeleton.joint(forearm).channels.size());
    int moved = 0;
    for (int i = 0; i < 25; ++i) {
        const Motion m = s.motionOf(i);
        EXPECT_EQ(m.frameTime(), clip.motion.frameTime()) << "child " << i;
        bool changed = false;
        for (int f = 0; f < m.frameCount(); ++f) {
            for (int c = 0; c < m.channelCount(); ++c) {
                if (c >= first && c < last)
                    changed = changed || m.value(f, c) != clip.motion.value(f, c);
                else
                    ASSERT_EQ(m.value(f, c), clip.motion.value(f, c)) << "child " << i << ", frame " << f << ", channel " << c;
            }
        }
        moved += changed;
    }
    EXPECT_GE(moved, 12); // 3 genes at 30 % over two generations: most children
}

INSTANTIATE_TEST_SUITE_P(Walks, MutateOnlyOneJoint,
                         ::testing::Values(test::ClipInput{"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
                                           test::ClipInput{"makehuman_walk1", "makehuman_walk1.bvh", ""},
                                           test::ClipInput{"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""}),
                         test::labelName<test::ClipInput>);
