// The editor's layout (offscreen), on a CMU walk: first-start dock widths that show every joint
// name and the preview, a genes table whose sliders stay in view, a channel tree that keeps its
// place across edits, toolbar buttons that stay put, and status messages that time out.

#include "ui/channeltree.h"
#include "ui/document.h"
#include "ui/genepanel.h"
#include "ui/mainwindow.h"
#include "ui/statusline.h"
#include "tests/support/testdata.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QStyle>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <QTreeWidgetItemIterator>
#include <gtest/gtest.h>

using namespace evo;

namespace {

QString cmuWalk()
{
    return test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
}

// How deep `item` sits in its tree (a top-level item: 0).
int depth(const QTreeWidgetItem* item)
{
    int d = 0;
    for (const QTreeWidgetItem* p = item->parent(); p; p = p->parent())
        ++d;
    return d;
}

// The pixels a row's first column needs: its indentation (and the root's branch when it has
// one), its swatch and its text in its own font.
int neededWidth(const QTreeWidget& tree, const QTreeWidgetItem* item)
{
    const int icon = item->icon(0).isNull() ? 0 : tree.style()->pixelMetric(QStyle::PM_SmallIconSize);
    return tree.indentation() * (depth(item) + (tree.rootIsDecorated() ? 1 : 0)) + icon
           + QFontMetrics(item->font(0)).horizontalAdvance(item->text(0));
}

// The joint item named `name` (a joint row: its channel rows are below it).
QTreeWidgetItem* jointItem(QTreeWidget& tree, const QString& name)
{
    for (QTreeWidgetItemIterator it(&tree); *it; ++it)
        if ((*it)->text(0) == name && (*it)->childCount() > 0)
            return *it;
    return nullptr;
}

// The column of the table whose cells hold sliders, or -1.
int sliderColumn(const QTableWidget& table)
{
    for (int c = 0; c < table.columnCount(); ++c)
        if (table.rowCount() > 0 && qobject_cast<QSlider*>(table.cellWidget(0, c)))
            return c;
    return -1;
}

// The width column `c`'s cells need (public in QAbstractItemView, protected in QTableView).
int contentWidth(const QTableWidget& table, int c)
{
    return static_cast<const QAbstractItemView&>(table).sizeHintForColumn(c);
}

// The slider column is at least GenePanel::kSliderMinimum wide and lies wholly in the viewport.
void expectSlidersInView(const QTableWidget& table)
{
    const int c = sliderColumn(table);
    ASSERT_GE(c, 0);
    const QHeaderView* header = table.horizontalHeader();
    EXPECT_GE(header->sectionSize(c), GenePanel::kSliderMinimum);
    EXPECT_GE(header->sectionViewportPosition(c), 0);
    EXPECT_LE(header->sectionViewportPosition(c) + header->sectionSize(c), table.viewport()->width());
    EXPECT_EQ(table.horizontalScrollBar()->maximum(), 0) << "a column is off to the right";
}

void clearSavedLayout()
{
    QSettings settings;
    settings.remove(QStringLiteral("window"));
}

class FirstStart : public ::testing::TestWithParam<QSize> {};

} // namespace

