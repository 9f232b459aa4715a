// A clip too long for the population view (limits::kPopulationFrameJoints) is refused there
// with a message to trim it, before any poses are computed; the editor still opens it.

#include "libevo/core/limits.h"
#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/populationview.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace evo {
namespace {

// The sample walk cycled to `frames` frames.
Clip longWalk(int frames)
{
    const Clip walk = readMotionFile(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).value().clip;
    std::vector<double> values;
    for (int f = 0; f < frames; ++f)
        for (int c = 0; c < walk.motion.channelCount(); ++c)
            values.push_back(walk.motion.value(f % walk.motion.frameCount(), c));
    Clip clip = walk;
    clip.motion = Motion(walk.motion.channelCount(), walk.motion.frameTime(), std::move(values));
    return clip;
}

bool showsText(const QWidget* w, const QString& part)
{
    for (const QLabel* label : w->findChildren<QLabel*>())
        if (label->text().contains(part))
            return true;
    return false;
}

TEST(LargeClip, ThePopulationViewRefusesAClipOverItsBudgetWithAMessageToTrimIt)
{
    const int joints = longWalk(1).skeleton.jointCount();
    const int over = int(limits::kPopulationFrameJoints / joints) + 1;
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("long.bvh"));
    ASSERT_TRUE(writeMotionFile(path, longWalk(over)).ok());

    MainWindow window;
    QElapsedTimer clock;
    clock.start();
    ASSERT_TRUE(window.openFile(path, true));
    window.setView(MainWindow::View::Population);
    window.show();
    QApplication::processEvents();
    EXPECT_EQ(window.document()->input().motion.frameCount(), over); // the editor has it
    EXPECT_EQ(window.populationView()->session(), nullptr);
    EXPECT_TRUE(showsText(window.populationView(), QStringLiteral("too long to evolve"))) << "no message";
    EXPECT_TRUE(showsText(window.populationView(), QStringLiteral("Trim the clip")));
    std::printf("[ figures  ] %d frames x %d joints refused by the population view in %lld ms\n", over, joints,
                static_cast<long long>(clock.elapsed()));

    // One frame less fits: the view evolves it.
    const QString fits = dir.filePath(QStringLiteral("fits.bvh"));
    ASSERT_TRUE(writeMotionFile(fits, longWalk(over - 1)).ok());
    ASSERT_TRUE(window.openFile(fits, true));
    EXPECT_NE(window.populationView()->session(), nullptr);
    EXPECT_FALSE(showsText(window.populationView(), QStringLiteral("too long to evolve")));
    window.document()->detachFromFile();
}

} // namespace
} // namespace evo
