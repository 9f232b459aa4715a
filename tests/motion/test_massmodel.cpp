#include "libevo/motion/bodyparts.h"
#include "libevo/motion/massmodel.h"
#include "tests/support/testdata.h"

#include <QFileInfo>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace evo;

namespace {

struct NameCase {
    const char* name;
    BodyPart part;
    Side side;
};

const NameCase kNames[] = {
    // CMU (cgspeed BVH)
    {"Hips", BodyPart::LowerTrunk, Side::None},
    {"LHipJoint", BodyPart::LowerTrunk, Side::Left},
    {"RHipJoint", BodyPart::LowerTrunk, Side::Right},
    {"LeftUpLeg", BodyPart::Thigh, Side::Left},
    {"LeftLeg", BodyPart::Shank, Side::Left},
    {"RightFoot", BodyPart::Foot, Side::Right},
    {"LeftToeBase", BodyPart::Toe, Side::Left},
    {"LowerBack", BodyPart::LowerTrunk, Side::None},
    {"Spine", BodyPart::MiddleTrunk, Side::None},
    {"Spine1", BodyPart::MiddleTrunk, Side::None},
    {"Neck1", BodyPart::Neck, Side::None},
    {"Head", BodyPart::Head, Side::None},
    {"LeftShoulder", BodyPart::UpperTrunk, Side::Left},
    {"RightArm", BodyPart::UpperArm, Side::Right},
    {"LeftForeArm", BodyPart::ForeArm, Side::Left},
    {"RightHand", BodyPart::Hand, Side::Right},
    {"LeftFingerBase", BodyPart::Hand, Side::Left},
    {"LeftHandIndex1", BodyPart::Hand, Side::Left},
    {"RThumb", BodyPart::Hand, Side::Right},
    {"LFingers", BodyPart::Hand, Side::Left},
    // MakeHuman
    {"Root", BodyPart::Other, Side::None}, // the pelvis by structure only (see below)
    {"UpLeg_L", BodyPart::Thigh, Side::Left},
    {"LoLeg_R", BodyPart::Shank, Side::Right},
    {"Foot_L", BodyPart::Foot, Side::Left},
    {"Toe_R", BodyPart::Toe, Side::Right},
    {"Spine3", BodyPart::UpperTrunk, Side::None},
    {"Clavicle_L", BodyPart::UpperTrunk, Side::Left},
    {"UpArm_R", BodyPart::UpperArm, Side::Right},
    {"LoArm_L", BodyPart::ForeArm, Side::Left},
    {"Hand_R", BodyPart::Hand, Side::Right},
    {"Middle2_L", BodyPart::Hand, Side::Left},
    {"Jaw", BodyPart::Head, Side::None},
    {"Eye_R", BodyPart::Head, Side::Right},
    {"__UpLeg_L", BodyPart::Other, Side::None},
    {"__Clavicle_R", BodyPart::Other, Side::None},
    // HumanIK / MotionBuilder (MASS)
    {"Character1_Hips", BodyPart::LowerTrunk, Side::None},
    {"Character1_LeftUpLeg", BodyPart::Thigh, Side::Left},
    {"Character1_RightToeBase", BodyPart::Toe, Side::Right},
    {"Character1_Spine1", BodyPart::MiddleTrunk, Side::None},
    {"L_Femur_RIGMESH", BodyPart::Other, Side::Left},
    {"Pelvis_RIGMESH", BodyPart::Other, Side::None},
    // Mixamo
    {"mixamorig:LeftUpLeg", BodyPart::Thigh, Side::Left},
    {"mixamorig:RightForeArm", BodyPart::ForeArm, Side::Right},
    {"mixamorig:Spine2", BodyPart::UpperTrunk, Side::None},
    {"mixamorig:HeadTop_End", BodyPart::Other, Side::None},
    // Khronos Fox (glTF)
    {"b_LeftLeg01_015", BodyPart::Thigh, Side::Left},
    {"b_LeftLeg02_016", BodyPart::Shank, Side::Left},
    {"b_RightFoot01_021", BodyPart::Foot, Side::Right},
    {"b_RightFoot02_022", BodyPart::Toe, Side::Right},
    {"b_Hip_01", BodyPart::LowerTrunk, Side::None},
    {"b_Tail02_013", BodyPart::Other, Side::None},
    {"b_LeftUpperArm_09", BodyPart::UpperArm, Side::Left},
    // Blender / Rigify / Unreal / 3ds Max
    {"thigh.L", BodyPart::Thigh, Side::Left},
    {"shin.R.001", BodyPart::Shank, Side::Right},
    {"DEF-forearm.L", BodyPart::ForeArm, Side::Left},
    {"calf_l", BodyPart::Shank, Side::Left},
    {"ball_r", BodyPart::Toe, Side::Right},
    {"upperarm_r", BodyPart::UpperArm, Side::Right},
    {"Bip01 L Thigh", BodyPart::Thigh, Side::Left},
    {"Bip01 Pelvis", BodyPart::LowerTrunk, Side::None},
    // Rig controls (Kenney / Maya) are helpers
    {"LeftFootCtrl", BodyPart::Other, Side::Left},
    {"LeftHeelRoll", BodyPart::Other, Side::Left},
    {"RightFootIK", BodyPart::Other, Side::Right},
    {"HipsCtrl", BodyPart::Other, Side::None},
    {"LeftToes", BodyPart::Toe, Side::Left},
    {"UpperChest", BodyPart::UpperTrunk, Side::None},
    // Unknown
    {"Bone.003", BodyPart::Other, Side::None},
    {"Armature", BodyPart::Other, Side::None},
};

class JointNames : public testing::TestWithParam<NameCase> {};

double massSum(const MassModel& m)
{
    return std::accumulate(m.segments.begin(), m.segments.end(), 0.0,
                           [](double s, const Segment& seg) { return s + seg.mass; });
}

const Segment* find(const MassModel& m, const Skeleton& s, BodyPart part, Side side)
{
    for (const Segment& seg : m.segments) {
        if (seg.part == part && seg.side == side)
            return &seg;
    }
    ADD_FAILURE() << "no " << bodyPartName(part).toStdString() << " segment";
    (void)s;
    return nullptr;
}

} // namespace

