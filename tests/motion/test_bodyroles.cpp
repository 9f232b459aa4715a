// Body roles found by shape, on every real clip: the roles a careful reader of each file
// names (checked against SOURCES.md and the joints' positions), the same roles with every
// joint renamed, and a clear "other" for what is not a body.

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/massmodel.h"
#include "libevo/motion/forwardkinematics.h"

#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace evo {
namespace {

struct RolesCase {
    const char* label;
    const char* path; // a shared motion's name, or absolute
    const char* take; // empty: the first
    BodyKind kind;
    const char* up;
    const char* forward;
    // Expected joints, by name: pelvis, head, leftUpperArm, leftForearm, leftHand, leftThigh,
    // leftShin, leftFoot, leftToe (empty: none), rightThigh. For a quadruped the arm entries
    // name the left fore leg's thigh, shin and foot.
    const char* joints[10];
    double height; // the rest pose's extent along up (bodyHeight()), file units; 0: not a standing rest pose
};

QString nameOf(const Skeleton& s, int joint) { return joint >= 0 ? s.joint(joint).name : QString(); }

std::vector<QString> rolesOf(const BodyRoles& r, const Skeleton& s)
{
    if (r.kind == BodyKind::Quadruped)
        return {nameOf(s, r.pelvis), nameOf(s, r.head), nameOf(s, r.foreLegs[0].thigh), nameOf(s, r.foreLegs[0].shin),
                nameOf(s, r.foreLegs[0].foot), nameOf(s, r.legs[0].thigh), nameOf(s, r.legs[0].shin),
                nameOf(s, r.legs[0].foot), nameOf(s, r.legs[0].toe), nameOf(s, r.legs[1].thigh)};
    return {nameOf(s, r.pelvis), nameOf(s, r.head), nameOf(s, r.arms[0].upperArm), nameOf(s, r.arms[0].forearm),
            nameOf(s, r.arms[0].hand), nameOf(s, r.legs[0].thigh), nameOf(s, r.legs[0].shin),
            nameOf(s, r.legs[0].foot), nameOf(s, r.legs[0].toe), nameOf(s, r.legs[1].thigh)};
}

class Roles : public testing::TestWithParam<RolesCase> {};

TEST_P(Roles, FoundByShape)
{
    const RolesCase& c = GetParam();
    const LoadedClip loaded = test::loadOrFail(test::motionPath(QString::fromLatin1(c.path)), QString::fromLatin1(c.take));
    const Clip& clip = loaded.clip;
    const BodyRoles roles = findBodyRoles(clip);
    ASSERT_EQ(roles.kind, c.kind) << roles.note.toStdString();
    EXPECT_EQ(roles.up.name(), QLatin1String(c.up));
    EXPECT_EQ(roles.forward.name(), QLatin1String(c.forward));
    // Walking, the body stands within 10 % of its rest height (knees and back bend a little).
    if (c.height > 0)
        EXPECT_NEAR(roles.height, c.height, 0.1 * c.height);
    const std::vector<QString> found = rolesOf(roles, clip.skeleton);
    for (size_t i = 0; i < found.size(); ++i)
        EXPECT_EQ(found[i], QLatin1String(c.joints[i])) << "role " << i;
    // Left is left: the left thigh stands on the up × forward side in the first frame.
    const Poses poses = computePoses(clip);
    const Eigen::Vector3d left = roles.up.vector().cross(roles.forward.vector());
    EXPECT_GT((poses.position(0, roles.legs[0].thigh) - poses.position(0, roles.legs[1].thigh)).dot(left), 0.0);
}

TEST_P(Roles, NamesAreNotTheRule)
{
    const RolesCase& c = GetParam();
    const LoadedClip loaded = test::loadOrFail(test::motionPath(QString::fromLatin1(c.path)), QString::fromLatin1(c.take));
    Clip renamed = loaded.clip;
    Skeleton s;
    for (int j = 0; j < renamed.skeleton.jointCount(); ++j) {
        Joint joint = renamed.skeleton.joint(j);
        joint.name = QStringLiteral("j%1").arg(j, 3, 10, QLatin1Char('0'));
        s.addJoint(std::move(joint));
    }
    renamed.skeleton = s;
    EXPECT_EQ(findBodyRoles(renamed), findBodyRoles(loaded.clip));
}

TEST_P(Roles, PartsAndMassFollowTheRoles)
{
    const RolesCase& c = GetParam();
    const LoadedClip loaded = test::loadOrFail(test::motionPath(QString::fromLatin1(c.path)), QString::fromLatin1(c.take));
    const Skeleton& s = loaded.clip.skeleton;
    const BodyRoles roles = findBodyRoles(loaded.clip);
    const std::vector<JointPart> parts = bodyParts(s, roles);
    const Side sides[2] = {Side::Left, Side::Right};
    for (int k = 0; k < 2; ++k) {
        for (const BodyRoles::Leg& leg : {roles.legs[k], roles.foreLegs[k]}) {
            if (leg.thigh < 0)
                continue;
            EXPECT_EQ(parts[size_t(leg.thigh)], (JointPart{BodyPart::Thigh, sides[k]}));
            EXPECT_EQ(parts[size_t(leg.shin)], (JointPart{BodyPart::Shank, sides[k]}));
            EXPECT_EQ(parts[size_t(leg.foot)], (JointPart{BodyPart::Foot, sides[k]}));
            if (leg.toe >= 0)
                EXPECT_EQ(parts[size_t(leg.toe)], (JointPart{BodyPart::Toe, sides[k]}));
        }
        if (roles.arms[k].hand >= 0)
            EXPECT_EQ(parts[size_t(roles.arms[k].hand)], (JointPart{BodyPart::Hand, sides[k]}));
    }
    EXPECT_EQ(parts[size_t(roles.pelvis)].part, BodyPart::LowerTrunk);
    EXPECT_EQ(parts[size_t(roles.head)].part, BodyPart::Head);
    // de Leva's segments on every body: 16 point masses on a biped with hands, summing to 1.
    const MassModel mass = massModel(s, roles);
    EXPECT_TRUE(mass.anthropometric);
    double sum = 0.0;
    for (const Segment& seg : mass.segments)
        sum += seg.mass;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (roles.kind == BodyKind::Biped && roles.arms[0].hand >= 0 && roles.arms[1].hand >= 0)
        EXPECT_EQ(mass.segments.size(), 16u);
}

const RolesCase kCases[] = {
    {"sample", EVO_SAMPLE_DIR "/walk.bvh", "", BodyKind::Biped, "+Y", "+Z",
     {"Hips", "Head", "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg"}, 0},
    {"cmu_02_01", "cmu_02_01_walk.bvh", "", BodyKind::Biped, "+Y", "+Z",
     {"Hips", "Head", "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg"}, 0},
    {"cmu_01_01", "cmu_01_01_long.bvh", "", BodyKind::Biped, "+Y", "+Z",
     {"Hips", "Head", "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg"}, 0},
    {"mass_walk", "mass_walk.bvh", "", BodyKind::Biped, "+Y", "+Z",
     {"Character1_Hips", "Character1_Head", "Character1_LeftArm", "Character1_LeftForeArm", "Character1_LeftHand",
      "Character1_LeftUpLeg", "Character1_LeftLeg", "Character1_LeftFoot", "Character1_LeftToeBase", "Character1_RightUpLeg"}, 0},
    {"mass_run", "mass_run.bvh", "", BodyKind::Biped, "+Y", "+Z",
     {"Character1_Hips", "Character1_Head", "Character1_LeftArm", "Character1_LeftForeArm", "Character1_LeftHand",
      "Character1_LeftUpLeg", "Character1_LeftLeg", "Character1_LeftFoot", "Character1_LeftToeBase", "Character1_RightUpLeg"}, 0},
    {"makehuman_walk1", "makehuman_walk1.bvh", "", BodyKind::Biped, "+Z", "-Y",
     {"Root", "Head", "UpArm_L", "LoArm_L", "Hand_L", "UpLeg_L", "LoLeg_L", "Foot_L", "Toe_L", "UpLeg_R"}, 0},
    {"makehuman_zombieWalk1", "makehuman_zombieWalk1.bvh", "", BodyKind::Biped, "+Z", "-Y",
     {"Root", "Head", "UpArm_L", "LoArm_L", "Hand_L", "UpLeg_L", "LoLeg_L", "Foot_L", "Toe_L", "UpLeg_R"}, 0},
    {"cmu_07_01_fbx", "cmu_07_01_walk_blender.fbx", "", BodyKind::Biped, "+Y", "+Z",
     {"Hips", "Head", "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "RightUpLeg"}, 0},
    {"kenney_maya_fbx", "ufbx_maya_kenney_character_7700_binary.fbx", "", BodyKind::Biped, "+Y", "+Z",
     {"Hips", "Head", "LeftArm", "LeftForeArm", "LeftHand", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToes", "RightUpLeg"}, 0},
    {"fox", "khronos_fox.glb", "", BodyKind::Quadruped, "+Y", "+Z",
     {"b_Hip_01", "b_Head_05", "b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011", "b_LeftLeg01_015",
      "b_LeftLeg02_016", "b_LeftFoot01_017", "b_LeftFoot02_018", "b_RightLeg01_019"}, 0},
    {"fox_walk", "khronos_fox.glb", "Walk", BodyKind::Quadruped, "+Y", "+Z",
     {"b_Hip_01", "b_Head_05", "b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011", "b_LeftLeg01_015",
      "b_LeftLeg02_016", "b_LeftFoot01_017", "b_LeftFoot02_018", "b_RightLeg01_019"}, 0},
    {"fox_run", "khronos_fox.glb", "Run", BodyKind::Quadruped, "+Y", "+Z",
     {"b_Hip_01", "b_Head_05", "b_LeftUpperArm_09", "b_LeftForeArm_010", "b_LeftHand_011", "b_LeftLeg01_015",
      "b_LeftLeg02_016", "b_LeftFoot01_017", "b_LeftFoot02_018", "b_RightLeg01_019"}, 0},
};

INSTANTIATE_TEST_SUITE_P(Files, Roles, testing::ValuesIn(kCases), test::labelName<RolesCase>);

TEST(Roles, TwoBoneChainsAreOther)
{
    // assimp's test file: an armature with two straight chains of seven bones.
    const LoadedClip loaded = test::loadOrFail(test::sharedMotion(QStringLiteral("assimp_animation_with_skeleton.fbx")));
    const BodyRoles roles = findBodyRoles(loaded.clip);
    EXPECT_EQ(roles.kind, BodyKind::Other);
    EXPECT_FALSE(roles.note.isEmpty());
    ASSERT_GE(roles.chains.size(), 2u);
    EXPECT_EQ(roles.chains[0].size(), 7u);
    EXPECT_EQ(roles.chains[1].size(), 7u);
    EXPECT_EQ(roles.pelvis, -1);
    EXPECT_EQ(roles.legs[0].foot, -1);
}

TEST(Roles, FourJointChainIsOther)
{
    Skeleton s;
    for (int j = 0; j < 4; ++j) {
        Joint joint;
        joint.name = QStringLiteral("LeftUpLeg%1").arg(j); // names alone make no body
        joint.parent = j - 1;
        joint.offset = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, -10, 0);
        joint.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
        s.addJoint(joint);
    }
    const BodyRoles roles = findBodyRoles(s);
    EXPECT_EQ(roles.kind, BodyKind::Other);
    ASSERT_EQ(roles.chains.size(), 1u);
    EXPECT_EQ(roles.chains[0], (std::vector<int>{0, 1, 2, 3}));
    EXPECT_NEAR(roles.height, 30.0, 1e-9);
}

TEST(Roles, RestPoseOfBvhAgreesWithItsFrames)
{
    // BVH rest poses stand: the skeleton alone gives the same roles as the clip's frames.
    for (const char* file : {"cmu_02_01_walk.bvh", "mass_walk.bvh", "makehuman_walk1.bvh"}) {
        const LoadedClip loaded = test::loadOrFail(test::sharedMotion(QLatin1String(file)));
        const BodyRoles fromFrames = findBodyRoles(loaded.clip);
        const BodyRoles fromRest = findBodyRoles(loaded.clip.skeleton);
        EXPECT_EQ(fromRest.kind, fromFrames.kind) << file;
        EXPECT_EQ(fromRest.up, fromFrames.up) << file;
        EXPECT_EQ(fromRest.legs[0], fromFrames.legs[0]) << file;
        EXPECT_EQ(fromRest.arms[1], fromFrames.arms[1]) << file;
        EXPECT_EQ(fromRest.spine, fromFrames.spine) << file;
    }
}

} // namespace
} // namespace evo
