#pragma once

#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/motion.h"
#include "libevo/motion/signedaxis.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>
#include <QString>

#include <vector>

namespace evo {

// The body found by its shape: which joint plays which role, found from the hierarchy and the
// rest pose (offsets only, every rotation zero). Names are hints that break ties (which of two
// equal chains is the neck, say), never the rule: a skeleton with every joint renamed gets the
// same roles.
//
// A role names the joint whose rotation swings that bone: the thigh is the hip joint (its bone
// runs to the knee), the shin the knee, the foot the ankle, the toe the ball of the foot; the
// upper arm is the shoulder joint, the forearm the elbow, the hand the wrist; the clavicle the
// joint whose bone runs from the chest to the shoulder (-1 when the arm hangs straight off the
// spine). Rig helpers (short leaves beside a limb, zero-length bones) never get a role.
//
// Directions are world axes of the rest pose: `up` from the feet to the hips (or to the head
// when there are no legs), with its sign; `forward` the way the toes point (the feet's heel to
// toe direction), or, without feet, the way the head's chain leans off the body's plane;
// left = up × forward, and the left limbs are those standing on that side.
enum class BodyKind : unsigned char { Biped, Quadruped, Other };

struct BodyRoles {
    struct Arm {
        int clavicle = -1, upperArm = -1, forearm = -1, hand = -1;
        bool operator==(const Arm&) const = default;
    };
    struct Leg {
        int thigh = -1, shin = -1, foot = -1, toe = -1; // toe -1 when the foot ends at its End Site
        bool operator==(const Leg&) const = default;
    };

    BodyKind kind = BodyKind::Other;
    SignedAxis up;
    SignedAxis forward{2, 1};
    // Standing height along `up` in file units (> 0): the extent of the legs, trunk and head
    // (not the arms) in the rest pose when that stands like the frames (BVH), else at the most
    // upright of the sampled frames (90th percentile).
    double height = 0.0;
    int pelvis = -1;       // where the legs and the spine meet
    std::vector<int> spine; // pelvis (exclusive) up to the chest joint the arms hang from, in order
    int neck = -1;         // first joint of the chain from the chest to the head
    int head = -1;
    Arm arms[2];           // [0] left, [1] right; for a quadruped: unused
    Leg legs[2];           // [0] left, [1] right; for a quadruped: the hind legs
    Leg foreLegs[2];       // quadruped only: the fore legs, [0] left, [1] right
    // Other (and quadrupeds' tail and head chains): every chain from a branch point to a
    // leaf, longest first, joints from the branch outwards.
    std::vector<std::vector<int>> chains;
    // Why the kind is what it is when it is not Biped ("3 chains reach the ground, not 2 or 4").
    QString note;

    bool isBiped() const { return kind == BodyKind::Biped; }
    // Every leg that reaches the ground: the two legs of a biped, four of a quadruped.
    std::vector<Leg> groundLegs() const;
    bool operator==(const BodyRoles&) const = default;
};

QString bodyKindName(BodyKind kind);

// The joint in the same role on the other side (left thigh ↔ right thigh, left hind foot ↔
// right hind foot), by role, never by name; a joint on the midline (pelvis, spine, neck, head)
// or without a role is its own mirror. -1 when the other side has no joint in that role.
int mirroredJoint(const BodyRoles& roles, int joint); // "biped", "quadruped", "other"

// Per joint, its role in words for a person ("left thigh", "chest", "left hind foot"), empty
// for joints without one. `jointCount` joints.
std::vector<QString> roleLabels(const BodyRoles& roles, int jointCount);

// The roles of a clip's skeleton, from up to 16 of its frames (forward kinematics): bone
// lengths, directions and sides are read from the poses the clip really takes, so files whose
// rest offsets are not a standing pose (Assimp imports, whose rotations live in the channels)
// get the same roles as BVH files. Pure.
BodyRoles findBodyRoles(const Clip& clip);
// The same from poses already computed for the skeleton (forward kinematics; End Sites used
// when present): for views that hold poses, not a clip.
BodyRoles findBodyRoles(const Skeleton& skeleton, const Poses& poses);
// The same from the skeleton's rest pose alone (offsets, every rotation zero): for BVH files,
// whose rest pose is the standing bind pose.
BodyRoles findBodyRoles(const Skeleton& skeleton);

} // namespace evo
