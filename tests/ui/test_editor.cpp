// The editor as a user drives it (offscreen): open the sample, drag a lattice point in the
// curve view, undo and redo, preview a gene, refuse a bad range, save and reopen.

#include "ui/channeltree.h"
#include "ui/curveview.h"
#include "ui/document.h"
#include "ui/genepanel.h"
#include "ui/mainwindow.h"
#include "ui/populationview.h"
#include "ui/statusline.h"
#include "ui/takedialog.h"
#include "libevo/deform/channelref.h"
#include "libevo/deform/loop.h"
#include "libevo/io/motionformat.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QMessageBox>
#include <QAbstractButton>
#include <QPushButton>
#include <QThreadPool>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <memory>

using namespace evo;

namespace {

// Closes the next message box to appear (looking every 10 ms); the text it showed is filled
// in when it is closed.
std::shared_ptr<QString> closeNextMessageBox()
{
    auto text = std::make_shared<QString>();
    auto* poll = new QTimer;
    poll->setInterval(10);
    QObject::connect(poll, &QTimer::timeout, [text, poll] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            if (auto* box = qobject_cast<QMessageBox*>(w); box && box->isVisible()) {
                *text = box->text();
                box->accept();
                poll->stop();
                poll->deleteLater();
                return;
            }
        }
    });
    poll->start();
    return text;
}

int pointIndex(const Document& doc, int column, int row)
{
    return std::get<LatticeDeformer>(doc.space().deformers[0]).pointIndex(column, row);
}

// Triggers the window's action with this text (menu accelerators ignored); false when none has it.
bool triggerAction(const QWidget& window, const QString& text)
{
    for (QAction* a : window.findChildren<QAction*>())
        if (a->text().remove(QLatin1Char('&')) == text) {
            a->trigger();
            return true;
        }
    return false;
}

} // namespace

