#pragma once

// One clip's motion on another skeleton (issue 15): joints matched by body role, each matched
// joint turning in the world as its source turns, measured from the two skeletons' reference
// poses, the travel scaled by the legs' length. Pure.

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <Eigen/Core>

#include <QString>

#include <memory>
#include <vector>

namespace evo {

// Which source joint drives each target joint.
struct RetargetMap {
    std::vector<int> sourceOf; // per target joint: its source joint, or -1 (it keeps its reference pose)
    std::vector<QString> role; // per target joint: the role that matched it ("left thigh"), or empty
    bool operator==(const RetargetMap&) const = default;
};

// The map by body role (findBodyRoles on each clip, never names): pelvis, thighs, shins, feet,
// toes, clavicles, upper arms, forearms and hands one to one; the spines (pelvis to chest) and
// the necks (to the head) by their place along the chain — the first joints together, the last
// together, each joint between of the shorter chain with the joint of the longer at the same
// fraction (the longer chain's other joints keep their reference pose). Joints without a role are then matched by shape below matched joints (the child with
// as many joints below it and as many children, in child order; the roots together), so a
// skeleton onto itself, or a hand onto a hand of the same shape, is carried whole. The others
// keep their reference pose. Errors: a body kind that is neither biped nor quadruped, or kinds
// that differ (a biped's motion does not go onto four legs).
Result<RetargetMap> matchByRole(const Clip& source, const Clip& target);

// The pose a clip's joints are measured from: its rest pose (offsets, every rotation zero) when
// that stands as its frames do — the body found the same way, same up and legs (BVH's bind
// pose) — else its first frame (Assimp imports, whose rest rotations live in the channels).
// One frame of channel values (position channels at their offsets in the rest pose).
std::vector<double> referenceFrame(const Clip& clip);

struct RetargetResult {
    Clip clip;                // the source's motion on the target's skeleton (source's name, frames, frame time)
    double legRatio = 1.0;    // the target's leg length over the source's (hip to ankle, file units)
    QString note;             // what was left as it is ("the target's root has no position channels: no travel")
};

// The source's motion on the target's skeleton. Per frame, a matched target joint k with source
// s turns in the world by the source joint's turn from its reference pose, carried into the
// target's body frame C (the rotation that takes the source's left, up and forward to the
// target's): W_k = C · W_s · W_s,refᵀ · Cᵀ · A_k, where A_k is the target's reference rotation
// laid, once, so that the bones from k to the matched joints below it point where the source's
// do in its reference pose (T-pose onto A-pose and back; several bones: the best rotation by
// Kabsch). So every matched bone points exactly as its source's does, whatever the two rest
// poses. Joints without a source keep their reference local rotation; every bone keeps the
// target's length. The pelvis goes where the source's goes, scaled about the ground by legRatio
// (through the position channels of the topmost joint from the root to the pelvis that has them). Errors: those of
// matchByRole when `map` is empty, a map whose size is not the target's joint count or whose
// source joints are out of range.
Result<RetargetResult> retarget(const Clip& source, const Clip& target, RetargetMap map = {});

// The same, prepared once and applied to many motions of the source's skeleton (amplify's
// variants): prepare() reads the roles, reference poses and map from the source and target
// clips (retarget()'s errors); apply() is pure, thread-safe and cheap (forward kinematics of the
// motion and one pass over its frames). A default-constructed Retargeter must not be applied.
class Retargeter {
public:
    static Result<Retargeter> prepare(const Clip& source, const Clip& target, RetargetMap map = {});
    // `motion` in the source's channel layout; the clip is the target's skeleton with its units
    // and axes, the motion's frame count and frame time.
    Clip apply(const Motion& motion, const QString& name) const;
    double legRatio() const;
    // The rotation that takes the source's body axes (left, up, forward) to the target's.
    Eigen::Matrix3d bodyTurn() const;
    QString note() const;
    const RetargetMap& map() const;

private:
    struct State;
    std::shared_ptr<const State> mState;
};

// How far a retargeted clip's limbs point from the source's, per limb (thigh, shin, upper arm,
// forearm of each side, by the target's roles and the map): the mean over frames of the angle
// between the bone from the joint to the next joint of the limb in the two clips, compared in
// the target's body frame. Degrees; a limb the map leaves out is not listed.
struct LimbAngle {
    QString limb; // "left thigh"
    double meanDegrees = 0.0;
    double maxDegrees = 0.0;
};
std::vector<LimbAngle> limbAngles(const Clip& source, const Clip& retargeted, const RetargetMap& map);

} // namespace evo
