#include "libevo/motion/motion.h"

#include <gtest/gtest.h>

using namespace evo;

namespace {
Joint joint(const char* name, int parent, Eigen::Vector3d offset, std::vector<Channel> channels = {})
{
    Joint j;
    j.name = QString::fromLatin1(name);
    j.parent = parent;
    j.offset = offset;
    j.channels = std::move(channels);
    return j;
}
} // namespace

TEST(Skeleton, ChannelIndicesFollowJointOrder)
{
    Skeleton s;
    s.addJoint(joint("Hips", -1, {0, 0, 0}, {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                            Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
    s.addJoint(joint("Spine", 0, {0, 10, 0}, {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
    s.addJoint(joint("Leg", 0, {2, -5, 0}, {Channel::Xrotation}));
    EXPECT_EQ(s.channelCount(), 10);
    EXPECT_EQ(s.firstChannel(1), 6);
    EXPECT_EQ(s.firstChannel(2), 9);
    EXPECT_EQ(s.findJoint(u"Leg"), 2);
    EXPECT_EQ(s.findJoint(u"leg"), -1);
    EXPECT_EQ(s.children(0), (std::vector<int>{1, 2}));
    EXPECT_TRUE(s.validate().ok());
}

TEST(Skeleton, RestSizeIsTheLargestExtentIncludingEndSites)
{
    Skeleton s;
    s.addJoint(joint("Hips", -1, {100, 100, 100}));
    s.addJoint(joint("Spine", 0, {0, 10, 0}));
    Joint leg = joint("Leg", 0, {3, -80, 0});
    leg.endSite = Eigen::Vector3d(0, -15, 4);
    s.addJoint(leg);
    EXPECT_DOUBLE_EQ(s.restSize(), 105.0); // y from 5 to 110
}

TEST(Skeleton, ValidateNamesTheJointThatBreaksAnInvariant)
{
    Skeleton notPreOrder;
    notPreOrder.addJoint(joint("A", -1, {0, 0, 0}));
    notPreOrder.addJoint(joint("B", 0, {0, 0, 0}));
    notPreOrder.addJoint(joint("C", 0, {0, 0, 0}));
    notPreOrder.addJoint(joint("D", 1, {0, 0, 0})); // B's subtree is not contiguous
    EXPECT_EQ(notPreOrder.validate().error().message, QStringLiteral("joint \"D\" breaks depth-first order"));

    Skeleton twice;
    twice.addJoint(joint("A", -1, {0, 0, 0}, {Channel::Xrotation, Channel::Xrotation}));
    EXPECT_EQ(twice.validate().error().message, QStringLiteral("joint \"A\" lists Xrotation twice"));

    Skeleton nan;
    nan.addJoint(joint("A", -1, {0, NAN, 0}));
    EXPECT_EQ(nan.validate().error().message, QStringLiteral("joint \"A\" has a non-finite offset"));

    Skeleton twoRoots;
    twoRoots.addJoint(joint("A", -1, {0, 0, 0}));
    twoRoots.addJoint(joint("B", -1, {0, 0, 0}));
    EXPECT_EQ(twoRoots.validate().error().message, QStringLiteral("joint \"B\" has no parent before it"));
}

TEST(Clip, ValidateRejectsNonFiniteValuesAndBadFrameTimes)
{
    Clip clip;
    clip.skeleton.addJoint(joint("A", -1, {0, 0, 0}, {Channel::Xrotation, Channel::Yrotation}));
    clip.motion = Motion(2, 3, 1.0 / 30.0);
    EXPECT_TRUE(clip.validate().ok());
    clip.motion.setValue(2, 1, INFINITY);
    EXPECT_EQ(clip.validate().error().message, QStringLiteral("frame 2, channel 1 is not a finite number"));
    clip.motion.setValue(2, 1, 0.0);
    clip.motion.setFrameTime(0.0);
    EXPECT_EQ(clip.validate().error().message, QStringLiteral("the frame time 0 is not a positive number"));
}

TEST(Motion, EqualityIsAboutTheValuesNotTheConstructor)
{
    Motion zeros(3, 2, 0.5); // 2 frames of 3 zeros
    const Motion taken(3, 0.5, std::vector<double>(6, 0.0));
    EXPECT_EQ(zeros, taken);
    zeros.setValue(1, 2, 1e-12);
    EXPECT_NE(zeros, taken);
    EXPECT_NE(Motion(3, 0.25, std::vector<double>(6, 0.0)), taken); // frame time counts
    EXPECT_NE(Motion(2, 0.5, std::vector<double>(6, 0.0)), taken);  // so does the layout
    EXPECT_NE(Motion(0, 4, 0.5), Motion(0, 5, 0.5));                 // and, without channels, the frame count
}
