#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

using namespace evo;

namespace {

constexpr double kTol = 1e-12;

// A root with 6 channels, a child B at (1, 2, 3) with the given rotation channels.
Skeleton twoJoints(std::vector<Channel> childChannels)
{
    Skeleton s;
    Joint root;
    root.name = QStringLiteral("Root");
    root.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    s.addJoint(root);
    Joint child;
    child.name = QStringLiteral("B");
    child.parent = 0;
    child.offset = {1, 2, 3};
    child.channels = std::move(childChannels);
    child.endSite = Eigen::Vector3d(1, 2, 3);
    s.addJoint(child);
    return s;
}

Eigen::Vector3d endSiteOf(const Skeleton& s, const std::vector<double>& frame)
{
    std::vector<Eigen::Vector3d> p(size_t(s.jointCount())), e(size_t(s.jointCount()));
    std::vector<Eigen::Matrix3d> r(size_t(s.jointCount()));
    computeFramePose(s, frame, p, r, e);
    return e[1];
}

struct OrderCase {
    std::vector<Channel> channels;
    double first, second;     // the first two listed angles; the third is 0
    Eigen::Vector3d expected; // R · (1, 2, 3), worked out by hand with 90° turns
};

} // namespace

// With root at the origin, B's End Site is at B + R_B · (1, 2, 3) = (1, 2, 3) + R_B (1, 2, 3).
// Rx90: (x, y, z) → (x, −z, y); Ry90: → (z, y, −x); Rz90: → (−y, x, z).
TEST(ForwardKinematics, EachRotationOrderComposesInListedOrder)
{
    using C = Channel;
    const std::vector<OrderCase> cases{
        {{C::Zrotation, C::Xrotation, C::Yrotation}, 90, 90, {3, 1, 2}},   // Rz(Rx v) = Rz(1,−3,2)
        {{C::Xrotation, C::Zrotation, C::Yrotation}, 90, 90, {-2, -3, 1}}, // Rx(Rz v) = Rx(−2,1,3)
        {{C::Yrotation, C::Xrotation, C::Zrotation}, 90, 90, {2, -3, -1}}, // Ry(Rx v) = Ry(1,−3,2)
        {{C::Xrotation, C::Yrotation, C::Zrotation}, 90, 90, {3, 1, 2}},   // Rx(Ry v) = Rx(3,2,−1)
        {{C::Zrotation, C::Yrotation, C::Xrotation}, 90, 90, {-2, 3, -1}}, // Rz(Ry v) = Rz(3,2,−1)
        {{C::Yrotation, C::Zrotation, C::Xrotation}, 90, 90, {3, 1, 2}},   // Ry(Rz v) = Ry(−2,1,3)
    };
    for (const OrderCase& c : cases) {
        const Skeleton s = twoJoints(c.channels);
        const std::vector<double> frame{0, 0, 0, 0, 0, 0, c.first, c.second, 0};
        const Eigen::Vector3d got = endSiteOf(s, frame);
        EXPECT_LT((got - (Eigen::Vector3d(1, 2, 3) + c.expected)).norm(), kTol)
            << qPrintable(channelName(c.channels[0]) + channelName(c.channels[1]));
    }
}

