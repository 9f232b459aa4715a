// The designer's engine end to end on the bundled sample project: breeding, determinism,
// backstep, the library, filters with replacement, dispersion, saving.

#include "libevo/evolve/session.h"
#include "libevo/evolve/benchmark.h"
#include "libevo/io/sessionfile.h"
#include "tests/support/testdata.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace evo;

namespace {

Project sampleProject()
{
    auto p = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    EXPECT_TRUE(p.ok()) << qPrintable(p.error().toString());
    return p.ok() ? p.value() : Project{};
}

EvolutionSession sessionFor(const Project& project, std::uint64_t seed = 7)
{
    auto s = evo::openSession(project, seed);
    EXPECT_TRUE(s.ok()) << qPrintable(s.error().toString());
    return std::move(s.value());
}

std::vector<Genome> genomes(const Generation& g)
{
    std::vector<Genome> out;
    for (const Individual& i : g.individuals)
        out.push_back(i.genome);
    return out;
}

std::vector<PointCloud> clouds(const EvolutionSession& s, const Generation& g)
{
    std::vector<PointCloud> out;
    for (const Individual& i : g.individuals)
        out.push_back(pointCloud(s.evaluator().evaluate(i.genome, s.filters.none()).poses, {}, 1));
    return out;
}

} // namespace

TEST(Session, FirstGenerationIsMutatedClonesOfTheDefault)
{
    const Project project = sampleProject();
    EvolutionSession s = sessionFor(project);
    ASSERT_EQ(s.breed({}).value(), 0);
    const Generation& g = s.currentGeneration();
    ASSERT_EQ(g.individuals.size(), 25u);
    ASSERT_EQ(g.parents.size(), 1u);
    EXPECT_EQ(g.parents[0].genome, project.space.defaultGenome());
    int differing = 0;
    for (const Individual& i : g.individuals) {
        EXPECT_EQ(i.parents, std::vector<int>{0});
        EXPECT_TRUE(validateGenome(project.space, i.genome).ok());
        differing += i.genome != project.space.defaultGenome();
    }
    EXPECT_GE(differing, 23); // 14 genes at 30%: a clone is unchanged with probability 0.7^14 ≈ 0.7%
}

// A new session plants the feet (FilterSettings::footLock on): what it breeds is the locked
// motion, which differs from the bare phenotype on the sample walk's legs.
TEST(Session, NewSessionsPlantTheFeet)
{
    const Project project = sampleProject();
    auto created = EvolutionSession::create(project.space, project.input, 3);
    ASSERT_TRUE(created.ok()) << qPrintable(created.error().toString());
    EvolutionSession& s = created.value();
    EXPECT_TRUE(s.filters.footLock);
    EXPECT_TRUE(FilterSettings().footLock);
    ASSERT_EQ(s.breed({}).value(), 0);
    Genome genome = s.currentGeneration().individuals[0].genome;
    for (const Individual& i : s.currentGeneration().individuals)
        if (i.genome != project.space.defaultGenome()) { // the default's feet are the input's own
            genome = i.genome;
            break;
        }
    const Motion locked = s.evaluator().phenotype(genome, s.filters);
    EXPECT_EQ(s.evaluator().evaluate(genome, s.filters).motion.values(), locked.values());
    FilterSettings off = s.filters;
    off.footLock = false;
    EXPECT_EQ(s.evaluator().phenotype(genome, off).values(), s.evaluator().phenotyper().applyValid(genome).values());
    EXPECT_NE(locked.values(), s.evaluator().phenotype(genome, off).values());
}

