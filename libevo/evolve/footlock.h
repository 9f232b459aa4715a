#pragma once

// Planted feet: a child's feet held still over the input's ground contacts by two-bone IK on
// the legs, so a variant does not skate where its input stood (issue 15). Pure; a FootLock is
// immutable after prepare() and safe to share between threads.

#include "libevo/motion/motion.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <QString>

#include <memory>
#include <utility>
#include <vector>

namespace evo {

// One leg's contacts on the input: whole-frame spans [first, last] in which its ankle touches
// the ground (detectContacts on the foot's ankle point, the filters' default thresholds).
struct LegContacts {
    int thigh = -1, shin = -1, foot = -1; // joints (body roles)
    QString name;                        // "leftFoot", "rightFoot", "leftHindFoot", …
    std::vector<std::pair<int, int>> spans;
    double reach = 0.0; // the input's own largest hip-to-ankle distance (file units)
};

class FootLock {
public:
    FootLock() = default; // locks nothing
    // The ground legs of the input (findBodyRoles: two for a biped, four for a quadruped) whose
    // hip, knee and ankle each have three rotation channels, and their contact spans. A body
    // without such legs gives a FootLock that locks nothing (note() says why).
    static FootLock prepare(const Clip& input);

    // Holds each foot of `motion` (the input's layout and frame count) over the input's contact
    // spans: in each span the ankle stays where the child's own ankle stands on average over it,
    // moving over the ground only as the input's ankle moves about its own average there (its
    // height stays its own, so heel and toe roll as they did; the input itself is unchanged),
    // eased in and out over `blendSeconds` either side by smoothstep. The hip and knee rotations
    // are solved by two-bone IK in the leg's own bending plane, never stretching the leg past
    // the input's own reach; the foot keeps its world orientation while locked. Frames outside
    // the spans and their blends, and every other joint, are untouched.
    void apply(Motion& motion, double blendSeconds = 0.1) const;

    const std::vector<LegContacts>& legs() const { return mLegs; }
    bool empty() const { return mLegs.empty(); }
    QString note() const { return mNote; }

private:
    std::shared_ptr<const Skeleton> mSkeleton; // the input's, for forward kinematics
    std::vector<LegContacts> mLegs;
    std::vector<std::vector<Eigen::Vector3d>> mInputAnkles; // per leg, per input frame: the ankle's world position
    Eigen::Vector3d mUp = Eigen::Vector3d::UnitY(); // world up
    QString mNote;
};

// Independent of the lock: how far ankles and toes slide over the ground while they are low —
// within 2 % of body height of their own lowest point over the clip — summed over the ground
// legs, per second of clip, in file units per second. The target measure for planted feet.
double lowFootSlide(const Clip& clip);

} // namespace evo