TEST(ForwardKinematics, RootPositionAndRotationMoveTheChild)
{
    const Skeleton s = twoJoints({Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    // Root at (10, 20, 30) turned 90° about Z: B = root + Rz90 (1, 2, 3) = (10 − 2, 20 + 1, 33).
    const std::vector<double> frame{10, 20, 30, 90, 0, 0, 0, 0, 0};
    std::vector<Eigen::Vector3d> p(2), e(2);
    std::vector<Eigen::Matrix3d> r(2);
    computeFramePose(s, frame, p, r, e);
    EXPECT_LT((p[0] - Eigen::Vector3d(10, 20, 30)).norm(), kTol);
    EXPECT_LT((p[1] - Eigen::Vector3d(8, 21, 33)).norm(), kTol);
    // The child inherits the turn: its End Site (1, 2, 3) also goes to (−2, 1, 3).
    EXPECT_LT((e[1] - Eigen::Vector3d(6, 22, 36)).norm(), kTol);
    EXPECT_TRUE(std::isnan(e[0].x())); // the root has no End Site
}

TEST(ForwardKinematics, PositionChannelsReplaceTheOffsetOnTheirAxesOnly)
{
    // A child with "Xposition Zrotation": x comes from the channel, y and z from OFFSET.
    Skeleton s = twoJoints({Channel::Xposition, Channel::Zrotation});
    const std::vector<double> frame{0, 0, 0, 0, 0, 0, /*Xposition*/ 7, /*Zrotation*/ 90};
    std::vector<Eigen::Vector3d> p(2), e(2);
    std::vector<Eigen::Matrix3d> r(2);
    computeFramePose(s, frame, p, r, e);
    EXPECT_LT((p[1] - Eigen::Vector3d(7, 2, 3)).norm(), kTol);
    EXPECT_LT((e[1] - Eigen::Vector3d(7 - 2, 2 + 1, 3 + 3)).norm(), kTol);
}

TEST(ForwardKinematics, JobMatchesFramePoseAndHonoursTheRange)
{
    Clip clip;
    clip.skeleton = twoJoints({Channel::Zrotation, Channel::Xrotation, Channel::Yrotation});
    clip.motion = Motion(clip.skeleton.channelCount(), 5, 0.1);
    for (int f = 0; f < 5; ++f) {
        for (int c = 0; c < clip.motion.channelCount(); ++c)
            clip.motion.setValue(f, c, f * 10.0 + c);
    }
    Poses poses;
    ForwardKinematicsJob job{&clip.skeleton, &clip.motion, 2, 3, true, &poses};
    ASSERT_TRUE(job.run().ok());
    ASSERT_EQ(poses.frameCount, 3);
    ASSERT_EQ(poses.jointCount, 2);
    std::vector<Eigen::Vector3d> p(2), e(2);
    std::vector<Eigen::Matrix3d> r(2);
    computeFramePose(clip.skeleton, clip.motion.frame(3), p, r, e);
    EXPECT_EQ(poses.position(1, 1), p[1]);
    EXPECT_EQ(poses.rotation(1, 1), r[1]);
    EXPECT_EQ(poses.endSites[1 * 2 + 1], e[1]);

    ForwardKinematicsJob tooLong{&clip.skeleton, &clip.motion, 3, 3, false, &poses};
    EXPECT_EQ(tooLong.validate().error().message,
              QStringLiteral("forward kinematics: the frame range is outside the motion"));
    EXPECT_EQ(poses.frameCount, 3); // an invalid job leaves the output alone

    Motion wrong(4, 1, 0.1);
    ForwardKinematicsJob mismatch{&clip.skeleton, &wrong, 0, -1, false, &poses};
    EXPECT_FALSE(mismatch.run().ok());
}

// Poses of a few chains: exactly the full forward kinematics on those joints and their
// ancestors, on every shared clip (the planted feet read only the legs this way).
TEST(ForwardKinematicsChains, AChainIsExactlyTheFullPoseOnItsJoints)
{
    for (const test::ClipInput& input : test::sharedClipInputs()) {
        SCOPED_TRACE(input.label);
        const Clip clip = test::loadInput(input);
        const int last = clip.skeleton.jointCount() - 1; // a leaf: its chain runs to the root
        const Poses full = computePoses(clip), chain = computeChainPoses(clip.skeleton, clip.motion, {last});
        ASSERT_EQ(chain.frameCount, full.frameCount);
        int checked = 0;
        for (int j = last; j >= 0; j = clip.skeleton.joint(j).parent, ++checked)
            for (int f = 0; f < full.frameCount; ++f) {
                ASSERT_EQ(chain.position(f, j), full.position(f, j));
                ASSERT_EQ(chain.rotation(f, j), full.rotation(f, j));
            }
        EXPECT_GE(checked, 2);
    }
}
