// The editor's layout (offscreen), on a CMU walk: status messages that time out.

#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/statusline.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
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
