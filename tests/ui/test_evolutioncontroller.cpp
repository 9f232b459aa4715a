// The designer's evolution without a window (EvolutionController, offscreen): breeds report
// what they did, undo and redo restore the typed state, backstep branches, the library keeps
// where a motion came from through a save and a reopen, masks say when they change nothing, and
// the first generation of every shared clip is bred.

#include "ui/document.h"
#include "ui/evolutioncontroller.h"
#include "tests/support/testdata.h"

#include "libevo/evolve/reproduction.h"
#include "libevo/io/projectfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>

using namespace evo;

namespace {

struct Fixture {
    Document doc;
    std::unique_ptr<EvolutionController> evo;

    explicit Fixture(const QString& path = QStringLiteral(":/samples/walk.motionevo"))
    {
        const Status opened = doc.open(path);
        EXPECT_TRUE(opened.ok()) << (opened ? "" : qPrintable(opened.error().toString()));
        evo = std::make_unique<EvolutionController>(&doc);
    }
    // Breeds and waits; the report of the breed.
    BreedReport breed()
    {
        const Status s = evo->breed();
        EXPECT_TRUE(s.ok()) << (s ? "" : qPrintable(s.error().message));
        evo->waitForBreed();
        return evo->lastBreed();
    }
};

// What the generation's individuals say, counted here independently of the controller.
BreedReport counted(const Generation& g)
{
    BreedReport r;
    r.generation = g.id;
    r.bred = int(g.individuals.size());
    for (const Individual& ind : g.individuals) {
        if (ind.elite)
            ++r.kept;
        else if (ind.bestEffort)
            ++r.bestEffort;
        else if (ind.tries > 1)
            ++r.replaced;
    }
    return r;
}

} // namespace

TEST(EvolutionController, BreedReportsWhatItDidAndUndoRestoresTheTypedState)
{
    Fixture f;
    ASSERT_NE(f.evo->session(), nullptr) << qPrintable(f.evo->problem());
    EXPECT_EQ(f.evo->session()->current(), -1);
    const int undoBefore = f.doc.undoStack()->count();

    const BreedReport first = f.breed();
    ASSERT_EQ(first.generation, 0) << qPrintable(first.error);
    const Generation& g0 = f.evo->session()->currentGeneration();
    const BreedReport expected = counted(g0);
    EXPECT_EQ(first.bred, 25);
    EXPECT_EQ(first.kept, 0); // the first generation has no parents to keep
    EXPECT_EQ(first.replaced, expected.replaced);
    EXPECT_EQ(first.bestEffort, expected.bestEffort);
    EXPECT_FALSE(first.cancelled);
    // The document holds exactly the session's state, typed, and one undo step was added.
    EXPECT_TRUE(f.doc.project().evolution == f.evo->session()->state());
    EXPECT_EQ(f.doc.undoStack()->count(), undoBefore + 1);

    f.evo->setSelection({3, 7, 7, 40, -1}); // duplicates and strangers dropped
    EXPECT_EQ(f.evo->selection(), (std::vector<int>{3, 7}));
    const Genome parentA = g0.individuals[3].genome;
    const BreedReport second = f.breed();
    ASSERT_EQ(second.generation, 1);
    const Generation& g1 = f.evo->session()->currentGeneration();
    EXPECT_EQ(g1.parentGeneration, 0);
    ASSERT_EQ(g1.parents.size(), 2u);
    EXPECT_EQ(g1.parents[0].source, QStringLiteral("g0:3"));
    EXPECT_EQ(g1.parents[0].genome, parentA);
    EXPECT_EQ(second.kept, counted(g1).kept);
    EXPECT_TRUE(f.evo->selection().empty()); // a new generation starts unpicked

    // Undo the second breed: generation 0 is back on screen, with its two generations gone to one.
    f.doc.undoStack()->undo();
    ASSERT_NE(f.evo->session(), nullptr);
    EXPECT_EQ(f.evo->session()->current(), 0);
    EXPECT_EQ(f.evo->session()->generations().size(), 1u);
    f.doc.undoStack()->redo();
    EXPECT_EQ(f.evo->session()->current(), 1);
    EXPECT_EQ(f.evo->session()->currentGeneration().parents[0].source, QStringLiteral("g0:3"));

    // Backstep and branch: generation 2 is bred from generation 0, next to 1.
    ASSERT_TRUE(f.evo->back().ok());
    EXPECT_EQ(f.evo->session()->current(), 0);
    EXPECT_FALSE(f.evo->back().ok()); // the first generation has nothing before it
    f.evo->setSelection({5});
    ASSERT_EQ(f.breed().generation, 2);
    EXPECT_EQ(f.evo->session()->currentGeneration().parentGeneration, 0);
    f.doc.undoStack()->undo(); // the breed
    f.doc.undoStack()->undo(); // the backstep
    EXPECT_EQ(f.evo->session()->current(), 1);
}

