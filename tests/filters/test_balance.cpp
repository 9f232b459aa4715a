#include "libevo/filters/balance.h"
#include "libevo/filters/convexhull.h"
#include "libevo/filters/footskate.h"
#include "libevo/motion/massmodel.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

Joint joint(const char* name, int parent, Eigen::Vector3d offset, std::optional<Eigen::Vector3d> endSite = {})
{
    Joint j;
    j.name = QString::fromLatin1(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = parent < 0 ? std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}
                            : std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    j.endSite = endSite;
    return j;
}

// A 175 cm biped without arms, Y up, facing +Z: hips at 90, ankles at 3, soles and toes at 0.
Skeleton biped()
{
    Skeleton s;
    s.addJoint(joint("Hips", -1, {0, 90, 0}));
    s.addJoint(joint("Spine", 0, {0, 10, 0}));
    s.addJoint(joint("Neck", 1, {0, 45, 0}));
    s.addJoint(joint("Head", 2, {0, 10, 0}, Eigen::Vector3d(0, 20, 0)));
    for (const double side : {1.0, -1.0}) {
        const int hip = s.jointCount();
        s.addJoint(joint(side > 0 ? "LeftUpLeg" : "RightUpLeg", 0, {10 * side, -5, 0}));
        s.addJoint(joint(side > 0 ? "LeftLeg" : "RightLeg", hip, {0, -42, 0}));
        s.addJoint(joint(side > 0 ? "LeftFoot" : "RightFoot", hip + 1, {0, -40, 0}));
        s.addJoint(joint(side > 0 ? "LeftToeBase" : "RightToeBase", hip + 2, {0, -3, 15}, Eigen::Vector3d(0, 0, 5)));
    }
    return s;
}

// `frames` copies of one frame.
Motion still(const Skeleton& s, int frames, const std::vector<double>& frame)
{
    Motion m(s.channelCount(), frames, 1.0 / 30.0);
    for (int f = 0; f < frames; ++f)
        std::copy(frame.begin(), frame.end(), m.frame(f).begin());
    return m;
}

Clip sampleWalk()
{
    return test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
}

BalanceResult balanceOf(const Clip& clip, const BalanceSettings& settings)
{
    return evaluateBalance(clip.skeleton, clip.motion, computePoses(clip, true), massModel(clip.skeleton), settings);
}

BalanceSettings defaults(const Clip& clip)
{
    return defaultBalanceSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount());
}

// `clip` judged against `input` (same skeleton): only what it adds over the input's distances.
BalanceResult balanceAgainst(const Clip& clip, const Clip& input, const BalanceSettings& settings)
{
    return evaluateBalance(clip.skeleton, clip.motion, computePoses(clip, true), massModel(clip.skeleton), settings,
                           balanceOf(input, settings).frameError);
}

// The mean over frames of the absolute distances (eq. 1 divided by the frame count), file units.
double meanDistance(const BalanceResult& r)
{
    double sum = 0.0;
    for (double d : r.frameError)
        sum += d;
    return r.frameError.empty() ? 0.0 : sum / double(r.frameError.size());
}

// Whether any point of the foot on `side` touches the ground in each frame.
std::vector<bool> footDown(const GroundContacts& contacts, Side side)
{
    std::vector<bool> down;
    for (const std::vector<int>& frame : contacts.frames) {
        bool any = false;
        for (const int i : frame)
            any = any || contacts.points.sides[size_t(i)] == side;
        down.push_back(any);
    }
    return down;
}

struct Stance {
    int first, last; // frames, inclusive
};

std::vector<Stance> runs(const std::vector<bool>& down, int from)
{
    std::vector<Stance> out;
    for (int f = from; f < int(down.size()); ++f) {
        if (!down[size_t(f)])
            continue;
        if (out.empty() || out.back().last != f - 1)
            out.push_back({f, f});
        else
            out.back().last = f;
    }
    return out;
}

} // namespace

// --- ZMP ------------------------------------------------------------------------------------