TEST(Session, ChildrenComeFromTheSelectedParents)
{
    const Project project = sampleProject();
    EvolutionSession s = sessionFor(project);
    s.filters = s.filters.none();
    ASSERT_TRUE(s.breed({}).ok());
    s.ga.mutationProbability = 0.0; // then every gene is one of the two parents' genes
    const Generation before = s.currentGeneration();
    ASSERT_EQ(s.breed({2, 5, 11}).value(), 1);
    const Generation& g = s.currentGeneration();
    ASSERT_EQ(g.individuals.size(), 25u);
    ASSERT_EQ(g.parents.size(), 3u);
    EXPECT_EQ(g.parents[1].source, QStringLiteral("g0:5"));
    EXPECT_EQ(g.parents[1].genome, before.individuals[5].genome);
    EXPECT_EQ(g.parentGeneration, 0);
    for (const Individual& i : g.individuals) {
        ASSERT_EQ(i.parents.size(), 2u);
        ASSERT_NE(i.parents[0], i.parents[1]);
        for (size_t k = 0; k < i.genome.size(); ++k) {
            const double v = i.genome[k];
            EXPECT_TRUE(v == g.parents[size_t(i.parents[0])].genome[k] || v == g.parents[size_t(i.parents[1])].genome[k]);
        }
    }
}

TEST(Session, SameSeedSameGenerationsWithOneThreadOrMany)
{
    const Project project = sampleProject();
    auto run = [&](int threads) {
        EvolutionSession s = sessionFor(project, 99);
        BreedControl control;
        control.threads = threads;
        s.filters.maxTries = 4;
        std::vector<std::vector<Genome>> out;
        EXPECT_TRUE(s.breed({}, {}, control).ok());
        out.push_back(genomes(s.currentGeneration()));
        EXPECT_TRUE(s.breed({0, 3, 7}, {}, control).ok());
        out.push_back(genomes(s.currentGeneration()));
        EXPECT_TRUE(s.breed({1}, {}, control).ok());
        out.push_back(genomes(s.currentGeneration()));
        return std::pair{out, s.generations()};
    };
    const auto [one, oneGens] = run(1);
    const auto [many, manyGens] = run(0);
    const auto [again, againGens] = run(4);
    EXPECT_EQ(one, many);
    EXPECT_EQ(one, again);
    EXPECT_EQ(oneGens, manyGens); // scores, tries and generator states too
    EvolutionSession other = sessionFor(project, 100);
    ASSERT_TRUE(other.breed({}).ok());
    EXPECT_NE(genomes(other.currentGeneration()), one[0]);
}

TEST(Session, BackstepBranchesTheHistory)
{
    EvolutionSession s = sessionFor(sampleProject());
    ASSERT_TRUE(s.breed({}).ok());
    ASSERT_TRUE(s.breed({0, 1}).ok());
    ASSERT_TRUE(s.breed({4}).ok());
    ASSERT_TRUE(s.backstep(0).ok());
    EXPECT_EQ(s.current(), 0);
    ASSERT_EQ(s.breed({9, 10}).value(), 3);
    EXPECT_EQ(s.generations()[3].parentGeneration, 0);
    EXPECT_EQ(s.generations()[2].parentGeneration, 1);
    EXPECT_EQ(s.generations().size(), 4u); // the old branch is kept
    EXPECT_EQ(s.backstep(7).error().message, QStringLiteral("there is no generation 7"));
    EXPECT_EQ(s.breed({30}).error().message, QStringLiteral("generation 3 has no individual 30"));
}

TEST(Session, LibraryMotionsComeBackAsParents)
{
    EvolutionSession s = sessionFor(sampleProject());
    ASSERT_TRUE(s.breed({}).ok());
    ASSERT_TRUE(s.addToLibrary(4, QStringLiteral("bouncy"), {QStringLiteral("crowd")}).ok());
    ASSERT_EQ(s.library().size(), 1u);
    EXPECT_EQ(s.library()[0].genome, s.currentGeneration().individuals[4].genome);
    EXPECT_EQ(s.library()[0].motion, s.motionOf(4));
    EXPECT_EQ(s.addToLibrary(5, QStringLiteral("bouncy")).error().message,
              QStringLiteral("the library already has a motion \"bouncy\""));
    ASSERT_TRUE(s.breed({0}).ok());
    ASSERT_TRUE(s.breed({}, {QStringLiteral("bouncy")}).ok()); // from the library alone, generations later
    EXPECT_EQ(s.currentGeneration().parents[0].source, QStringLiteral("library:bouncy"));
    EXPECT_EQ(s.breed({}, {QStringLiteral("nope")}).error().message, QStringLiteral("the library has no motion \"nope\""));
    ASSERT_TRUE(s.renameInLibrary(QStringLiteral("bouncy"), QStringLiteral("springy")).ok());
    ASSERT_TRUE(s.removeFromLibrary(QStringLiteral("springy")).ok());
    EXPECT_TRUE(s.library().empty());
}