// With no saved layout the Channels dock is as wide as the CMU walk's deepest names need (no
// name cut, nothing scrolled off to the right), the preview dock is in the window at its
// minimum size or more, and the genes table's sliders are in view.
TEST_P(FirstStart, TheChannelsShowEveryNameAndThePreviewAndSlidersAreInView)
{
    clearSavedLayout();
    MainWindow window;
    window.resize(GetParam());
    ASSERT_TRUE(window.openFile(cmuWalk(), true));
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QApplication::processEvents(); // the docks are fitted once the window has its size
    QApplication::processEvents();
    ASSERT_EQ(window.size(), GetParam());

    ChannelTree* tree = window.channelTree();
    const QHeaderView* header = tree->header();
    QString longest;
    int widest = 0;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        if ((*it)->childCount() > 0
            && tree->fontMetrics().horizontalAdvance((*it)->text(0)) > tree->fontMetrics().horizontalAdvance(longest))
            longest = (*it)->text(0);
        const int need = neededWidth(*tree, *it);
        widest = std::max(widest, need);
        EXPECT_GE(header->sectionSize(0), need) << qPrintable((*it)->text(0)) << " is cut";
    }
    ASSERT_TRUE(longest == QStringLiteral("RightHandIndex1") || longest == QStringLiteral("RightFingerBase")) << qPrintable(longest);
    EXPECT_GE(header->sectionSize(0), tree->fontMetrics().horizontalAdvance(longest));
    EXPECT_LE(header->sectionViewportPosition(0) + header->sectionSize(0), tree->viewport()->width())
        << "the name column is wider than the dock";
    EXPECT_EQ(tree->horizontalScrollBar()->maximum(), 0);
    std::printf("[ figures  ] %dx%d: name column %d px (widest row %d px), dock %d px\n", GetParam().width(),
                GetParam().height(), header->sectionSize(0), widest, tree->width());

    auto* preview = window.findChild<QDockWidget*>(QStringLiteral("preview"));
    ASSERT_NE(preview, nullptr);
    EXPECT_TRUE(preview->isVisible());
    EXPECT_TRUE(window.rect().contains(preview->geometry())) << "the preview is outside the window";
    QWidget* scene = preview->widget();
    EXPECT_GE(scene->width(), 320); // the 3D view's minimum size (mainwindow.cpp)
    EXPECT_GE(scene->height(), 260);

    ASSERT_GT(window.genePanel()->table()->rowCount(), 0);
    expectSlidersInView(*window.genePanel()->table());

    // EVO_LAYOUT_PNG names a folder: the window saved there, to look at (the 3D view is empty).
    if (const QString dir = qEnvironmentVariable("EVO_LAYOUT_PNG"); !dir.isEmpty())
        window.grab().save(QDir(dir).filePath(QStringLiteral("first-start-%1x%2.png").arg(GetParam().width()).arg(GetParam().height())));
}

INSTANTIATE_TEST_SUITE_P(Window, FirstStart, ::testing::Values(QSize(1280, 800), QSize(1920, 1080)),
                         [](const ::testing::TestParamInfo<QSize>& info) {
                             return std::to_string(info.param.width()) + "x" + std::to_string(info.param.height());
                         });

// Until the designer sizes the Channels dock, each new project fits it to its own names; once
// they have, their width stays.
TEST(DockFit, ANewProjectRefitsTheChannelsUntilTheDesignerSizesThem)
{
    clearSavedLayout();
    MainWindow window;
    window.resize(1920, 1080);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    auto* dock = window.findChild<QDockWidget*>(QStringLiteral("channels"));
    ASSERT_NE(dock, nullptr);
    auto openAndSettle = [&](const QString& path) {
        ASSERT_TRUE(window.openFile(path, true));
        QApplication::processEvents();
        QApplication::processEvents();
    };
    openAndSettle(QStringLiteral(":/samples/walk.motionevo"));
    const int sample = dock->width();
    openAndSettle(cmuWalk());
    const QHeaderView* header = window.channelTree()->header();
    EXPECT_LE(header->sectionSize(0), window.channelTree()->viewport()->width()) << "the CMU names do not fit";
    EXPECT_GT(dock->width(), sample) << "not refitted: the CMU walk's hands are deeper than the sample's";

    window.resizeDocks({dock}, {200}, Qt::Horizontal); // the designer drags the splitter
    QApplication::processEvents();
    ASSERT_EQ(dock->width(), 200);
    openAndSettle(QStringLiteral(":/samples/walk.motionevo"));
    EXPECT_EQ(dock->width(), 200) << "the designer's width was replaced";
}

// A narrow table gives the sliders their minimum by cutting the text columns, never the
// numbers; a wide one shows every column whole.
TEST(GeneTable, TheSliderColumnKeepsItsMinimumAndTheNumbersStayWhole)
{
    Document doc;
    ASSERT_TRUE(doc.open(cmuWalk()).ok());
    GenePanel panel(&doc);
    QTableWidget* table = panel.table();
    ASSERT_GT(table->rowCount(), 0);
    const QHeaderView* header = table->horizontalHeader();
    const int slider = sliderColumn(*table);
    ASSERT_GE(slider, 0);
    int natural = 0; // what every other column needs in full
    for (int c = 0; c < table->columnCount(); ++c)
        if (c != slider)
            natural += std::max(header->sectionSizeHint(c), contentWidth(*table, c));

    panel.resize(natural / 2 + GenePanel::kSliderMinimum, 300);
    panel.show();
    QApplication::processEvents();
    ASSERT_LT(table->viewport()->width(), natural + GenePanel::kSliderMinimum) << "not narrow enough to test the fit";
    expectSlidersInView(*table);
    for (int c = 0; c < table->columnCount(); ++c) {
        const QString name = table->horizontalHeaderItem(c)->text();
        if (name == QStringLiteral("Min") || name == QStringLiteral("Max") || name == QStringLiteral("Default"))
            EXPECT_GE(header->sectionSize(c), contentWidth(*table, c)) << qPrintable(name) << " is cut";
    }

    panel.resize(natural + GenePanel::kSliderMinimum + 200, 300);
    QApplication::processEvents();
    expectSlidersInView(*table);
    for (int c = 0; c < table->columnCount(); ++c)
        if (c != slider)
            EXPECT_GE(header->sectionSize(c), contentWidth(*table, c)) << "column " << c << " is cut in a wide table";
    EXPECT_GE(header->sectionSize(slider), 200);
}

