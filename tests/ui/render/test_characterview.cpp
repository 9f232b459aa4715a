// The 3D character view: the CPU-built character mesh, playback timing, and the Qt3D scene
// rendering the sample walk (one figure, a 5 x 5 grid, a long playback, picking, marks and
// mouse callbacks) under a real X server (xvfb-run; Qt3D renders nothing offscreen). Without
// $DISPLAY the rendering tests are skipped. The editor preview's camera is tested in
// test_previewcamera.cpp; what both share, and main(), is in scenetest.h.
//
// EVO_RENDER_SNAPSHOT_DIR=<dir> saves the captured images there as PNG for a look.

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"
#include "tests/ui/render/scenetest.h"
#include "sketch/charactermesh.h"
#include "ui/render/playback.h"
#include "ui/render/qt3dcharacterscene.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QImage>
#include <QLineF>
#include <QMatrix4x4>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <span>

using namespace evo;
using namespace evo::test;

namespace {

std::vector<float> vertices(const CharacterMesh& mesh, const Poses& poses, double frame,
                            const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
    std::vector<float> out(size_t(mesh.vertexCount()) * CharacterMesh::kFloatsPerVertex);
    mesh.writeVertices(poses, frame, offset, out.data());
    return out;
}

Eigen::AlignedBox3d vertexBox(const std::vector<float>& v)
{
    Eigen::AlignedBox3d box;
    for (size_t i = 0; i + 2 < v.size(); i += CharacterMesh::kFloatsPerVertex)
        box.extend(Eigen::Vector3d(v[i], v[i + 1], v[i + 2]));
    return box;
}

// Share of pixels whose colour differs from `background` by more than 24 in some channel.
double nonBackgroundShare(const QImage& image, QColor background)
{
    qint64 n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - background.red()) > 24 || std::abs(c.green() - background.green()) > 24
                || std::abs(c.blue() - background.blue()) > 24)
                ++n;
        }
    return double(n) / (double(image.width()) * image.height());
}

// Sets the time `steps` times, `step` frames apart, letting Qt3D run in between.
void play(CharacterScene& scene, int steps, double step)
{
    for (int i = 0; i < steps; ++i) {
        scene.setTime(scene.time() + step);
        QApplication::processEvents();
    }
}

std::vector<CharacterInstance> grid(int columns, int rows, int highlighted = -1)
{
    const Sample& s = sample();
    std::vector<CharacterInstance> characters;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
            CharacterInstance ch;
            ch.skeleton = &s.clip.skeleton;
            ch.poses = s.poses;
            const int i = r * columns + c;
            ch.colour = QColor::fromHsvF(float(i) / float(columns * rows), 0.8f, 0.9f);
            ch.offset = Eigen::Vector3d(c * 1.0 * s.height, 0.0, r * 2.0 * s.height);
            ch.highlighted = i == highlighted;
            characters.push_back(ch);
        }
    return characters;
}

} // namespace

// ---- geometry, no window -------------------------------------------------------------------

TEST(LoopedFrame, WrapsBlendsAndHoldsTheLastFrameAtTheSeam)
{
    FrameBlend b = loopedFrame(32, 33.25);
    EXPECT_EQ(b.first, 1);
    EXPECT_EQ(b.second, 2);
    EXPECT_DOUBLE_EQ(b.weight, 0.25);
    b = loopedFrame(32, 31.5); // between the last frame and the loop point
    EXPECT_EQ(b.first, 31);
    EXPECT_EQ(b.second, 31);
    b = loopedFrame(32, -0.5);
    EXPECT_EQ(b.first, 31);
    b = loopedFrame(32, std::nan(""));
    EXPECT_EQ(b.first, 0);
    EXPECT_EQ(loopedFrame(1, 7.5).first, 0);
}

TEST(SceneAxes, TurnTheUpAxisOntoYRightHanded)
{
    for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Matrix3d m = sceneAxes(axis);
        EXPECT_NEAR(m.determinant(), 1.0, 1e-12) << "axis " << axis;
        EXPECT_NEAR((m * Eigen::Vector3d::Unit(axis) - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12) << "axis " << axis;
    }
}

TEST(CharacterMesh, SampleStandsOnTheGroundAndFitsItsBounds)
{
    const Sample& s = sample();
    const CharacterMesh mesh(s.clip.skeleton, QColor(224, 138, 60), false);
    // 20 bones joint to joint and 5 to End Sites, 14 vertices each, except the Head's End Site
    // bone, drawn as a 42-vertex sphere.
    ASSERT_EQ(mesh.vertexCount(), 24 * 14 + 42);
    EXPECT_EQ(mesh.colours().size(), size_t(mesh.vertexCount()) * CharacterMesh::kFloatsPerColour);
    for (std::uint32_t i : mesh.indices())
        ASSERT_LT(i, std::uint32_t(mesh.vertexCount()));
    const Eigen::AlignedBox3d bounds = mesh.bounds(*s.poses, Eigen::Vector3d::Zero());
    for (int f = 0; f < s.poses->frameCount; ++f) {
        const Eigen::AlignedBox3d box = vertexBox(vertices(mesh, *s.poses, f + 0.5));
        EXPECT_TRUE(bounds.contains(box)) << "frame " << f;
        // The soles: the lowest surface point is within a bone radius (2.4 % of the height) of y = 0.
        EXPECT_NEAR(box.min().y(), 0.0, 0.03 * s.height) << "frame " << f;
        // The top of the head: 175 cm tall, give or take the stride's bob and the head sphere.
        EXPECT_NEAR(box.max().y(), s.height, 0.06 * s.height) << "frame " << f;
    }
    // Facing: the walk advances along +Z, the way the hips say the body faces.
    EXPECT_NEAR(mesh.forward().z(), 1.0, 1e-6);
}