TEST(Zmp, StaticPoseIsTheCentreOfMassProjection)
{
    const Skeleton s = biped();
    std::vector<double> frame(size_t(s.channelCount()), 0.0);
    frame[0] = 12.0;  // root X
    frame[1] = 90.0;  // root Y
    frame[2] = -7.0;  // root Z
    frame[6 + 1] = 25.0;  // Spine Xrotation: lean forward
    frame[9 + 0] = -10.0; // Neck Zrotation: tilt sideways
    const Clip clip{QStringLiteral("still"), s, still(s, 12, frame)};
    const Poses poses = computePoses(clip, true);
    const MassModel model = massModel(s);
    ASSERT_TRUE(model.anthropometric);
    const BalanceResult r = evaluateBalance(s, clip.motion, poses, model, defaults(clip));
    ASSERT_EQ(r.zmp.size(), 12u);
    for (int f = 0; f < 12; ++f) {
        const Eigen::Vector3d com = centreOfMass(model, poses, f);
        ASSERT_TRUE(r.zmp[size_t(f)]);
        EXPECT_NEAR(r.zmp[size_t(f)]->x(), com.x(), 1e-9 * 175.0) << f;
        EXPECT_NEAR(r.zmp[size_t(f)]->y(), com.z(), 1e-9 * 175.0) << f;
    }
    EXPECT_GT(centreOfMass(model, poses, 0).z(), -7.0 + 1.0); // the lean moved it forward
}

namespace {

// One point mass (a joint with position channels) moving with constant accelerations.
BalanceResult pointMass(double ax, double ay, double height, double gravity, int frames, double dt)
{
    Skeleton s;
    Joint body;
    body.name = QStringLiteral("Body");
    body.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    s.addJoint(body);
    Motion m(s.channelCount(), frames, dt);
    for (int f = 0; f < frames; ++f) {
        const double t = f * dt;
        m.setValue(f, 0, 3.0 + 0.5 * ax * t * t);
        m.setValue(f, 1, height + 0.5 * ay * t * t);
        m.setValue(f, 2, -4.0);
    }
    MassModel model;
    model.segments = {{0, -1, 1.0, 0.0, BodyPart::Other, Side::None}};
    model.totalMass = 1.0;
    BalanceSettings settings;
    settings.gravity = gravity;
    settings.groundLevel = 0.0;
    const Clip clip{QStringLiteral("mass"), s, m};
    return evaluateBalance(s, m, computePoses(clip, true), model, settings);
}

} // namespace

TEST(Zmp, ConstantHorizontalAccelerationShiftsItByMinusAccelerationTimesHeightOverG)
{
    const double a = 250.0, h = 100.0, g = 981.0, dt = 1.0 / 30.0;
    const BalanceResult r = pointMass(a, 0.0, h, g, 31, dt);
    for (int f = 0; f < 31; ++f) { // the clip's ends included
        ASSERT_TRUE(r.zmp[size_t(f)]);
        const double x = 3.0 + 0.5 * a * (f * dt) * (f * dt);
        const double offset = r.zmp[size_t(f)]->x() - x;
        EXPECT_NEAR(offset, -a * h / g, 0.01 * a * h / g) << f;
        EXPECT_NEAR(r.zmp[size_t(f)]->y(), -4.0, 1e-9);
    }
}

TEST(Zmp, VerticalAccelerationScalesTheShift)
{
    // Accelerating upwards at b needs a vertical force m (g + b): x_zmp = x - a y / (g + b).
    const double a = -120.0, b = 300.0, h = 80.0, g = 981.0, dt = 1.0 / 120.0;
    const BalanceResult r = pointMass(a, b, h, g, 60, dt);
    for (int f = 0; f < 60; f += 7) {
        const double t = f * dt;
        const double y = h + 0.5 * b * t * t;
        ASSERT_TRUE(r.zmp[size_t(f)]);
        EXPECT_NEAR(r.zmp[size_t(f)]->x() - (3.0 + 0.5 * a * t * t), -a * y / (g + b), 1e-6) << f;
    }
}

TEST(Zmp, FreeFallHasNone)
{
    const BalanceResult r = pointMass(0.0, -981.0, 100.0, 981.0, 10, 1.0 / 30.0);
    for (const auto& zmp : r.zmp)
        EXPECT_FALSE(zmp);
    EXPECT_EQ(r.flightFrames, 10); // no feet, no support, airborne
    EXPECT_EQ(r.error, 0.0);
}

// --- Leaning ----------------------------------------------------------------------------------

