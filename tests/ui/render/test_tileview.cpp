// The population's tile grid (TileView) and the timeline bar under it: the layout for any count
// and size, what each cell draws (character pixels inside their cell, the number in the corner),
// enlarge and A/B, the shared camera, mouse clicks, and a throughput print (not a pass/fail: the
// machine is shared). Real data: the bundled sample walk and the CMU 07_01 mocap walk. Needs X
// (xvfb-run); without $DISPLAY the drawing tests are skipped.
//
// Pictures for a look are written to /tmp/tiles-*.png.

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "sketch/charactermesh.h"
#include "tests/support/guimain.h"
#include "tests/support/testdata.h"
#include "ui/render/tileview.h"
#include "ui/timelinebar.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <QToolTip>
#include <QHelpEvent>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <sys/resource.h>

using namespace evo;

namespace {

#define NEED_DISPLAY()                                                                                                                     \
    do {                                                                                                                                   \
        if (!test::haveDisplay())                                                                                                          \
            GTEST_SKIP() << "no X display";                                                                                                \
    } while (0)

// A clip as the population view gives it to the grid: world poses with End Sites, in place.
struct Source {
    Clip clip;
    BodyFrame body;
    std::shared_ptr<const Poses> poses;   // with the travel
    std::shared_ptr<const Poses> inPlace; // the root's travel over the ground taken out
};

std::shared_ptr<const Poses> inPlace(const Poses& poses, int up)
{
    auto out = std::make_shared<Poses>(poses);
    for (int f = 0; f < out->frameCount; ++f) {
        Eigen::Vector3d d = poses.position(f, 0) - poses.position(0, 0);
        d[up] = 0.0;
        for (int j = 0; j < out->jointCount; ++j) {
            const size_t k = size_t(f) * size_t(out->jointCount) + size_t(j);
            out->positions[k] -= d;
            if (k < out->endSites.size())
                out->endSites[k] -= d;
        }
    }
    return out;
}

Source load(const QString& path)
{
    Source s;
    s.clip = test::loadOrFail(path).clip;
    s.body = bodyFrame(s.clip);
    s.poses = std::make_shared<const Poses>(computePoses(s.clip, true));
    s.inPlace = inPlace(*s.poses, s.body.upAxis);
    return s;
}

const Source& sample()
{
    static const Source s = load(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"));
    return s;
}

const Source& mocap()
{
    static const Source s = load(test::sharedMotion(QStringLiteral("cmu_07_01_walk_blender.fbx")));
    return s;
}

// n tiles of the clip, numbered 1 ... n, at slightly different tempi so they do not march in step.
std::vector<Tile> tiles(const Source& s, int n)
{
    std::vector<Tile> out;
    for (int i = 0; i < n; ++i) {
        Tile t;
        t.skeleton = &s.clip.skeleton;
        t.poses = s.inPlace;
        t.sketchPoses = s.poses;
        t.speed = 0.8 + 0.4 * double((i * 7) % 11) / 10.0;
        t.label = QString::number(i + 1);
        out.push_back(std::move(t));
    }
    return out;
}

// Overlay data from the poses themselves (what the filters would give): the pelvis's ground point
// as a stand-in for the ZMP, the feet near the ground as contacts, their hull as the support.
TileOverlay overlay(const Source& s)
{
    TileOverlay o;
    const Eigen::Matrix3d axes = sceneAxes(s.body.upAxis);
    const Poses& p = *s.inPlace;
    const double h = s.body.height;
    const std::vector<JointPart> parts = bodyParts(s.clip.skeleton);
    auto ghost = std::make_shared<Poses>(p);
    for (int f = 0; f < p.frameCount; ++f) { // the ghost: the same walk a quarter cycle later
        const int g = (f + 12) % p.frameCount;
        for (int j = 0; j < p.jointCount; ++j) {
            ghost->positions[size_t(f) * size_t(p.jointCount) + size_t(j)] = p.position(g, j);
            ghost->rotations[size_t(f) * size_t(p.jointCount) + size_t(j)] = p.rotation(g, j);
        }
    }
    o.ghost = ghost;
    for (int f = 0; f < p.frameCount; ++f) {
        Eigen::Vector3d root = axes * p.position(f, 0);
        root.y() = 0;
        o.zmp.push_back(root);
        std::vector<Eigen::Vector3d> feet;
        for (int j = 0; j < p.jointCount; ++j) {
            const Eigen::Vector3d q = axes * p.position(f, j);
            const BodyPart part = parts[size_t(j)].part;
            if ((part == BodyPart::Foot || part == BodyPart::Toe) && q.y() < 0.06 * h)
                feet.push_back(Eigen::Vector3d(q.x(), 0, q.z()));
        }
        o.contacts.push_back(feet);
        if (feet.size() >= 2) {
            Eigen::Vector3d c = Eigen::Vector3d::Zero();
            for (const auto& q : feet)
                c += q;
            c /= double(feet.size());
            std::vector<Eigen::Vector3d> hull = feet; // sorted round their centre: a fan good enough here
            std::sort(hull.begin(), hull.end(), [&](const auto& a, const auto& b) {
                return std::atan2(a.z() - c.z(), a.x() - c.x()) < std::atan2(b.z() - c.z(), b.x() - c.x());
            });
            o.support.push_back(hull);
        } else {
            o.support.emplace_back();
        }
    }
    return o;
}

// Character pixels: the body colour is orange, the cells and frames grey, the labels white.
bool isCharacter(QRgb c)
{
    return qRed(c) - qBlue(c) > 45 && qRed(c) > 90;
}

int characterPixels(const QImage& image, const QRect& r)
{
    int n = 0;
    for (int y = std::max(0, r.top()); y <= std::min(image.height() - 1, r.bottom()); ++y)
        for (int x = std::max(0, r.left()); x <= std::min(image.width() - 1, r.right()); ++x)
            n += isCharacter(image.pixel(x, y));
    return n;
}

// A shown view of this size with the tiles.
struct Shown {
    TileView view;
    Shown(QSize size, std::vector<Tile> t, BodyFrame body, int samples = 0)
        : view(nullptr, samples)
    {
        view.resize(size);
        view.setTiles(std::move(t), body);
        view.setTime(20.0);
        view.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&view));
        EXPECT_TRUE(QTest::qWaitForWindowExposed(view.renderWindow()));
        QTest::qWait(50); // the first frame: the OpenGL context exists
    }
    QImage grab() { return view.grabFramebuffer().convertToFormat(QImage::Format_RGB32); }
};