TEST(CharacterMesh, RigHelpersAreNotDrawnAndNotInTheBounds)
{
    // MASS puts 16 "*_RIGMESH" helper joints off the body; the sample has none.
    const Clip mass = test::loadOrFail(test::sharedMotion(QStringLiteral("mass_run.bvh"))).clip;
    const std::vector<bool> helper = rigHelperJoints(mass.skeleton);
    ASSERT_EQ(int(helper.size()), mass.skeleton.jointCount());
    int helpers = 0;
    for (int j = 0; j < mass.skeleton.jointCount(); ++j) {
        EXPECT_EQ(helper[size_t(j)], mass.skeleton.joint(j).name.endsWith(QStringLiteral("_RIGMESH"))) << j;
        helpers += helper[size_t(j)];
    }
    EXPECT_EQ(helpers, 16);
    const Clip sample = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    const std::vector<bool> none = rigHelperJoints(sample.skeleton);
    EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);

    // The drawn box leaves the helpers out: every helper position of some frame is outside it.
    const CharacterMesh mesh(mass.skeleton, QColor(200, 120, 60), false);
    const Poses poses = computePoses(mass, true);
    const Eigen::AlignedBox3d box = mesh.bounds(poses, Eigen::Vector3d::Zero());
    int outside = 0;
    for (int j = 0; j < mass.skeleton.jointCount(); ++j)
        if (helper[size_t(j)])
            outside += !box.contains(mesh.axes() * poses.position(0, j));
    EXPECT_GT(outside, 0);
    EXPECT_LT(box.sizes().y(), 1.6 * bodyHeight(mass.skeleton));
}

TEST(CharacterMesh, LoopsAndBlendsBetweenFrames)
{
    const Sample& s = sample();
    const CharacterMesh mesh(s.clip.skeleton, Qt::red, true);
    const std::vector<float> at0 = vertices(mesh, *s.poses, 0.0);
    EXPECT_EQ(vertices(mesh, *s.poses, double(s.poses->frameCount)), at0);
    // Half way between frames 3 and 4 the root is half way between: the travel is 130/30 cm a frame.
    const Eigen::AlignedBox3d a = vertexBox(vertices(mesh, *s.poses, 3.0));
    const Eigen::AlignedBox3d mid = vertexBox(vertices(mesh, *s.poses, 3.5));
    const Eigen::AlignedBox3d b = vertexBox(vertices(mesh, *s.poses, 4.0));
    EXPECT_NEAR(mid.center().z(), 0.5 * (a.center().z() + b.center().z()), 0.01 * s.height);
    EXPECT_GT(b.center().z() - a.center().z(), 2.0);
    // An offset moves every vertex by exactly that much.
    const std::vector<float> moved = vertices(mesh, *s.poses, 0.0, Eigen::Vector3d(100, 0, -50));
    for (size_t i = 0; i < at0.size(); i += CharacterMesh::kFloatsPerVertex) {
        ASSERT_NEAR(moved[i] - at0[i], 100.0f, 1e-3f);
        ASSERT_NEAR(moved[i + 2] - at0[i + 2], -50.0f, 1e-3f);
        ASSERT_NEAR(std::hypot(at0[i + 3], at0[i + 4], at0[i + 5]), 1.0, 1e-4); // unit normals
    }
}

TEST(CharacterMesh, AZUpSkeletonStandsUpInTheScene)
{
    // The sample's rest pose turned so that it stands along +Z, as MakeHuman files do.
    const Sample& s = sample();
    Skeleton zUp;
    auto turn = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), -v.z(), v.y()); };
    for (Joint j : s.clip.skeleton.joints()) {
        j.offset = turn(j.offset);
        if (j.endSite)
            j.endSite = turn(*j.endSite);
        zUp.addJoint(j);
    }
    ASSERT_EQ(upAxis(zUp), 2);
    Clip clip{QStringLiteral("rest"), zUp, Motion(zUp.channelCount(), 1, 1.0 / 30.0)};
    const Poses poses = computePoses(clip, true);
    const CharacterMesh mesh(zUp, Qt::blue, false);
    const Eigen::AlignedBox3d box = vertexBox(vertices(mesh, poses, 0.0));
    const double h = bodyHeight(zUp);
    EXPECT_NEAR(box.sizes().y(), h, 0.12 * h); // plus the head sphere and the soles' caps
    EXPECT_LT(box.sizes().z(), 0.5 * h);
}

// ---- picking geometry, marks, joint colours and sketchbook meshes, no window -------------------