TEST(Session, SavedWithTheProjectAndResumedExactly)
{
    Project project = sampleProject();
    EvolutionSession s = sessionFor(project, 5);
    ASSERT_TRUE(s.breed({}).ok());
    ASSERT_TRUE(s.breed({1, 2}).ok());
    ASSERT_TRUE(s.addToLibrary(3, QStringLiteral("keeper")).ok());
    ASSERT_TRUE(s.backstep(0).ok());
    s.ga.mutationAmount = 0.4;
    s.filters.skate.enabled = true; // every filter scores, so any setting lost in the file shows
    s.filters.dispersion.enabled = true;
    storeSession(s, project);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("evolved.motionevo"));
    ASSERT_TRUE(saveProject(path, project).ok());
    const Project loaded = loadProject(path).value();
    EvolutionSession resumed = sessionFor(loaded, 12345); // the stored generator wins over the seed
    EXPECT_EQ(resumed.generations(), s.generations());
    EXPECT_EQ(resumed.library(), s.library());
    EXPECT_EQ(resumed.current(), 0);
    EXPECT_EQ(resumed.ga, s.ga);
    ASSERT_TRUE(s.breed({6, 8}).ok());
    ASSERT_TRUE(resumed.breed({6, 8}).ok());
    EXPECT_EQ(resumed.currentGeneration(), s.currentGeneration()); // genomes, scores, tries: same settings
}

TEST(Session, FailingChildrenAreReplacedAndTheBestKept)
{
    EvolutionSession s = sessionFor(sampleProject());
    // A balance threshold no variant meets (scores are what a child adds over the input, >= 0;
    // a negative tolerance fails even a child that adds nothing): every place uses all its
    // tries and keeps its best.
    s.filters.balance.enabled = true;
    s.filters.balance.tolerance = -1.0;
    s.filters.collision.enabled = false;
    s.filters.maxTries = 3;
    ASSERT_TRUE(s.breed({}).ok());
    const Generation& g = s.currentGeneration();
    for (const Individual& i : g.individuals) {
        EXPECT_EQ(i.tries, 3);
        EXPECT_TRUE(i.bestEffort);
        EXPECT_FALSE(i.scores.balancePass);
    }
    EXPECT_EQ(g.rejected, 25 * 3);
    // At the default threshold the sample's variants mostly pass at once.
    EvolutionSession relaxed = sessionFor(sampleProject());
    ASSERT_TRUE(relaxed.breed({}).ok());
    int passed = 0;
    for (const Individual& i : relaxed.currentGeneration().individuals)
        passed += i.scores.pass();
    EXPECT_GE(passed, 20);
}

TEST(Session, DispersionRaisesTheSmallestDistance)
{
    const Project project = sampleProject();
    double without = 0, with = 0;
    for (bool disperse : {false, true}) {
        EvolutionSession s = sessionFor(project, 21);
        s.filters = s.filters.none();
        s.filters.dispersion.enabled = disperse;
        s.filters.dispersion.level = 1.0;
        ASSERT_TRUE(s.breed({}).ok());
        const double d = smallestPairwiseDistance(clouds(s, s.currentGeneration()));
        (disperse ? with : without) = d;
        if (disperse)
            EXPECT_EQ(s.currentGeneration().dispersed, 25);
    }
    EXPECT_GT(with, without * 1.2) << "without " << without << ", with " << with;
}