void save(const QImage& image, const char* name)
{
    const QString path = QStringLiteral("/tmp/tiles-%1.png").arg(QLatin1String(name));
    image.save(path);
    std::printf("[ picture  ] %s\n", qPrintable(path));
}

} // namespace

// ---- layout ----------------------------------------------------------------------------------

TEST(TileLayout, CellsAreEqualDisjointAndInsideForAnyCount)
{
    for (QSize size : {QSize(1280, 800), QSize(600, 900)}) {
        for (int n : {1, 4, 9, 25, 26, 100}) {
            SCOPED_TRACE(QStringLiteral("%1 tiles in %2x%3").arg(n).arg(size.width()).arg(size.height()).toStdString());
            TileView view;
            view.resize(size);
            view.setTiles(tiles(sample(), n), sample().body);
            const QRect widget(QPoint(0, 0), size);
            const QSize cell = view.tileRect(0).size();
            ASSERT_FALSE(cell.isEmpty());
            for (int i = 0; i < n; ++i) {
                const QRect r = view.tileRect(i);
                EXPECT_EQ(r.size(), cell) << i;
                EXPECT_TRUE(widget.contains(r)) << i;
                EXPECT_EQ(view.tileAt(r.center()), i);
                for (int k = 0; k < i; ++k)
                    ASSERT_FALSE(r.intersects(view.tileRect(k))) << i << " meets " << k;
            }
            // The cells use the widget: at least half of it (the rest is gaps and the last row).
            const double used = double(n) * cell.width() * cell.height() / (size.width() * size.height());
            EXPECT_GT(used, n == 26 ? 0.5 : 0.6);
            EXPECT_EQ(view.tileAt(QPoint(1, 1)), -1); // the margin
        }
    }
}