TEST(Balance, UprightIsInLeaningFarForwardIsOut)
{
    const Skeleton s = biped();
    std::vector<double> upright(size_t(s.channelCount()), 0.0);
    upright[1] = 90.0;
    const Clip standing{QStringLiteral("upright"), s, still(s, 20, upright)};
    const BalanceSettings settings = defaults(standing);
    const BalanceResult in = balanceOf(standing, settings);
    EXPECT_EQ(in.flightFrames, 0);
    EXPECT_EQ(in.unsupportedFrames, 0);
    EXPECT_NEAR(in.error, 0.0, 1e-9);
    EXPECT_TRUE(in.pass);
    EXPECT_EQ(in.contacts[0].size(), 6u); // both ankles, toes and toe tips

    // The rigid body tipped 30 degrees forward about its toe tips, which stay on the ground.
    const double tilt = 30.0 * M_PI / 180.0;
    std::vector<double> lean(size_t(s.channelCount()), 0.0);
    lean[4] = 30.0; // root Xrotation: the head goes toward +Z
    const Eigen::Vector3d tip(10, -90, 20); // a toe tip from the hips, at rest
    lean[1] = -(tip.y() * std::cos(tilt) - tip.z() * std::sin(tilt));
    const Clip leaning{QStringLiteral("lean"), s, still(s, 20, lean)};
    const Poses poses = computePoses(leaning, true);
    EXPECT_NEAR(poses.endSites[size_t(s.findJoint(u"LeftToeBase"))].y(), 0.0, 1e-9);
    const BalanceResult out = balanceOf(leaning, settings);
    EXPECT_GT(out.error, settings.tolerance);
    EXPECT_FALSE(out.pass);
    // Static, so the ZMP is the COM's projection, tens of cm past the toes (the front of the
    // support polygon).
    const Eigen::Vector3d com = centreOfMass(massModel(s), poses, 0);
    double front = -INFINITY;
    for (const Eigen::Vector2d& c : out.support[0])
        front = std::max(front, c.y());
    EXPECT_GT(com.z() - front, 0.15 * 175.0);
    EXPECT_NEAR(out.frameError[0], com.z() - front, 1e-6 * 175.0);
}

// --- Contacts ---------------------------------------------------------------------------------

TEST(Contacts, SampleWalkStancePhases)
{
    // The sample's right heel strikes at frame 0 and the left at 16; each foot stands for 60 %
    // of the 32-frame cycle (19.2 frames) with 10 % double support at either end.
    const Clip clip = sampleWalk();
    const GroundContacts c = detectContacts(clip.skeleton, computePoses(clip, true), clip.motion.frameTime(),
                                            defaults(clip).contactSettings());
    EXPECT_NEAR(c.groundLevel, 0.0, 0.005 * 175.0);
    const std::vector<bool> left = footDown(c, Side::Left), right = footDown(c, Side::Right);
    for (int f = 0; f <= 19; ++f)
        EXPECT_TRUE(right[size_t(f)]) << "right stance, frame " << f;
    for (int f = 22; f <= 30; ++f) // at 31 the heel, 3 cm up and slowing, is caught early
        EXPECT_FALSE(right[size_t(f)]) << "right swing, frame " << f;
    for (int f = 16; f <= 31; ++f)
        EXPECT_TRUE(left[size_t(f)]) << "left stance, frame " << f;
    for (int f = 0; f <= 3; ++f)
        EXPECT_TRUE(left[size_t(f)]) << "left stance, frame " << f;
    for (int f = 6; f <= 14; ++f)
        EXPECT_FALSE(left[size_t(f)]) << "left swing, frame " << f;
    // At heel strike only the heel is down: the right ankle's sole point, not its toes.
    const int ankle = clip.skeleton.findJoint(u"RightFoot"), toe = clip.skeleton.findJoint(u"RightToeBase");
    auto touches = [&](int frame, int id) {
        for (const int i : c.frames[size_t(frame)])
            if (c.points.ids[size_t(i)] == id)
                return true;
        return false;
    };
    EXPECT_TRUE(touches(0, ankle));
    EXPECT_FALSE(touches(0, toe));
    EXPECT_NEAR(c.soleOffset[0], 8.0, 0.01); // LeftFoot: the ankle stands 8 cm above the sole
}