// Issue 12: dispersion keeps passing children first. With one try per place, `rejected` counts
// the failing candidates among all 50 bred (25 places + 25 extra), so exactly
// min(25, 50 − rejected) of the kept 25 must pass, whatever the tolerance.
TEST(Session, DispersionKeepsPassingChildrenFirst)
{
    // Seed 1's 14-gene setup of the sample (the bundled sample now has the wider starter space,
    // whose children fail balance more often, so "enough pass" would not be met).
    auto loaded = loadProject(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"));
    ASSERT_TRUE(loaded.ok());
    const Project project = loaded.value();
    int sawTooFew = 0, sawEnough = 0;
    for (const double tolerance : {0.0, 0.5, 1.0, 2.0, 4.0}) {
        EvolutionSession s = sessionFor(project, 21);
        s.filters = s.filters.none();
        s.filters.balance.enabled = true;
        s.filters.balance.tolerance = tolerance;
        s.filters.dispersion.enabled = true;
        s.filters.dispersion.level = 1.0;
        s.filters.maxTries = 1;
        ASSERT_TRUE(s.breed({}).ok());
        const Generation& g = s.currentGeneration();
        ASSERT_EQ(g.dispersed, 25);
        int passing = 0;
        for (const Individual& i : g.individuals)
            passing += i.scores.pass();
        const int candidatesPassing = 50 - g.rejected;
        EXPECT_EQ(passing, std::min(25, candidatesPassing)) << "tolerance " << tolerance << " cm";
        (candidatesPassing < 25 ? sawTooFew : sawEnough) += 1;
    }
    // Both cases were met: too few pass (all passing kept, the rest filled) and enough pass.
    EXPECT_GT(sawTooFew, 0);
    EXPECT_GT(sawEnough, 0);
}

TEST(Session, ElitesAreTheParentsUnchanged)
{
    EvolutionSession s = sessionFor(sampleProject());
    ASSERT_TRUE(s.breed({}).ok());
    const Generation first = s.currentGeneration();
    s.ga.elitism = true;
    ASSERT_TRUE(s.breed({3, 4}).ok());
    const Generation& g = s.currentGeneration();
    ASSERT_EQ(g.individuals.size(), 25u);
    EXPECT_TRUE(g.individuals[0].elite);
    EXPECT_EQ(g.individuals[0].genome, first.individuals[3].genome);
    EXPECT_EQ(g.individuals[1].genome, first.individuals[4].genome);
    EXPECT_FALSE(g.individuals[2].elite);
}

TEST(Session, ACancelledJobLeavesTheSessionAsItWas)
{
    EvolutionSession s = sessionFor(sampleProject());
    ASSERT_TRUE(s.breed({}).ok());
    const auto before = s.generations();
    std::atomic<bool> cancel{true};
    BreedControl control;
    control.cancel = &cancel;
    auto job = s.makeJob({0, 1}).value();
    EXPECT_EQ(s.run(job, control).error().message, QStringLiteral("cancelled"));
    EXPECT_EQ(s.generations(), before);
    EXPECT_EQ(s.current(), 0);
}

TEST(Session, NoLimitTolerancesSurviveTheProjectFile)
{
    Project project = sampleProject();
    EvolutionSession s = sessionFor(project);
    s.filters.collision.tolerance = INFINITY; // "no limit"
    storeSession(s, project);
    const QByteArray text = writeProject(project);
    auto read = readProject(text, QStringLiteral("inf.motionevo"));
    ASSERT_TRUE(read.ok()) << qPrintable(read.error().toString());
    EvolutionSession back = sessionFor(read.value());
    EXPECT_TRUE(std::isinf(back.filters.collision.tolerance));
}

TEST(Session, BenchmarkCopesWithTinyPopulations)
{
    const Project project = sampleProject();
    auto t = benchmarkGeneration(project.space, project.input, 2, 1);
    ASSERT_TRUE(t.ok()) << qPrintable(t.error().message);
    EXPECT_EQ(t->population, 2);
    EXPECT_FALSE(benchmarkGeneration(project.space, project.input, 25, 0).ok());
}