// The editor's mechanics on seed 1's setup (the bundled sample as it was before the starter
// space was built per joint: tests/data/projects/seed1_walk.motionevo).
TEST(Editor, DragALatticePointUndoRedoSaveReopen)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"), true));
    window.show();
    Document* doc = window.document();
    CurveView* view = window.curveView();
    // The first lattice's channels (leftArm: LeftArm and LeftForeArm); opening shows the
    // lattice whose curves move most.
    std::vector<int> armChannels;
    for (const ChannelRef& ref : deformerChannels(doc->space().deformers[0]))
        armChannels.push_back(resolveChannel(doc->input().skeleton, ref).value());
    window.findChild<ChannelTree*>()->selectChannels(armChannels);
    ASSERT_EQ(view->channels().size(), 2u);
    view->resize(900, 500);
    view->frameAll();
    QApplication::processEvents();

    // The centre control point (column 2, row 1) of the 5 × 3 lattice: press on it.
    const Motion before = doc->previewMotion();
    const LatticeDeformer lattice = std::get<LatticeDeformer>(doc->space().deformers[0]);
    const auto position = view->handlePosition({0, 2, 1});
    ASSERT_TRUE(position.has_value());
    const QPoint at = position->toPoint();
    QTest::mousePress(view, Qt::LeftButton, {}, at);
    ASSERT_TRUE(view->selectedHandle().has_value());
    EXPECT_EQ(*view->selectedHandle(), (CurveView::Handle{0, 2, 1}));
    const int undoBefore = doc->undoStack()->count();
    for (int dy = 5; dy <= 60; dy += 5)
        QTest::mouseMove(view, at - QPoint(0, dy));
    // During the drag the view says what it changes: the bound gene's default, in its unit.
    const int pointGene = doc->space().findGene(0, QStringLiteral("p2_1"));
    ASSERT_GE(pointGene, 0) << "seed1_walk binds leftArm.bend to this point";
    const Gene& g = doc->space().genes[size_t(pointGene)];
    EXPECT_EQ(view->dragHint(), QStringLiteral("Sets %1 default %2%3 (bound: the designer's children start there)")
                                    .arg(g.name, QString::number(g.defaultValue, 'f', 2), g.unit));
    EXPECT_NE(g.defaultValue, 0.0);
    QTest::mouseRelease(view, Qt::LeftButton, {}, at - QPoint(0, 60));
    EXPECT_TRUE(view->dragHint().isEmpty());
    EXPECT_EQ(doc->undoStack()->count(), undoBefore + 1); // the whole drag is one step
    // Straight up: the undo step names the point and the value, and the gene whose default moves.
    EXPECT_TRUE(doc->undoStack()->undoText().startsWith(QStringLiteral("Move point 2, 1 of %1 in value").arg(lattice.name)))
        << qPrintable(doc->undoStack()->undoText());
    const int boundGene = doc->space().findGene(0, QStringLiteral("p2_1"));
    if (boundGene >= 0)
        EXPECT_TRUE(doc->undoStack()->undoText().endsWith(QStringLiteral("(the default of gene %1)").arg(doc->space().genes[size_t(boundGene)].name)))
            << qPrintable(doc->undoStack()->undoText());
    const double moved = std::get<LatticeDeformer>(doc->space().deformers[0]).attributes[size_t(pointIndex(*doc, 2, 1))];
    EXPECT_GT(moved, 0.05); // up by a good part of the box (60 px of a ~450 px plot)
    EXPECT_LT(moved, 1.0);
    // The arm's curve moved with it by the point's Bernstein weights — B₂⁴(s) · B₁²(w) of the
    // offset, s = 15/31, w the value's place in the box — and the window's ends did not move.
    const int ch = view->channels().front();
    const double s = 15.0 / 31.0, h = lattice.channels[0].maxValue - lattice.channels[0].minValue;
    const double w = (before.value(15, ch) - lattice.channels[0].minValue) / h;
    const double expected = before.value(15, ch) + 6 * s * s * (1 - s) * (1 - s) * 2 * w * (1 - w) * moved * h;
    EXPECT_NEAR(doc->previewMotion().value(15, ch), expected, 0.02); // 0.02°: the drag may nudge time by a pixel
    EXPECT_GT(doc->previewMotion().value(15, ch), before.value(15, ch) + 0.2);
    EXPECT_EQ(doc->previewMotion().value(0, ch), before.value(0, ch));
    EXPECT_TRUE(doc->isModified());

    doc->undoStack()->undo();
    EXPECT_EQ(std::get<LatticeDeformer>(doc->space().deformers[0]).attributes[size_t(pointIndex(*doc, 2, 1))], 0.0);
    EXPECT_EQ(doc->previewMotion(), before);
    doc->undoStack()->redo();
    EXPECT_EQ(std::get<LatticeDeformer>(doc->space().deformers[0]).attributes[size_t(pointIndex(*doc, 2, 1))], moved);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("edited.motionevo"));
    ASSERT_TRUE(doc->save(path).ok());
    EXPECT_FALSE(doc->isModified());
    const SearchSpace saved = doc->space();
    MainWindow other;
    ASSERT_TRUE(other.openFile(path, true));
    EXPECT_EQ(other.document()->space(), saved);
}

