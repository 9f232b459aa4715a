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
#include "ui/render/tileview.h"
#include "tests/support/testdata.h"

#include "libevo/evolve/reproduction.h"
#include "libevo/io/contactsjson.h"
#include "libevo/io/filterreport.h"

#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QGroupBox>
#include <QJsonArray>
#include <QListWidget>
#include <QScrollBar>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

#include <cmath>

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
    EXPECT_EQ(f.view->tiles()->isVisible(), true);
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

    // Click generation 0 in the history (one flat row per generation).
    QTreeWidget* tree = f.view->historyPanel()->tree();
    ASSERT_EQ(tree->topLevelItemCount(), 2);
    QTreeWidgetItem* root = tree->topLevelItem(0);
    EXPECT_EQ(root->childCount(), 0);
    EXPECT_EQ(root->data(0, Qt::UserRole).toInt(), 0);
    emit tree->itemClicked(root, 0);
    EXPECT_EQ(f.view->session()->current(), 0);
    EXPECT_EQ(f.doc->undoStack()->undoText(), QStringLiteral("Back to generation 0"));

    f.view->setSelection({9});
    ASSERT_TRUE(f.breed()); // generation 2, a second branch from generation 0
    const auto& generations = f.view->session()->generations();
    ASSERT_EQ(generations.size(), 3u);
    EXPECT_EQ(generations[2].parentGeneration, 0);
    EXPECT_EQ(generations[2].parents[0].source, QStringLiteral("g0:9"));
    ASSERT_EQ(tree->topLevelItemCount(), 3);
    EXPECT_TRUE(tree->topLevelItem(2)->text(0).startsWith(QStringLiteral("↳ Generation 2 · from 0 · 1 parent · 25 bred")));
    EXPECT_FALSE(tree->topLevelItem(0)->icon(0).isNull()); // a thumbnail of the generation
    // Generation 0's thumbnail is the individual its children were first bred from (#4), so it
    // differs from generation 2's (a child of #9).
    EXPECT_NE(tree->topLevelItem(0)->icon(0).pixmap(64).toImage(), tree->topLevelItem(2)->icon(0).pixmap(64).toImage());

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
    EXPECT_EQ(f.view->tiles()->tileCount(), 1);
    f.view->playLibraryEntry({});
    EXPECT_EQ(f.view->tiles()->tileCount(), 25);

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
    EXPECT_EQ(f.view->tiles()->tileCount(), 9);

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
    const size_t deformers = f.doc->space().deformers.size();
    ASSERT_TRUE(f.breed());
    f.window.playback()->setFrame(12);
    // A character whose tempo gene moved plays its frames faster or slower: the frame it shows,
    // and pins, is the clock's × its speed.
    int pinned = 3;
    for (int i = 0; i < 25; ++i)
        if (f.view->session()->motionOf(i).frameTime() != f.doc->input().motion.frameTime())
            pinned = i;
    const Motion pinnedFrom = f.view->session()->motionOf(pinned);
    const double speed = f.doc->input().motion.frameTime() / pinnedFrom.frameTime();
    EXPECT_NE(speed, 1.0) << "no tempo gene moved in generation 0";
    const int frame = int(std::lround(12 * speed)) % pinnedFrom.frameCount();
    ASSERT_TRUE(f.view->pinJoint(pinned, QStringLiteral("LeftForeArm")).ok());
    const auto* pins = std::get_if<DisplacementDeformer>(&f.doc->space().deformers.back());
    ASSERT_NE(pins, nullptr);
    EXPECT_EQ(pins->name, QStringLiteral("Pins"));
    ASSERT_EQ(pins->pins.size(), 3u); // LeftForeArm's three rotation channels
    EXPECT_EQ(pins->pins[0].frame, frame);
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
            EXPECT_NEAR(m.value(frame, first + c), pinnedFrom.value(frame, first + c), 1e-6) << "individual " << i;
    }
    f.doc->undoStack()->undo(); // the breed
    f.doc->undoStack()->undo(); // the pin
    EXPECT_EQ(f.doc->space().deformers.size(), deformers);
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
    // With units, against the tolerance: what the child adds over the input (issue 12).
    EXPECT_TRUE(text.contains(QStringLiteral(" cm over the input, tolerance 3 cm — "))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral(" cm³ over the input, tolerance 50 cm³ — "))) << text.toStdString();
}