TEST(TileLayout, ColumnsFollowTheWidgetsShape)
{
    // Standing figures are taller than wide: a wide widget takes more columns than rows.
    TileView view;
    view.setTiles(tiles(sample(), 25), sample().body);
    view.resize(1280, 800);
    const QRect a = view.tileRect(0);
    const QRect b = view.tileRect(1);
    EXPECT_EQ(a.top(), b.top()); // 0 and 1 share a row
    int columns = 0;
    while (columns < 25 && view.tileRect(columns).top() == a.top())
        ++columns;
    EXPECT_GE(columns, 7);
    view.resize(600, 900);
    int narrow = 0;
    while (narrow < 25 && view.tileRect(narrow).top() == view.tileRect(0).top())
        ++narrow;
    EXPECT_LT(narrow, columns);
}

// ---- drawing ---------------------------------------------------------------------------------

TEST(TileView, EveryCellDrawsItsCharacterInsideIt)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(sample(), 25), sample().body);
    const QImage image = s.grab();
    ASSERT_FALSE(image.isNull());
    save(image, "25-1280x800");
    const QRect widget = s.view.rect();
    QRegion cells;
    for (int i = 0; i < 25; ++i) {
        const QRect r = s.view.tileRect(i);
        cells += r;
        const int inside = characterPixels(image, r);
        // A figure covers a few per cent of its cell, at least.
        EXPECT_GT(inside, r.width() * r.height() / 50) << "tile " << i;
        // Nothing at the cell's edges: the character fits inside its frame.
        EXPECT_EQ(characterPixels(image, QRect(r.left(), r.top(), r.width(), 3)), 0) << i;
        EXPECT_EQ(characterPixels(image, QRect(r.left(), r.bottom() - 2, r.width(), 3)), 0) << i;
        EXPECT_EQ(characterPixels(image, QRect(r.left(), r.top(), 3, r.height())), 0) << i;
        EXPECT_EQ(characterPixels(image, QRect(r.right() - 2, r.top(), 3, r.height())), 0) << i;
    }
    // Between and around the cells: only the background.
    int strays = 0;
    const QRegion outside = QRegion(widget) - cells;
    for (const QRect& r : outside)
        strays += characterPixels(image, r);
    EXPECT_EQ(strays, 0);
}

TEST(TileView, NumbersAreDrawnInTheTopLeftCorner)
{
    NEED_DISPLAY();
    Shown s(QSize(1040, 800), tiles(sample(), 25), sample().body);
    const QImage image = s.grab();
    for (int i = 0; i < 25; ++i) {
        const QRect r = s.view.tileRect(i);
        int label = 0;
        int elsewhere = 0;
        const QColor c = TileView::labelColour();
        for (int y = r.top(); y < r.top() + 24; ++y)
            for (int x = r.left(); x < r.left() + r.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                const bool hit = std::abs(qRed(p) - c.red()) < 30 && std::abs(qGreen(p) - c.green()) < 30
                    && std::abs(qBlue(p) - c.blue()) < 30;
                (x < r.left() + 36 ? label : elsewhere) += hit;
            }
        EXPECT_GT(label, 12) << "tile " << i;
        EXPECT_LT(elsewhere, label) << "tile " << i;
    }
}

