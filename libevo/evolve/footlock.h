#pragma once

// Planted feet: a child's feet held still over the input's ground contacts by two-bone IK on
// the legs, so a variant does not skate where its input stood (issue 15). Pure; a FootLock is
// immutable after prepare() and safe to share between threads.

#include "libevo/motion/motion.h"
#include "libevo/motion/retarget.h"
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
    // side by smoothstep; on an input that loops, also faded out towards the clip's first and
    // last frames, so a looping child still loops. The hip and knee rotations are solved by two-bone IK in the leg's own
    // bending plane, never stretching the leg past the input's own reach (a foot out of reach
    // falls short and slides); the ankle and toe joints get the held orientations. Frames
    // outside the spans and their blends, and every other joint, are untouched.
    void apply(Motion& motion, double blendSeconds = 0.1) const;

    // This lock (prepared on a clip) holding its feet over `contacts` instead (spans by foot
    // role; a leg not listed is not held), each ankle moving over a span as `ankles[leg][frame]`
    // does (per leg of legs(), per frame of the clip; a leg without them keeps the clip's own):
    // a retargeted motion's feet following the source's.
    FootLock following(const std::vector<FootContacts>& contacts, const std::vector<std::vector<Eigen::Vector3d>>& ankles) const;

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
    bool mLoops = false; // the input loops (clipLoops): the lock fades out over blendSeconds at both ends
    QString mNote;
};

// A retargeted clip's feet held where the source's were (issue 15's retarget): over the source
// motion's own contacts (FootLock::prepare on `source`), each of the target's feet moves as the
// source's foot of the same role does — its ankle path carried into the target's body axes and
// scaled by the leg ratio, its orientation as retargeted — by the lock's two-bone IK on the
// target's legs (never past their reach). `retargeted` is retargeter.apply() of `source`'s motion;
// its contacts become the source's. Without legs on either side it is left as it is.
void holdRetargetedFeet(const Retargeter& retargeter, const Clip& source, Clip& retargeted);
// retargeter.apply() of the source's motion (named as `source`) with its feet held so; the clip
// carries the source's own contacts when it has them (a variant's locked spans), else those found.
Clip retargetWithFeet(const Retargeter& retargeter, const Clip& source);

// Independent of the lock: how far ankles and toes slide over the ground while they are low —
// within 2 % of body height of their own lowest point over the clip — summed over the ground
// legs, per second of clip, in file units per second. The target measure for planted feet.
double lowFootSlide(const Clip& clip);

} // namespace evo