TEST_P(JointNames, Classified)
{
    const NameCase& c = GetParam();
    const JointPart got = classifyJointName(QString::fromLatin1(c.name));
    EXPECT_EQ(bodyPartName(got.part), bodyPartName(c.part)) << c.name;
    EXPECT_EQ(sideName(got.side), sideName(c.side)) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Conventions, JointNames, testing::ValuesIn(kNames),
                         [](const testing::TestParamInfo<NameCase>& info) {
                             std::string n;
                             for (const char* p = info.param.name; *p; ++p)
                                 n += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
                             return n + "_" + std::to_string(info.index);
                         });

TEST(BodyParts, PelvisFoundByStructure)
{
    // MakeHuman's "Root" is where the spine and the legs meet: LowerTrunk by structure.
    const LoadedClip c = test::loadOrFail(test::sharedMotion(QStringLiteral("makehuman_walk1.bvh")));
    const std::vector<JointPart> parts = bodyParts(c.clip.skeleton);
    EXPECT_EQ(bodyPartName(parts[0].part), QStringLiteral("LowerTrunk"));
    const BodyLandmarks marks = bodyLandmarks(c.clip.skeleton, parts);
    EXPECT_EQ(marks.pelvis, 0);
    EXPECT_EQ(c.clip.skeleton.joint(marks.legs[0].upper).name, QStringLiteral("UpLeg_L"));
    EXPECT_EQ(c.clip.skeleton.joint(marks.legs[1].tip).name, QStringLiteral("Toe_R"));
    EXPECT_EQ(c.clip.skeleton.joint(marks.neckBase).name, QStringLiteral("Neck"));
    EXPECT_EQ(c.clip.skeleton.joint(marks.head).name, QStringLiteral("Head"));
}

struct UpCase {
    const char* file; // in the shared motions; empty: the bundled sample
    int axis;
    double height;    // bodyHeight() in file units, from the files' OFFSETs
};

class UpAxis : public testing::TestWithParam<UpCase> {};

TEST_P(UpAxis, RestPoseStandsAlong)
{
    const UpCase& c = GetParam();
    const QString path = *c.file ? test::sharedMotion(QString::fromLatin1(c.file))
                                 : QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh");
    const LoadedClip loaded = test::loadOrFail(path);
    EXPECT_EQ(upAxis(loaded.clip.skeleton), c.axis);
    EXPECT_NEAR(bodyHeight(loaded.clip.skeleton), c.height, 1e-3);
}

// Heights: sample 175 (toes at 0, head top at 175); CMU 02_01 toe tip -16.35 to head top 8.87;
// MakeHuman along Z from the toe tips to the eyes / tongue tips; MASS 4.07 (talus helpers) to
// 160.59 (head).
INSTANTIATE_TEST_SUITE_P(Files, UpAxis,
                         testing::Values(UpCase{"", 1, 175.0}, UpCase{"cmu_02_01_walk.bvh", 1, 25.217},
                                         UpCase{"makehuman_walk1.bvh", 2, 16.363},
                                         UpCase{"mass_walk.bvh", 1, 156.519}));