TEST(TileView, EnlargeAndSideBySide)
{
    NEED_DISPLAY();
    std::vector<Tile> t = tiles(sample(), 25);
    t[7].overlay = overlay(sample());
    t[7].caption = QStringLiteral("best effort");
    t[7].marks = TileMark::BestEffort | TileMark::Current;
    Shown s(QSize(1280, 800), std::move(t), sample().body);
    s.view.setShown({7});
    const QRect r = s.view.tileRect(7);
    EXPECT_GT(double(r.width()) * r.height(), 0.85 * 1280 * 800);
    EXPECT_EQ(s.view.tileAt(QPoint(640, 400)), 7);
    EXPECT_TRUE(s.view.tileRect(0).isEmpty());
    const QImage one = s.grab();
    save(one, "enlarged-overlay");
    EXPECT_GT(characterPixels(one, r), r.width() * r.height() / 40);

    s.view.setShown({3, 7});
    const QRect a = s.view.tileRect(3);
    const QRect b = s.view.tileRect(7);
    EXPECT_LT(a.right(), b.left()); // side by side, A on the left
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(s.view.tileAt(a.center()), 3);
    EXPECT_EQ(s.view.tileAt(b.center()), 7);
    save(s.grab(), "ab");

    s.view.setShown({});
    EXPECT_EQ(s.view.tileAt(s.view.tileRect(24).center()), 24);
}

TEST(TileView, TurningChangesThePictureButKeepsCharactersInTheirCells)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(sample(), 25), sample().body);
    s.view.setViewPreset(TileView::ViewPreset::Front);
    const QImage front = s.grab();
    TileCamera c = s.view.camera();
    c.yaw += 90;
    s.view.setCamera(c);
    const QImage side = s.grab();
    save(side, "side");
    int changed = 0;
    for (int y = 0; y < front.height(); ++y)
        for (int x = 0; x < front.width(); ++x)
            changed += isCharacter(front.pixel(x, y)) != isCharacter(side.pixel(x, y));
    EXPECT_GT(changed, 5000);
    for (int i = 0; i < 25; ++i) {
        const QRect r = s.view.tileRect(i);
        EXPECT_GT(characterPixels(side, r), r.width() * r.height() / 80) << i;
        EXPECT_EQ(characterPixels(side, QRect(r.left(), r.top(), 3, r.height())), 0) << i;
        EXPECT_EQ(characterPixels(side, QRect(r.right() - 2, r.top(), 3, r.height())), 0) << i;
    }
    s.view.setViewPreset(TileView::ViewPreset::Top);
    EXPECT_DOUBLE_EQ(s.view.camera().pitch, 89.0);
    save(s.grab(), "top");
    c.pitch = 120;
    s.view.setCamera(c);
    EXPECT_DOUBLE_EQ(s.view.camera().pitch, 89.0); // clamped
}

TEST(TileView, FrameAllRestoresWhatZoomAndPanMoved)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(sample(), 25), sample().body);
    const QRect cell = s.view.tileRect(12);
    const QPointF before = s.view.project(12, Eigen::Vector3d(0, sample().body.height, 0));
    QWheelEvent wheel(QPointF(cell.center()), QPointF(s.view.mapToGlobal(cell.center())), QPoint(), QPoint(0, 480),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&s.view, &wheel);
    EXPECT_GT(s.view.camera().zoom, 1.5);
    TileCamera c = s.view.camera();
    c.pan = Eigen::Vector2d(0.2, -0.1);
    s.view.setCamera(c);
    EXPECT_GT(std::abs(s.view.project(12, Eigen::Vector3d(0, sample().body.height, 0)).y() - before.y()), 5.0);
    QTest::keyClick(&s.view, Qt::Key_Home);
    EXPECT_EQ(s.view.tileRect(12), cell);
    const QPointF after = s.view.project(12, Eigen::Vector3d(0, sample().body.height, 0));
    EXPECT_NEAR(after.x(), before.x(), 1e-9);
    EXPECT_NEAR(after.y(), before.y(), 1e-9);
    EXPECT_DOUBLE_EQ(s.view.camera().zoom, 1.0);
    EXPECT_DOUBLE_EQ(s.view.camera().yaw, c.yaw); // frameAll keeps the turn
}

TEST(TileView, NewTilesKeepTheCamera)
{
    TileView view;
    view.resize(1280, 800);
    view.setTiles(tiles(sample(), 25), sample().body);
    TileCamera c;
    c.yaw = 60;
    c.pitch = 25;
    c.zoom = 1.4;
    view.setCamera(c);
    view.setTiles(tiles(sample(), 9), sample().body);
    EXPECT_DOUBLE_EQ(view.camera().yaw, 60);
    EXPECT_DOUBLE_EQ(view.camera().pitch, 25);
    EXPECT_DOUBLE_EQ(view.camera().zoom, 1.4);
    view.setShown({4});
    view.setTiles(tiles(sample(), 3), sample().body); // 4 is gone: back to the grid
    EXPECT_TRUE(view.shown().empty());
    EXPECT_EQ(view.tileAt(view.tileRect(2).center()), 2);
}