TEST(PickGeometry, ClosestApproachOfARayAndASegment)
{
    const Ray ray{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()};
    // Crossing in front: closest at (0, 2, 5) on the segment's middle.
    RaySegmentApproach a = closestApproach(ray, Eigen::Vector3d(-1, 2, 5), Eigen::Vector3d(1, 2, 5));
    EXPECT_NEAR(a.distance, 2.0, 1e-12);
    EXPECT_NEAR(a.along, 5.0, 1e-12);
    EXPECT_NEAR(a.segment, 0.5, 1e-12);
    // Off to the side: the segment's end a = (3, 1, 4) is closest.
    a = closestApproach(ray, Eigen::Vector3d(3, 1, 4), Eigen::Vector3d(5, 1, 4));
    EXPECT_NEAR(a.distance, std::sqrt(10.0), 1e-12);
    EXPECT_NEAR(a.along, 4.0, 1e-12);
    EXPECT_NEAR(a.segment, 0.0, 1e-12);
    // Behind the origin: the ray's origin is its closest point.
    a = closestApproach(ray, Eigen::Vector3d(-1, 0, -3), Eigen::Vector3d(1, 0, -3));
    EXPECT_NEAR(a.distance, 3.0, 1e-12);
    EXPECT_NEAR(a.along, 0.0, 1e-12);
    // Parallel, one unit aside, in front: the segment's near end.
    a = closestApproach(ray, Eigen::Vector3d(1, 0, 7), Eigen::Vector3d(1, 0, 5));
    EXPECT_NEAR(a.distance, 1.0, 1e-12);
    EXPECT_NEAR(a.along, 5.0, 1e-12);
    EXPECT_NEAR(a.segment, 1.0, 1e-12);
    // Skew, not axis aligned: ray along (1, 1, 0)/sqrt2 and the segment (0, 2, -1)-(0, 2, 1)
    // (along Z at x = 0, y = 2): closest at (1, 1, 0) and (0, 2, 0), sqrt2 apart.
    const Ray diagonal{Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0).normalized()};
    a = closestApproach(diagonal, Eigen::Vector3d(0, 2, -1), Eigen::Vector3d(0, 2, 1));
    EXPECT_NEAR(a.distance, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(a.along, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(a.segment, 0.5, 1e-12);
    // A degenerate segment is a point.
    a = closestApproach(ray, Eigen::Vector3d(0, 3, 4), Eigen::Vector3d(0, 3, 4));
    EXPECT_NEAR(a.distance, 3.0, 1e-12);
    EXPECT_NEAR(a.along, 4.0, 1e-12);

    double along = -1;
    EXPECT_NEAR(rayPointDistance(ray, Eigen::Vector3d(0, 4, 3), &along), 4.0, 1e-12);
    EXPECT_NEAR(along, 3.0, 1e-12);
    EXPECT_NEAR(rayPointDistance(ray, Eigen::Vector3d(0, 4, -3)), 5.0, 1e-12); // behind: from the origin

    EXPECT_TRUE(rayHitsBox(ray, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 5), Eigen::Vector3d(1, 1, 6))));
    EXPECT_FALSE(rayHitsBox(ray, Eigen::AlignedBox3d(Eigen::Vector3d(1.5, -1, 5), Eigen::Vector3d(2, 1, 6))));
    EXPECT_FALSE(rayHitsBox(ray, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -6), Eigen::Vector3d(1, 1, -5))));
    EXPECT_TRUE(rayHitsBox(diagonal, Eigen::AlignedBox3d(Eigen::Vector3d(2, 2, -1), Eigen::Vector3d(3, 3, 1))));
}

TEST(PickGeometry, ViewportRayAndProjectionAreInverse)
{
    // Eye at z = 10 looking at the origin, 90 degrees vertical field of view, a 200 x 100 viewport.
    QMatrix4x4 view, projection;
    view.lookAt(QVector3D(0, 0, 10), QVector3D(0, 0, 0), QVector3D(0, 1, 0));
    projection.perspective(90.0f, 2.0f, 1.0f, 100.0f);
    Eigen::Matrix4d v, p;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            v(r, c) = view(r, c);
            p(r, c) = projection(r, c);
        }
    const Eigen::Vector2d size(200, 100);
    // The centre looks straight ahead, from the near plane.
    Ray ray = viewportRay(v, p, size, Eigen::Vector2d(100, 50));
    EXPECT_NEAR((ray.origin - Eigen::Vector3d(0, 0, 9)).norm(), 0.0, 1e-5);
    EXPECT_NEAR((ray.direction - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-6);
    // The right edge's middle: 45 degrees up-down means tan = 1 vertically, 2 horizontally.
    ray = viewportRay(v, p, size, Eigen::Vector2d(200, 50));
    EXPECT_NEAR((ray.direction - Eigen::Vector3d(2, 0, -1).normalized()).norm(), 0.0, 1e-6);
    // (2, 1, 6) is 4 in front of the eye: x = 100 + 100 * 2 / (4 * 2), y = 50 - 50 * 1 / 4.
    const Eigen::Vector2d at = projectToViewport(v, p, size, Eigen::Vector3d(2, 1, 6));
    EXPECT_NEAR(at.x(), 125.0, 1e-4);
    EXPECT_NEAR(at.y(), 37.5, 1e-4);
    ray = viewportRay(v, p, size, at);
    EXPECT_NEAR(rayPointDistance(ray, Eigen::Vector3d(2, 1, 6)), 0.0, 1e-5);
    EXPECT_TRUE(std::isnan(projectToViewport(v, p, size, Eigen::Vector3d(0, 0, 20)).x())); // behind
}

TEST(CharacterMesh, JointColoursOverrideTheBonesOfTheirJoints)
{
    const Sample& s = sample();
    const Skeleton& skeleton = s.clip.skeleton;
    ASSERT_EQ(skeleton.joint(13).name, QStringLiteral("LeftUpLeg"));
    ASSERT_EQ(skeleton.joint(4).name, QStringLiteral("Head"));
    MeshStyle style;
    style.jointColours.assign(size_t(skeleton.jointCount()), QColor()); // invalid: as usual
    style.jointColours[13] = QColor(0, 255, 0);
    style.jointColours[4] = QColor(0, 0, 255);
    const CharacterMesh mesh(skeleton, style);
    const CharacterMesh plain(skeleton, style.colour, false);
    ASSERT_EQ(mesh.vertexCount(), plain.vertexCount());
    int green = 0, blue = 0, changed = 0;
    for (int i = 0; i < mesh.vertexCount(); ++i) {
        const float* c = mesh.colours().data() + 3 * i;
        green += c[0] == 0.0f && c[1] == 0.5f && c[2] == 0.0f; // half strength, unshaded
        blue += c[0] == 0.0f && c[1] == 0.0f && c[2] == 0.5f;
        changed += !std::equal(c, c + 3, plain.colours().data() + 3 * i);
    }
    EXPECT_EQ(green, 14); // LeftUpLeg's one bone (to LeftLeg): one 14-vertex capsule
    EXPECT_EQ(blue, 42);  // the head joint's bone is the 42-vertex head sphere
    EXPECT_EQ(changed, 14 + 42);
    // A list of the wrong size is ignored.
    style.jointColours.resize(3, QColor(0, 255, 0));
    EXPECT_EQ(CharacterMesh(skeleton, style).colours(), plain.colours());
}