TEST(Contacts, CmuWalkAlternatesStancePhases)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    const double dt = clip.motion.frameTime();
    const GroundContacts c = detectContacts(clip.skeleton, computePoses(clip, true), dt, defaults(clip).contactSettings());
    const std::vector<bool> left = footDown(c, Side::Left), right = footDown(c, Side::Right);
    // Frame 0 is a T-pose and the first steps start from standing; from 0.25 s on it walks.
    const int from = int(0.25 / dt);
    const std::vector<Stance> l = runs(left, from), r = runs(right, from);
    ASSERT_GE(l.size(), 3u);
    ASSERT_GE(r.size(), 3u);
    // Left and right stance phases take turns; a stance (not cut by the clip's end) lasts
    // 0.5-0.9 s and the swing between two of a foot's stances 0.3-0.5 s.
    std::vector<std::pair<int, char>> starts;
    for (const Stance& run : l)
        starts.push_back({run.first, 'L'});
    for (const Stance& run : r)
        starts.push_back({run.first, 'R'});
    std::sort(starts.begin(), starts.end());
    for (size_t i = 1; i < starts.size(); ++i)
        EXPECT_NE(starts[i].second, starts[i - 1].second) << "two stances of one foot in a row at frame " << starts[i].first;
    const int last = clip.motion.frameCount() - 1;
    for (const std::vector<Stance>* foot : {&l, &r}) {
        for (size_t i = 0; i < foot->size(); ++i) {
            const Stance& run = (*foot)[i];
            if (run.first > from && run.last < last) {
                EXPECT_GT((run.last - run.first + 1) * dt, 0.5) << run.first;
                EXPECT_LT((run.last - run.first + 1) * dt, 0.9) << run.first;
            }
            if (i > 0) {
                const double swing = (run.first - (*foot)[i - 1].last - 1) * dt;
                EXPECT_GT(swing, 0.3) << run.first;
                EXPECT_LT(swing, 0.5) << run.first;
            }
        }
    }
    // Walking: a foot is always down, and both only briefly (double support about 0.15 s).
    int both = 0;
    for (int f = from; f <= last; ++f) {
        EXPECT_TRUE(left[size_t(f)] || right[size_t(f)]) << "no foot down at frame " << f;
        both += left[size_t(f)] && right[size_t(f)];
    }
    const double doubleSupport = double(both) / double(last - from + 1);
    EXPECT_GT(doubleSupport, 0.1);
    EXPECT_LT(doubleSupport, 0.35);
}

// --- Balance of the sample --------------------------------------------------------------------

TEST(Balance, SampleWalkPassesWithDefaults)
{
    const Clip clip = sampleWalk();
    const BalanceSettings settings = defaults(clip);
    EXPECT_EQ(settings.upAxis, 1);
    EXPECT_NEAR(settings.gravity, 981.0, 1.0); // 175 cm tall: centimetres
    const BalanceResult r = balanceOf(clip, settings);
    EXPECT_EQ(r.flightFrames, 0);
    EXPECT_EQ(r.unsupportedFrames, 0);
    // On average the ZMP stays within about 2 % of the body height of the support polygon.
    EXPECT_LT(meanDistance(r), 0.025 * 175.0);
    // Absolute, its worst tenth of the frames is some 10 cm out (a keyframed walk's ZMP runs
    // ahead of the toes at push-off); judged against itself it adds nothing and passes.
    EXPECT_NEAR(r.error, 11.23, 0.05);
    const BalanceResult self = balanceAgainst(clip, clip, settings);
    EXPECT_EQ(self.error, 0.0);
    EXPECT_TRUE(self.pass);
    ASSERT_EQ(r.support.size(), 32u);
    for (int f = 0; f < 32; ++f) {
        EXPECT_FALSE(r.support[size_t(f)].empty()) << f;
        EXPECT_NEAR(r.frameError[size_t(f)], distanceToHull(*r.zmp[size_t(f)], r.support[size_t(f)]), 1e-9);
    }
}

TEST(Balance, TiltedSampleFails)
{
    Clip tilted = sampleWalk();
    const int rootX = 4; // Xposition Yposition Zposition Zrotation Xrotation Yrotation
    for (int f = 0; f < tilted.motion.frameCount(); ++f)
        tilted.motion.setValue(f, rootX, tilted.motion.value(f, rootX) + 40.0);
    const BalanceSettings settings = defaults(tilted);
    const BalanceResult r = balanceAgainst(tilted, sampleWalk(), settings);
    EXPECT_FALSE(r.pass);
    EXPECT_GT(r.error, 3.0 * settings.tolerance);
    EXPECT_EQ(settings.tolerance, kBalanceToleranceCm); // cm, whatever the clip
}