class ShippedMassModels : public testing::TestWithParam<QString> {};

TEST_P(ShippedMassModels, FractionsSumToOne)
{
    const LoadedClip loaded = test::loadOrFail(GetParam());
    const Skeleton& s = loaded.clip.skeleton;
    const MassModel m = massModel(s);
    ASSERT_FALSE(m.segments.empty());
    EXPECT_NEAR(massSum(m), 1.0, 1e-12);
    EXPECT_EQ(m.totalMass, 1.0);
    for (const Segment& seg : m.segments) {
        EXPECT_GT(seg.mass, 0.0);
        ASSERT_GE(seg.joint, 0);
        ASSERT_LT(seg.joint, s.jointCount());
        if (seg.child >= 0)
            EXPECT_EQ(s.joint(seg.child).parent, seg.joint);
        else
            EXPECT_TRUE(s.joint(seg.joint).endSite.has_value());
    }
    // The COM of every frame is a finite point within the body's reach of its root.
    const Poses poses = computePoses(loaded.clip, true);
    for (int f = 0; f < poses.frameCount; f += std::max(1, poses.frameCount / 10)) {
        const Eigen::Vector3d com = centreOfMass(m, poses, f);
        ASSERT_TRUE(com.allFinite());
        EXPECT_LT((com - poses.position(f, 0)).norm(), s.restSize());
    }
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedMassModels, testing::ValuesIn([] {
                             QStringList files = test::sharedMotions({QStringLiteral("bvh"), QStringLiteral("fbx"), QStringLiteral("glb")});
                             files.prepend(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"));
                             return std::vector<QString>(files.begin(), files.end());
                         }()),
                         [](const testing::TestParamInfo<QString>& info) {
                             std::string n = QFileInfo(info.param).completeBaseName().toStdString();
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch)))
                                     ch = '_';
                             return n;
                         });

TEST(MassModel, CmuWalkGetsDeLevasSegments)
{
    const LoadedClip loaded = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    const Skeleton& s = loaded.clip.skeleton;
    const MassModel m = massModel(s);
    EXPECT_TRUE(m.anthropometric);
    ASSERT_EQ(m.segments.size(), 16u); // head, 3 trunk, 2 x (upper arm, forearm, hand, thigh, shank, foot)
    for (const Side side : {Side::Left, Side::Right}) {
        const QString prefix = side == Side::Left ? QStringLiteral("Left") : QStringLiteral("Right");
        const Segment* thigh = find(m, s, BodyPart::Thigh, side);
        ASSERT_TRUE(thigh);
        EXPECT_EQ(s.joint(thigh->joint).name, prefix + QStringLiteral("UpLeg"));
        EXPECT_EQ(s.joint(thigh->child).name, prefix + QStringLiteral("Leg"));
        EXPECT_NEAR(thigh->mass, 0.1416, 1e-12); // all 14 segments found: no rescaling
        EXPECT_NEAR(thigh->comFraction, 0.4095, 1e-12);
        const Segment* shank = find(m, s, BodyPart::Shank, side);
        ASSERT_TRUE(shank);
        EXPECT_NEAR(shank->mass, 0.0433, 1e-12);
        EXPECT_NEAR(shank->comFraction, 0.4459, 1e-12);
        const Segment* upperArm = find(m, s, BodyPart::UpperArm, side);
        ASSERT_TRUE(upperArm);
        EXPECT_EQ(s.joint(upperArm->joint).name, prefix + QStringLiteral("Arm"));
        EXPECT_NEAR(upperArm->comFraction, 0.5772, 1e-12);
        // The hand runs from the wrist to the index knuckle (FingerBase has zero length).
        const Segment* hand = find(m, s, BodyPart::Hand, side);
        ASSERT_TRUE(hand);
        EXPECT_EQ(s.joint(hand->child).name, prefix + QStringLiteral("HandIndex1"));
        EXPECT_NEAR(hand->comFraction, 0.79, 1e-12);
    }
    const Segment* head = find(m, s, BodyPart::Head, Side::None);
    ASSERT_TRUE(head);
    EXPECT_NEAR(head->mass, 0.0694, 1e-12);
    double trunk = 0.0;
    for (const Segment& seg : m.segments) {
        if (seg.part == BodyPart::UpperTrunk || seg.part == BodyPart::MiddleTrunk || seg.part == BodyPart::LowerTrunk)
            trunk += seg.mass;
    }
    EXPECT_NEAR(trunk, 0.4346, 1e-12);
}

