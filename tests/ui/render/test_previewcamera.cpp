// The editor preview's camera (Qt3D under a real X server; without $DISPLAY these tests skip):
// framing one character among several, wheel zoom, orbit about the character, pan, F and Home,
// following the root of a walker; and the preview's body when the Fox is opened after the walk.
//
// EVO_RENDER_SNAPSHOT_DIR=<dir> saves the captured images there as PNG for a look.

#include "libevo/motion/bodyparts.h"
#include "tests/support/testdata.h"
#include "tests/ui/render/scenetest.h"
#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/render/playback.h"
#include "ui/render/qt3dcharacterscene.h"
#include "ui/takedialog.h"

#include <QApplication>
#include <QDir>
#include <QLineF>
#include <QTest>
#include <QWheelEvent>
#include <QWindow>
#include <gtest/gtest.h>

#include <limits>

using namespace evo;
using namespace evo::test;

TEST_F(RenderTest, FrameCharacterFillsTheViewWithThatCharacter)
{
    const Sample& s = sample();
    std::vector<CharacterInstance> characters;
    for (int i = 0; i < 5; ++i)
        characters.push_back(walker(Eigen::Vector3d(i * 1.2 * s.height, 0, 0), QColor(224, 138, 60)));
    characters[3].colour = QColor(60, 200, 90);
    auto scene = makeScene(characters, QSize(640, 480));
    const QImage all = capture(*scene);
    scene->frameCharacter(3);
    const QImage one = capture(*scene);
    ASSERT_FALSE(all.isNull());
    ASSERT_FALSE(one.isNull());
    saveSnapshot(one, QStringLiteral("frame_character"));
    const qint64 before = countHue(all, 133.0, 12.0, 0.4f), after = countHue(one, 133.0, 12.0, 0.4f);
    EXPECT_GT(after, 4 * before);
    const QPointF centre = hueCentroid(one, 133.0, 12.0);
    EXPECT_NEAR(centre.x() / one.width(), 0.5, 0.15);
    EXPECT_NEAR(centre.y() / one.height(), 0.5, 0.15);
    // It is the character under its own hips (at frame 0, the start of its path).
    EXPECT_EQ(scene->pick(scene->project(jointAt(characters[3], 0, 0)).toPoint()), (SceneHit{3, 0}));
    // An index that is not shown leaves the camera alone.
    const QPointF origin = scene->project(Eigen::Vector3d::Zero());
    scene->frameCharacter(7);
    EXPECT_EQ(scene->project(Eigen::Vector3d::Zero()), origin);
}