TEST(EvolutionController, NothingToBreedFromIsRefusedWithAReason)
{
    Fixture f;
    ASSERT_EQ(f.breed().generation, 0);
    const Status s = f.evo->breed(); // nothing picked
    ASSERT_FALSE(s.ok());
    EXPECT_TRUE(s.error().message.contains(QStringLiteral("Select one or more parents"))) << qPrintable(s.error().message);
    EXPECT_FALSE(f.evo->isBreeding());
}

TEST(EvolutionController, SettingsStepsMergeIntoOneUndoStep)
{
    Fixture f;
    const int steps = f.doc.undoStack()->count();
    GaSettings ga = f.evo->session()->ga;
    ASSERT_NE(ga.mutationProbability, 0.43);
    const double before = ga.mutationProbability;
    for (double rate : {0.41, 0.42, 0.43}) {
        ga.mutationProbability = rate;
        f.evo->setGaSettings(ga, 101);
    }
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    EXPECT_EQ(f.evo->session()->ga.mutationProbability, 0.43);
    ASSERT_TRUE(f.doc.project().evolution.settings.has_value());
    EXPECT_EQ(f.doc.project().evolution.settings->ga.mutationProbability, 0.43);
    f.evo->setGaSettings(ga, 101); // no change, no step
    EXPECT_EQ(f.doc.undoStack()->count(), steps + 1);
    f.doc.undoStack()->undo();
    EXPECT_EQ(f.evo->session()->ga.mutationProbability, before);
}

TEST(EvolutionController, LibraryKeepsOriginAndScoresThroughSaveAndReopen)
{
    Fixture f;
    ASSERT_EQ(f.breed().generation, 0);
    f.evo->setSelection({4});
    ASSERT_EQ(f.breed().generation, 1);
    const Individual saved = f.evo->session()->currentGeneration().individuals[6];
    f.evo->setSelection({6, 9});
    EXPECT_FALSE(f.evo->saveSelectionToLibrary(QStringLiteral("  ")).ok());
    ASSERT_TRUE(f.evo->saveSelectionToLibrary(QStringLiteral("stride")).ok());
    ASSERT_EQ(f.evo->session()->library().size(), 2u);
    EXPECT_EQ(f.evo->session()->library()[0].name, QStringLiteral("stride 1"));
    EXPECT_FALSE(f.evo->saveSelectionToLibrary(QStringLiteral("stride")).ok()); // "stride 1" is taken: nothing saved
    EXPECT_EQ(f.evo->session()->library().size(), 2u);
    ASSERT_TRUE(f.evo->renameLibraryEntry(QStringLiteral("stride 1"), QStringLiteral("proud")).ok());
    f.evo->setLibraryParents({QStringLiteral("proud"), QStringLiteral("nobody")});
    EXPECT_EQ(f.evo->libraryParents(), QStringList{QStringLiteral("proud")});

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("lib.motionevo"));
    ASSERT_TRUE(f.doc.save(path).ok());
    Fixture reopened(path);
    ASSERT_NE(reopened.evo->session(), nullptr) << qPrintable(reopened.evo->problem());
    const auto& library = reopened.evo->session()->library();
    ASSERT_EQ(library.size(), 2u);
    EXPECT_EQ(library[0].name, QStringLiteral("proud"));
    EXPECT_EQ(library[0].generation, 1);
    EXPECT_EQ(library[0].individual, 6);
    EXPECT_EQ(library[0].scores, saved.scores);
    EXPECT_EQ(library[1].individual, 9);
    EXPECT_TRUE(reopened.evo->historyProblem().isEmpty()) << qPrintable(reopened.evo->historyProblem());

    ASSERT_TRUE(reopened.evo->removeLibraryEntry(QStringLiteral("proud")).ok());
    EXPECT_EQ(reopened.evo->session()->library().size(), 1u);
    reopened.doc.undoStack()->undo();
    EXPECT_EQ(reopened.evo->session()->library().size(), 2u);
}

