#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace evo {

// A point mass on a bone: at p(joint) + comFraction * (p(child) - p(joint)), where p(child) is
// the End Site of `joint` when child is -1. `mass` is a fraction of the body's mass.
// comFraction is 0 at the joint and 1 at the child; it exceeds 1 where the segment reaches
// past the last bone (a head whose top has no End Site, a hand without fingers).
struct Segment {
    int joint = -1;
    int child = -1;
    double mass = 0.0;
    double comFraction = 0.5;
    BodyPart part = BodyPart::Other; // the de Leva segment; Other in the bone-length fallback
    Side side = Side::None;

    bool operator==(const Segment&) const = default;
};

// The body as point masses, one per anthropometric segment.
struct MassModel {
    std::vector<Segment> segments;
    double totalMass = 0.0; // sum of the segment masses: 1, or 0 for a skeleton without bones
    bool anthropometric = false; // true: de Leva segments; false: mass by bone length

    bool operator==(const MassModel&) const = default;
};

// de Leva (1996), table 4, male column (Zatsiorsky-Seluyanov's parameters adjusted to joint
// centres): mass fractions of the body (they sum to 1) and COM positions as fractions of the
// segment from its proximal end (the head and neck: from C7, i.e. 1 - 0.5002 of de Leva's
// vertex-based value). The trunk (0.4346) is split into upper / middle / lower parts.
namespace deleva {
inline constexpr double headNeckMass = 0.0694, headNeckCom = 1.0 - 0.5002;
inline constexpr double upperTrunkMass = 0.1596, middleTrunkMass = 0.1633, lowerTrunkMass = 0.1117;
inline constexpr double upperArmMass = 0.0271, upperArmCom = 0.5772;
inline constexpr double foreArmMass = 0.0162, foreArmCom = 0.4574;
inline constexpr double handMass = 0.0061, handCom = 0.7900; // wrist to 3rd metacarpal head
inline constexpr double thighMass = 0.1416, thighCom = 0.4095;
inline constexpr double shankMass = 0.0433, shankCom = 0.4459; // knee to lateral malleolus
inline constexpr double footMass = 0.0137, footCom = 0.4415;   // heel to toe tip
} // namespace deleva

// The mass model of a skeleton, from its rest pose and joint names (bodyParts()).
//
// Humanoids (a pelvis, both thighs and both shanks found) get de Leva's segments as 16 point
// masses: head and neck from the neck base to the top of the head; the trunk as three point
// masses on the spine from the pelvis to the neck base, at the heights of de Leva's upper,
// middle and lower trunk centres (90.4 %, 49.7 % and 10.6 % of the way up); upper arm, forearm
// and hand; thigh, shank and foot (ankle to toe tip). The centres sit at de Leva's fractions along the joint
// chain of each segment. Segments the skeleton lacks (no hands, say) are left out and the others
// scaled up to sum to 1. Bones de Leva's segments already contain (fingers, toes, jaw, eyes,
// clavicles, pelvis-to-hip bones, rig helpers, tails) carry no mass of their own.
//
// Any other skeleton (no recognisable legs or pelvis) falls back to one point mass at the middle
// of every bone, proportional to its rest length. Zero-length bones never carry mass.
MassModel massModel(const Skeleton& skeleton);
// The same with the parts and landmarks of body roles (bodyParts(skeleton, roles)), which is
// what a clip's filters use: the body found by its shape in the clip's frames.
MassModel massModel(const Skeleton& skeleton, const BodyRoles& roles);

// World position of a segment's centre at a frame. `poses` must hold End Sites (computePoses(
// clip, true)) when a segment ends at one; without them (or where the joint has no End Site)
// the joint's position stands in.
Eigen::Vector3d segmentCentre(const Segment& segment, const Poses& poses, int frame);
// Every segment's centre at a frame, in segment order, written to `out` (size segments.size()).
void segmentCentres(const MassModel& model, const Poses& poses, int frame, std::span<Eigen::Vector3d> out);
std::vector<Eigen::Vector3d> segmentCentres(const MassModel& model, const Poses& poses, int frame);
// The body's centre of mass at a frame (file units). Zero for a model without mass.
Eigen::Vector3d centreOfMass(const MassModel& model, const Poses& poses, int frame);

} // namespace evo