// Scrolled half way and with two joints collapsed, the tree stays so through a lattice added, a
// gene bound, undo and redo (while its "deformed by" texts follow the edits); a new project
// starts it afresh.
TEST(ChannelTreeState, ScrollAndCollapsedJointsSurviveEditsUndoAndRedo)
{
    Document doc;
    ASSERT_TRUE(doc.open(cmuWalk()).ok());
    ChannelTree tree(&doc);
    tree.resize(320, 260);
    tree.show();
    QApplication::processEvents();
    QTreeWidgetItem* leg = jointItem(tree, QStringLiteral("LeftUpLeg"));
    QTreeWidgetItem* shoulder = jointItem(tree, QStringLiteral("RightShoulder"));
    ASSERT_TRUE(leg && shoulder);
    leg->setExpanded(false);
    shoulder->setExpanded(false);
    QApplication::processEvents();
    QScrollBar* bar = tree.verticalScrollBar();
    ASSERT_GT(bar->maximum(), 20) << "the tree should scroll";
    bar->setValue(bar->maximum() / 2);
    const int scroll = bar->value();
    ASSERT_GT(scroll, 0);
    int expanded = 0;
    for (QTreeWidgetItemIterator it(&tree); *it; ++it)
        expanded += (*it)->isExpanded() ? 1 : 0;
    QTreeWidgetItem* neckX = nullptr;
    for (QTreeWidgetItemIterator it(&tree); *it; ++it)
        if ((*it)->parent() && (*it)->parent()->text(0) == QStringLiteral("Neck") && (*it)->text(0).startsWith(u'X'))
            neckX = *it;
    ASSERT_NE(neckX, nullptr);

    auto expectKept = [&](const char* after) {
        QApplication::processEvents();
        EXPECT_EQ(bar->value(), scroll) << "scrolled after " << after;
        EXPECT_FALSE(leg->isExpanded()) << "LeftUpLeg expanded after " << after;
        EXPECT_FALSE(shoulder->isExpanded()) << "RightShoulder expanded after " << after;
        int now = 0;
        for (QTreeWidgetItemIterator it(&tree); *it; ++it)
            now += (*it)->isExpanded() ? 1 : 0;
        EXPECT_EQ(now, expanded) << "after " << after;
    };
    const size_t deformers = doc.space().deformers.size();
    doc.addDeformer(LatticeDeformer::create(QStringLiteral("nod"), {{{QStringLiteral("Neck"), Channel::Xrotation}, -10, 10}}, 4, 20, 5, 3),
                    QStringLiteral("Add nod"));
    ASSERT_EQ(doc.space().deformers.size(), deformers + 1);
    expectKept("adding a lattice");
    EXPECT_TRUE(neckX->text(1).contains(QStringLiteral("nod"))) << qPrintable(neckX->text(1));
    ASSERT_TRUE(doc.bindGene({QStringLiteral("nod.bend"), int(deformers), QStringLiteral("p2_1"), -0.5, 0.5, 0.0}).ok());
    expectKept("binding a gene");
    doc.undoStack()->undo();
    expectKept("undoing the gene");
    doc.undoStack()->undo();
    expectKept("undoing the lattice");
    EXPECT_FALSE(neckX->text(1).contains(QStringLiteral("nod"))) << qPrintable(neckX->text(1));
    doc.undoStack()->redo();
    expectKept("redoing the lattice");
    EXPECT_TRUE(neckX->text(1).contains(QStringLiteral("nod")));

    // A new project: every joint open again, at the top.
    ASSERT_TRUE(doc.open(cmuWalk()).ok());
    QApplication::processEvents();
    EXPECT_EQ(bar->value(), 0);
    for (QTreeWidgetItemIterator it(&tree); *it; ++it)
        if ((*it)->childCount() > 0)
            EXPECT_TRUE((*it)->isExpanded()) << qPrintable((*it)->text(0));
}

