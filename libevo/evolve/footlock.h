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

// One leg's contacts on the input: whole-frame spans [first, last] (0-based input frames,
// ascending, disjoint) in which any point of its foot — the ankle, the toe, their End Sites —
// touches the ground (detectContacts, the filters' default thresholds), so a span runs from
// heel-strike through heel-off to toe-off.
struct LegContacts {
    int thigh = -1, shin = -1, foot = -1; // joints (body roles)
    int toe = -1; // the toe / ball joint when it is the foot's child with three rotation channels, else -1
    QString name; // "leftFoot", "rightFoot", "leftHindFoot", …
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
    // spans: in each span the whole foot (ankle position, foot and toe orientation) moves as the
    // input's foot does there, carried by one rigid placement per span — a turn about up and a
    // shift — fitted to where the child's own foot stands on average over the span (its mean
    // ankle position and mean heading relative to the input's foot). So the ankle and toe slide,
    // lift and roll (heel-off) exactly as the input's do over the span, wherever the child put
    // the foot; the input itself is left unchanged. Eased in and out over `blendSeconds` either
    // side by smoothstep. The hip and knee rotations are solved by two-bone IK in the leg's own
    // bending plane, never stretching the leg past the input's own reach (a foot out of reach
    // falls short and slides); the ankle and toe joints get the held orientations. Frames
    // outside the spans and their blends, and every other joint, are untouched.
    void apply(Motion& motion, double blendSeconds = 0.1) const;

    const std::vector<LegContacts>& legs() const { return mLegs; }
    // The legs' spans by foot role, on the input's frames (what apply() holds).
    std::vector<FootContacts> contacts() const;
    bool empty() const { return mLegs.empty(); }
    QString note() const { return mNote; }

private:
    std::shared_ptr<const Skeleton> mSkeleton; // the input's, for forward kinematics
    std::vector<LegContacts> mLegs;
    // Per leg, per input frame: the input's foot in the world.
    struct InputFoot {
        Eigen::Vector3d ankle;
        Eigen::Matrix3d foot, toe; // world rotations (toe: identity without a held toe)
    };
    std::vector<std::vector<InputFoot>> mInputFeet;
    Eigen::Vector3d mUp = Eigen::Vector3d::UnitY(); // world up
    QString mNote;
};

// Independent of the lock: how far ankles and toes slide over the ground while they are low —
// within 2 % of body height of their own lowest point over the clip — summed over the ground
// legs, per second of clip, in file units per second. The target measure for planted feet.
double lowFootSlide(const Clip& clip);

} // namespace evo
