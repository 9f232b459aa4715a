#pragma once

// A clip mirrored left to right: across the plane of the body's up and forward axes through
// the origin, each joint taking the motion of its counterpart on the other side. Pure.

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace evo {

// Per joint, the joint it trades motion with (itself on the midline). Found by role first
// (findBodyRoles: thighs, shins, feet, toes, clavicles, arms, hands — never by name), then for
// every other joint from its parent's counterpart: below a joint on the other side, its child
// with the same number of joints below it and the nearest bone length; below a midline joint,
// the sibling standing nearest to its mirror image in the first frame (itself when it stands
// on the midline). Errors: a body that is neither a biped nor a quadruped (no sides to swap),
// a joint whose counterpart's parent is not its parent's counterpart
// (the map would tear the hierarchy), a joint with no counterpart left to take.
Result<std::vector<int>> mirrorJointMap(const Clip& clip);

// The reflection across the plane of the rest pose's up and forward axes (findBodyRoles),
// through the origin: x ↦ x − 2 (x · left) left.
Eigen::Matrix3d mirrorReflection(const Clip& clip);

// The clip mirrored: the root's path reflected, and each joint's world rotation the reflection
// of its counterpart's, turned so that its bones lie along the counterpart's mirrored bones —
// W'_k = M · W_s · M · Q_k for s its counterpart, Q_k constant (the identity where the rig's
// sides are mirror images in its axes) — written back as the joint's own channels (Euler angles in its
// channel order, continuous from frame to frame; position channels from the counterpart's
// bone vector, reflected). Mirroring twice gives the input (to rounding) on any skeleton; once, each
// joint stands where its counterpart's mirror image stands as far as the rig itself is
// symmetric. A joint with one or two rotation channels keeps the nearest rotation it can
// express. Same skeleton, frame count and frame time. Errors: those of mirrorJointMap.
Result<Clip> mirrorClip(const Clip& clip);

// mirrorClip() prepared once for a skeleton and applied to many motions of it (the mirror gene's
// phenotypes): prepare() finds the map and the turns from the clip (mirrorJointMap's errors);
// apply() mirrors a motion of that skeleton in place. Immutable after prepare(), safe to share
// between threads; a default-constructed Mirrorer must not be applied.
class Mirrorer {
public:
    static Result<Mirrorer> prepare(const Clip& clip);
    void apply(Motion& motion) const;
    const std::vector<int>& map() const;

private:
    struct State;
    std::shared_ptr<const State> mState;
};

} // namespace evo