TEST(Editor, GeneSlidersPreviewAndBadRangesAreRefused)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"), true));
    Document* doc = window.document();
    QTableWidget* table = window.genePanel()->table();
    ASSERT_EQ(table->rowCount(), 14);
    auto* slider = qobject_cast<QSlider*>(table->cellWidget(0, 5));
    ASSERT_NE(slider, nullptr);
    const Motion before = doc->previewMotion();
    slider->setValue(slider->maximum()); // leftArm.swing to 1.6
    EXPECT_DOUBLE_EQ(doc->previewGenome()[0], 1.6);
    EXPECT_EQ(table->item(0, 6)->text(), QStringLiteral("1.60")); // the slider's value beside it (this old gene has no unit)
    EXPECT_NE(doc->previewMotion(), before);
    EXPECT_EQ(doc->undoStack()->count(), 0); // previewing is not an edit

    // A minimum above the maximum is refused with a message and nothing changes.
    const SearchSpace space = doc->space();
    const auto message = closeNextMessageBox();
    table->item(0, 2)->setText(QStringLiteral("5"));
    QApplication::processEvents();
    EXPECT_EQ(*message, QStringLiteral("gene 0 (\"leftArm.swing\"): the minimum 5 must be below the maximum 1.6"));
    EXPECT_EQ(doc->space(), space);
    EXPECT_EQ(doc->undoStack()->count(), 0);
    // A valid range is an undo step.
    table->item(0, 3)->setText(QStringLiteral("2.5"));
    QApplication::processEvents();
    EXPECT_EQ(doc->space().genes[0].maximum, 2.5);
    EXPECT_EQ(doc->undoStack()->count(), 1);
}

// The starter space's genes are in degrees, % and frames: the table says so, and editing an
// attribute a gene drives (a lattice drag) moves the gene's default in its own unit.
TEST(Editor, GeneTableShowsUnitsAndEditsKeepThem)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    Document* doc = window.document();
    QTableWidget* table = window.genePanel()->table();
    ASSERT_EQ(table->rowCount(), int(doc->space().genes.size()));
    EXPECT_EQ(table->horizontalHeaderItem(6)->text(), QStringLiteral("Value"));
    auto row = [&](const char* name) {
        for (int r = 0; r < table->rowCount(); ++r)
            if (table->item(r, 0)->text() == QLatin1String(name))
                return r;
        ADD_FAILURE() << name;
        return 0;
    };
    // Beside each slider, its value in the gene's unit (the defaults here); the range's cells
    // say the unit in their tooltips.
    EXPECT_EQ(table->item(row("leftThigh.pitch"), 6)->text(), QStringLiteral("0.00°"));
    EXPECT_EQ(table->item(row("leftThigh.swing"), 6)->text(), QStringLiteral("100%"));
    EXPECT_EQ(table->item(row("timing.t2"), 6)->text(), QStringLiteral("0.00\u00A0frames")); // a no-break space
    EXPECT_EQ(table->item(row("tempo"), 6)->text(), QStringLiteral("100%"));
    EXPECT_EQ(table->item(row("leftThigh.pitch"), 2)->toolTip(), QStringLiteral("In °"));
    EXPECT_EQ(table->item(row("timing.t2"), 3)->toolTip(), QStringLiteral("In frames"));

    // The lattice's offset is in box heights; the gene in degrees: +0.05 box heights is
    // 0.05 × height degrees (the pitch's sign aside).
    const int g = row("leftThigh.pitch");
    const Gene gene = doc->space().genes[size_t(g)];
    const auto& lattice = std::get<LatticeDeformer>(doc->space().deformers[size_t(gene.deformer)]);
    const double height = lattice.channels[0].maxValue - lattice.channels[0].minValue;
    doc->setAttribute(gene.deformer, LatticeDeformer::kOffset, 0.05);
    EXPECT_NEAR(doc->space().genes[size_t(g)].defaultValue, 0.05 / gene.factor, 1e-9);
    EXPECT_NEAR(std::abs(doc->space().genes[size_t(g)].defaultValue), 0.05 * height, 1e-9);
    EXPECT_EQ(std::get<LatticeDeformer>(doc->space().deformers[size_t(gene.deformer)]).attributes[LatticeDeformer::kOffset], 0.05);
    EXPECT_TRUE(validateSearchSpace(doc->space(), doc->input()).ok());

    // A project saved before units shows none.
    MainWindow old;
    ASSERT_TRUE(old.openFile(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"), true));
    EXPECT_EQ(old.genePanel()->table()->item(0, 2)->toolTip(), QStringLiteral("In the attribute's own units"));
}

TEST(Editor, AddingAndBindingALattice)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"), true));
    Document* doc = window.document();
    const size_t deformers = doc->space().deformers.size();
    LatticeDeformer lattice = LatticeDeformer::create(QStringLiteral("neck"), {{{QStringLiteral("Neck"), Channel::Xrotation}, -10, 10}},
                                                      4, 20, 5, 3);
    doc->addDeformer(lattice, QStringLiteral("Add neck"));
    ASSERT_EQ(doc->space().deformers.size(), deformers + 1);
    const int d = int(deformers);
    EXPECT_FALSE(doc->bindGene({QStringLiteral("neck.bend"), d, QStringLiteral("p2_1"), 0.5, 0.2, 0.0}).ok()); // inverted range
    ASSERT_TRUE(doc->bindGene({QStringLiteral("neck.bend"), d, QStringLiteral("p2_1"), -0.5, 0.5, 0.0}).ok());
    EXPECT_EQ(doc->space().genes.back().name, QStringLiteral("neck.bend"));
    EXPECT_EQ(window.genePanel()->table()->rowCount(), 14); // rebuilt on the next event loop turn
    QApplication::processEvents();
    EXPECT_EQ(window.genePanel()->table()->rowCount(), 15);
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    EXPECT_EQ(doc->space().deformers.size(), deformers);
}