namespace {

// Whether every corner of `box` projects inside a viewport of `size` (logical pixels).
bool projectsInside(const Qt3DCharacterScene& scene, const Eigen::AlignedBox3d& box, QSize size, QString* why)
{
    for (int i = 0; i < 8; ++i) {
        const QPointF p = scene.project(box.corner(Eigen::AlignedBox3d::CornerType(i)));
        if (!(p.x() >= 0 && p.y() >= 0 && p.x() <= size.width() && p.y() <= size.height())) {
            *why = QStringLiteral("corner %1 at (%2, %3)").arg(i).arg(p.x()).arg(p.y());
            return false;
        }
    }
    return true;
}

void wheel(QWindow* window, QPoint at, int notches)
{
    QWheelEvent event(QPointF(at), window->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(window, &event);
}

void drag(QWindow* window, Qt::MouseButton button, QPoint from, QPoint by)
{
    QTest::mousePress(window, button, {}, from);
    for (int k = 1; k <= 8; ++k) {
        QTest::mouseMove(window, from + by * k / 8);
        QTest::qWait(10);
    }
    QTest::mouseRelease(window, button, {}, from + by);
}

} // namespace

TEST_F(RenderTest, WheelZoomsLeftDragOrbitsAboutTheCharacterAndFFramesIt)
{
    const Sample& s = sample();
    const QSize size(640, 480);
    auto scene = makeScene({walker(Eigen::Vector3d::Zero(), QColor(224, 138, 60))}, size);
    ASSERT_FALSE(capture(*scene).isNull()) << "no capture within 30 s";
    QWindow* window = scene->renderWindow();
    const Eigen::AlignedBox3d box = scene->frameBounds(0);
    ASSERT_FALSE(box.isEmpty());
    QString why;
    EXPECT_TRUE(projectsInside(*scene, box, size, &why)) << qPrintable(why);

    // The wheel: one notch forward brings the eye 15 % closer, one back takes it away again.
    const double before = (scene->eye() - scene->viewCentre()).norm();
    wheel(window, QPoint(320, 240), 1);
    EXPECT_NEAR((scene->eye() - scene->viewCentre()).norm(), 0.85 * before, 1e-3 * before);
    wheel(window, QPoint(320, 240), -1);
    EXPECT_NEAR((scene->eye() - scene->viewCentre()).norm(), before, 1e-3 * before);

    // A left drag turns the eye about the character: the view centre stays at the centre of the
    // character's box and the distance stays; the eye moves.
    const Eigen::Vector3d centre = scene->viewCentre();
    EXPECT_LT((centre - box.center()).norm(), 1e-3 * s.height);
    const Eigen::Vector3d eyeBefore = scene->eye();
    drag(window, Qt::LeftButton, QPoint(100, 100), QPoint(80, 0));
    EXPECT_LT((scene->viewCentre() - centre).norm(), 1e-3 * s.height);
    EXPECT_NEAR((scene->eye() - centre).norm(), before, 1e-3 * before);
    EXPECT_GT((scene->eye() - eyeBefore).norm(), 0.2 * before) << "80 pixels should turn the eye by ~30 degrees";
    // The character stays in the middle of the view while it is turned about.
    const QPointF middle = scene->project(box.center());
    EXPECT_NEAR(middle.x(), 320.0, 2.0);
    EXPECT_NEAR(middle.y(), 240.0, 2.0);

    // Zoomed right in and panned away, F brings the whole character back into the view.
    for (int k = 0; k < 8; ++k)
        wheel(window, QPoint(320, 240), 1);
    drag(window, Qt::MiddleButton, QPoint(300, 200), QPoint(250, 0));
    EXPECT_FALSE(projectsInside(*scene, box, size, &why));
    QTest::keyClick(window, Qt::Key_F);
    EXPECT_TRUE(projectsInside(*scene, box, size, &why)) << "after F: " << qPrintable(why);
    for (int k = 0; k < 8; ++k)
        wheel(window, QPoint(320, 240), 1);
    QTest::keyClick(window, Qt::Key_Home);
    EXPECT_TRUE(projectsInside(*scene, box, size, &why)) << "after Home: " << qPrintable(why);
    const QImage image = capture(*scene);
    ASSERT_FALSE(image.isNull());
    saveSnapshot(image, QStringLiteral("framed_after_f"));
}

TEST_F(RenderTest, FollowingTheRootKeepsAWalkerWhereItIsOnScreen)
{
    const Sample& s = sample();
    const QSize size(640, 480);
    const CharacterInstance one = walker(Eigen::Vector3d::Zero(), QColor(224, 138, 60));
    auto scene = makeScene({one}, size);
    const int hips = bodyLandmarks(s.clip.skeleton, bodyParts(s.clip.skeleton)).pelvis;
    ASSERT_GE(hips, 0);
    scene->setFollowRoot(true);
    scene->setTime(0.0);
    scene->frameAll();
    const QPointF start = scene->project(scene->jointPosition(0, hips));
    const int last = s.poses->frameCount - 1;
    // The walk travels (over 1 m in the sample); frame by frame the hips stay where they were on
    // screen but for their height, and the character as it is now stays inside the view.
    ASSERT_GT((jointAt(one, last, hips) - jointAt(one, 0, hips)).norm(), 0.5 * s.height);
    QString why;
    for (int f = 0; f <= last; f += 5) {
        scene->setTime(f);
        const QPointF p = scene->project(scene->jointPosition(0, hips));
        EXPECT_NEAR(p.x(), start.x(), 0.02 * size.width()) << "frame " << f;
        EXPECT_TRUE(projectsInside(*scene, scene->frameBounds(0), size, &why)) << "frame " << f << ": " << qPrintable(why);
    }
    // Off: the camera stays, and the walker leaves its place on screen.
    scene->setFollowRoot(false);
    scene->setTime(0.0);
    scene->frameAll();
    const QPointF unfollowed = scene->project(scene->jointPosition(0, hips));
    scene->setTime(last);
    EXPECT_GT(QLineF(unfollowed, scene->project(scene->jointPosition(0, hips))).length(), 0.05 * size.width());
}

// ---- the editor's preview of a clip opened after another ------------------------------------

namespace {

QString foxPath()
{
    return test::sharedMotion(QStringLiteral("khronos_fox.glb"));
}

} // namespace

// The bug: New Project from Motion on the Fox after the bundled walk drew it lying flat. The
// preview's scene positions: the head above the hips by a good part of the body, as when the
// Fox is opened first.
TEST(Preview, TheFoxOpenedAfterTheWalkStandsUp)
{
    auto headOverHips = [](MainWindow& window) {
        auto* scene = dynamic_cast<Qt3DCharacterScene*>(window.previewScene());
        const Skeleton& skeleton = window.document()->input().skeleton;
        const BodyLandmarks marks = bodyLandmarks(skeleton, bodyParts(skeleton));
        EXPECT_GE(marks.head, 0);
        EXPECT_GE(marks.pelvis, 0);
        if (!scene || marks.head < 0 || marks.pelvis < 0)
            return std::numeric_limits<double>::quiet_NaN();
        const double height = bodyFrame(window.document()->input()).height;
        return (scene->jointPosition(0, marks.head).y() - scene->jointPosition(0, marks.pelvis).y()) / height;
    };
    MainWindow alone;
    ASSERT_TRUE(alone.openFile(foxPath(), true));
    const double foxAlone = headOverHips(alone);

    MainWindow window;
    ASSERT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
    EXPECT_GT(headOverHips(window), 0.3); // a standing human: the head well above the hips
    window.playback()->setFrame(17);
    window.setTakeChooser([](const QString&, const std::vector<TakeChoice>&) { return 0; }); // Survey, as `alone`
    window.openFileInBackground(foxPath()); // New Project from Motion
    QTRY_COMPARE_WITH_TIMEOUT(window.document()->input().skeleton.jointCount(), alone.document()->input().skeleton.jointCount(), 20000);
    window.playback()->setFrame(0);
    const double foxAfterWalk = headOverHips(window);
    EXPECT_GT(foxAfterWalk, 0.1);
    EXPECT_NEAR(foxAfterWalk, foxAlone, 1e-6) << "the Fox drawn differently after the walk";

    // Under X (QT_QPA_PLATFORM=xcb) with EVO_RENDER_SNAPSHOT_DIR set: a picture of each window.
    const QString dir = qEnvironmentVariable("EVO_RENDER_SNAPSHOT_DIR");
    if (!dir.isEmpty() && QGuiApplication::platformName() == QLatin1String("xcb")) {
        for (const auto& shot : {std::pair<MainWindow*, QString>{&alone, QStringLiteral("fox_alone")}, {&window, QStringLiteral("fox_after_walk")}}) {
            MainWindow* w = shot.first;
            const QString name = shot.second;
            w->show();
            ASSERT_TRUE(QTest::qWaitForWindowExposed(w));
            QTest::qWait(500);
            bool saved = false;
            w->captureWindow([&](QImage image) { saved = image.save(QDir(dir).filePath(name + QStringLiteral(".png"))); });
            QTRY_VERIFY_WITH_TIMEOUT(saved, 30000);
        }
    }
}