TEST(Population, MinutesOfPlaybackNeitherLeakNorStall)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    TileView* scene = f.view->tiles();
    PlaybackController* playback = f.window.playback();
    EXPECT_TRUE(playback->isPlaying()); // the first breed starts playback
    playback->pause();
    // Warm up, then play two minutes of frames (3,600 at 30 fps), letting the view draw after
    // every 4th (drawing each would take as long as the clip plays).
    for (int i = 0; i < 200; ++i) {
        playback->setFrame(i);
        QApplication::processEvents();
    }
    const long before = residentKb();
    const qint64 framesBefore = scene->framesDrawn();
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < 3600; ++i) {
        playback->setFrame(i * 0.5);
        if (i % 4 == 3)
            QApplication::processEvents();
    }
    QTest::qWait(200);
    const long after = residentKb();
    ASSERT_GT(before, 0);
    EXPECT_LT(after - before, 40 * 1024) << before << " kB before, " << after << " kB after";
    // The grid draws at its own pace (at most once per screen refresh), never stopping.
    const double seconds = double(clock.elapsed()) / 1000.0;
    EXPECT_GT(double(scene->framesDrawn() - framesBefore), 10.0 * seconds) << "the grid stopped drawing";
    EXPECT_EQ(scene->time(), playback->frame()); // the last frame set is the one shown
    EXPECT_NEAR(playback->frame(), std::fmod(3599 * 0.5, f.doc->input().motion.frameCount()), 1e-9);
}

// Saving to the library while the next generation is bred must not disturb the breed: the
// job reads the session's evaluator on another thread, so the same generation comes out.
TEST(Population, SavingToTheLibraryWhileBreedingGivesTheSameGeneration)
{
    auto bredWith = [](bool saveMeanwhile) {
        Fixture f;
        f.view->gaPanel()->findChild<QSpinBox*>()->setValue(100);
        EXPECT_TRUE(f.breed());
        f.view->setSelection({1, 2});
        f.view->breed();
        EXPECT_TRUE(f.view->isBreeding());
        if (saveMeanwhile) {
            // The running job holds references into the session's evaluator: it stays in place.
            const Gene* genes = f.view->session()->evaluator().phenotyper().space().genes.data();
            EXPECT_TRUE(f.view->saveSelectionToLibrary(QStringLiteral("Keep")).ok());
            EXPECT_EQ(f.view->session()->evaluator().phenotyper().space().genes.data(), genes);
        }
        EXPECT_TRUE(QTest::qWaitFor([&f] { return !f.view->isBreeding(); }, 60000));
        QApplication::processEvents();
        EXPECT_EQ(f.view->session()->library().size(), saveMeanwhile ? 2u : 0u);
        return f.view->session()->generations();
    };
    const std::vector<Generation> quiet = bredWith(false);
    const std::vector<Generation> busy = bredWith(true);
    ASSERT_EQ(quiet.size(), 2u);
    ASSERT_EQ(busy.size(), 2u);
    EXPECT_EQ(busy[1], quiet[1]);
}

// Checking an individual far down the list keeps the list where it is: the current row and
// the scroll position survive (a rebuilt list jumped back to the top).
TEST(Population, CheckingAnIndividualInTheListKeepsItsPlace)
{
    Fixture f;
    f.view->gaPanel()->findChild<QSpinBox*>()->setValue(100);
    ASSERT_TRUE(f.breed());
    auto* list = f.view->findChild<QListWidget*>();
    ASSERT_EQ(list->count(), 100);
    list->setCurrentRow(90);
    list->scrollToBottom();
    QApplication::processEvents();
    const int scrolled = list->verticalScrollBar()->value();
    ASSERT_GT(scrolled, 0);
    list->item(90)->setCheckState(Qt::Checked);
    QApplication::processEvents();
    EXPECT_EQ(f.view->selection(), std::vector<int>{90});
    EXPECT_EQ(list->currentRow(), 90);
    EXPECT_EQ(list->verticalScrollBar()->value(), scrolled);
    EXPECT_EQ(list->item(90)->checkState(), Qt::Checked);
    f.view->setSelection({3});
    EXPECT_EQ(list->item(90)->checkState(), Qt::Unchecked);
    EXPECT_EQ(list->item(3)->checkState(), Qt::Checked);
}