TEST(TileView, SameCellsFitTheLargestCharacter)
{
    // All characters share one scale: the ground sits at the same height in every cell, and a
    // joint at the same place in two cells projects to the same place within them.
    TileView view;
    view.resize(1280, 800);
    view.setTiles(tiles(sample(), 25), sample().body);
    for (int i = 1; i < 25; ++i) {
        const QPointF a = view.project(0, Eigen::Vector3d(0, 0, 0)) - QPointF(view.tileRect(0).topLeft());
        const QPointF b = view.project(i, Eigen::Vector3d(0, 0, 0)) - QPointF(view.tileRect(i).topLeft());
        EXPECT_NEAR(a.y(), b.y(), 1e-9) << i;
    }
}

TEST(TileView, ClicksNameTheCellUnderTheMouse)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(sample(), 25), sample().body);
    QSignalSpy clicked(&s.view, &TileView::clicked);
    QSignalSpy doubled(&s.view, &TileView::doubleClicked);
    QSignalSpy menu(&s.view, &TileView::contextMenuRequested);
    // A corner of the cell, away from the limbs: the whole cell is the target.
    const QPoint corner = s.view.tileRect(3).bottomRight() - QPoint(6, 6);
    QTest::mouseClick(&s.view, Qt::LeftButton, Qt::ControlModifier, corner);
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked[0][0].toInt(), 3);
    EXPECT_EQ(clicked[0][1].value<Qt::KeyboardModifiers>(), Qt::ControlModifier);
    clicked.clear();
    QTest::mouseClick(&s.view, Qt::LeftButton, Qt::NoModifier, QPoint(1, 1));
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked[0][0].toInt(), -1);
    clicked.clear();
    QTest::qWait(QApplication::doubleClickInterval() + 50); // the next press is not a double click
    QTest::mouseDClick(&s.view, Qt::LeftButton, Qt::NoModifier, s.view.tileRect(17).center());
    ASSERT_EQ(doubled.count(), 1);
    EXPECT_EQ(doubled[0][0].toInt(), 17);
    EXPECT_LE(clicked.count(), 1);
    QTest::qWait(QApplication::doubleClickInterval() + 50);
    QTest::mouseClick(&s.view, Qt::RightButton, Qt::NoModifier, s.view.tileRect(20).center());
    ASSERT_EQ(menu.count(), 1);
    EXPECT_EQ(menu[0][0].toInt(), 20);

    // Hovering names the cell once per change; a left drag turns the camera and is no click.
    // (Moves are sent to the view itself: QTest moves the pointer through the window system,
    // where the OpenGL window, which forwards to the view, would get them.)
    QSignalSpy hovered(&s.view, &TileView::hovered);
    auto hover = [&](QPoint p) {
        QMouseEvent e(QEvent::MouseMove, QPointF(p), QPointF(s.view.mapToGlobal(p)), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&s.view, &e);
    };
    hover(s.view.tileRect(5).center());
    hover(s.view.tileRect(5).center() + QPoint(3, 0));
    ASSERT_EQ(hovered.count(), 1);
    EXPECT_EQ(hovered[0][0].toInt(), 5);
    clicked.clear();
    const double yaw = s.view.camera().yaw;
    const QPoint from = s.view.tileRect(6).center();
    QTest::mousePress(&s.view, Qt::LeftButton, Qt::NoModifier, from);
    QMouseEvent move(QEvent::MouseMove, QPointF(from + QPoint(50, 0)), QPointF(s.view.mapToGlobal(from + QPoint(50, 0))),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&s.view, &move);
    QTest::mouseRelease(&s.view, Qt::LeftButton, Qt::NoModifier, from + QPoint(50, 0));
    EXPECT_EQ(clicked.count(), 0);
    EXPECT_NEAR(s.view.camera().yaw, yaw - 50 * 0.4, 1e-9);

    // What the window system delivers goes to the OpenGL window: it reaches the view too.
    QTest::qWait(QApplication::doubleClickInterval() + 50);
    const QPoint p = s.view.tileRect(9).center();
    QTest::mouseClick(s.view.renderWindow(), Qt::LeftButton, Qt::NoModifier, p);
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked[0][0].toInt(), 9);
}