// A joint that no gene moves: masking it is said to change nothing, and soloing it really does
// leave every child equal to its parent; a joint with genes is masked without a note.
TEST(EvolutionController, MaskingAJointNoGeneMovesSaysSo)
{
    Fixture f;
    // The sample's starter space moves every joint: unbind every gene that moves the head.
    const QString idle = QStringLiteral("Head");
    const std::vector<bool> moving = frozenGenes(f.doc.space(), {idle});
    ASSERT_TRUE(std::find(moving.begin(), moving.end(), true) != moving.end());
    for (int g = int(moving.size()) - 1; g >= 0; --g)
        if (moving[size_t(g)])
            f.doc.removeGene(g);
    f.evo->reload();
    EXPECT_FALSE(f.evo->jointHasGenes(idle));
    const QString moved = QStringLiteral("LeftForeArm");
    ASSERT_TRUE(f.evo->jointHasGenes(moved));
    EXPECT_TRUE(f.evo->toggleJointMutation(moved).isEmpty());
    EXPECT_TRUE(f.evo->session()->ga.frozenJoints.contains(moved));
    EXPECT_TRUE(f.evo->toggleJointMutation(moved).isEmpty());
    EXPECT_FALSE(f.evo->session()->ga.frozenJoints.contains(moved));

    const QString note = f.evo->toggleJointMutation(idle);
    EXPECT_TRUE(note.contains(idle) && note.contains(QStringLiteral("No gene moves"))) << qPrintable(note);

    ASSERT_EQ(f.breed().generation, 0);
    EXPECT_FALSE(f.evo->soloJointMutation(idle).isEmpty());
    f.evo->setSelection({2});
    const Genome parent = f.evo->session()->currentGeneration().individuals[2].genome;
    ASSERT_EQ(f.breed().generation, 1);
    for (const Individual& child : f.evo->session()->currentGeneration().individuals)
        EXPECT_EQ(child.genome, parent);
}

// The first generation of every shared clip: 25 bred, the report agrees with the generation.
class EveryClip : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryClip, FirstGenerationIsBredAndReported)
{
    Fixture f(test::sharedMotion(QString::fromStdString(GetParam())));
    if (!f.evo->session())
        GTEST_SKIP() << qPrintable(f.evo->problem()); // a clip too long for 25 characters says why
    const BreedReport r = f.breed();
    ASSERT_EQ(r.generation, 0) << qPrintable(r.error);
    EXPECT_EQ(r.bred, f.evo->session()->ga.populationSize);
    const BreedReport expected = counted(f.evo->session()->currentGeneration());
    EXPECT_EQ(r.replaced, expected.replaced);
    EXPECT_EQ(r.bestEffort, expected.bestEffort);
    EXPECT_EQ(r.mostlyBestEffort(), 2 * expected.bestEffort > expected.bred);
    EXPECT_TRUE(f.doc.project().evolution == f.evo->session()->state());
}

std::vector<std::string> sharedFiles()
{
    std::vector<std::string> files;
    for (const QString& path : test::sharedMotions({QStringLiteral("bvh"), QStringLiteral("fbx"), QStringLiteral("glb")}))
        files.push_back(QFileInfo(path).fileName().toStdString());
    return files;
}

INSTANTIATE_TEST_SUITE_P(Shared, EveryClip, ::testing::ValuesIn(sharedFiles()), [](const auto& info) {
    std::string name = info.param;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
});