TEST(CharacterMesh, MarkFloatsAboveTheHighestJointOfEachFrame)
{
    const Sample& s = sample();
    MeshStyle style;
    style.markColour = markColour(CharacterMark::BestEffort);
    const CharacterMesh mesh(s.clip.skeleton, style);
    const CharacterMesh plain(s.clip.skeleton, style.colour, false);
    ASSERT_EQ(mesh.vertexCount(), plain.vertexCount() + 24);
    const float* markRgb = mesh.colours().data() + 3 * plain.vertexCount();
    EXPECT_FLOAT_EQ(markRgb[0], 0.8f * 220 / 255); // brighter than the figure: see the class comment
    EXPECT_FLOAT_EQ(markRgb[1], 0.8f * 60 / 255);
    EXPECT_EQ(markColour(CharacterMark::Replaced), QColor(70, 140, 230));
    EXPECT_FALSE(markColour(CharacterMark::None).isValid());
    const double h = s.height;
    const Eigen::AlignedBox3d bounds = mesh.bounds(*s.poses, Eigen::Vector3d::Zero());
    for (int f = 0; f < s.poses->frameCount; f += 5) {
        const std::vector<float> v = vertices(mesh, *s.poses, f);
        double top = -1e9;
        for (int j = 0; j < s.poses->jointCount; ++j) {
            top = std::max(top, s.poses->position(f, j).y());
            if (s.poses->endSites[size_t(f * s.poses->jointCount + j)].allFinite())
                top = std::max(top, s.poses->endSites[size_t(f * s.poses->jointCount + j)].y());
        }
        const Eigen::AlignedBox3d mark = vertexBox(std::vector<float>(v.begin() + plain.vertexCount() * 6, v.end()));
        // A diamond 0.09 body heights tall and 0.06 wide, centred 0.12 above the top joint.
        EXPECT_NEAR(mark.center().y(), top + 0.12 * h, 1e-3 * h) << "frame " << f;
        EXPECT_NEAR(mark.sizes().y(), 0.09 * h, 1e-3 * h);
        EXPECT_NEAR(mark.sizes().x(), 0.06 * h, 1e-3 * h);
        // Over the head, which is what it follows.
        const Eigen::Vector3d head = s.poses->position(f, 4);
        EXPECT_NEAR(mark.center().x(), head.x(), 1e-3 * h);
        EXPECT_NEAR(mark.center().z(), head.z(), 1e-3 * h);
        EXPECT_TRUE(bounds.contains(mark)) << "frame " << f;
    }
}

TEST(CharacterMesh, SketchbookHoldsEveryFourthPoseOldestWashedOut)
{
    EXPECT_EQ(sketchFrames(32), (std::vector<double>{0, 4, 8, 12, 16, 20, 24, 28}));
    EXPECT_EQ(sketchFrames(9), (std::vector<double>{0, 4, 8}));
    EXPECT_EQ(sketchFrames(1), (std::vector<double>{0}));
    const std::vector<double> longClip = sketchFrames(400); // sparser: at most 40 poses
    ASSERT_EQ(longClip.size(), 40u);
    EXPECT_EQ(longClip[1], 10.0);

    const Sample& s = sample();
    const std::vector<double> frames = sketchFrames(s.poses->frameCount);
    ASSERT_EQ(frames.size(), 8u);
    MeshStyle style;
    style.poseCount = int(frames.size());
    style.highlighted = true;
    style.markColour = markColour(CharacterMark::Replaced);
    const CharacterMesh sketch(s.clip.skeleton, style);
    const CharacterMesh one(s.clip.skeleton, style.colour, false);
    ASSERT_EQ(one.vertexCount(), 24 * 14 + 42);
    EXPECT_EQ(sketch.poseVertexCount(), one.vertexCount());
    EXPECT_EQ(sketch.vertexCount(), 8 * one.vertexCount() + 64 + 24); // poses, ring, mark
    EXPECT_EQ(sketch.indices().size(), 8 * one.indices().size() + 2 * 32 * 3 + 24);
    for (std::uint32_t i : sketch.indices())
        ASSERT_LT(i, std::uint32_t(sketch.vertexCount()));

    // Copy k is the pose at frame 4k.
    std::vector<float> out(size_t(sketch.vertexCount()) * CharacterMesh::kFloatsPerVertex);
    sketch.writePoses(*s.poses, frames, Eigen::Vector3d(10, 0, 0), out.data());
    const size_t block = size_t(one.vertexCount()) * CharacterMesh::kFloatsPerVertex;
    for (size_t k = 0; k < frames.size(); ++k) {
        const std::vector<float> single = vertices(one, *s.poses, frames[k], Eigen::Vector3d(10, 0, 0));
        ASSERT_TRUE(std::equal(single.begin(), single.end(), out.begin() + std::ptrdiff_t(k * block))) << "pose " << k;
    }
    // The last copy is in full colour, the first mixed 60 % with pale grey: lighter, less saturated.
    const std::vector<float>& c = sketch.colours();
    const size_t last = 7 * size_t(one.vertexCount()) * 3;
    EXPECT_TRUE(std::equal(one.colours().begin(), one.colours().end(), c.begin() + std::ptrdiff_t(last)));
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(c[size_t(i)], one.colours()[size_t(i)] + 0.6f * (0.43f - one.colours()[size_t(i)]), 1e-6);
}

