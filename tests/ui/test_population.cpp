// The designer's loop as a user drives it, under X (xcb, the 3D grid really draws): open the
// sample, breed, select, breed from those parents, undo a breed, go back and branch, save to
// the library and reopen, change the settings in the docks, switch a joint's mutation off, pin
// a pose, and play for minutes without leaking or stalling.

#include "ui/document.h"
#include "ui/evolutionpanels.h"
#include "ui/historypanels.h"
#include "ui/mainwindow.h"
#include "ui/populationview.h"
#include "ui/render/playback.h"
#include "ui/render/qt3dcharacterscene.h"
#include "tests/support/testdata.h"

#include "libevo/evolve/reproduction.h"

#include <QApplication>
#include <QCheckBox>
#include <QFile>
#include <QGroupBox>
#include <QListWidget>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// A main window on the bundled sample, on the population view.
struct Fixture {
    MainWindow window;
    PopulationView* view = nullptr;
    Document* doc = nullptr;

    Fixture()
    {
        EXPECT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
        window.setView(MainWindow::View::Population);
        window.resize(1280, 800);
        window.show();
        view = window.populationView();
        doc = window.document();
    }
    // Breeds and waits for the new generation; false when it did not come.
    bool breed()
    {
        const size_t before = view->session()->generations().size();
        view->breed();
        if (!QTest::qWaitFor([this] { return !view->isBreeding(); }, 30000))
            return false;
        QApplication::processEvents();
        return view->session()->generations().size() == before + 1;
    }
};

// Resident memory of this process in kB (Linux).
long residentKb()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').value(0).toLong();
    return -1;
}

} // namespace

TEST(Population, ChildrenOfThreeSelectedParentsComeFromThem)
{
    Fixture f;
    ASSERT_NE(f.view->session(), nullptr);
    ASSERT_TRUE(f.breed());
    const Generation g0 = f.view->session()->currentGeneration();
    ASSERT_EQ(g0.individuals.size(), 25u);

    f.view->setSelection({11, 2, 5});
    EXPECT_EQ(f.view->selection(), (std::vector<int>{2, 5, 11}));
    ASSERT_TRUE(f.breed());
    const EvolutionSession& session = *f.view->session();
    const Generation& g1 = session.currentGeneration();
    EXPECT_EQ(g1.id, 1);
    EXPECT_EQ(g1.parentGeneration, 0);
    ASSERT_EQ(g1.individuals.size(), 25u);
    ASSERT_EQ(g1.parents.size(), 3u);
    const int chosen[3] = {2, 5, 11};
    for (int p = 0; p < 3; ++p) {
        EXPECT_EQ(g1.parents[size_t(p)].source, QStringLiteral("g0:%1").arg(chosen[p]));
        EXPECT_EQ(g1.parents[size_t(p)].genome, g0.individuals[size_t(chosen[p])].genome);
    }
    // Every gene of every child is one of its parents' genes moved by at most one mutation
    // (amount × range; reflection only brings it closer).
    const SearchSpace& space = session.evaluator().phenotyper().space();
    const double amount = g1.ga.mutationAmount;
    for (const Individual& child : g1.individuals) {
        ASSERT_FALSE(child.parents.empty());
        for (int p : child.parents)
            EXPECT_TRUE(p >= 0 && p < 3);
        for (size_t gene = 0; gene < space.genes.size(); ++gene) {
            double nearest = INFINITY;
            for (int p : child.parents)
                nearest = std::min(nearest, std::abs(child.genome[gene] - g1.parents[size_t(p)].genome[gene]));
            const Gene& G = space.genes[gene];
            EXPECT_LE(nearest, amount * (G.maximum - G.minimum) + 1e-9) << G.name.toStdString();
        }
    }
    // The selection is cleared for the new generation; the list shows its 25.
    EXPECT_TRUE(f.view->selection().empty());
    EXPECT_EQ(f.view->findChild<QListWidget*>()->count(), 25);
    EXPECT_EQ(f.view->scene()->widget()->isVisible(), true);
}