// Genotypes in one step from the Deformers menu: a blueprint on the selected channels' joints
// and scale/offset genes on the selected channels each add their deformer and every gene as
// one undo step.
TEST(Editor, GenotypesAreMadeInOneStepFromTheMenu)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    Document* doc = window.document();
    auto* channels = window.findChild<ChannelTree*>();
    ASSERT_NE(channels, nullptr);
    const Skeleton& skeleton = doc->input().skeleton;
    const int knee = skeleton.findJoint(QStringLiteral("LeftLeg"));
    ASSERT_GE(knee, 0);
    const int first = skeleton.firstChannel(knee);
    channels->selectChannels({first, first + 1});
    auto trigger = [&](const QString& text) { return triggerAction(window, text); };
    const SearchSpace before = doc->space();
    const int steps = doc->undoStack()->count();
    ASSERT_TRUE(trigger(QStringLiteral("Add Blueprint Genotype on Selected Joints")));
    ASSERT_EQ(doc->space().deformers.size(), before.deformers.size() + 1);
    const auto& blueprint = std::get<DisplacementDeformer>(doc->space().deformers.back());
    EXPECT_EQ(blueprint.name, QStringLiteral("left shin blueprint")); // LeftLeg is the knee: named by its role
    EXPECT_EQ(blueprint.channels.size(), 3u); // every rotation of the knee, not only the two selected
    EXPECT_EQ(doc->space().genes.size(), before.genes.size() + 3 * 7);
    EXPECT_EQ(doc->undoStack()->count(), steps + 1);
    // The new genes are selected in the Genes table, the first of them current.
    QApplication::processEvents(); // the table rebuilds after the space changed
    QTableWidget* genes = window.findChild<GenePanel*>()->table();
    EXPECT_EQ(genes->currentRow(), int(before.genes.size()));
    EXPECT_EQ(genes->selectionModel()->selectedRows().size(), 3 * 7);

    ASSERT_TRUE(trigger(QStringLiteral("Add Scale/Offset Genes on Selected Channels")));
    const auto& so = std::get<ScaleOffsetDeformer>(doc->space().deformers.back());
    EXPECT_EQ(so.name, QStringLiteral("left shin scale/offset"));
    EXPECT_EQ(so.channels.size(), 2u);
    EXPECT_EQ(doc->space().genes.size(), before.genes.size() + 3 * 7 + 2 * 2);
    EXPECT_EQ(doc->space().genes.back().unit, QStringLiteral("°"));
    doc->undoStack()->undo();
    doc->undoStack()->undo();
    EXPECT_TRUE(doc->space() == before);
}