TEST(Balance, SupportScaleKTightensOrRelaxes)
{
    const Clip clip = sampleWalk();
    BalanceSettings settings = defaults(clip);
    const double base = meanDistance(balanceOf(clip, settings));
    settings.supportScale = 0.5;
    const double shrunk = meanDistance(balanceOf(clip, settings));
    settings.supportScale = 2.0;
    const double grown = meanDistance(balanceOf(clip, settings));
    EXPECT_GT(shrunk, base + 0.01 * 175.0);
    EXPECT_LT(grown, base - 0.01 * 175.0);
}

TEST(Balance, DisabledPassesWithoutWork)
{
    const Clip clip = sampleWalk();
    BalanceSettings settings = defaults(clip);
    settings.enabled = false;
    settings.tolerance = -1.0;
    const BalanceResult r = balanceOf(clip, settings);
    EXPECT_TRUE(r.pass);
    EXPECT_TRUE(r.zmp.empty());
}

TEST(Balance, DefaultsScaleWithTheBody)
{
    // The same clip in metres instead of centimetres: every default in file units scales by
    // 1/100, the distances with it, and the score (cm, from the body height) stays the same.
    const Clip cm = sampleWalk();
    Clip m = cm;
    Skeleton scaled;
    for (Joint j : cm.skeleton.joints()) {
        j.offset /= 100.0;
        if (j.endSite)
            *j.endSite /= 100.0;
        scaled.addJoint(j);
    }
    m.skeleton = scaled;
    for (int f = 0; f < m.motion.frameCount(); ++f)
        for (int c = 0; c < 3; ++c)
            m.motion.setValue(f, c, cm.motion.value(f, c) / 100.0);
    const BalanceSettings a = defaults(cm), b = defaults(m);
    EXPECT_NEAR(b.gravity, a.gravity / 100.0, 1e-9);
    EXPECT_EQ(b.tolerance, a.tolerance); // cm for both
    EXPECT_NEAR(meanDistance(balanceOf(m, b)), meanDistance(balanceOf(cm, a)) / 100.0, 1e-6);
    EXPECT_NEAR(balanceOf(m, b).error, balanceOf(cm, a).error, 1e-6);
}

// --- Foot skate -------------------------------------------------------------------------------

TEST(FootSkate, SampleWalkBarelySlides)
{
    const Clip clip = sampleWalk();
    const FootSkateSettings settings = defaultFootSkateSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount());
    const Poses poses = computePoses(clip, true);
    const FootSkateResult r = evaluateFootSkate(clip.skeleton, clip.motion, poses, settings);
    // Planted feet do not slide; the sum only picks up the frame a landing foot is caught
    // early: under 2.5 % of the 139 cm the clip walks, over its 32 / 30 s.
    const double duration = 32.0 / 30.0;
    EXPECT_LT(r.skate * duration, 0.025 * 175.0);
    EXPECT_GE(r.steps, 32);
    // Judged against itself it adds nothing.
    const FootSkateResult self = evaluateFootSkate(clip.skeleton, clip.motion, poses, settings, r.slide);
    EXPECT_EQ(self.skate, 0.0);
    EXPECT_TRUE(self.pass);
}

TEST(FootSkate, SlidingRootAddsItsSlidePerContactStep)
{
    const Clip clip = sampleWalk();
    const FootSkateSettings settings = defaultFootSkateSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount());
    const double base = evaluateFootSkate(clip.skeleton, clip.motion, computePoses(clip, true), settings).skate;

    // The whole body glides sideways 1 cm per frame (30 cm/s, slower than a contact may move).
    const double slide = 1.0;
    Clip sliding = clip;
    for (int f = 0; f < sliding.motion.frameCount(); ++f)
        sliding.motion.setValue(f, 0, clip.motion.value(f, 0) + slide * f);
    const FootSkateResult r = evaluateFootSkate(sliding.skeleton, sliding.motion, computePoses(sliding, true), settings);
    // Each (foot, frame) term is the still pivot's displacement, now 1 cm: skate = steps * 1 cm
    // per clip duration (cm/s), give or take what the feet moved before.
    const double duration = clip.motion.frameCount() * clip.motion.frameTime();
    EXPECT_NEAR(r.skate * duration, slide * r.steps, base * duration + 1e-9);
    EXPECT_GT(r.skate, 5.0 * base);
    EXPECT_FALSE(r.pass);
}