TEST(Population, ABreedIsOneUndoStep)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({0, 3});
    ASSERT_TRUE(f.breed());
    const std::vector<Generation> bred = f.view->session()->generations();
    ASSERT_EQ(bred.size(), 2u);
    ASSERT_TRUE(f.doc->undoStack()->canUndo());
    EXPECT_EQ(f.doc->undoStack()->undoText(), QStringLiteral("Breed generation 1"));

    f.doc->undoStack()->undo();
    ASSERT_NE(f.view->session(), nullptr);
    EXPECT_EQ(f.view->session()->generations().size(), 1u);
    EXPECT_EQ(f.view->session()->current(), 0);
    EXPECT_EQ(f.view->session()->currentGeneration(), bred[0]);

    f.doc->undoStack()->redo();
    EXPECT_EQ(f.view->session()->generations(), bred);
    EXPECT_EQ(f.view->session()->current(), 1);

    // Undo both: the project is as it was opened, so it is clean again.
    f.doc->undoStack()->undo();
    f.doc->undoStack()->undo();
    EXPECT_EQ(f.view->session()->current(), -1);
    EXPECT_FALSE(f.doc->isModified());
}

TEST(Population, BackstepFromTheHistoryAndBranch)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({4});
    ASSERT_TRUE(f.breed()); // generation 1, from g0:4
    ASSERT_EQ(f.view->session()->current(), 1);

    // Click generation 0 in the history tree.
    QTreeWidget* tree = f.view->historyPanel()->tree();
    ASSERT_EQ(tree->topLevelItemCount(), 1);
    QTreeWidgetItem* root = tree->topLevelItem(0);
    ASSERT_EQ(root->childCount(), 1);
    emit tree->itemClicked(root, 0);
    EXPECT_EQ(f.view->session()->current(), 0);
    EXPECT_EQ(f.doc->undoStack()->undoText(), QStringLiteral("Back to generation 0"));

    f.view->setSelection({9});
    ASSERT_TRUE(f.breed()); // generation 2, a second branch from generation 0
    const auto& generations = f.view->session()->generations();
    ASSERT_EQ(generations.size(), 3u);
    EXPECT_EQ(generations[2].parentGeneration, 0);
    EXPECT_EQ(generations[2].parents[0].source, QStringLiteral("g0:9"));
    ASSERT_EQ(tree->topLevelItemCount(), 1);
    EXPECT_EQ(tree->topLevelItem(0)->childCount(), 2);
    EXPECT_FALSE(tree->topLevelItem(0)->icon(0).isNull()); // a thumbnail of the generation

    // Back (Alt+Left) steps to the parent generation; undo returns to generation 2.
    f.view->back();
    EXPECT_EQ(f.view->session()->current(), 0);
    f.doc->undoStack()->undo();
    EXPECT_EQ(f.view->session()->current(), 2);
}

TEST(Population, TheLibraryIsSavedWithTheProjectAndBreedsAgain)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({1, 6});
    ASSERT_TRUE(f.view->saveSelectionToLibrary(QStringLiteral("Strut")).ok());
    const auto& library = f.view->session()->library();
    ASSERT_EQ(library.size(), 2u);
    EXPECT_EQ(library[0].name, QStringLiteral("Strut 1"));
    EXPECT_EQ(library[1].name, QStringLiteral("Strut 2"));
    EXPECT_EQ(library[1].genome, f.view->session()->currentGeneration().individuals[6].genome);
    EXPECT_EQ(library[1].motion, f.view->session()->motionOf(6));
    EXPECT_EQ(f.view->libraryPanel()->list()->count(), 2);
    // A name already in the library is refused and nothing is saved.
    f.view->setSelection({2});
    EXPECT_FALSE(f.view->saveSelectionToLibrary(QStringLiteral("Strut 1")).ok());
    EXPECT_EQ(f.view->session()->library().size(), 2u);

    ASSERT_TRUE(f.view->renameLibraryEntry(QStringLiteral("Strut 2"), QStringLiteral("Proud")).ok());
    ASSERT_TRUE(f.view->removeLibraryEntry(QStringLiteral("Strut 1")).ok());
    ASSERT_EQ(f.view->session()->library().size(), 1u);
    f.doc->undoStack()->undo(); // the delete
    ASSERT_EQ(f.view->session()->library().size(), 2u);
    EXPECT_EQ(f.view->session()->library()[1].name, QStringLiteral("Proud"));

    f.view->playLibraryEntry(QStringLiteral("Proud"));
    EXPECT_EQ(f.view->playingLibraryEntry(), QStringLiteral("Proud"));
    EXPECT_EQ(dynamic_cast<Qt3DCharacterScene*>(f.view->scene())->characterCount(), 1);
    f.view->playLibraryEntry({});
    EXPECT_EQ(dynamic_cast<Qt3DCharacterScene*>(f.view->scene())->characterCount(), 25);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("library.motionevo"));
    ASSERT_TRUE(f.doc->save(path).ok());
    MainWindow other;
    ASSERT_TRUE(other.openFile(path, true));
    const EvolutionSession* reopened = other.populationView()->session();
    ASSERT_NE(reopened, nullptr);
    EXPECT_EQ(reopened->library(), f.view->session()->library());
    EXPECT_EQ(other.populationView()->libraryPanel()->list()->count(), 2);

    // Brought back as a parent: the next generation is bred from it.
    f.view->setSelection({});
    f.view->setLibraryParents({QStringLiteral("Proud")});
    ASSERT_TRUE(f.breed());
    const Generation& g = f.view->session()->currentGeneration();
    ASSERT_EQ(g.parents.size(), 1u);
    EXPECT_EQ(g.parents[0].source, QStringLiteral("library:Proud"));
    EXPECT_EQ(g.parents[0].genome, f.view->session()->library()[1].genome);
}