TEST(CharacterMesh, HitFindsTheNearestBoneAndTheJointNearestTheRay)
{
    const Sample& s = sample();
    const CharacterMesh mesh(s.clip.skeleton, QColor(224, 138, 60), false);
    const double h = s.height;
    const Eigen::Vector3d offset(50, 0, 0);
    const double frame = 6.0;
    const Eigen::Vector3d knee = s.poses->position(6, 14) + offset; // LeftLeg
    const PickTolerance tolerance{0.01 * h, 0.0};
    // From in front (the walk faces +Z) straight at the left knee.
    const Ray ray{knee + Eigen::Vector3d(0, 0, 1000), -Eigen::Vector3d::UnitZ()};
    MeshHit hit = mesh.hit(*s.poses, std::span<const double>(&frame, 1), offset, ray, tolerance);
    ASSERT_TRUE(hit.hit());
    EXPECT_EQ(hit.joint, 14);
    EXPECT_EQ(hit.pose, 0);
    EXPECT_NEAR(hit.along, 1000.0, 0.05 * h); // at the knee, give or take the bone's closest point
    // Half a body height beside the knee, and pointing away: nothing.
    const Ray beside{ray.origin + Eigen::Vector3d(0.5 * h, 0, 0), ray.direction};
    EXPECT_FALSE(mesh.hit(*s.poses, std::span<const double>(&frame, 1), offset, beside, tolerance).hit());
    const Ray away{ray.origin, -ray.direction};
    EXPECT_FALSE(mesh.hit(*s.poses, std::span<const double>(&frame, 1), offset, away, tolerance).hit());
    // Several poses: the ray through frame 16's hips hits the second of {0, 16}, and the hips.
    const std::vector<double> two = {0.0, 16.0};
    const Eigen::Vector3d hips16 = s.poses->position(16, 0) + offset;
    const Ray fromSide{hips16 - Eigen::Vector3d(1000, 0, 0), Eigen::Vector3d::UnitX()};
    hit = mesh.hit(*s.poses, two, offset, fromSide, tolerance);
    ASSERT_TRUE(hit.hit());
    EXPECT_EQ(hit.pose, 1);
    EXPECT_EQ(hit.joint, 0);
}

// ---- playback --------------------------------------------------------------------------------

TEST(PlaybackController, AdvancesAtTheClipRateLoopsAndToggles)
{
    PlaybackController p;
    p.setClip(32, 0.0333333);
    EXPECT_NEAR(p.fps(), 30.0, 1e-3);
    QSignalSpy frames(&p, &PlaybackController::frameChanged);
    p.advance(0.5); // paused: nothing
    EXPECT_EQ(p.frame(), 0.0);
    p.toggle();
    EXPECT_TRUE(p.isPlaying());
    p.advance(0.5);
    EXPECT_NEAR(p.frame(), 15.0, 1e-3);
    p.advance(0.6); // 18 more frames: 33 wraps to 1
    EXPECT_NEAR(p.frame(), 1.0, 1e-3);
    EXPECT_EQ(frames.count(), 2);
    EXPECT_NEAR(frames.last().at(0).toDouble(), 1.0, 1e-3);
    p.toggle();
    EXPECT_FALSE(p.isPlaying());
    p.advance(1.0);
    EXPECT_NEAR(p.frame(), 1.0, 1e-3);
}

TEST(PlaybackController, WithoutLoopingStopsOnTheLastFrameAndRestarts)
{
    PlaybackController p;
    p.setClip(32, 1.0 / 30.0);
    p.setLooping(false);
    QSignalSpy playing(&p, &PlaybackController::playingChanged);
    p.play();
    p.advance(5.0);
    EXPECT_EQ(p.frame(), 31.0);
    EXPECT_FALSE(p.isPlaying());
    EXPECT_EQ(playing.count(), 2);
    p.play(); // from the end: starts over
    EXPECT_EQ(p.frame(), 0.0);
    p.setFrame(100.0);
    EXPECT_EQ(p.frame(), 31.0);
}

TEST(PlaybackController, TimerDrivesTheFrameInRealTime)
{
    PlaybackController p;
    p.setClip(1000, 0.01); // 100 frames a second
    QElapsedTimer clock;
    p.play();
    clock.start();
    QTest::qWait(300);
    p.pause();
    const double expected = clock.elapsed() / 10.0;
    EXPECT_GT(p.frame(), 0.5 * expected); // a loaded machine may tick late, never early
    EXPECT_LE(p.frame(), expected + 1.0);
}

// ---- rendering -------------------------------------------------------------------------------

TEST_F(RenderTest, OneCharacterIsDrawnLitAtTheCentre)
{
    const Sample& s = sample();
    CharacterInstance one;
    one.skeleton = &s.clip.skeleton;
    one.poses = s.poses;
    one.colour = QColor(224, 138, 60); // orange: hue 28
    auto scene = makeScene({one}, QSize(640, 480));
    EXPECT_EQ(scene->characterCount(), 1);
    play(*scene, 300, 0.5); // 150 frames: four and a half loops
    const QImage image = capture(*scene);
    ASSERT_FALSE(image.isNull()) << "no capture within 30 s";
    saveSnapshot(image, QStringLiteral("one_character"));
    EXPECT_EQ(image.size(), scene->widget()->size() * scene->widget()->devicePixelRatio());
    EXPECT_GT(nonBackgroundShare(image, Qt3DCharacterScene::backgroundColour()), 0.02);

    const HuePixels figure = huePixels(image, 28.0, 8.0);
    const double share = double(figure.count) / (double(image.width()) * image.height());
    // Framed: a 175 cm figure over a 1.4 m walk fills a good part of the view, and sits in its middle.
    EXPECT_GT(share, 0.01) << figure.count << " figure pixels";
    EXPECT_NEAR(figure.meanX, 0.5, 0.2);
    EXPECT_NEAR(figure.meanY, 0.5, 0.2);
    // Lit, not flat: the figure's pixels span a range of brightness.
    int darkest = 255, brightest = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (const QColor c = image.pixelColor(x, y); isCharacterPixel(c, 28.0, 8.0)) {
                darkest = std::min(darkest, c.value());
                brightest = std::max(brightest, c.value());
            }
    EXPECT_GT(brightest - darkest, 50);
    EXPECT_FALSE(poolExhausted()) << messages().join(u'\n').toStdString();
}

