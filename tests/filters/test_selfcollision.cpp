#include "libevo/filters/selfcollision.h"

#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace evo;

namespace {

Clip sampleWalk()
{
    return test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
}

// Adds `degrees` to one rotation channel of a joint, in every frame or only in `onlyFrame`.
void addRotation(Clip& clip, const QString& jointName, Channel channel, double degrees, int onlyFrame = -1)
{
    const int joint = clip.skeleton.findJoint(jointName);
    ASSERT_GE(joint, 0) << qPrintable(jointName);
    const auto& channels = clip.skeleton.joint(joint).channels;
    const auto it = std::find(channels.begin(), channels.end(), channel);
    ASSERT_NE(it, channels.end());
    const int column = clip.skeleton.firstChannel(joint) + int(it - channels.begin());
    for (int f = 0; f < clip.motion.frameCount(); ++f)
        if (onlyFrame < 0 || f == onlyFrame)
            clip.motion.setValue(f, column, clip.motion.value(f, column) + degrees);
}

// The bone start → end (end empty: the start joint's End Site), or -1.
int boneIndex(const SelfCollisionModel& model, const Skeleton& skeleton, const QString& start, const QString& end = {})
{
    const auto& bones = model.bones();
    for (size_t i = 0; i < bones.size(); ++i) {
        const bool endMatches = end.isEmpty() ? bones[i].end < 0
                                              : bones[i].end >= 0 && skeleton.joint(bones[i].end).name == end;
        if (skeleton.joint(bones[i].start).name == start && endMatches)
            return int(i);
    }
    return -1;
}

bool contains(const std::vector<std::pair<int, int>>& pairs, int a, int b)
{
    return std::find(pairs.begin(), pairs.end(), std::pair{std::min(a, b), std::max(a, b)}) != pairs.end();
}

bool isLeg(const QString& boneName, const char* side)
{
    const QString s = QLatin1String(side);
    return boneName.startsWith(s + QLatin1String("UpLeg")) || boneName.startsWith(s + QLatin1String("Leg"))
           || boneName.startsWith(s + QLatin1String("Foot")) || boneName.startsWith(s + QLatin1String("ToeBase"));
}

// The sample walk with the left hip turned 30° inward about the forward (z) axis: the left
// leg swings across the right one.
Clip crossedLegs()
{
    Clip clip = sampleWalk();
    addRotation(clip, QStringLiteral("LeftUpLeg"), Channel::Zrotation, -30.0);
    return clip;
}

} // namespace

// The tolerance is cm³ of overlap a variant adds over its input in the worst tenth of the
// frames: the same for any body size, frame rate and clip length.
TEST(SelfCollision, DefaultToleranceIsCubicCentimetresForAnyClip)
{
    const Clip clip = sampleWalk();
    const Skeleton& s = clip.skeleton;
    EXPECT_EQ(defaultCollisionSettings(s, 1.0 / 30, 32).tolerance, kCollisionToleranceCm3);
    EXPECT_EQ(defaultCollisionSettings(s, 1.0 / 120, 128).tolerance, kCollisionToleranceCm3);
    EXPECT_EQ(defaultCollisionSettings(s, 1.0 / 30, 600).tolerance, kCollisionToleranceCm3);
    EXPECT_EQ(defaultCollisionSettings(s, 0.0, 0).tolerance, kCollisionToleranceCm3);
    EXPECT_EQ(kCollisionToleranceCm3, 50.0);
    EXPECT_TRUE(defaultCollisionSettings(s, 1.0 / 30, 32).enabled);
}