// An editor dock the designer closed (restored closed at start, or closed before switching to
// the population view) stays closed when the window opens on, or comes back to, the editor.
TEST(Population, ClosedEditorDocksStayClosed)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    auto* genes = window.findChild<QDockWidget*>(QStringLiteral("genes"));
    auto* channels = window.findChild<QDockWidget*>(QStringLiteral("channels"));
    ASSERT_NE(genes, nullptr);
    ASSERT_NE(channels, nullptr);
    genes->hide(); // as restoreState() does for a dock closed in the last session
    window.setView(MainWindow::View::Editor);
    window.show();
    EXPECT_TRUE(genes->isHidden());
    EXPECT_TRUE(channels->isVisible());
    window.setView(MainWindow::View::Population);
    EXPECT_TRUE(channels->isHidden());
    window.setView(MainWindow::View::Editor);
    EXPECT_TRUE(genes->isHidden());
    EXPECT_TRUE(channels->isVisible());

    // Opening on the population view, before the window is shown.
    MainWindow other;
    ASSERT_TRUE(other.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    auto* otherGenes = other.findChild<QDockWidget*>(QStringLiteral("genes"));
    otherGenes->hide();
    other.setView(MainWindow::View::Population);
    other.show();
    other.setView(MainWindow::View::Editor);
    EXPECT_TRUE(otherGenes->isHidden());
    EXPECT_TRUE(other.findChild<QDockWidget*>(QStringLiteral("channels"))->isVisible());
}

// Back from playing a library motion, the camera frames what enlarged() says: the grid.
TEST(Population, PlayingALibraryMotionLeavesTheEnlargedCharacter)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({4});
    ASSERT_TRUE(f.view->saveSelectionToLibrary(QStringLiteral("Four")).ok());
    f.view->enlarge(12);
    f.view->playLibraryEntry(QStringLiteral("Four"));
    f.view->playLibraryEntry({});
    EXPECT_EQ(f.view->enlarged(), -1);
}

// Renaming in the library's list by typing: the letters (N breeds, K sketches, L saves) go into
// the name, Enter renames as one undo step, Escape cancels the edit and leaves the view alone.
TEST(Population, TypingALibraryNameInTheListRenamesIt)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({4});
    ASSERT_TRUE(f.view->saveSelectionToLibrary(QStringLiteral("Four")).ok());
    QListWidget* list = f.view->libraryPanel()->list();
    ASSERT_EQ(list->count(), 1);
    f.window.activateWindow();
    list->setFocus();
    list->setCurrentRow(0);
    list->editItem(list->item(0));
    QApplication::processEvents();
    QWidget* editor = QApplication::focusWidget();
    ASSERT_NE(editor, nullptr);
    ASSERT_NE(editor, list);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, QStringLiteral("Nkl"));
    // The list is rebuilt only once its editor has closed (no "closeEditor called with an
    // editor that does not belong to this view").
    static int closeEditorWarnings = 0;
    closeEditorWarnings = 0;
    const QtMessageHandler previous = qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString& message) {
        closeEditorWarnings += message.contains(QStringLiteral("closeEditor"));
    });
    QTest::keyClick(editor, Qt::Key_Return);
    EXPECT_TRUE(QTest::qWaitFor([&f] { return f.view->session()->library()[0].name != QStringLiteral("Four"); }, 2000));
    qInstallMessageHandler(previous);
    EXPECT_EQ(closeEditorWarnings, 0);
    EXPECT_FALSE(f.view->isBreeding());
    EXPECT_FALSE(f.view->sketchbook());
    EXPECT_EQ(f.view->session()->generations().size(), 1u);
    ASSERT_EQ(f.view->session()->library().size(), 1u);
    EXPECT_EQ(f.view->session()->library()[0].name, QStringLiteral("Nkl"));
    EXPECT_EQ(f.doc->undoStack()->undoText(), QStringLiteral("Rename “Four” to “Nkl”"));
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("Nkl"));

    f.view->enlarge(7);
    list->editItem(list->item(0));
    QApplication::processEvents();
    editor = QApplication::focusWidget();
    QTest::keyClicks(editor, QStringLiteral("x"));
    QTest::keyClick(editor, Qt::Key_Escape);
    QApplication::processEvents();
    EXPECT_EQ(f.view->session()->library()[0].name, QStringLiteral("Nkl"));
    EXPECT_EQ(f.view->enlarged(), 7);
}

// Real clicks: a check box in the Individuals list, then a generation in the history tree
// (both lists are rebuilt while their own signal is being handled).
TEST(Population, ClickingTheListsSelectsAndSteps)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({2});
    ASSERT_TRUE(f.breed());
    auto* list = f.view->findChild<QListWidget*>();
    const QRect row = list->visualItemRect(list->item(5));
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, QPoint(row.left() + row.height() / 2 + 2, row.center().y()));
    QApplication::processEvents();
    EXPECT_EQ(f.view->selection(), std::vector<int>{5});
    QTreeWidget* tree = f.view->historyPanel()->tree();
    const QRect root = tree->visualItemRect(tree->topLevelItem(0));
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, root.center());
    QApplication::processEvents();
    EXPECT_EQ(f.view->session()->current(), 0);
    EXPECT_TRUE(f.view->selection().empty());
}