TEST(TileView, JointUnderTheMouse)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(sample(), 4), sample().body);
    const Source& src = sample();
    const std::vector<JointPart> parts = bodyParts(src.clip.skeleton);
    const BodyLandmarks marks = bodyLandmarks(src.clip.skeleton, parts);
    ASSERT_GE(marks.head, 0);
    const double speed = 0.8 + 0.4 * double((2 * 7) % 11) / 10.0; // tile 2's (see tiles())
    s.view.setTime(10.0);
    const FrameBlend blend = loopedFrame(src.inPlace->frameCount, 10.0 * speed);
    const Eigen::Vector3d head = sceneAxes(src.body.upAxis)
        * ((1 - blend.weight) * src.inPlace->position(blend.first, marks.head) + blend.weight * src.inPlace->position(blend.second, marks.head));
    const QPointF at = s.view.project(2, head);
    EXPECT_EQ(s.view.jointAt(2, at.toPoint()), marks.head);
    EXPECT_EQ(s.view.jointAt(2, s.view.tileRect(2).topLeft() + QPoint(2, 2)), -1);
    EXPECT_EQ(s.view.jointAt(1, at.toPoint()), -1); // another tile's cell
}

TEST(TileView, MarksChangeWithoutNewTiles)
{
    NEED_DISPLAY();
    Shown s(QSize(1040, 800), tiles(sample(), 25), sample().body);
    s.view.updateMarks(0, TileMark::Selected | TileMark::InLibrary, QColor(255, 196, 80), QStringLiteral("kept"));
    s.view.updateMarks(1, unsigned(TileMark::BestEffort), QColor(150, 120, 120), QStringLiteral("best effort"));
    s.view.updateMarks(2, unsigned(TileMark::Replaced), QColor(224, 138, 60), QStringLiteral("replaced"));
    s.view.updateMarks(3, TileMark::Kept | TileMark::Current, QColor(224, 138, 60), {});
    const QImage image = s.grab();
    save(image, "marks-1040x800");
    // The selected cell's frame is the accent colour along its top edge.
    const QRect r = s.view.tileRect(0);
    const QColor accent = TileView::selectedColour();
    int frame = 0;
    for (int x = r.left() + 40; x < r.right() - 40; ++x) {
        const QRgb p = image.pixel(x, r.top() + 1);
        frame += std::abs(qRed(p) - accent.red()) < 20 && std::abs(qGreen(p) - accent.green()) < 20
            && std::abs(qBlue(p) - accent.blue()) < 20;
    }
    EXPECT_GT(frame, r.width() - 100);
    // The best-effort character is drawn in its new greyish colour: hardly any orange left inside
    // its (red) frame and above its caption.
    auto figure = [&](int i) { return characterPixels(image, s.view.tileRect(i).adjusted(5, 5, -5, -25)); };
    EXPECT_GT(figure(4), 150);
    EXPECT_LT(figure(1), figure(4) / 4);
}

TEST(TileView, SketchbookFitsThePath)
{
    NEED_DISPLAY();
    Shown s(QSize(1280, 800), tiles(mocap(), 9), mocap().body);
    s.view.setSketchbook(true);
    s.view.setViewPreset(TileView::ViewPreset::Side);
    const QImage image = s.grab();
    save(image, "sketchbook");
    for (int i = 0; i < 9; ++i) {
        const QRect r = s.view.tileRect(i);
        EXPECT_GT(characterPixels(image, r), 200) << i;
        EXPECT_EQ(characterPixels(image, QRect(r.left(), r.top(), 3, r.height())), 0) << i;
        EXPECT_EQ(characterPixels(image, QRect(r.right() - 2, r.top(), 3, r.height())), 0) << i;
    }
}

