#pragma once

// How a clip's joints turn in the body's own frame: shared by the starter space (which channel
// swings a limb forward, which way is "up") and the editor's mirrored bindings (which sign
// makes a right channel move as the left one's mirror image). Pure.

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/motion.h"

#include <Eigen/Core>

#include <vector>

namespace evo::detail {

// The body's own frame at each frame of the clip: columns forward, left and up (world).
// For a biped or quadruped it is read off the posed joints — left from the right hip to the
// left one (and shoulder to shoulder), up from the pelvis to the chest (a quadruped: forward
// from the pelvis to the chest), the third axis from left = up × forward — so it holds
// whatever the rig's bone orientations, and turns as the body turns. Otherwise the roles' axes
// (world axes of the clip's poses).
std::vector<Eigen::Matrix3d> bodyFrames(const Poses& poses, const BodyRoles& roles);

// How a joint's rotation channels and bone sit in the body's frame, summed over up to 120
// sampled frames, in body coordinates (forward, left, up). Non-rotation channels get zeros.
struct JointAxes {
    std::vector<double> left, forward; // per channel of the joint: Σ |axis · left|, Σ |axis · forward|
    std::vector<Eigen::Vector3d> tip;  // per channel: Σ axis × bone (where a positive turn moves the bone's end)
};

// `next` is the joint the bone runs to (-1: along the joint's End Site; no End Site: +Z). A channel's world axis is the parent's world rotation times the rotations listed
// before it.
JointAxes jointAxes(const Clip& clip, const Poses& poses, const std::vector<Eigen::Matrix3d>& body, int joint, int next);

} // namespace evo::detail
