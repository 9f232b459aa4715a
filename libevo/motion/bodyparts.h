#pragma once

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>
#include <QString>
#include <QStringView>

#include <vector>

namespace evo {

// Anatomical body parts a joint can stand for. A joint's part is the bone that starts at it:
// `Thigh` is the hip joint (its bone runs to the knee), `Shank` the knee, `Foot` the ankle,
// `Toe` the ball of the foot, `UpperArm` the shoulder joint, `ForeArm` the elbow, `Hand` the
// wrist and every finger joint. Clavicles and shoulder girdles are `UpperTrunk`, the pelvis and
// the pelvis-to-hip bones `LowerTrunk`, jaw, eyes and tongue `Head`. Rig helpers (IK and roll
// controls, twist bones, "__" and "*_RIGMESH" helpers, "*_End" markers), tails and unknown
// names are `Other`.
enum class BodyPart : unsigned char {
    Head, Neck, UpperTrunk, MiddleTrunk, LowerTrunk,
    UpperArm, ForeArm, Hand, Thigh, Shank, Foot, Toe, Other
};
enum class Side : unsigned char { None, Left, Right };

struct JointPart {
    BodyPart part = BodyPart::Other;
    Side side = Side::None;
    bool operator==(const JointPart&) const = default;
};

// "UpperArm", "Left", ...: for messages and test names.
QString bodyPartName(BodyPart part);
QString sideName(Side side);

// The part a joint name stands for, from the name alone. Knows the CMU / cgspeed names
// (Hips, LHipJoint, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, LowerBack, Spine, Spine1,
// Neck, Neck1, Head, LeftShoulder, LeftArm, LeftForeArm, LeftHand, fingers and thumbs),
// MakeHuman (UpLeg_L, LoLeg_L, Foot_L, Toe_L, Spine1-3, Clavicle_L, UpArm_L, LoArm_L, Hand_L;
// "__" helpers are Other), HumanIK / MotionBuilder ("Character1_" prefixes, "*_RIGMESH" helpers
// are Other), Mixamo ("mixamorig:" namespaces), Blender and Unreal styles (".L", "_l", "thigh",
// "shin", "calf", "ball") and, on a best-effort basis, the Khronos Fox ("b_LeftLeg01_015").
// Case-insensitive.
JointPart classifyJointName(QStringView name);

// Every joint's part as the body roles (findBodyRoles()) have it: the pelvis and the bones
// from it to the hips are LowerTrunk, the spine MiddleTrunk up to the chest (UpperTrunk, with
// the clavicles and the bones to them), the neck chain Neck, the head and all it carries Head;
// each limb's joints from its role joint to the next role's are that role's part (UpperArm,
// ForeArm, Thigh, Shank, Foot), the hand and all below it Hand, the toe and all below it Toe.
// A quadruped's fore legs are legs (Thigh … Toe). Joints off the body (rig helpers, tails)
// are Other. Sides are the roles' sides, never the names'.
std::vector<JointPart> bodyParts(const Skeleton& skeleton, const BodyRoles& roles);

// Whether a joint name is a rig helper rather than anatomy (the ones classifyJointName() calls
// Other for that reason: IK and roll controls, twist bones, "__" and "*_RIGMESH" helpers,
// "*_End" markers). Unknown names are not helpers.
bool isRigHelperName(QStringView name);

// classifyJointName() for every joint, refined by the hierarchy: the pelvis (the joint where
// the legs and the spine meet) is LowerTrunk even when its name is unknown (MakeHuman "Root").
std::vector<JointPart> bodyParts(const Skeleton& skeleton);

// The rest pose (all rotations zero, offsets only, the root at its OFFSET) in file units:
// one position per joint and one End Site position per joint (NaN where the joint has none).
struct RestPose {
    std::vector<Eigen::Vector3d> joints;
    std::vector<Eigen::Vector3d> endSites;
};
RestPose restPose(const Skeleton& skeleton);

// The main joints of a humanoid, found from bodyParts(); -1 where missing. A limb's joints
// are searched within the subtree of the one before, so the knee found is the knee of that
// thigh. `legs[0]`/`arms[0]` are the left side, `[1]` the right.
struct BodyLandmarks {
    struct Limb {
        int upper = -1; // hip joint (Thigh) / shoulder joint (UpperArm)
        int lower = -1; // knee (Shank) / elbow (ForeArm)
        int end = -1;   // ankle (Foot) / wrist (Hand)
        int tip = -1;   // ball of the foot (Toe) / -1 for arms
    };
    int pelvis = -1;   // where the legs and the spine meet
    int neckBase = -1; // the first Neck joint above the pelvis
    int head = -1;     // the first Head joint
    Limb legs[2];
    Limb arms[2];
};
BodyLandmarks bodyLandmarks(const Skeleton& skeleton, const std::vector<JointPart>& parts);
// The landmarks of body roles: legs from the roles' legs, arms from the arms (for a
// quadruped: its fore legs), the neck base from the neck.
BodyLandmarks bodyLandmarks(const BodyRoles& roles);

// The world axis (0 = X, 1 = Y, 2 = Z) the body stands along in the rest pose: the largest
// component of the direction from the feet (Foot and Toe joints) up to the hip joints (Thigh),
// or to the head and neck when there are no legs. The positive direction of the axis is taken
// as up. 1 (Y) when the skeleton has no recognisable feet, or neither legs nor head. MakeHuman's BVH files give 2: their rest pose stands along +Z
// (legs along -Z, root OFFSET 0 1.2 9.6).
int upAxis(const Skeleton& skeleton);

// The body's standing height in file units: the rest pose's extent (joints and End Sites)
// along upAxis(). Never below 1e-9. What the filters' defaults are relative to.
double bodyHeight(const Skeleton& skeleton);

// What the filters measure a body by: its up axis (0 = X, 1 = Y, 2 = Z, pointing up) and
// standing height in file units (> 0).
struct BodyFrame {
    int upAxis = 1;
    double height = 1.0;
    bool operator==(const BodyFrame&) const = default;
};
// From body roles found for `skeleton`: their up axis and height, except that a body of kind
// Other keeps the rest pose's upAxis() (it has no legs to stand on) with the roles' height.
BodyFrame bodyFrame(const BodyRoles& roles, const Skeleton& skeleton);
// A clip's: bodyFrame(findBodyRoles(clip), clip.skeleton) — the posed frames, right for files
// whose rest offsets are no standing pose.
BodyFrame bodyFrame(const Clip& clip);
// From poses of the skeleton (findBodyRoles(skeleton, poses)), as bodyFrame(clip) does.
BodyFrame bodyFrame(const Skeleton& skeleton, const Poses& poses);
// A skeleton's alone: {upAxis(skeleton), bodyHeight(skeleton)} from its rest pose.
BodyFrame bodyFrame(const Skeleton& skeleton);

} // namespace evo