TEST(Population, TheDocksSettingsAreUndoableAndBreedWith)
{
    Fixture f;
    // Population size 9 in the Breeding dock: a 3 × 3 grid.
    auto* size = f.view->gaPanel()->findChild<QSpinBox*>();
    ASSERT_NE(size, nullptr);
    size->setValue(9);
    EXPECT_EQ(f.view->session()->ga.populationSize, 9);
    // Balance off in the Filters dock.
    QGroupBox* balance = nullptr;
    for (QGroupBox* box : f.view->filterPanel()->findChildren<QGroupBox*>())
        if (box->title() == QStringLiteral("Balance"))
            balance = box;
    ASSERT_NE(balance, nullptr);
    balance->setChecked(false);
    EXPECT_FALSE(f.view->session()->filters.balance.enabled);

    ASSERT_TRUE(f.breed());
    const Generation& g = f.view->session()->currentGeneration();
    EXPECT_EQ(g.individuals.size(), 9u);
    EXPECT_FALSE(g.filters.balance.enabled);
    EXPECT_EQ(g.ga.populationSize, 9);
    EXPECT_EQ(dynamic_cast<Qt3DCharacterScene*>(f.view->scene())->characterCount(), 9);

    f.doc->undoStack()->undo(); // the breed
    f.doc->undoStack()->undo(); // balance
    EXPECT_TRUE(f.view->session()->filters.balance.enabled);
    EXPECT_TRUE(balance->isChecked());
    f.doc->undoStack()->undo(); // the size (one step however many times it was stepped)
    EXPECT_EQ(f.view->session()->ga.populationSize, 25);
    EXPECT_EQ(size->value(), 25);
}

TEST(Population, AFrozenJointDoesNotMutate)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    const QStringList arm{QStringLiteral("LeftShoulder"), QStringLiteral("LeftArm"), QStringLiteral("LeftForeArm"),
                          QStringLiteral("LeftHand")};
    for (const QString& joint : arm)
        f.view->toggleJointMutation(joint);
    EXPECT_EQ(f.view->session()->ga.frozenJoints.size(), 4);
    const SearchSpace& space = f.view->session()->evaluator().phenotyper().space();
    const std::vector<bool> frozen = frozenGenes(space, f.view->session()->ga.frozenJoints);
    const int frozenCount = int(std::count(frozen.begin(), frozen.end(), true));
    ASSERT_GT(frozenCount, 0);
    ASSERT_LT(frozenCount, int(space.genes.size()));

    f.view->setSelection({7}); // one parent: mutation only
    ASSERT_TRUE(f.breed());
    const Generation& g = f.view->session()->currentGeneration();
    const Genome& parent = g.parents[0].genome;
    int moved = 0;
    for (const Individual& child : g.individuals)
        for (size_t gene = 0; gene < frozen.size(); ++gene) {
            if (frozen[gene])
                EXPECT_EQ(child.genome[gene], parent[gene]);
            else
                moved += child.genome[gene] != parent[gene];
        }
    EXPECT_GT(moved, 25); // the other genes did mutate

    // Solo, then every joint back on; each an undo step.
    f.view->soloJointMutation(QStringLiteral("Head"));
    EXPECT_EQ(f.view->session()->ga.frozenJoints.size(), 20);
    EXPECT_FALSE(f.view->session()->ga.frozenJoints.contains(QStringLiteral("Head")));
    f.doc->undoStack()->undo();
    EXPECT_EQ(f.view->session()->ga.frozenJoints.size(), 4);
}