// Make Loop and Mirror from the Clip menu on a CMU walk: one undo step each, the search space
// carried onto the cycle, refused once generations were bred from the clip.
TEST(Editor, MakeLoopAndMirrorAreOneUndoStepEach)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), true));
    Document* doc = window.document();
    auto trigger = [&](const QString& text) { return triggerAction(window, text); };
    const Clip input = doc->input();
    const SearchSpace space = doc->space();
    const int steps = doc->undoStack()->count();
    ASSERT_TRUE(trigger(QStringLiteral("Make Loop")));
    EXPECT_EQ(doc->undoStack()->count(), steps + 1);
    EXPECT_EQ(doc->input().motion.frameCount(), 133); // frames 100–232: tests/deform/test_loop.cpp
    EXPECT_TRUE(clipLoops(doc->input()));
    for (const Deformer& d : doc->space().deformers)
        if (const auto* lattice = std::get_if<LatticeDeformer>(&d))
            EXPECT_EQ(lattice->endFrame, 132.0) << qPrintable(lattice->name);
    EXPECT_TRUE(window.statusLine()->text().startsWith(QStringLiteral("Loop of frames 100–232 (133 frames)")))
        << qPrintable(window.statusLine()->text());
    EXPECT_TRUE(doc->isModified());
    doc->undoStack()->undo();
    EXPECT_EQ(doc->input(), input);
    EXPECT_EQ(doc->space(), space);

    // Mirror: the left foot now walks where the right one's mirror image walked (X is left).
    ASSERT_TRUE(trigger(QStringLiteral("Mirror Left and Right")));
    EXPECT_EQ(doc->undoStack()->undoText(), QStringLiteral("Mirror Left and Right"));
    const Poses before = computePoses(input), after = computePoses(doc->input());
    const int left = input.skeleton.findJoint(QStringLiteral("LeftFoot")), right = input.skeleton.findJoint(QStringLiteral("RightFoot"));
    double largest = 0.0;
    for (int f = 0; f < before.frameCount; ++f) {
        Eigen::Vector3d reflected = before.position(f, right);
        reflected.x() = -reflected.x();
        largest = std::max(largest, (after.position(f, left) - reflected).norm());
    }
    EXPECT_LT(largest, 0.02 * 25.22); // the CMU rig is 25.22 units tall; its sides differ by under 1 %
    doc->undoStack()->undo();
    EXPECT_EQ(doc->input(), input);
}

TEST(Editor, PinningTheCurrentPoseHoldsItInEveryChild)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    Document* doc = window.document();
    const ChannelRef fore{QStringLiteral("LeftForeArm"), Channel::Yrotation};
    const int ch = resolveChannel(doc->input().skeleton, fore).value();
    doc->addDeformer(DisplacementDeformer::create(QStringLiteral("blueprint"), {fore}, 1), QStringLiteral("Add blueprint"));
    const int d = int(doc->space().deformers.size()) - 1;
    ASSERT_TRUE(doc->bindGene({QStringLiteral("fore.a1"), d, fore.label() + QStringLiteral(".a1"), -10, 10, 0}).ok());
    const int gene = int(doc->space().genes.size()) - 1;
    doc->setPreviewGene(gene, 6.0);
    const double posed = doc->previewMotion().value(12, ch);
    ASSERT_TRUE(doc->pinPose({ch}, 12).ok());
    const auto& pins = std::get<DisplacementDeformer>(doc->space().deformers[size_t(d)]).pins;
    ASSERT_EQ(pins.size(), 1u);
    EXPECT_EQ(pins[0].frame, 12);
    EXPECT_EQ(pins[0].value, posed);
    for (double a1 : {-10.0, -3.0, 0.0, 9.0}) {
        doc->setPreviewGene(gene, a1);
        EXPECT_NEAR(doc->previewMotion().value(12, ch), posed, 1e-6) << "a1 = " << a1;
    }
    // Channels without a displacement deformer cannot be pinned.
    const int spine = resolveChannel(doc->input().skeleton, {QStringLiteral("Spine"), Channel::Xrotation}).value();
    EXPECT_EQ(doc->pinPose({spine}, 3).error().message,
              QStringLiteral("none of the selected channels is deformed by an unmasked displacement deformer"));
    doc->undoStack()->undo(); // the pin
    EXPECT_TRUE(std::get<DisplacementDeformer>(doc->space().deformers[size_t(d)]).pins.empty());
}