TEST(Population, ExportTheSelectionAndAContactSheet)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    f.view->setSelection({3, 8});
    QTemporaryDir dir;
    ExportRequest request;
    request.source = ExportRequest::Source::Selection;
    request.folder = dir.filePath(QStringLiteral("walks"));
    request.extension = QStringLiteral("bvh");
    request.pattern = QStringLiteral("{name}");
    ASSERT_TRUE(f.view->startExport(request, PopulationView::Existing::Keep).ok());
    EXPECT_TRUE(f.view->isBusy());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !f.view->isBusy(); }, 20000));
    QApplication::processEvents();
    EXPECT_EQ(f.view->lastExport().written, 2);
    for (int i : {3, 8}) {
        const Clip back = test::loadOrFail(dir.filePath(QStringLiteral("walks/g0-%1.bvh").arg(i))).clip;
        EXPECT_EQ(back.motion, f.view->session()->motionOf(i));
    }
    // The same again keeps both files.
    ASSERT_TRUE(f.view->startExport(request, PopulationView::Existing::Keep).ok());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !f.view->isBusy(); }, 20000));
    QApplication::processEvents();
    EXPECT_EQ(f.view->lastExport().written, 0);
    EXPECT_EQ(f.view->lastExport().skipped, 2);
    // As GLB, with the feet locked (the default): each file says where, the input's spans.
    ASSERT_TRUE(f.view->session()->filters.footLock);
    request.extension = QStringLiteral("glb");
    ASSERT_TRUE(f.view->startExport(request, PopulationView::Existing::Keep).ok());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !f.view->isBusy(); }, 20000));
    QApplication::processEvents();
    const QJsonObject contacts = contactsJson(f.view->session()->evaluator().footLock().contacts());
    EXPECT_EQ(contacts.keys(), (QStringList{QStringLiteral("leftFoot"), QStringLiteral("rightFoot")}));
    for (int i : {3, 8}) {
        const QJsonObject json = test::glbJson(test::fileContents(dir.filePath(QStringLiteral("walks/g0-%1.glb").arg(i))));
        EXPECT_EQ(json[QStringLiteral("animations")][0][QStringLiteral("extras")][QStringLiteral("contacts")].toObject(), contacts) << i;
    }
    // An empty library is refused with a reason.
    request.source = ExportRequest::Source::Library;
    EXPECT_FALSE(f.view->startExport(request, PopulationView::Existing::Keep).ok());

    // A contact sheet of the two selected: 2 columns of 320 × 220 cells.
    const QString sheet = dir.filePath(QStringLiteral("sheet.png"));
    ASSERT_TRUE(f.view->exportContactSheet(sheet).ok());
    const QImage image(sheet);
    EXPECT_EQ(image.size(), QSize(640, 220));
}