TEST_F(RenderTest, TwentyFiveCharactersInAGridAreAllVisible)
{
    const int highlighted = 12;
    auto scene = makeScene(grid(5, 5, highlighted), QSize(960, 640));
    EXPECT_EQ(scene->characterCount(), 25);
    play(*scene, 300, 0.37);
    const QImage image = capture(*scene);
    ASSERT_FALSE(image.isNull()) << "no capture within 30 s";
    saveSnapshot(image, QStringLiteral("grid_5x5"));
    EXPECT_GT(nonBackgroundShare(image, Qt3DCharacterScene::backgroundColour()), 0.02);
    // Each character has its own hue, 14.4 degrees apart; a pixel counts for the nearest one
    // (dark shades quantised to 8 bits drift by a few degrees). Every character shows: the
    // farthest are ~12 x 60 pixels of figure at this size.
    qint64 fewest = image.width() * image.height();
    for (int i = 0; i < 25; ++i) {
        const HuePixels p = huePixels(image, i * 360.0 / 25.0, 7.2);
        EXPECT_GT(p.count, 100) << "character " << i;
        fewest = std::min(fewest, p.count);
    }
    std::printf("[ pixels   ] the least visible character covers %lld pixels\n", fewest);
    EXPECT_FALSE(poolExhausted()) << messages().join(u'\n').toStdString();
}

TEST_F(RenderTest, LongPlaybackKeepsUpdatingTheMeshes)
{
    auto scene = makeScene(grid(5, 5), QSize(640, 480));
    play(*scene, 2000, 0.5);
    // The meshes still follow setTime() after 2000 updates: two times a quarter cycle apart differ.
    scene->setTime(0.0);
    const QImage a = capture(*scene);
    scene->setTime(8.0);
    const QImage b = capture(*scene);
    ASSERT_FALSE(a.isNull());
    ASSERT_FALSE(b.isNull());
    saveSnapshot(b, QStringLiteral("after_long_playback"));
    qint64 changed = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (a.pixel(x, y) != b.pixel(x, y))
                ++changed;
    EXPECT_GT(double(changed) / (double(a.width()) * a.height()), 0.005);
    EXPECT_FALSE(poolExhausted()) << messages().join(u'\n').toStdString();
}