TEST(MassModel, SampleRestPoseCentreOfMassHeight)
{
    // Standing adults' centre of mass is at 55-57 % of their height; the T-pose's raised arms
    // lift it a little.
    const LoadedClip loaded = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"));
    Clip rest = loaded.clip;
    rest.motion = Motion(rest.skeleton.channelCount(), 1, rest.motion.frameTime());
    rest.motion.setValue(0, 1, 95.0); // the root at its rest height; the soles at y = 0
    const Poses poses = computePoses(rest, true);
    const MassModel m = massModel(rest.skeleton);
    const Eigen::Vector3d com = centreOfMass(m, poses, 0);
    EXPECT_NEAR(com.x(), 0.0, 1e-9); // the skeleton is symmetric
    EXPECT_GT(com.y(), 0.55 * 175.0);
    EXPECT_LT(com.y(), 0.59 * 175.0);
    // segmentCentres() and centreOfMass() agree.
    const std::vector<Eigen::Vector3d> centres = segmentCentres(m, poses, 0);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < centres.size(); ++i)
        sum += m.segments[i].mass * centres[i];
    EXPECT_NEAR((sum - com).norm(), 0.0, 1e-9);
}

TEST(MassModel, UnknownNamesGetMassByBoneLength)
{
    // A chain a -> b -> c -> End Site with bones 1, 2 and 3 long, plus a zero-length side bone.
    Skeleton s;
    Joint a;
    a.name = QStringLiteral("a");
    a.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
    s.addJoint(a);
    Joint b;
    b.name = QStringLiteral("b");
    b.parent = 0;
    b.offset = {0, 1, 0};
    s.addJoint(b);
    Joint c;
    c.name = QStringLiteral("c");
    c.parent = 1;
    c.offset = {2, 0, 0};
    c.endSite = Eigen::Vector3d(0, 0, 3);
    s.addJoint(c);
    Joint d;
    d.name = QStringLiteral("d");
    d.parent = 0;
    s.addJoint(d);

    const MassModel m = massModel(s);
    EXPECT_FALSE(m.anthropometric);
    ASSERT_EQ(m.segments.size(), 3u); // a-d has no length: no mass
    EXPECT_EQ(m.segments[0].joint, 0);
    EXPECT_EQ(m.segments[0].child, 1);
    EXPECT_NEAR(m.segments[0].mass, 1.0 / 6.0, 1e-12);
    EXPECT_EQ(m.segments[1].child, 2);
    EXPECT_NEAR(m.segments[1].mass, 2.0 / 6.0, 1e-12);
    EXPECT_EQ(m.segments[2].joint, 2);
    EXPECT_EQ(m.segments[2].child, -1);
    EXPECT_NEAR(m.segments[2].mass, 3.0 / 6.0, 1e-12);
    for (const Segment& seg : m.segments)
        EXPECT_EQ(seg.comFraction, 0.5);

    // At rest (a at the origin): centres (0, .5, 0), (1, 1, 0), (2, 1, 1.5).
    Clip clip{QStringLiteral("chain"), s, Motion(s.channelCount(), 1, 1.0 / 30.0)};
    const Eigen::Vector3d com = centreOfMass(m, computePoses(clip, true), 0);
    EXPECT_NEAR(com.x(), (2.0 * 1.0 + 3.0 * 2.0) / 6.0, 1e-12);
    EXPECT_NEAR(com.y(), (0.5 + 2.0 + 3.0) / 6.0, 1e-12);
    EXPECT_NEAR(com.z(), 3.0 * 1.5 / 6.0, 1e-12);
}

TEST(MassModel, HeadWithoutTopEndSiteIsExtrapolated)
{
    // MASS: Character1_Head's End Site has no length, so the head's centre lies past the head
    // joint along the neck: comFraction > 1 on Neck -> Head.
    const LoadedClip loaded = test::loadOrFail(test::sharedMotion(QStringLiteral("mass_walk.bvh")));
    const Skeleton& s = loaded.clip.skeleton;
    const MassModel m = massModel(s);
    const Segment* head = find(m, s, BodyPart::Head, Side::None);
    ASSERT_TRUE(head);
    EXPECT_EQ(s.joint(head->joint).name, QStringLiteral("Character1_Neck"));
    EXPECT_EQ(s.joint(head->child).name, QStringLiteral("Character1_Head"));
    // The head joint at 40 % of C7-to-vertex: the centre at 0.4998 / 0.40 of the neck bone.
    EXPECT_NEAR(head->comFraction, (1.0 - 0.5002) / 0.40, 1e-12);
}