// --- The shared captures ----------------------------------------------------------------------

class CapturedClips : public testing::TestWithParam<const char*> {};

TEST_P(CapturedClips, PassBalanceAndFootSkateWithDefaults)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QString::fromLatin1(GetParam()))).clip;
    const Poses poses = computePoses(clip, true);
    const BalanceSettings balance = defaults(clip);
    const FootSkateSettings skate = defaultFootSkateSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount());
    // One set of contacts serves both filters.
    const GroundContacts contacts = detectContacts(footPoints(clip.skeleton), poses, clip.motion.frameTime(),
                                                   balance.contactSettings());
    const double cm = centimetresPerUnit(clip.skeleton);
    const BalanceResult b = evaluateBalance(contacts, clip.motion, poses, massModel(clip.skeleton), balance, {{}, cm});
    // Captured walks' ZMPs stay within 1.5 % of the body height of the support on average.
    EXPECT_LT(meanDistance(b) * cm, 0.015 * 175.0);
    EXPECT_LT(b.unsupportedFrames, clip.motion.frameCount() / 20);
    const FootSkateResult k = evaluateFootSkate(contacts, clip.motion, poses, skate, {{}, cm});
    EXPECT_EQ(k.skate, evaluateFootSkate(clip.skeleton, clip.motion, poses, skate).skate);
    // Judged against themselves (the evolution's view) they add nothing and pass.
    const BalanceResult bSelf = evaluateBalance(contacts, clip.motion, poses, massModel(clip.skeleton), balance, {b.frameError, cm});
    const FootSkateResult kSelf = evaluateFootSkate(contacts, clip.motion, poses, skate, {k.slide, cm, &contacts.frames});
    EXPECT_EQ(bSelf.error, 0.0);
    EXPECT_TRUE(bSelf.pass);
    EXPECT_EQ(kSelf.skate, 0.0);
    EXPECT_TRUE(kSelf.pass);
}

// CMU 02_01 (walk), CMU 01_01 (forward jumps: its airborne frames are skipped), MASS walk.
INSTANTIATE_TEST_SUITE_P(Shared, CapturedClips,
                         testing::Values("cmu_02_01_walk.bvh", "cmu_01_01_long.bvh", "mass_walk.bvh"),
                         [](const testing::TestParamInfo<const char*>& info) {
                             std::string n = info.param;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch)))
                                     ch = '_';
                             return n;
                         });

TEST(Contacts, MakeHumanStandsAlongZ)
{
    // MakeHuman's rest pose and motion stand along +Z; the zombie walk's root is at z = 9.3
    // (decimetres) and its feet on z = 0.
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("makehuman_zombieWalk1.bvh"))).clip;
    const BalanceSettings settings = defaults(clip);
    EXPECT_EQ(settings.upAxis, 2);
    EXPECT_NEAR(settings.gravity, 9.81 * bodyHeight(clip.skeleton) / 1.75, 1e-9); // ~ 92 dm/s^2
    EXPECT_NEAR(centimetresPerUnit(clip.skeleton), 175.0 / bodyHeight(clip.skeleton), 1e-12);
    const Poses poses = computePoses(clip, true);
    const GroundContacts c = detectContacts(clip.skeleton, poses, clip.motion.frameTime(), settings.contactSettings());
    double lowest = INFINITY;
    for (int f = 0; f < poses.frameCount; ++f)
        for (size_t i = 0; i < c.points.ids.size(); ++i)
            lowest = std::min(lowest, c.sole(f, i).z());
    EXPECT_NEAR(c.groundLevel, 0.0, 0.01 * bodyHeight(clip.skeleton));
    EXPECT_GE(c.groundLevel, lowest);
    int touching = 0;
    for (const auto& frame : c.frames)
        touching += !frame.empty();
    EXPECT_GT(touching, poses.frameCount / 2);
}