TEST(Editor, OpeningInTheBackgroundAndCancelling)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    const QString cmu = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    // Cancel straight away: the sample stays open even after the read has finished.
    window.openFileInBackground(cmu);
    QPushButton* cancel = nullptr;
    for (QPushButton* b : window.findChildren<QPushButton*>())
        if (b->text() == QLatin1String("Cancel"))
            cancel = b;
    ASSERT_NE(cancel, nullptr);
    EXPECT_TRUE(cancel->isVisibleTo(&window));
    cancel->click();
    QThreadPool::globalInstance()->waitForDone();
    QApplication::processEvents();
    EXPECT_EQ(window.document()->input().skeleton.jointCount(), 21);
    // The same for a file the import helper reads.
    window.openFileInBackground(test::sharedMotion(QStringLiteral("khronos_fox.glb")));
    cancel->click();
    QThreadPool::globalInstance()->waitForDone();
    QApplication::processEvents();
    EXPECT_EQ(window.document()->input().skeleton.jointCount(), 21);
    // Not cancelled: the clip arrives with its starter search space.
    window.openFileInBackground(cmu);
    QThreadPool::globalInstance()->waitForDone();
    QTRY_COMPARE_WITH_TIMEOUT(window.document()->input().skeleton.jointCount(), 31, 10000);
    EXPECT_EQ(window.document()->space().genes.size(), 57u); // tests/deform/test_starterspace.cpp
    // A new project from a motion: nothing to save until the first edit.
    EXPECT_FALSE(window.document()->isModified());
    EXPECT_FALSE(window.windowTitle().contains(QLatin1Char('*'))) << qPrintable(window.windowTitle());
}

TEST(Population, BreedSelectBreedAgainAndKeepTheHistory)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    window.setView(MainWindow::View::Population);
    PopulationView* view = window.populationView();
    ASSERT_NE(view->session(), nullptr);
    EXPECT_EQ(view->session()->current(), -1);
    view->breed();
    QTRY_VERIFY_WITH_TIMEOUT(!view->isBreeding(), 20000);
    QApplication::processEvents();
    ASSERT_EQ(view->session()->current(), 0);
    EXPECT_EQ(view->session()->currentGeneration().individuals.size(), 25u);
    view->setSelection({1, 4, 7});
    EXPECT_EQ(view->selection(), (std::vector<int>{1, 4, 7}));
    view->breed();
    QTRY_VERIFY_WITH_TIMEOUT(!view->isBreeding(), 20000);
    QApplication::processEvents();
    ASSERT_EQ(view->session()->current(), 1);
    EXPECT_EQ(view->session()->currentGeneration().parents.size(), 3u);
    EXPECT_EQ(view->session()->currentGeneration().parents[1].source, QStringLiteral("g0:4"));
    EXPECT_TRUE(window.document()->isModified());

    view->back(); // backstep to generation 0, then branch
    EXPECT_EQ(view->session()->current(), 0);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("evolved.motionevo"));
    ASSERT_TRUE(window.document()->save(path).ok());
    MainWindow other;
    ASSERT_TRUE(other.openFile(path, true));
    ASSERT_NE(other.populationView()->session(), nullptr);
    EXPECT_EQ(other.populationView()->session()->generations(), view->session()->generations());
    EXPECT_EQ(other.populationView()->session()->current(), 0);
}

