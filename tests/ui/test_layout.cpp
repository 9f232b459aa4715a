// The editor's layout (offscreen), on a CMU walk: a channel tree that keeps its place across
// edits, toolbar buttons that stay put, and status messages that time out.

#include "ui/channeltree.h"
#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/statusline.h"
#include "tests/support/testdata.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QScrollBar>
#include <QSettings>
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

// The joint item named `name` (a joint row: its channel rows are below it).
QTreeWidgetItem* jointItem(QTreeWidget& tree, const QString& name)
{
    for (QTreeWidgetItemIterator it(&tree); *it; ++it)
        if ((*it)->text(0) == name && (*it)->childCount() > 0)
            return *it;
    return nullptr;
}

void clearSavedLayout()
{
    QSettings settings;
    settings.remove(QStringLiteral("window"));
}

} // namespace

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen"); // widgets only; also at test discovery, where there is no display
    ::testing::InitGoogleTest(&argc, argv);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionEvoTests"));
    QApplication::setApplicationName(QStringLiteral("test_layout"));
    return RUN_ALL_TESTS();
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
