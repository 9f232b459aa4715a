// The 2D pose sketches, measured on the pixels they draw (offscreen): single poses of real
// clips stand upright and fill their image, the sketchbook of a walk spreads along its path,
// the overlaid poses are the ones sketchFrames() names, contact sheets have the exact size.
//
// EVO_SKETCH_DIR=<dir> saves the drawn images there as PNG for a look.

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"
#include "sketch/posesketch.h"

#include <Eigen/Geometry>
#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <tuple>

using namespace evo;

namespace {

struct Loaded {
    Clip clip;
    std::shared_ptr<const Poses> poses;
};

const Loaded& load(const QString& path)
{
    static std::map<QString, Loaded> cache;
    auto it = cache.find(path);
    if (it == cache.end()) {
        Loaded l;
        l.clip = test::loadOrFail(path).clip;
        if (l.clip.skeleton.jointCount() > 0)
            l.poses = std::make_shared<const Poses>(computePoses(l.clip, true));
        else
            l.poses = std::make_shared<const Poses>();
        it = cache.emplace(path, std::move(l)).first;
    }
    return it->second;
}

QString sample() { return QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"); }

void saveIfAsked(const QImage& image, const QString& name)
{
    const QString dir = qEnvironmentVariable("EVO_SKETCH_DIR");
    if (!dir.isEmpty())
        image.save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

// How far a pixel is from the paper: the largest channel difference, 0-255.
int inkLevel(const QImage& image, int x, int y, const QColor& paper)
{
    const QColor c = image.pixelColor(x, y);
    return std::max({std::abs(c.red() - paper.red()), std::abs(c.green() - paper.green()),
                     std::abs(c.blue() - paper.blue())});
}

// The bounding box of the pixels at least `level` away from the paper, within `area`.
QRect inkBox(const QImage& image, const QColor& paper, int level = 60, QRect area = {})
{
    if (area.isNull())
        area = image.rect();
    QRect box;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            if (inkLevel(image, x, y, paper) >= level)
                box |= QRect(x, y, 1, 1);
    return box;
}

int inkCount(const QImage& image, const QColor& paper, int level, const QRect& area)
{
    int n = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
        for (int x = area.left(); x <= area.right(); ++x)
            n += inkLevel(image, x, y, paper) >= level;
    return n;
}

// The accent's orange (hue about 28 degrees, well saturated), not the blue-grey ink or the paper.
bool isAccent(const QColor& c)
{
    const float hue = c.hsvHueF() * 360.0f;
    return hue >= 12.0f && hue <= 45.0f && c.hsvSaturationF() >= 0.3f;
}

QPointF accentCentroid(const QImage& image)
{
    double sx = 0, sy = 0;
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (isAccent(image.pixelColor(x, y))) {
                sx += x;
                sy += y;
                ++n;
            }
    return n ? QPointF(sx / n, sy / n) : QPointF(-1, -1);
}

// Connected groups (4-neighbour) of accent pixels with at least `minArea` pixels.
int accentBlobs(const QImage& image, int minArea)
{
    const int w = image.width(), h = image.height();
    std::vector<char> mask(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            mask[size_t(y) * w + x] = isAccent(image.pixelColor(x, y));
    int blobs = 0;
    std::vector<int> stack;
    for (int i = 0; i < w * h; ++i) {
        if (!mask[size_t(i)])
            continue;
        int area = 0;
        stack.push_back(i);
        mask[size_t(i)] = 0;
        while (!stack.empty()) {
            const int j = stack.back();
            stack.pop_back();
            ++area;
            const int x = j % w, y = j / w;
            for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                const int nx = x + dx, ny = y + dy;
                if (nx >= 0 && ny >= 0 && nx < w && ny < h && mask[size_t(ny) * w + nx]) {
                    mask[size_t(ny) * w + nx] = 0;
                    stack.push_back(ny * w + nx);
                }
            }
        }
        blobs += area >= minArea;
    }
    return blobs;
}

SketchStyle noGround()
{
    SketchStyle s;
    s.groundLine = false;
    return s;
}

// A human standing in the first walking frame (CMU files start with a T-pose at frame 0).
struct HumanClip {
    const char* name;
    QString path;
    int frame;
};

std::vector<HumanClip> humans()
{
    return {{"sample_walk", sample(), 0},
            {"cmu_02_01_walk", test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), 1},
            {"mass_walk", test::sharedMotion(QStringLiteral("mass_walk.bvh")), 0},
            {"makehuman_walk1_zup", test::sharedMotion(QStringLiteral("makehuman_walk1.bvh")), 0},
            {"cmu_07_01_fbx", test::sharedMotion(QStringLiteral("cmu_07_01_walk_blender.fbx")), 1}};
}

void PrintTo(const HumanClip& c, std::ostream* os)
{
    *os << c.name;
}

class StandingHuman : public ::testing::TestWithParam<HumanClip> {};

} // namespace

TEST(SketchFrames, EveryStepthFrameFromZeroWithoutAddingTheLast)
{
    EXPECT_EQ(sketchFrames(10, 4), (std::vector<int>{0, 4, 8}));
    EXPECT_EQ(sketchFrames(9, 4), (std::vector<int>{0, 4, 8}));
    EXPECT_EQ(sketchFrames(8, 4), (std::vector<int>{0, 4}));
    EXPECT_EQ(sketchFrames(1, 4), (std::vector<int>{0}));
    EXPECT_EQ(sketchFrames(3, 1), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(sketchFrames(3, 0), (std::vector<int>{0, 1, 2})); // step < 1 is 1
    // The paper's every 4th frame at 30 fps, at other rates.
    EXPECT_EQ(sketchStep(1.0 / 30.0), 4);
    EXPECT_EQ(sketchStep(0.0083333), 16); // CMU's 120 fps
    EXPECT_EQ(sketchStep(0.041667), 3);   // MakeHuman's 24 fps
    EXPECT_EQ(sketchStep(1.0 / 30.0, 2), 2);
    EXPECT_EQ(sketchStep(0.5), 1);
    EXPECT_EQ(sketchStep(0.0), 4);
    EXPECT_TRUE(sketchFrames(0, 4).empty());
    EXPECT_TRUE(sketchFrames(-3, 4).empty());
    for (int frames = 1; frames <= 40; ++frames)
        for (int step = 1; step <= 9; ++step)
            EXPECT_EQ(int(sketchFrames(frames, step).size()), (frames + step - 1) / step) << frames << " / " << step;
}

TEST_P(StandingHuman, PoseIsUprightTallerThanWideAndFillsTheImageWithinTheMargin)
{
    const HumanClip& c = GetParam();
    const Loaded& clip = load(c.path);
    ASSERT_GT(clip.poses->frameCount, c.frame);
    const QSize size(240, 240);
    const QImage image = poseImage(clip.clip.skeleton, *clip.poses, c.frame, size, noGround());
    saveIfAsked(image, QStringLiteral("pose_%1").arg(QLatin1String(c.name)));
    const QRect box = inkBox(image, SketchStyle{}.background);
    ASSERT_FALSE(box.isNull());
    EXPECT_GT(box.height(), box.width());
    EXPECT_GE(box.height(), 0.80 * size.height());
    // The 5% margin is kept on every side (a pixel of antialiasing allowed).
    const int margin = int(0.05 * size.height()) - 1;
    EXPECT_GE(box.top(), margin);
    EXPECT_GE(box.left(), margin);
    EXPECT_LE(box.bottom(), size.height() - 1 - margin);
    EXPECT_LE(box.right(), size.width() - 1 - margin);
    // Upright: the head (the accent circle) is in the top quarter of the figure.
    const QPointF head = accentCentroid(image);
    ASSERT_GE(head.y(), 0) << "no head drawn";
    EXPECT_LE(head.y(), box.top() + 0.25 * box.height());
}

TEST_P(StandingHuman, GroundLineIsAtTheLowestFoot)
{
    const HumanClip& c = GetParam();
    const Loaded& clip = load(c.path);
    // The lowest foot of the clip: the frame whose figure reaches lowest.
    const QSize size(200, 200);
    int lowestBottom = -1;
    for (int f = 0; f < clip.poses->frameCount; f += std::max(1, clip.poses->frameCount / 12))
        lowestBottom = std::max(lowestBottom, inkBox(poseImage(clip.clip.skeleton, *clip.poses, f, size, noGround()), SketchStyle{}.background).bottom());
    const QImage withGround = poseImage(clip.clip.skeleton, *clip.poses, c.frame, size);
    // The ground line spans the image inside the margin: find its row in a column clear of the figure.
    const int x = 12;
    int groundRow = -1;
    for (int y = 0; y < size.height(); ++y)
        if (inkLevel(withGround, x, y, SketchStyle{}.background) >= 30)
            groundRow = y;
    ASSERT_GE(groundRow, 0) << "no ground line";
    EXPECT_NEAR(groundRow, lowestBottom, 3.0); // within a line width (2% of 180 px)
}

INSTANTIATE_TEST_SUITE_P(RealClips, StandingHuman, ::testing::ValuesIn(humans()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PoseSketch, ZUpFileIsTurnedUpright)
{
    const Loaded& clip = load(test::sharedMotion(QStringLiteral("makehuman_walk1.bvh")));
    ASSERT_EQ(upAxis(clip.clip.skeleton), 2); // the premise: this file stands along +Z
    const QImage image = poseImage(clip.clip.skeleton, *clip.poses, 0, QSize(160, 200), noGround());
    const QRect box = inkBox(image, SketchStyle{}.background);
    const QPointF head = accentCentroid(image);
    ASSERT_GE(head.y(), 0);
    EXPECT_LE(head.y(), box.top() + 0.25 * box.height());
    EXPECT_GE(box.height(), 0.8 * image.height());
}

TEST(PoseSketch, WithoutEndSitesTheFigureStillStandsWithItsHead)
{
    // Poses without End Sites (computePoses(clip) alone): the End Site bones are left out and
    // the head circle sits on the head joint, still at the top.
    const Loaded& clip = load(sample());
    const Poses bare = computePoses(clip.clip, false);
    ASSERT_TRUE(bare.endSites.empty());
    const QImage image = poseImage(clip.clip.skeleton, bare, 0, QSize(160, 200), noGround());
    const QRect box = inkBox(image, SketchStyle{}.background);
    const QPointF head = accentCentroid(image);
    ASSERT_GE(head.y(), 0);
    EXPECT_LE(head.y(), box.top() + 0.25 * box.height());
    EXPECT_GT(box.height(), box.width());
    EXPECT_GE(box.height(), 0.8 * image.height());
}

TEST(PoseSketch, AJumpLeavesTheGroundLineAtTheSameScale)
{
    // CMU 01_01 has forward jumps: in the frame where the hips are highest the feet are off the
    // ground line, which is where the lowest foot of the whole clip is.
    const Loaded& clip = load(test::sharedMotion(QStringLiteral("cmu_01_01_long.bvh")));
    const int up = upAxis(clip.clip.skeleton);
    int highest = 0;
    for (int f = 1; f < clip.poses->frameCount; ++f)
        if (clip.poses->position(f, 0)[up] > clip.poses->position(highest, 0)[up])
            highest = f;
    const QSize size(200, 200);
    const QImage air = poseImage(clip.clip.skeleton, *clip.poses, highest, size);
    const QImage figure = poseImage(clip.clip.skeleton, *clip.poses, highest, size, noGround());
    saveIfAsked(air, QStringLiteral("jump_%1").arg(highest));
    int groundRow = -1;
    for (int y = 0; y < size.height(); ++y)
        if (inkLevel(air, 12, y, SketchStyle{}.background) >= 30)
            groundRow = y;
    const QRect box = inkBox(figure, SketchStyle{}.background);
    ASSERT_GE(groundRow, 0);
    std::printf("[ measured ] jump frame %d: feet %d px above the ground line of a %d px image\n", highest,
                groundRow - box.bottom(), size.height());
    EXPECT_GE(groundRow - box.bottom(), 0.05 * size.height());
}

TEST(PoseSketch, SketchOfATravellingWalkIsMuchWiderThanItsPoses)
{
    const Loaded& clip = load(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    SketchStyle style = noGround();
    style.frameStep = sketchStep(clip.clip.motion.frameTime()); // 120 fps: every 16th
    const QImage sketch = sketchImage(clip.clip.skeleton, *clip.poses, QSize(600, 240), style);
    SketchStyle paper;
    paper.frameStep = style.frameStep;
    saveIfAsked(sketchImage(clip.clip.skeleton, *clip.poses, QSize(900, 300), paper, QStringLiteral("CMU 02_01 walk")),
                QStringLiteral("sketch_cmu_02_01_walk_labelled"));
    const QImage pose = poseImage(clip.clip.skeleton, *clip.poses, 1, QSize(240, 240), noGround());
    saveIfAsked(sketch, QStringLiteral("sketch_cmu_02_01_walk"));
    const QRect s = inkBox(sketch, SketchStyle{}.background, 30);
    const QRect p = inkBox(pose, SketchStyle{}.background, 30);
    std::printf("[ measured ] sketch %dx%d (%.2f), pose %dx%d (%.2f)\n", s.width(), s.height(),
                double(s.width()) / s.height(), p.width(), p.height(), double(p.width()) / p.height());
    EXPECT_GE(s.width(), 2.0 * s.height());
    EXPECT_LT(p.width(), p.height());
    EXPECT_GE(double(s.width()) / s.height(), 3.0 * double(p.width()) / p.height());
}

TEST(PoseSketch, TravelDirectionAndUpAxisDoNotChangeTheDrawing)
{
    // The sample walks along +Z, Y up. Turned a quarter about Y (walking along -X) the side view
    // follows the path; turned so that it stands along +Z (skeleton and poses alike) it is
    // drawn upright. Either way the image is the same.
    const Loaded& clip = load(sample());
    const QSize size(480, 200);
    const QImage original = sketchImage(clip.clip.skeleton, *clip.poses, size);
    saveIfAsked(original, QStringLiteral("sketch_sample_walk"));
    saveIfAsked(sketchImage(clip.clip.skeleton, *clip.poses, QSize(96, 64)), QStringLiteral("thumbnail_sample_walk"));
    const Eigen::Matrix3d turnY = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d toZUp = Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix(); // +Y to +Z
    for (const auto& [name, q, turnSkeleton] : {std::tuple{"walking along -X", turnY, false}, std::tuple{"Z up", toZUp, true}}) {
        Skeleton skeleton;
        for (Joint j : clip.clip.skeleton.joints()) {
            if (turnSkeleton) {
                j.offset = q * j.offset;
                if (j.endSite)
                    j.endSite = q * *j.endSite;
            }
            skeleton.addJoint(j);
        }
        Poses turned = *clip.poses;
        for (auto& p : turned.positions)
            p = q * p;
        for (auto& p : turned.endSites)
            p = q * p;
        if (turnSkeleton)
            ASSERT_EQ(upAxis(skeleton), 2);
        const QImage image = sketchImage(skeleton, turned, size);
        int differing = 0;
        for (int y = 0; y < size.height(); ++y)
            for (int x = 0; x < size.width(); ++x)
                differing += std::abs(qGray(image.pixel(x, y)) - qGray(original.pixel(x, y))) > 24;
        EXPECT_LE(differing, 0.001 * size.width() * size.height()) << name;
    }
}

TEST(PoseSketch, AWalkInPlaceIsSeenFromTheSideFacingRight)
{
    // The sample with its forward travel (root Zposition) held: the view falls back to the
    // direction the character faces, which is the way it walked, so every pose looks as before.
    const Loaded& clip = load(sample());
    Clip inPlace = clip.clip;
    const int z = inPlace.skeleton.firstChannel(0) + 2;
    ASSERT_EQ(inPlace.skeleton.joint(0).channels[2], Channel::Zposition);
    for (int f = 0; f < inPlace.motion.frameCount(); ++f)
        inPlace.motion.setValue(f, z, clip.clip.motion.value(0, z));
    const Poses poses = computePoses(inPlace, true);
    const QColor paper = SketchStyle{}.background;
    for (int f : {0, 8, 16, 24}) {
        const QImage a = poseImage(clip.clip.skeleton, *clip.poses, f, QSize(160, 200), noGround());
        const QImage b = poseImage(inPlace.skeleton, poses, f, QSize(160, 200), noGround());
        // The same figure to a pixel (the view turns by the hips' average, not exactly +Z).
        const QRect boxA = inkBox(a, paper), boxB = inkBox(b, paper);
        EXPECT_NEAR(boxA.left(), boxB.left(), 1) << "frame " << f;
        EXPECT_NEAR(boxA.right(), boxB.right(), 1) << "frame " << f;
        EXPECT_NEAR(boxA.top(), boxB.top(), 1) << "frame " << f;
        EXPECT_NEAR(boxA.bottom(), boxB.bottom(), 1) << "frame " << f;
        const QPointF headA = accentCentroid(a), headB = accentCentroid(b);
        EXPECT_NEAR(headA.x(), headB.x(), 0.5) << "frame " << f;
        EXPECT_NEAR(headA.y(), headB.y(), 0.5) << "frame " << f;
    }
    // Overlaid in place the sketch is no wider than a striding pose.
    const QImage sketch = sketchImage(inPlace.skeleton, poses, QSize(480, 200), noGround());
    saveIfAsked(sketch, QStringLiteral("sketch_sample_in_place"));
    const QRect box = inkBox(sketch, SketchStyle{}.background, 30);
    EXPECT_LT(box.width(), 0.8 * box.height());
}

TEST(PoseSketch, OnePoseIsDrawnForEachSketchFrame)
{
    // Unfaded, every head is a separate accent disc; the last pose is all accent, one with its head.
    const Loaded& clip = load(sample());
    for (int step : {8, 11, 16, 40}) {
        SketchStyle style;
        style.frameStep = step;
        style.fadeOlder = false;
        const QImage image = sketchImage(clip.clip.skeleton, *clip.poses, QSize(800, 240), style);
        saveIfAsked(image, QStringLiteral("sketch_sample_step%1").arg(step));
        EXPECT_EQ(accentBlobs(image, 20), int(sketchFrames(clip.poses->frameCount, step).size())) << "step " << step;
    }
}

TEST(PoseSketch, OlderPosesAreLighterWhenFaded)
{
    const Loaded& clip = load(sample());
    SketchStyle faded = noGround(), plain = noGround();
    plain.fadeOlder = false;
    const QImage a = sketchImage(clip.clip.skeleton, *clip.poses, QSize(600, 200), faded);
    const QImage b = sketchImage(clip.clip.skeleton, *clip.poses, QSize(600, 200), plain);
    const QColor paper = SketchStyle{}.background;
    const QRect box = inkBox(b, paper, 30);
    EXPECT_TRUE(box.contains(inkBox(a, paper, 30))); // the same poses, in the same place
    // The oldest pose's head: the leftmost accent pixels of the unfaded sketch (a head's width
    // of them). Faded, the same pixels are about a quarter as far from the paper.
    int left = b.width();
    for (int y = 0; y < b.height(); ++y)
        for (int x = 0; x < b.width(); ++x)
            if (isAccent(b.pixelColor(x, y)))
                left = std::min(left, x);
    double sumFaded = 0, sumPlain = 0;
    int n = 0;
    for (int y = 0; y < b.height(); ++y)
        for (int x = left; x < left + box.height() / 10; ++x)
            if (isAccent(b.pixelColor(x, y))) {
                sumFaded += inkLevel(a, x, y, paper);
                sumPlain += inkLevel(b, x, y, paper);
                ++n;
            }
    ASSERT_GT(n, 20);
    std::printf("[ measured ] oldest head: ink level %.0f faded, %.0f plain (%d px)\n", sumFaded / n, sumPlain / n, n);
    EXPECT_GE(sumPlain / n, 150);                 // the accent is 190 from the paper
    EXPECT_LE(sumFaded, 0.35 * sumPlain);         // 22% strength (some antialiased neighbours)
    EXPECT_GE(sumFaded, 0.15 * sumPlain);         // still visible
}

TEST(PoseSketch, PosesOfOneClipShareTheScale)
{
    // The head disc is as large in every frame, and the ground line stays on its row.
    const Loaded& clip = load(sample());
    std::vector<int> areas;
    for (int f = 0; f < clip.poses->frameCount; f += 5) {
        const QImage image = poseImage(clip.clip.skeleton, *clip.poses, f, QSize(200, 200));
        int area = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                area += isAccent(image.pixelColor(x, y));
        areas.push_back(area);
    }
    const auto [lo, hi] = std::minmax_element(areas.begin(), areas.end());
    EXPECT_GT(*lo, 100);
    EXPECT_LE(*hi - *lo, 0.05 * *hi);
}

TEST(PoseSketch, LabelIsWrittenInInkInTheBottomBandAndTheFigureKeepsClear)
{
    const Loaded& clip = load(sample());
    const QSize size(300, 200);
    const QRect band(0, size.height() - int(0.12 * size.height()), size.width(), int(0.12 * size.height()));
    const QColor paper = SketchStyle{}.background;
    // Alone (no poses to draw) the label is the only ink, and it is in the band.
    const QImage label = sketchImage(clip.clip.skeleton, Poses{}, size, {}, QStringLiteral("generation 3"));
    EXPECT_GE(inkCount(label, paper, 100, band), 40);
    EXPECT_EQ(inkCount(label, paper, 1, QRect(0, 0, size.width(), band.top())), 0);
    EXPECT_EQ(inkCount(sketchImage(clip.clip.skeleton, Poses{}, size), paper, 1, band), 0);
    // With the figure: the same text, and the figure above the band where without a label it
    // reaches into it.
    const QImage with = sketchImage(clip.clip.skeleton, *clip.poses, size, {}, QStringLiteral("generation 3"));
    const QImage without = sketchImage(clip.clip.skeleton, *clip.poses, size);
    saveIfAsked(with, QStringLiteral("sketch_labelled"));
    EXPECT_LT(inkBox(with, paper, 20, QRect(0, 0, size.width(), band.top())).bottom(), band.top());
    EXPECT_GE(inkBox(without, paper, 20).bottom(), band.top());
    int same = 0, text = 0;
    for (int y = band.top(); y <= band.bottom(); ++y)
        for (int x = band.left(); x <= band.right(); ++x)
            if (inkLevel(label, x, y, paper) >= 100) {
                ++text;
                same += label.pixel(x, y) == with.pixel(x, y);
            }
    EXPECT_EQ(same, text);
}

TEST(PoseSketch, PosesThatDoNotFitTheSkeletonDrawOnlyPaper)
{
    const Loaded& walk = load(sample());
    const Loaded& other = load(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    ASSERT_NE(walk.poses->jointCount, other.poses->jointCount);
    const QImage image = sketchImage(walk.clip.skeleton, *other.poses, QSize(120, 80));
    EXPECT_EQ(inkCount(image, SketchStyle{}.background, 1, image.rect()), 0);
    EXPECT_EQ(inkCount(poseImage(walk.clip.skeleton, Poses{}, 0, QSize(120, 80)), SketchStyle{}.background, 1,
                       QRect(0, 0, 120, 80)), 0);
}

TEST(ContactSheet, ThreeEntriesInTwoColumnsAreTwoByTwoCells)
{
    const Loaded& a = load(sample());
    const Loaded& b = load(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    const Loaded& c = load(test::sharedMotion(QStringLiteral("makehuman_zombieWalk1.bvh")));
    const QSize cell(260, 150);
    const SketchStyle style;
    auto entry = [](const Loaded& l, const char* label) {
        return SketchEntry{&l.clip.skeleton, l.poses, QString::fromUtf8(label), sketchStep(l.clip.motion.frameTime())};
    };
    const std::vector<SketchEntry> entries{entry(a, "sample walk (30 fps)"), entry(b, "CMU 02_01 walk (120 fps)"),
                                           entry(c, "MakeHuman zombie walk (24 fps)")};
    const QImage sheet = contactSheet(entries, cell, 2, style);
    saveIfAsked(sheet, QStringLiteral("contact_sheet"));
    EXPECT_EQ(sheet.size(), QSize(2 * cell.width(), 2 * cell.height()));
    const QColor paper = style.background;
    const int band = int(0.12 * cell.height());
    for (int i = 0; i < 4; ++i) {
        const QRect r(i % 2 * cell.width(), i / 2 * cell.height(), cell.width(), cell.height());
        const QRect figure = r.adjusted(2, 2, -2, -band - 1);
        const QRect label(r.left() + 2, r.bottom() - band + 1, r.width() - 4, band - 2);
        if (i < 3) {
            EXPECT_GE(inkCount(sheet, paper, 100, figure), 300) << "cell " << i;
            EXPECT_GE(inkCount(sheet, paper, 100, label), 40) << "cell " << i;
        } else {
            EXPECT_EQ(inkCount(sheet, paper, 20, r.adjusted(2, 2, -2, -2)), 0) << "the fourth cell is blank";
        }
    }
    EXPECT_TRUE(contactSheet({}, cell, 2).isNull());
    EXPECT_EQ(contactSheet(entries, QSize(40, 30), 0).size(), QSize(40, 90)); // columns < 1: one
}