TEST(Editor, AFileThatCrashesTheImporterIsAMessageAndTheWorkStaysOpen)
{
    // Assimp reads through a null pointer on this GLB (found by fuzz_assimp); it runs in the
    // import helper, so the editor only reports it, whichever way the file is opened.
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    window.show();
    const Clip before = window.document()->input();
    const QString glb = QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/gltf-null-dereference-in-assimp.glb");
    const QString expected = glb + QStringLiteral(": cannot import: the importer (Assimp) crashed on this file (Segmentation "
                                                  "fault); the file is damaged or uses something Assimp cannot read. "
                                                  "MotionEvo itself was not affected.");
    const auto direct = closeNextMessageBox();
    EXPECT_FALSE(window.openFile(glb));
    EXPECT_EQ(*direct, expected);

    window.openFileInBackground(glb); // File > Open
    QThreadPool::globalInstance()->waitForDone();
    const auto background = closeNextMessageBox();
    QTRY_COMPARE_WITH_TIMEOUT(*background, expected, 10000);
    EXPECT_EQ(window.document()->input(), before);
    EXPECT_EQ(window.document()->undoStack()->count(), 0);
}

TEST(Editor, ImportingAMotionKeepsTheSearchSpaceOrRefuses)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    Document* doc = window.document();
    const SearchSpace space = doc->space();
    const Clip before = doc->input();
    // The same skeleton, another take: the walk with its root a bit higher.
    QTemporaryDir dir;
    Clip take = before;
    for (int f = 0; f < take.motion.frameCount(); ++f)
        take.motion.setValue(f, 1, take.motion.value(f, 1) + 5.0);
    const QString path = dir.filePath(QStringLiteral("take2.bvh"));
    ASSERT_TRUE(writeMotionFile(path, take).ok());
    ASSERT_TRUE(doc->importMotion(path).ok());
    EXPECT_EQ(doc->input().motion, take.motion);
    EXPECT_EQ(doc->space(), space);
    doc->undoStack()->undo();
    EXPECT_EQ(doc->input().motion, before.motion);
    // Another skeleton does not fit the lattices: refused, nothing changes.
    const auto refused = doc->importMotion(test::sharedMotion(QStringLiteral("makehuman_walk1.bvh")));
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().message.startsWith(QStringLiteral("the search space does not fit this clip: deformer 0")))
        << qPrintable(refused.error().message);
    EXPECT_EQ(doc->input().motion, before.motion);
}

TEST(Editor, AnAutosaveIsOfferedAndRestoredAfterACrash)
{
    // What a killed session leaves behind: an autosave of an edited project.
    Project project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo")).value();
    std::get<LatticeDeformer>(project.space.deformers[0]).attributes[1] = 0.125; // offset of the left arm
    project.space.genes[2].defaultValue = 0.125;                                 // its gene follows
    ASSERT_TRUE(saveProject(MainWindow::autosavePath(), project).ok());
    MainWindow window;
    QTimer::singleShot(0, [] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(w))
                box->button(QMessageBox::Yes)->click();
    });
    ASSERT_TRUE(window.offerRecovery());
    EXPECT_EQ(std::get<LatticeDeformer>(window.document()->space().deformers[0]).attributes[1], 0.125);
    EXPECT_TRUE(window.document()->filePath().isEmpty()); // Save will ask where to keep it
    EXPECT_TRUE(window.document()->isModified());
    QTimer::singleShot(0, [] { // the close prompt: discard
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(w))
                box->button(QMessageBox::Discard)->click();
    });
    window.close(); // a clean exit removes the autosave
    EXPECT_FALSE(QFile::exists(MainWindow::autosavePath()));
}

// ---- takes and the preview's body (the Khronos Fox: Survey, Walk, Run) -----------------------

namespace {

QString fox()
{
    return test::sharedMotion(QStringLiteral("khronos_fox.glb"));
}

int foxFrames(const QString& take)
{
    return test::loadOrFail(fox(), take).clip.motion.frameCount();
}

} // namespace