TEST(TileView, Pictures)
{
    NEED_DISPLAY();
    {
        std::vector<Tile> t = tiles(sample(), 25);
        t[2].marks = TileMark::Selected | TileMark::InLibrary;
        t[2].colour = TileView::selectedColour();
        t[5].marks = unsigned(TileMark::BestEffort);
        t[5].colour = QColor(150, 120, 120);
        t[5].caption = QStringLiteral("best effort");
        t[8].marks = unsigned(TileMark::Replaced);
        t[11].marks = TileMark::Kept | TileMark::Current;
        Shown s(QSize(1920, 1080), std::move(t), sample().body);
        save(s.grab(), "25-1920x1080");
    }
    {
        Shown s(QSize(1280, 800), tiles(mocap(), 100), mocap().body);
        save(s.grab(), "100-mocap-1280x800");
    }
    {
        std::vector<Tile> t = tiles(mocap(), 25);
        t[0].overlay = overlay(mocap());
        Shown s(QSize(1280, 800), std::move(t), mocap().body);
        save(s.grab(), "25-mocap-1280x800");
        s.view.setShown({0});
        save(s.grab(), "enlarged-mocap-overlay");
    }
}

// ---- throughput (printed, not judged) -----------------------------------------------------------

namespace {

double cpuSeconds()
{
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return double(r.ru_utime.tv_sec + r.ru_stime.tv_sec) + 1e-6 * double(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

struct Throughput {
    double fps = 0.0;
    double cpuMs = 0.0; // this process's CPU time (every thread, llvmpipe's too) per frame
};

Throughput measure(const Source& src, int samples, double seconds)
{
    Shown s(QSize(1280, 800), tiles(src, 25), src.body, samples);
    QElapsedTimer clock;
    clock.start();
    double warm = 0.0;
    while (clock.elapsed() < 700) { // llvmpipe compiles its shader variants in the first frames
        warm += 0.5;
        s.view.setTime(warm);
        QCoreApplication::processEvents();
    }
    clock.restart();
    const double cpu = cpuSeconds();
    const qint64 first = s.view.framesDrawn();
    double frame = 0.0;
    while (clock.elapsed() < seconds * 1000.0) {
        frame += 0.5;
        s.view.setTime(frame); // schedules a frame; no vsync: the default format's swap interval is 0
        QCoreApplication::processEvents();
    }
    const double frames = double(s.view.framesDrawn() - first);
    return {frames / (clock.nsecsElapsed() * 1e-9), (cpuSeconds() - cpu) * 1e3 / std::max(1.0, frames)};
}

} // namespace

TEST(TileView, Throughput)
{
    NEED_DISPLAY();
    // Best of two runs each, alternating, as the machine is shared (other processes' load shows
    // up as lost frames, never as extra ones).
    auto best = [](Throughput x, Throughput y) { return x.fps >= y.fps ? x : y; };
    for (int samples : {0, 4}) {
        const Throughput a1 = measure(sample(), samples, 2.0);
        const Throughput b1 = measure(mocap(), samples, 2.0);
        const Throughput b2 = measure(mocap(), samples, 2.0);
        const Throughput a2 = measure(sample(), samples, 2.0);
        const Throughput a = best(a1, a2);
        const Throughput b = best(b1, b2);
        std::printf("[ fps      ] 25 tiles 1280x800 MSAA %dx: sample (%d joints, %d frames) %.1f fps, %.1f ms CPU a frame; "
                    "mocap (%d joints, %d frames) %.1f fps, %.1f ms CPU a frame\n",
                    samples, sample().clip.skeleton.jointCount(), sample().poses->frameCount, a.fps, a.cpuMs,
                    mocap().clip.skeleton.jointCount(), mocap().poses->frameCount, b.fps, b.cpuMs);
        EXPECT_GT(a.fps, 0.0);
        EXPECT_GT(b.fps, 0.0);
    }
    // The longest shared mocap (no shared clip has the 994 frames of the first brief): the cost
    // a frame does not depend on the clip's length.
    static const Source longClip = load(test::sharedMotion(QStringLiteral("cmu_01_01_long.bvh")));
    const Throughput c = best(measure(longClip, 0, 2.0), measure(longClip, 0, 2.0));
    std::printf("[ fps      ] 25 tiles 1280x800 MSAA 0x: cmu_01_01_long (%d joints, %d frames) %.1f fps, %.1f ms CPU a frame\n",
                longClip.clip.skeleton.jointCount(), longClip.poses->frameCount, c.fps, c.cpuMs);
}

// ---- the timeline bar ----------------------------------------------------------------------------

TEST(TimelineBar, TicksFrameMappingAndScrubbing)
{
    TimelineBar bar;
    bar.resize(800, 36);
    bar.setRange(994);
    EXPECT_EQ(bar.tickStep(), 100); // 46 px at least between numbers: 50 frames are 39 px
    bar.resize(1600, 36);
    EXPECT_EQ(bar.tickStep(), 50);
    bar.setRange(60);
    bar.resize(800, 36);
    EXPECT_EQ(bar.tickStep(), 5);
    EXPECT_GE(bar.minimumSizeHint().height(), 34);

    bar.setRange(994);
    EXPECT_NEAR(bar.frameAt(bar.xOf(500)), 500, 1e-9);
    bar.setFrame(2000);
    EXPECT_DOUBLE_EQ(bar.frame(), 993); // clamped
    QSignalSpy scrubbed(&bar, &TimelineBar::scrubbed);
    bar.show();
    QTest::mouseClick(&bar, Qt::LeftButton, Qt::NoModifier, QPoint(int(std::lround(bar.xOf(250))), 10));
    ASSERT_EQ(scrubbed.count(), 1);
    EXPECT_NEAR(scrubbed[0][0].toDouble(), 250, 1.0);
    EXPECT_DOUBLE_EQ(bar.frame(), scrubbed[0][0].toDouble());
    bar.setFrame(10);
    bar.setFocus();
    QTest::keyClick(&bar, Qt::Key_Right);
    EXPECT_DOUBLE_EQ(bar.frame(), 11);
    QTest::keyClick(&bar, Qt::Key_Left);
    QTest::keyClick(&bar, Qt::Key_Left);
    EXPECT_DOUBLE_EQ(bar.frame(), 9);
    EXPECT_EQ(scrubbed.count(), 4);
    bar.setFrame(0);
    QTest::keyClick(&bar, Qt::Key_Left);
    EXPECT_DOUBLE_EQ(bar.frame(), 0);
}

TEST(TimelineBar, MarksAreDrawnInTheirColour)
{
    NEED_DISPLAY();
    TimelineBar bar;
    bar.resize(800, 36);
    bar.setRange(994);
    bar.setMarks({{100, 199, QColor(220, 60, 60), QStringLiteral("self collision")},
                  {600, 640, QColor(60, 120, 230), QStringLiteral("foot sliding")}});
    bar.setFrame(333);
    bar.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&bar));
    const QImage image = bar.grab().toImage().convertToFormat(QImage::Format_RGB32);
    save(image, "timeline");
    const QRgb in = image.pixel(int(bar.xOf(150)), 8);
    EXPECT_EQ(QColor(in), QColor(220, 60, 60));
    const QRgb in2 = image.pixel(int(bar.xOf(620)), 8);
    EXPECT_EQ(QColor(in2), QColor(60, 120, 230));
    const QRgb out = image.pixel(int(bar.xOf(400)), 8);
    EXPECT_NE(QColor(out), QColor(220, 60, 60));
    EXPECT_EQ(bar.marks().size(), 2u);
    // The tooltip over a span names it.
    QHelpEvent over(QEvent::ToolTip, QPoint(int(bar.xOf(150)), 8), bar.mapToGlobal(QPoint(int(bar.xOf(150)), 8)));
    QApplication::sendEvent(&bar, &over);
    EXPECT_EQ(QToolTip::text(), QStringLiteral("self collision"));
}
