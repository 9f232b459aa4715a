// The editor's layout (offscreen), on a CMU walk: toolbar buttons that stay put and status
// messages that time out.

#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/statusline.h"
#include "tests/support/testdata.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>
#include <gtest/gtest.h>

using namespace evo;

namespace {

QString cmuWalk()
{
    return test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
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