TEST(Population, APinnedPoseIsMetByTheNextGeneration)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.window.playback()->setFrame(12);
    const Motion pinnedFrom = f.view->session()->motionOf(3);
    ASSERT_TRUE(f.view->pinJoint(3, QStringLiteral("LeftForeArm")).ok());
    const auto* pins = std::get_if<DisplacementDeformer>(&f.doc->space().deformers.back());
    ASSERT_NE(pins, nullptr);
    EXPECT_EQ(pins->name, QStringLiteral("Pins"));
    ASSERT_EQ(pins->pins.size(), 3u); // LeftForeArm's three rotation channels
    EXPECT_EQ(pins->pins[0].frame, 12);
    QTest::qWait(400); // the view rebuilds its session after the space settles
    ASSERT_NE(f.view->session(), nullptr);
    ASSERT_EQ(f.view->session()->generations().size(), 1u); // the history still fits

    f.view->setSelection({0, 1});
    ASSERT_TRUE(f.breed());
    const Skeleton& skeleton = f.doc->input().skeleton;
    const int first = skeleton.firstChannel(skeleton.findJoint(QStringLiteral("LeftForeArm")));
    for (int i = 0; i < 25; ++i) {
        const Motion m = f.view->session()->motionOf(i);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(m.value(12, first + c), pinnedFrom.value(12, first + c), 1e-6) << "individual " << i;
    }
    f.doc->undoStack()->undo(); // the breed
    f.doc->undoStack()->undo(); // the pin
    EXPECT_EQ(f.doc->space().deformers.size(), 6u);
}

TEST(Population, SelectionShortcutsEnlargeAndSketchbook)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->selectAll();
    EXPECT_EQ(f.view->selection().size(), 25u);
    f.view->setSelection({0, 24});
    f.view->invertSelection();
    const std::vector<int> inverted = f.view->selection();
    EXPECT_EQ(inverted.size(), 23u);
    EXPECT_EQ(inverted.front(), 1);
    EXPECT_EQ(inverted.back(), 23);
    f.view->selectNone();
    EXPECT_TRUE(f.view->selection().empty());

    f.view->enlarge(12);
    EXPECT_EQ(f.view->enlarged(), 12);
    f.view->enlarge(-1);
    EXPECT_EQ(f.view->enlarged(), -1);
    f.view->setSketchbook(true);
    EXPECT_TRUE(f.view->sketchbook());
    f.view->setSketchbook(false);
    EXPECT_FALSE(f.view->sketchbook());

    // Hovering tells the scores and marks replacements.
    const QString text = f.view->describe(0);
    EXPECT_TRUE(text.contains(QStringLiteral("Balance: "))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Self-collision: "))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Foot skate: off"))) << text.toStdString();
}

TEST(Population, MinutesOfPlaybackNeitherLeakNorStall)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    auto* scene = dynamic_cast<Qt3DCharacterScene*>(f.view->scene());
    ASSERT_NE(scene, nullptr);
    PlaybackController* playback = f.window.playback();
    // Warm up, then play two minutes of frames (3,600 at 30 fps), letting the view draw after
    // every 4th (drawing each would take as long as the clip plays).
    for (int i = 0; i < 200; ++i) {
        playback->setFrame(i);
        QApplication::processEvents();
    }
    const long before = residentKb();
    const qint64 framesBefore = scene->frameCount();
    for (int i = 0; i < 3600; ++i) {
        playback->setFrame(i * 0.5);
        if (i % 4 == 3)
            QApplication::processEvents();
    }
    QTest::qWait(200);
    const long after = residentKb();
    ASSERT_GT(before, 0);
    EXPECT_LT(after - before, 40 * 1024) << before << " kB before, " << after << " kB after";
    EXPECT_GT(scene->frameCount() - framesBefore, 100) << "Qt3D stopped drawing";
    EXPECT_EQ(scene->time(), playback->frame()); // the last frame set is the one shown
    EXPECT_NEAR(playback->frame(), std::fmod(3599 * 0.5, f.doc->input().motion.frameCount()), 1e-9);
}

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    if (GTEST_FLAG_GET(list_tests)) // test discovery at build time: no window system needed
        return RUN_ALL_TESTS();
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionEvoTests"));
    return RUN_ALL_TESTS();
}