// Not a timed assertion: prints the frame rate of 25 walking characters at 1280 x 800.
TEST_F(RenderTest, FramesPerSecondOfTwentyFiveCharacters)
{
    auto scene = makeScene(grid(5, 5), QSize(1280, 800));
    ASSERT_FALSE(capture(*scene).isNull()); // warm up: shaders built, first frame out

    // Free running: a new pose whenever the event loop comes round; frames counted by Qt3D.
    const qint64 frames0 = scene->frameCount();
    QElapsedTimer clock;
    clock.start();
    int updates = 0;
    while (clock.elapsed() < 3000) {
        scene->setTime(scene->time() + 0.5);
        ++updates;
        QApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    const double seconds = clock.elapsed() / 1000.0;
    const double freeFps = double(scene->frameCount() - frames0) / seconds;

    // Lock step: every frame updated, rendered and read back before the next.
    clock.restart();
    const int n = 40;
    for (int i = 0; i < n; ++i) {
        scene->setTime(scene->time() + 0.5);
        ASSERT_FALSE(capture(*scene).isNull());
    }
    const double lockFps = n / (clock.elapsed() / 1000.0);
    std::printf("[ fps      ] 25 characters, 1280x800, renderer %s: %.1f fps free running "
                "(%d pose updates in %.1f s), %.1f fps updating and reading back every frame\n",
                Qt3DCharacterScene::rendererName().constData(), freeFps, updates, seconds, lockFps);
    RecordProperty("fps_free_running", QString::number(freeFps, 'f', 1).toStdString());
    RecordProperty("fps_lock_step", QString::number(lockFps, 'f', 1).toStdString());
    EXPECT_GT(scene->frameCount(), frames0);
    EXPECT_FALSE(poolExhausted()) << messages().join(u'\n').toStdString();
}

// ---- picking, joint colours, marks, sketchbook and mouse callbacks in the Qt3D scene ----------

TEST_F(RenderTest, PickFindsTheCharacterAndJointDrawnUnderThePoint)
{
    const Sample& s = sample();
    const double hues[3] = {28.0, 133.0, 260.0};
    std::vector<CharacterInstance> characters;
    for (int i = 0; i < 3; ++i)
        characters.push_back(walker(Eigen::Vector3d(i * 1.2 * s.height, 0, 0), QColor::fromHsvF(float(hues[i] / 360.0), 0.75f, 0.9f)));
    const QSize size(800, 480);
    auto scene = makeScene(characters, size);
    scene->setTime(6.0);
    const QImage image = capture(*scene);
    ASSERT_FALSE(image.isNull()) << "no capture within 30 s";
    saveSnapshot(image, QStringLiteral("pick"));
    const double dpr = double(image.width()) / size.width();
    for (int i = 0; i < 3; ++i)
        for (int joint : {0, 14}) { // Hips, LeftLeg (the knee)
            const Eigen::Vector3d world = jointAt(characters[size_t(i)], 6, joint);
            const QPointF at = scene->project(world);
            ASSERT_TRUE(QRectF(QPointF(0, 0), QSizeF(size)).contains(at)) << "character " << i << " joint " << joint;
            const QPoint pixel(int(std::floor(at.x())), int(std::floor(at.y())));
            // What is drawn there is this character, so the matrices are the ones rendered with.
            EXPECT_TRUE(isCharacterPixel(image.pixelColor(int(pixel.x() * dpr), int(pixel.y() * dpr)), hues[i], 12.0))
                << "character " << i << " joint " << joint << " at " << at.x() << ", " << at.y();
            const SceneHit hit = scene->pick(pixel);
            EXPECT_EQ(hit.character, i) << "joint " << joint;
            EXPECT_EQ(hit.joint, joint) << "character " << i;
            // The picked joint lies on the ray through the point (half a pixel at most).
            ASSERT_GE(hit.joint, 0);
            const Ray ray = scene->viewRay(QPointF(pixel) + QPointF(0.5, 0.5));
            EXPECT_LT(rayPointDistance(ray, jointAt(characters[size_t(i)], 6, hit.joint)), 0.01 * s.height);
        }
    // Above the horizon, in the top corners: nothing.
    EXPECT_EQ(scene->pick(QPoint(3, 3)), SceneHit{});
    EXPECT_EQ(scene->pick(QPoint(size.width() - 4, 3)), SceneHit{});
    // Half a body height to the side of the last character's hips, at hip height: nothing.
    const QPointF aside = scene->project(jointAt(characters[2], 6, 0) + Eigen::Vector3d(0.6 * s.height, 0, 0));
    EXPECT_EQ(scene->pick(aside.toPoint()), SceneHit{});
}

TEST_F(RenderTest, JointColoursReplaceTheCharacterColour)
{
    const Sample& s = sample();
    const int joints = s.clip.skeleton.jointCount();
    CharacterInstance one = walker(Eigen::Vector3d::Zero(), QColor(224, 138, 60)); // orange: hue 28
    const QColor green(60, 200, 90);                                              // hue 133
    one.jointColours.assign(size_t(joints), green);
    auto scene = makeScene({one}, QSize(640, 480));
    const QImage all = capture(*scene);
    ASSERT_FALSE(all.isNull()) << "no capture within 30 s";
    saveSnapshot(all, QStringLiteral("joint_colours_all"));
    const qint64 area = qint64(all.width()) * all.height();
    const qint64 allGreen = countHue(all, 133.0, 12.0, 0.4f);
    EXPECT_GT(allGreen, area / 100);
    EXPECT_EQ(countHue(all, 28.0, 12.0, 0.4f), 0); // every bone and the head recoloured

    // Only the left leg (LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase): a green leg on an orange body.
    one.jointColours.assign(size_t(joints), QColor());
    for (int j = 13; j <= 16; ++j)
        one.jointColours[size_t(j)] = green;
    scene->setCharacters({one});
    const QImage leg = capture(*scene);
    ASSERT_FALSE(leg.isNull());
    saveSnapshot(leg, QStringLiteral("joint_colours_leg"));
    const qint64 legGreen = countHue(leg, 133.0, 12.0, 0.4f);
    const qint64 legOrange = countHue(leg, 28.0, 12.0, 0.4f);
    EXPECT_GT(legGreen, 200);
    EXPECT_LT(legGreen, allGreen / 3);
    EXPECT_GT(legOrange, 2 * legGreen);
}

TEST_F(RenderTest, MarksFloatAboveTheirCharactersInTheirColours)
{
    const Sample& s = sample();
    std::vector<CharacterInstance> characters = {walker(Eigen::Vector3d::Zero(), QColor(60, 200, 90)),
                                                 walker(Eigen::Vector3d(1.2 * s.height, 0, 0), QColor(60, 200, 90))};
    characters[0].mark = CharacterMark::Replaced;   // hue 214
    characters[1].mark = CharacterMark::BestEffort; // hue 0
    auto scene = makeScene(characters, QSize(640, 480));
    const QImage image = capture(*scene);
    ASSERT_FALSE(image.isNull()) << "no capture within 30 s";
    saveSnapshot(image, QStringLiteral("marks"));
    const double dpr = double(image.width()) / scene->widget()->width();
    // Where the marks' centres should be: 0.12 body heights above the top joint, over the head.
    auto markCentre = [&](const CharacterInstance& c) {
        double top = -1e9;
        for (int j = 0; j < c.poses->jointCount; ++j) {
            top = std::max(top, jointAt(c, 0, j).y());
            if (const Eigen::Vector3d& e = c.poses->endSites[size_t(j)]; e.allFinite())
                top = std::max(top, (sceneAxes(upAxis(*c.skeleton)) * e + c.offset).y());
        }
        Eigen::Vector3d p = jointAt(c, 0, 4);
        p.y() = top + 0.12 * s.height;
        return scene->project(p) * dpr;
    };
    const qint64 blue = countHue(image, 214.0, 10.0, 0.4f), red = countHue(image, 0.0, 10.0, 0.4f);
    EXPECT_GT(blue, 30);
    EXPECT_GT(red, 30);
    const QPointF blueAt = hueCentroid(image, 214.0, 10.0), redAt = hueCentroid(image, 0.0, 10.0);
    EXPECT_LT(QLineF(blueAt, markCentre(characters[0])).length(), 4.0 * dpr);
    EXPECT_LT(QLineF(redAt, markCentre(characters[1])).length(), 4.0 * dpr);
    // Above the head: higher on screen than the head joint.
    EXPECT_LT(blueAt.y(), scene->project(jointAt(characters[0], 0, 4)).y() * dpr - 10);
}

TEST_F(RenderTest, SketchbookDrawsEveryFourthPoseAtOnceAndHoldsStill)
{
    const CharacterInstance one = walker(Eigen::Vector3d::Zero(), QColor(224, 138, 60));
    auto scene = makeScene({one}, QSize(640, 480));
    EXPECT_FALSE(scene->sketchbook());
    EXPECT_EQ(scene->meshVertexCount(0), 24 * 14 + 42);
    const QImage animated = capture(*scene);
    ASSERT_FALSE(animated.isNull()) << "no capture within 30 s";

    scene->setSketchbook(true);
    EXPECT_TRUE(scene->sketchbook());
    EXPECT_EQ(scene->meshVertexCount(0), 8 * (24 * 14 + 42)); // frames 0, 4, ..., 28 of 32
    const QImage sketch = capture(*scene);
    scene->setTime(13.0);
    const QImage later = capture(*scene);
    ASSERT_FALSE(sketch.isNull());
    ASSERT_FALSE(later.isNull());
    saveSnapshot(animated, QStringLiteral("sketchbook_off"));
    saveSnapshot(sketch, QStringLiteral("sketchbook_on"));
    // Washed-out poses keep the hue at lower saturation: count from 0.2 (the ground is below).
    QRect animatedBox, sketchBox;
    const qint64 animatedPixels = countHue(animated, 28.0, 10.0, 0.2f, &animatedBox);
    const qint64 sketchPixels = countHue(sketch, 28.0, 10.0, 0.2f, &sketchBox);
    std::printf("[ sketch   ] %lld figure pixels animated, %lld in the sketch; %d and %d wide\n",
                animatedPixels, sketchPixels, animatedBox.width(), sketchBox.width());
    EXPECT_GT(sketchPixels, 2 * animatedPixels);
    EXPECT_GT(sketchBox.width(), animatedBox.width() * 3 / 2); // the 1.3 m path, not one figure
    EXPECT_EQ(later, sketch) << "setTime() changed the sketch";

    scene->setSketchbook(false);
    EXPECT_EQ(scene->meshVertexCount(0), 24 * 14 + 42);
    scene->setTime(0.0);
    const QImage back = capture(*scene);
    ASSERT_FALSE(back.isNull());
    EXPECT_EQ(back, animated);
}

TEST_F(RenderTest, ClicksDoubleClicksMenusAndHoversReachTheCallbacksButDragsDoNot)
{
    const Sample& s = sample();
    const std::vector<CharacterInstance> characters = {walker(Eigen::Vector3d::Zero(), QColor(224, 138, 60)),
                                                       walker(Eigen::Vector3d(1.2 * s.height, 0, 0), QColor(60, 200, 90))};
    auto scene = makeScene(characters, QSize(640, 480));
    ASSERT_FALSE(capture(*scene).isNull()) << "no capture within 30 s";
    std::vector<std::pair<SceneHit, Qt::KeyboardModifiers>> clicks;
    std::vector<SceneHit> doubleClicks, hovers;
    std::vector<std::pair<SceneHit, QPoint>> menus;
    SceneInteraction interaction;
    interaction.clicked = [&](SceneHit hit, Qt::KeyboardModifiers m) { clicks.emplace_back(hit, m); };
    interaction.doubleClicked = [&](SceneHit hit) { doubleClicks.push_back(hit); };
    interaction.contextMenu = [&](SceneHit hit, QPoint global) { menus.emplace_back(hit, global); };
    interaction.hovered = [&](SceneHit hit, QPoint) { hovers.push_back(hit); };
    scene->setInteraction(interaction);
    QWindow* window = scene->renderWindow();
    ASSERT_NE(window, nullptr);
    auto hipsOf = [&](int i) { return scene->project(jointAt(characters[size_t(i)], 0, 0)).toPoint(); };

    const QPoint hips1 = hipsOf(1);
    QTest::mouseClick(window, Qt::LeftButton, Qt::ControlModifier, hips1);
    ASSERT_EQ(clicks.size(), 1u);
    EXPECT_EQ(clicks[0].first, (SceneHit{1, 0}));
    EXPECT_EQ(clicks[0].second, Qt::ControlModifier);

    // A drag of 40 pixels is the camera's, not a click; the camera follows it.
    const QPointF originBefore = scene->project(Eigen::Vector3d::Zero());
    QTest::mousePress(window, Qt::LeftButton, {}, hips1);
    for (int dx = 5; dx <= 40; dx += 5) {
        QTest::mouseMove(window, hips1 + QPoint(dx, 0));
        QTest::qWait(20);
    }
    QTest::mouseRelease(window, Qt::LeftButton, {}, hips1 + QPoint(40, 0));
    QTest::qWait(200);
    EXPECT_EQ(clicks.size(), 1u);
    EXPECT_GT(QLineF(originBefore, scene->project(Eigen::Vector3d::Zero())).length(), 2.0) << "the drag did not move the camera";
    scene->frameAll(); // back where the projections below expect it
    ASSERT_FALSE(capture(*scene).isNull());

    // A double click: one click (the first press), one double click, both on character 0.
    QTest::mouseDClick(window, Qt::LeftButton, {}, hipsOf(0));
    ASSERT_EQ(doubleClicks.size(), 1u);
    EXPECT_EQ(doubleClicks[0], (SceneHit{0, 0}));
    ASSERT_EQ(clicks.size(), 2u);
    EXPECT_EQ(clicks[1].first, (SceneHit{0, 0}));

    // A right click in empty space: a context menu for nothing, at the screen position.
    QTest::mouseClick(window, Qt::RightButton, {}, QPoint(3, 3));
    ASSERT_EQ(menus.size(), 1u);
    EXPECT_EQ(menus[0].first, SceneHit{});
    EXPECT_EQ(menus[0].second, window->mapToGlobal(QPoint(3, 3)));
    EXPECT_EQ(clicks.size(), 2u);

    // Moving without a button: hovered, with what is under the mouse.
    hovers.clear();
    QTest::mouseMove(window, hipsOf(1));
    ASSERT_FALSE(hovers.empty());
    EXPECT_EQ(hovers.back(), (SceneHit{1, 0}));
    QTest::mouseMove(window, QPoint(3, 3));
    EXPECT_EQ(hovers.back(), SceneHit{});

    // Empty callbacks are ignored.
    scene->setInteraction({});
    QTest::mouseClick(window, Qt::LeftButton, {}, hipsOf(0));
    EXPECT_EQ(clicks.size(), 2u);
}