// One box per bone, from joint to joint, thickness by body part (see selfcollision.h).
TEST(SelfCollision, BoxesSpanTheBonesWithPartThickness)
{
    const Clip clip = sampleWalk();
    const Poses poses = computePoses(clip, true);
    const auto model = SelfCollisionModel::prepare(clip.skeleton, poses);
    ASSERT_EQ(model.bones().size(), 25u); // 20 joint → child bones and 5 End Sites

    const Skeleton& s = clip.skeleton;
    const double size = 178.0;
    struct Expected { const char* start; const char* end; double half; };
    const Expected expected[] = {
        {"Spine", "Chest", 0.05 * size},           // trunk: 8.9 cm whatever the length
        {"Hips", "LeftUpLeg", 0.05 * size},        // pelvis, named by its start joint
        {"Head", "", 0.45 * 18.0},                 // head: 8.1
        {"Neck", "Head", 0.025 * size},            // neck: 4.45
        {"LeftShoulder", "LeftArm", 0.25 * 12.0},  // collar bone: 3
        {"LeftArm", "LeftForeArm", 0.12 * 30.0},   // upper arm: 3.6
        {"LeftHand", "", 0.15 * 18.0},             // hand: 2.7
        {"LeftUpLeg", "LeftLeg", 0.10 * 42.0},     // thigh: 4.2
        {"LeftToeBase", "", 0.2 * 6.0},            // toe: 1.2, above the floor 0.005 S = 0.89
    };
    for (const Expected& e : expected) {
        const int b = boneIndex(model, s, QLatin1String(e.start), QLatin1String(e.end));
        ASSERT_GE(b, 0) << e.start;
        EXPECT_NEAR(model.bones()[size_t(b)].halfThickness, e.half, 1e-12) << e.start;
    }

    // The thigh's box in frame 7: centred between hip and knee, first axis along the bone.
    const int thigh = boneIndex(model, s, QStringLiteral("LeftUpLeg"), QStringLiteral("LeftLeg"));
    const Eigen::Vector3d hip = poses.position(7, s.findJoint(u"LeftUpLeg"));
    const Eigen::Vector3d knee = poses.position(7, s.findJoint(u"LeftLeg"));
    const Obb box = model.boxAt(poses, 7, thigh);
    EXPECT_LT((box.centre - 0.5 * (hip + knee)).norm(), 1e-9);
    EXPECT_LT((box.axes.col(0) - (knee - hip).normalized()).norm(), 1e-12);
    EXPECT_LT((box.axes.transpose() * box.axes - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_LT((box.halfExtents - Eigen::Vector3d(21.0, 4.2, 4.2)).norm(), 1e-9);
}

// CMU joints with OFFSET 0 0 0 (Hips → LHipJoint, LeftHand → LThumb, …) give no box, and
// the bones on either side of one meet at a single joint.
TEST(SelfCollision, ZeroLengthBonesGetNoBoxAndJoinTheirNeighbours)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    ASSERT_EQ(clip.skeleton.jointCount(), 31);
    const auto model = SelfCollisionModel::prepare(clip.skeleton, computePoses(clip, true));
    // 30 joint → child bones + 7 End Sites, less the 10 zero offsets below the root.
    EXPECT_EQ(model.bones().size(), 27u);
    for (const auto& bone : model.bones())
        EXPECT_GT(bone.length, 1e-3);
    // The 0.66-unit index finger (0.15 · L = 0.10) is raised to the floor 0.005 · S.
    const int finger = boneIndex(model, clip.skeleton, QStringLiteral("LeftFingerBase"), QStringLiteral("LeftHandIndex1"));
    ASSERT_GE(finger, 0);
    EXPECT_NEAR(model.bones()[size_t(finger)].halfThickness, 0.005 * clip.skeleton.restSize(), 1e-12);
    const Skeleton& s = clip.skeleton;
    const int forearm = boneIndex(model, s, QStringLiteral("LeftForeArm"), QStringLiteral("LeftHand"));
    const int index = boneIndex(model, s, QStringLiteral("LeftFingerBase"), QStringLiteral("LeftHandIndex1"));
    const int thumb = boneIndex(model, s, QStringLiteral("LThumb"));
    const int upperArm = boneIndex(model, s, QStringLiteral("LeftArm"), QStringLiteral("LeftForeArm"));
    const int collar = boneIndex(model, s, QStringLiteral("LeftShoulder"), QStringLiteral("LeftArm"));
    ASSERT_TRUE(forearm >= 0 && index >= 0 && thumb >= 0 && upperArm >= 0 && collar >= 0);
    // Finger and thumb start at LeftHand through zero-length bones: siblings of each other
    // and children of the forearm.
    const auto untested = [&](int a, int b) { return !contains(model.pairs(), a, b) && !contains(model.inputCollisions(), a, b); };
    EXPECT_TRUE(untested(index, thumb));
    EXPECT_TRUE(untested(forearm, thumb));
    EXPECT_TRUE(untested(upperArm, thumb)); // one bone (the forearm) between them
    EXPECT_FALSE(untested(collar, thumb));  // two bones between them
}

TEST(SelfCollision, PairsSkipNearLinksAndTrunkPairs)
{
    const Clip clip = sampleWalk();
    const Skeleton& s = clip.skeleton;
    const auto model = SelfCollisionModel::prepare(s, computePoses(clip, true));
    // Of the C(25, 2) = 300 pairs, 59 are within 2 links and 6 more join two trunk bones
    // (counted by hand from the hierarchy); none collides in the sample walk itself.
    EXPECT_EQ(model.pairs().size(), 235u);
    EXPECT_TRUE(model.inputCollisions().empty());

    auto bone = [&](const char* start, const char* end = "") {
        return boneIndex(model, s, QLatin1String(start), QLatin1String(end));
    };
    const auto& pairs = model.pairs();
    EXPECT_FALSE(contains(pairs, bone("LeftArm", "LeftForeArm"), bone("LeftForeArm", "LeftHand"))); // parent/child
    EXPECT_FALSE(contains(pairs, bone("LeftArm", "LeftForeArm"), bone("LeftHand")));                 // one between
    EXPECT_FALSE(contains(pairs, bone("LeftUpLeg", "LeftLeg"), bone("Hips", "RightUpLeg")));         // one between
    EXPECT_FALSE(contains(pairs, bone("Hips", "Spine"), bone("Chest", "Neck")));                    // trunk–trunk
    EXPECT_TRUE(contains(pairs, bone("LeftShoulder", "LeftArm"), bone("LeftHand")));                // two between
    EXPECT_TRUE(contains(pairs, bone("LeftUpLeg", "LeftLeg"), bone("RightUpLeg", "RightLeg")));      // thighs
    EXPECT_TRUE(contains(pairs, bone("LeftLeg", "LeftFoot"), bone("RightLeg", "RightFoot")));        // shins
    EXPECT_TRUE(contains(pairs, bone("LeftHand"), bone("LeftUpLeg", "LeftLeg")));                   // hand, thigh
    EXPECT_TRUE(contains(pairs, bone("LeftForeArm", "LeftHand"), bone("Spine", "Chest")));           // forearm, trunk
}

// Every real clip passes against a model prepared from itself: its own frames give exactly 0.
TEST(SelfCollision, InputClipsGiveZero)
{
    QStringList files = test::sharedMotions({QStringLiteral("bvh")});
    files.prepend(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"));
    for (const QString& file : files) {
        const Clip clip = test::loadOrFail(file).clip;
        const Poses poses = computePoses(clip, true);
        const auto model = SelfCollisionModel::prepare(clip.skeleton, poses);
        // MASS's *_RIGMESH helper bones get no boxes: 192 pairs there, 235 to 435 elsewhere.
        EXPECT_GT(model.pairs().size(), 190u) << qPrintable(file);
        const auto result = model.evaluate(
            poses, defaultCollisionSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount()));
        EXPECT_EQ(result.volume, 0.0) << qPrintable(file);
        EXPECT_EQ(result.collidingFrames, 0) << qPrintable(file);
        EXPECT_TRUE(result.pass) << qPrintable(file);
        EXPECT_TRUE(result.worstPair.empty()) << qPrintable(file);
    }
}

// Folding the left elbow 150° lays the forearm's box into the upper arm's (and the hand
// next to it) in every frame, yet they are adjacent links: no collision.
TEST(SelfCollision, AdjacentLinksNeverCount)
{
    const Clip walk = sampleWalk();
    const auto model = SelfCollisionModel::prepare(walk.skeleton, computePoses(walk, true));
    Clip folded = walk;
    addRotation(folded, QStringLiteral("LeftForeArm"), Channel::Zrotation, 150.0);
    const Poses poses = computePoses(folded, true);

    const int upperArm = boneIndex(model, walk.skeleton, QStringLiteral("LeftArm"), QStringLiteral("LeftForeArm"));
    const int forearm = boneIndex(model, walk.skeleton, QStringLiteral("LeftForeArm"), QStringLiteral("LeftHand"));
    double least = std::numeric_limits<double>::infinity();
    for (int f = 0; f < poses.frameCount; ++f)
        least = std::min(least, intersectionVolume(model.boxAt(poses, f, upperArm), model.boxAt(poses, f, forearm)));
    EXPECT_GT(least, 100.0); // cm³: the boxes really do overlap, by ~190 cm³ per frame

    const auto result = model.evaluate(poses, defaultCollisionSettings(walk.skeleton, walk.motion.frameTime(), 32));
    EXPECT_EQ(result.volume, 0.0);
    EXPECT_TRUE(result.pass);
}

// Crossing the legs of the real walk: thighs and shins pass through each other.
TEST(SelfCollision, CrossedLegsCollideAndFail)
{
    const Clip walk = sampleWalk();
    const Poses original = computePoses(walk, true);
    const auto model = SelfCollisionModel::prepare(walk.skeleton, original);
    const auto settings = defaultCollisionSettings(walk.skeleton, walk.motion.frameTime(), walk.motion.frameCount());
    ASSERT_EQ(settings.tolerance, kCollisionToleranceCm3); // cm³, whatever the clip

    const CollisionResult before = model.evaluate(original, settings);
    EXPECT_EQ(before.volume, 0.0);
    EXPECT_TRUE(before.pass);

    const CollisionResult after = model.evaluate(computePoses(crossedLegs(), true), settings);
    // About 3,100 cm³ over 11 of the 32 frames (a mean of 97 cm³ per frame; 175 cm tall, so
    // file units are cm): the legs cross while they pass each other.
    double sum = 0.0;
    for (double v : after.frameVolume)
        sum += v;
    EXPECT_NEAR(sum, 3100.0, 150.0);
    // The score, the 90th percentile of the frames, is what the worst tenth adds.
    EXPECT_NEAR(after.volume, 264.5, 1.0);
    EXPECT_GT(after.volume, 4.0 * settings.tolerance);
    ASSERT_EQ(after.worstPairVolume.size(), after.worstPair.size());
    EXPECT_GT(after.worstPairVolume[0], 0.3 * after.volume);
    EXPECT_FALSE(after.pass);
    EXPECT_GE(after.collidingFrames, 8);
    EXPECT_LT(after.collidingFrames, 32); // at full stride the legs are apart
    ASSERT_FALSE(after.worstPair.empty());
    // Only left leg against right leg, the thighs worst.
    for (const auto& [a, b] : after.worstPair) {
        const QString na = model.boneName(a), nb = model.boneName(b);
        EXPECT_TRUE((isLeg(na, "Left") && isLeg(nb, "Right")) || (isLeg(na, "Right") && isLeg(nb, "Left")))
            << qPrintable(na + QLatin1String(" / ") + nb);
    }
    EXPECT_EQ(model.boneName(after.worstPair[0].first), QStringLiteral("LeftUpLeg\u2192LeftLeg"));
    EXPECT_EQ(model.boneName(after.worstPair[0].second), QStringLiteral("RightUpLeg\u2192RightLeg"));

    // Disabled: not tested, passes.
    CollisionSettings off = settings;
    off.enabled = false;
    const CollisionResult skipped = model.evaluate(computePoses(crossedLegs(), true), off);
    EXPECT_EQ(skipped.volume, 0.0);
    EXPECT_TRUE(skipped.pass);
}

// Overlap the input has is a design artefact (seed 1), subtracted per pair and frame: prepared
// from the crossed-legs clip, that clip gives 0 — but a pair the input touches in one frame
// gets no free pass for the others (issue 12).
TEST(SelfCollision, InputOverlapIsSubtractedPerPairAndFrame)
{
    const Clip walk = sampleWalk();
    const Clip crossed = crossedLegs();
    const Poses crossedPoses = computePoses(crossed, true);
    const auto settings = defaultCollisionSettings(walk.skeleton, walk.motion.frameTime(), walk.motion.frameCount());

    const auto fromWalk = SelfCollisionModel::prepare(walk.skeleton, computePoses(walk, true));
    const CollisionResult flagged = fromWalk.evaluate(crossedPoses, settings);
    ASSERT_GT(flagged.volume, 0.0);

    const auto fromCrossed = SelfCollisionModel::prepare(crossed.skeleton, crossedPoses);
    for (const auto& [a, b] : flagged.worstPair) // every colliding pair was recognised…
        EXPECT_TRUE(contains(fromCrossed.inputCollisions(), a, b)) << qPrintable(fromCrossed.boneName(a));
    EXPECT_EQ(fromCrossed.evaluate(crossedPoses, settings).volume, 0.0); // …and adds nothing over itself
    EXPECT_TRUE(fromCrossed.evaluate(crossedPoses, settings).pass);
    // Every pair is still tested: the original walk (less overlap everywhere) gives 0 too.
    EXPECT_EQ(fromCrossed.pairs().size(), fromWalk.pairs().size());
    EXPECT_EQ(fromCrossed.evaluate(computePoses(walk, true), settings).volume, 0.0);
    // Without the reference the same model gives the absolute figures.
    EXPECT_EQ(fromCrossed.withoutReference().evaluate(crossedPoses, settings).volume, flagged.volume);

    // One crossed frame in the input: the thigh pair's overlap in that frame is the input's,
    // and every other frame of the crossed clip still counts.
    Clip once = walk;
    int worstFrame = -1;
    double worst = 0.0;
    const int leftThigh = boneIndex(fromWalk, walk.skeleton, QStringLiteral("LeftUpLeg"), QStringLiteral("LeftLeg"));
    const int rightThigh = boneIndex(fromWalk, walk.skeleton, QStringLiteral("RightUpLeg"), QStringLiteral("RightLeg"));
    for (int f = 0; f < crossedPoses.frameCount; ++f) {
        const double v = intersectionVolume(fromWalk.boxAt(crossedPoses, f, leftThigh), fromWalk.boxAt(crossedPoses, f, rightThigh));
        if (v > worst) {
            worst = v;
            worstFrame = f;
        }
    }
    ASSERT_GE(worstFrame, 0);
    addRotation(once, QStringLiteral("LeftUpLeg"), Channel::Zrotation, -30.0, worstFrame);
    const auto fromOnce = SelfCollisionModel::prepare(once.skeleton, computePoses(once, true));
    EXPECT_TRUE(contains(fromOnce.inputCollisions(), leftThigh, rightThigh));
    EXPECT_TRUE(contains(fromOnce.pairs(), leftThigh, rightThigh));
    EXPECT_EQ(fromOnce.evaluate(computePoses(once, true), settings).volume, 0.0);
    const CollisionResult again = fromOnce.evaluate(crossedPoses, settings);
    EXPECT_FALSE(again.pass);
    EXPECT_GT(again.volume, 0.5 * flagged.volume);
    EXPECT_LT(again.volume, flagged.volume);
    double otherFrames = 0.0;
    for (int f = 0; f < crossedPoses.frameCount; ++f)
        if (f != worstFrame)
            otherFrames += std::abs(again.frameVolume[size_t(f)] - flagged.frameVolume[size_t(f)]);
    EXPECT_EQ(otherFrames, 0.0); // only the frame the input itself crosses is forgiven
}

TEST(SelfCollision, PosesOfAnotherSkeletonFail)
{
    const Clip walk = sampleWalk();
    const auto model = SelfCollisionModel::prepare(walk.skeleton, computePoses(walk, true));
    const Clip cmu = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    const CollisionResult result = model.evaluate(computePoses(cmu, true), CollisionSettings{true, 1e9});
    EXPECT_TRUE(std::isinf(result.volume));
    EXPECT_FALSE(result.pass);
    // An empty model tests nothing.
    EXPECT_TRUE(SelfCollisionModel().evaluate(computePoses(cmu, true), CollisionSettings{}).pass);
}