// The grid is tiles: one per individual, equal, inside the view; a click anywhere in a cell picks
// it (not only on its limbs); arrows step, Space picks, Return enlarges; the camera stays put.
TEST(Population, TilesAreClickTargetsAndTheKeyboardWalksThem)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    TileView* tiles = f.view->tiles();
    ASSERT_EQ(tiles->tileCount(), 25);
    const QRect view = tiles->rect();
    const QRect first = tiles->tileRect(0);
    for (int i = 0; i < 25; ++i) {
        const QRect r = tiles->tileRect(i);
        EXPECT_EQ(r.size(), first.size()) << i;
        EXPECT_TRUE(view.contains(r)) << i;
        for (int j = 0; j < i; ++j)
            EXPECT_FALSE(r.intersects(tiles->tileRect(j))) << i << " and " << j;
    }
    // A corner of cell 7, far from the character's limbs.
    const QRect seven = tiles->tileRect(7);
    QTest::mouseClick(tiles->renderWindow(), Qt::LeftButton, Qt::NoModifier, seven.topLeft() + QPoint(6, seven.height() - 6));
    EXPECT_TRUE(QTest::qWaitFor([&] { return f.view->selection() == std::vector<int>{7}; }, 2000));
    EXPECT_EQ(f.view->controller()->currentIndividual(), 7);

    const TileCamera before = tiles->camera();
    f.window.activateWindow();
    tiles->setFocus(); // the grid widget keeps the focus (its OpenGL window takes none)
    ASSERT_TRUE(QTest::qWaitFor([&] { return QApplication::focusWidget() == tiles; }, 2000))
        << (QApplication::focusWidget() ? QApplication::focusWidget()->metaObject()->className() : "no focus widget");
    QTest::keyClick(tiles, Qt::Key_Right);
    EXPECT_EQ(f.view->controller()->currentIndividual(), 8);
    QTest::keyClick(tiles, Qt::Key_Down); // the cell drawn below 8
    const int below = f.view->controller()->currentIndividual();
    EXPECT_EQ(tiles->tileRect(below).left(), tiles->tileRect(8).left());
    EXPECT_GT(tiles->tileRect(below).top(), tiles->tileRect(8).top());
    QTest::keyClick(tiles, Qt::Key_Space);
    EXPECT_EQ(f.view->selection(), (std::vector<int>{7, below}));
    QTest::keyClick(tiles, Qt::Key_Return);
    EXPECT_EQ(f.view->enlarged(), below);
    EXPECT_EQ(tiles->shown(), std::vector<int>{below});
    QTest::keyClick(tiles, Qt::Key_Escape);
    EXPECT_EQ(f.view->enlarged(), -1);
    EXPECT_TRUE(tiles->shown().empty());

    // Breeding keeps the camera where the designer left it.
    ASSERT_TRUE(f.breed());
    EXPECT_EQ(tiles->camera().yaw, before.yaw);
    EXPECT_EQ(tiles->camera().zoom, before.zoom);
}

// The status bar says what is on screen, after a breed, a backstep, an undo and a redo; a breed
// says what it did.
TEST(Population, TheStatusSaysWhatIsShown)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 0 shown"))) << qPrintable(f.view->statusText());
    const BreedReport& r = f.view->controller()->lastBreed();
    EXPECT_TRUE(f.view->statusText().contains(QStringLiteral("%1 replaced, %2 best effort").arg(r.replaced).arg(r.bestEffort)))
        << qPrintable(f.view->statusText());
    f.view->setSelection({1, 2});
    EXPECT_TRUE(f.view->statusText().contains(QStringLiteral("2 picked")));
    ASSERT_TRUE(f.breed());
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 1 shown (bred from generation 0)")));
    f.view->back();
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 0 shown"))) << qPrintable(f.view->statusText());
    f.doc->undoStack()->undo(); // the backstep
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 1 shown"))) << qPrintable(f.view->statusText());
    f.doc->undoStack()->undo(); // the breed
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 0 shown"))) << qPrintable(f.view->statusText());
    f.doc->undoStack()->redo();
    EXPECT_TRUE(f.view->statusText().startsWith(QStringLiteral("Generation 1 shown"))) << qPrintable(f.view->statusText());
}

// Enlarged, an individual is judged in the background: the timeline marks exactly the frames
// where it is over a filter's tolerance, as the filter report of its motion says.
TEST(Population, TheTimelineMarksWhereTheEnlargedOneFails)
{
    Fixture f;
    ASSERT_TRUE(f.breed());
    // The individual with the most frames over a tolerance, found from its own report.
    const EvolutionSession* session = f.view->session();
    const Clip& input = f.doc->input();
    int worst = 0;
    std::vector<FailingSpan> worstSpans;
    for (int i = 0; i < 25; ++i) {
        Clip child = input;
        child.motion = session->motionOf(i);
        auto report = filterReport(child, session->currentGeneration().filters, &input);
        ASSERT_TRUE(report.ok());
        std::vector<FailingSpan> spans = failingSpans(report.value(), child.motion.frameTime());
        if (spans.size() > worstSpans.size()) {
            worst = i;
            worstSpans = spans;
        }
    }
    f.view->enlarge(worst);
    ASSERT_TRUE(QTest::qWaitFor([&] { return f.view->timeline()->marks().size() == worstSpans.size(); }, 10000))
        << f.view->timeline()->marks().size() << " marks, " << worstSpans.size() << " spans";
    // In the view's frames: a tempo gene plays the child's frames faster or slower.
    const double speed = input.motion.frameTime() / session->motionOf(worst).frameTime();
    for (size_t k = 0; k < worstSpans.size(); ++k) {
        EXPECT_EQ(f.view->timeline()->marks()[k].first, int(std::floor(worstSpans[k].first / speed)));
        EXPECT_EQ(f.view->timeline()->marks()[k].last, int(std::ceil(worstSpans[k].last / speed)));
    }
    f.view->enlarge(-1);
}