TEST(Takes, OpeningTheFoxWithTheRunTakeByNameAndByIndex)
{
    const LoadedClip first = test::loadOrFail(fox());
    ASSERT_EQ(first.takes, (QStringList{QStringLiteral("Survey"), QStringLiteral("Walk"), QStringLiteral("Run")}));
    const int run = foxFrames(QStringLiteral("Run"));
    ASSERT_NE(run, first.clip.motion.frameCount()); // else the test could not tell the takes apart

    MainWindow window;
    ASSERT_TRUE(window.openFile(fox(), true, QStringLiteral("Run")));
    EXPECT_EQ(window.document()->input().motion.frameCount(), run);
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    ASSERT_TRUE(window.openFile(fox(), true, QStringLiteral("2")));
    EXPECT_EQ(window.document()->input().motion.frameCount(), run);
    // Quiet and no take: the first, as before.
    ASSERT_TRUE(window.openFile(fox(), true));
    EXPECT_EQ(window.document()->input().motion.frameCount(), first.clip.motion.frameCount());
    // An unknown take opens nothing and says which there are.
    EXPECT_FALSE(window.openFile(fox(), true, QStringLiteral("Jump")));
    EXPECT_EQ(window.document()->input().motion.frameCount(), first.clip.motion.frameCount());
    auto refused = Document::load(fox(), {}, QStringLiteral("Jump"));
    ASSERT_FALSE(refused);
    EXPECT_TRUE(refused.error().message.contains(QStringLiteral("Survey, Walk, Run"))) << qPrintable(refused.error().message);
}

// File > Open and New Project from Motion read in the background and ask which take.
TEST(Takes, TheOpenPathAsksWhichTakeWithNamesAndFrameCounts)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    std::vector<TakeChoice> offered;
    window.setTakeChooser([&offered](const QString&, const std::vector<TakeChoice>& takes) {
        offered = takes;
        return 2; // Run
    });
    window.openFileInBackground(fox());
    QTRY_COMPARE_WITH_TIMEOUT(window.document()->input().skeleton.jointCount(), test::loadOrFail(fox()).clip.skeleton.jointCount(), 20000);
    ASSERT_EQ(offered.size(), 3u);
    EXPECT_EQ(offered[0].name, QStringLiteral("Survey"));
    EXPECT_EQ(offered[2].name, QStringLiteral("Run"));
    EXPECT_EQ(offered[0].frameCount, foxFrames(QStringLiteral("Survey")));
    EXPECT_EQ(offered[1].frameCount, foxFrames(QStringLiteral("Walk")));
    EXPECT_EQ(offered[2].frameCount, foxFrames(QStringLiteral("Run")));
    EXPECT_EQ(window.document()->input().motion.frameCount(), foxFrames(QStringLiteral("Run")));

    // The blocking open (the command line's, a recovered file) asks too unless quiet; a
    // cancelled choice keeps what is open.
    window.setTakeChooser([](const QString&, const std::vector<TakeChoice>&) { return 1; });
    ASSERT_TRUE(window.openFile(fox()));
    EXPECT_EQ(window.document()->input().motion.frameCount(), foxFrames(QStringLiteral("Walk")));
    window.setTakeChooser([](const QString&, const std::vector<TakeChoice>&) { return -1; });
    EXPECT_FALSE(window.openFile(fox()));
    EXPECT_EQ(window.document()->input().motion.frameCount(), foxFrames(QStringLiteral("Walk")));
}

TEST(Takes, ImportingATakeOfTheSameSkeleton)
{
    // Run is the shortest: its starter space fits the longer Survey (not the other way round).
    Document doc;
    ASSERT_TRUE(doc.open(fox(), QStringLiteral("Run")));
    ASSERT_EQ(doc.input().motion.frameCount(), foxFrames(QStringLiteral("Run")));
    const Status imported = doc.importMotion(fox(), QStringLiteral("Survey"));
    ASSERT_TRUE(imported) << qPrintable(imported.error().toString());
    EXPECT_EQ(doc.input().motion.frameCount(), foxFrames(QStringLiteral("Survey")));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.input().motion.frameCount(), foxFrames(QStringLiteral("Run")));
}