// The menu's Undo says what it undoes; the toolbar's says "Undo", the rest in its tooltip, so no
// button after it moves when that text grows; and it still undoes.
TEST(Toolbar, ButtonsKeepTheirPlaceWhenTheUndoTextGrows)
{
    clearSavedLayout();
    MainWindow window;
    ASSERT_TRUE(window.openFile(cmuWalk(), true));
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QToolBar* tools = window.findChild<QToolBar*>(QStringLiteral("main"));
    ASSERT_NE(tools, nullptr);
    QApplication::processEvents();
    std::vector<int> before;
    for (QAction* a : tools->actions())
        before.push_back(tools->widgetForAction(a) ? tools->widgetForAction(a)->x() : -1);
    ASSERT_GE(before.size(), 6u);
    const int last = before.back();

    Document* doc = window.document();
    const int steps = doc->undoStack()->index();
    const QString text = QStringLiteral("Move p2_1 of a lattice with a rather long name over the left forearm");
    int lattice = 0;
    while (lattice < int(doc->space().deformers.size())
           && !std::holds_alternative<LatticeDeformer>(doc->space().deformers[size_t(lattice)]))
        ++lattice;
    ASSERT_LT(lattice, int(doc->space().deformers.size()));
    const Deformer& d = doc->space().deformers[size_t(lattice)];
    const int attribute = int(attributeNames(d).indexOf(QStringLiteral("p2_1")));
    ASSERT_GE(attribute, 0);
    doc->setAttribute(lattice, attribute, attributeValues(d)[size_t(attribute)] + 1.0, -1, text);
    ASSERT_EQ(doc->undoStack()->index(), steps + 1);
    ASSERT_TRUE(doc->undoStack()->undoText().contains(QStringLiteral("rather long")));
    QApplication::processEvents();

    QAction* undo = nullptr; // the toolbar's Undo
    for (QAction* a : tools->actions())
        if (a->toolTip().contains(text))
            undo = a;
    ASSERT_NE(undo, nullptr) << "no toolbar action says what it undoes in its tooltip";
    EXPECT_EQ(undo->text(), QStringLiteral("Undo"));
    EXPECT_TRUE(undo->isEnabled());
    for (size_t i = 0; i < before.size(); ++i) {
        QWidget* w = tools->widgetForAction(tools->actions()[qsizetype(i)]);
        EXPECT_EQ(w ? w->x() : -1, before[i]) << "toolbar item " << i << " moved";
    }
    EXPECT_EQ(tools->widgetForAction(tools->actions().back())->x(), last);

    undo->trigger();
    EXPECT_EQ(doc->undoStack()->index(), steps);
    EXPECT_EQ(undo->isEnabled(), doc->undoStack()->canUndo());
}

// A message stays for the timeout and gives way to the state, which stays; a new state replaces
// a message, clearing the state does not.
TEST(StatusLine, MessagesTimeOutOverAStateThatStays)
{
    StatusLine line;
    EXPECT_EQ(line.timeoutMs(), StatusLine::kMessageMs);
    line.setTimeoutMs(150);
    line.setState(QStringLiteral("Control point column 2, row 1"));
    QElapsedTimer clock;
    clock.start();
    line.setText(QStringLiteral("Added nod"));
    EXPECT_EQ(line.text(), QStringLiteral("Added nod"));
    QTRY_COMPARE_WITH_TIMEOUT(line.text(), QStringLiteral("Control point column 2, row 1"), 1000);
    EXPECT_GE(clock.elapsed(), 140); // not before its time (a coarse timer may be 5 % early)
    EXPECT_FALSE(line.showsMessage());

    line.setText(QStringLiteral("Pinned 3 channel(s) at frame 12"));
    line.setState(QString()); // the point deselected: the message stays
    EXPECT_EQ(line.text(), QStringLiteral("Pinned 3 channel(s) at frame 12"));
    line.setState(QStringLiteral("Control point column 0, row 0")); // newer news
    EXPECT_EQ(line.text(), QStringLiteral("Control point column 0, row 0"));
    EXPECT_FALSE(line.showsMessage());
}

// Save (and Save As alike) says "Saved <file>" in the status bar, for the timeout only.
TEST(StatusLine, SavingSaysSoAndTheMessageClears)
{
    clearSavedLayout();
    MainWindow window;
    ASSERT_TRUE(window.openFile(cmuWalk(), true));
    window.statusLine()->setTimeoutMs(150);
    QApplication::processEvents();
    window.statusLine()->setText(QString()); // "Opened …" gone
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(window.document()->save(path).ok());
    EXPECT_EQ(window.statusLine()->text(), QStringLiteral("Saved %1").arg(path));
    QTRY_COMPARE_WITH_TIMEOUT(window.statusLine()->text(), QString(), 1000);
}
