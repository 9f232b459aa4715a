#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace evo {

// World transforms of every joint for a run of frames, in file units, frame-major:
// entry (frame, joint) is at frame * jointCount + joint. `rotations` are the joints' world
// rotations (the frame their children's offsets and End Sites are expressed in).
struct Poses {
    int frameCount = 0;
    int jointCount = 0;
    std::vector<Eigen::Vector3d> positions;
    std::vector<Eigen::Matrix3d> rotations;
    std::vector<Eigen::Vector3d> endSites; // only when requested: one per joint, NaN where none

    const Eigen::Vector3d& position(int frame, int joint) const { return positions[size_t(frame) * size_t(jointCount) + size_t(joint)]; }
    const Eigen::Matrix3d& rotation(int frame, int joint) const { return rotations[size_t(frame) * size_t(jointCount) + size_t(joint)]; }
};

// A joint's local transform from its channel values: rotation = product of its rotation
// channels in listed order (degrees); translation = offset, with each position channel
// replacing the offset on its axis.
void localTransform(const Joint& joint, std::span<const double> jointValues,
                    Eigen::Matrix3d& rotation, Eigen::Vector3d& translation);

// World positions and rotations for one frame of channel values (size channelCount).
// Writes jointCount entries to each output; `endSites` may be empty to skip them.
void computeFramePose(const Skeleton& skeleton, std::span<const double> frame,
                      std::span<Eigen::Vector3d> positions, std::span<Eigen::Matrix3d> rotations,
                      std::span<Eigen::Vector3d> endSites = {});

// Forward kinematics of a clip, as a job (ozz style): set the inputs, validate(), run().
// Inputs are borrowed and must outlive run(); the output is overwritten.
struct ForwardKinematicsJob {
    const Skeleton* skeleton = nullptr;
    const Motion* motion = nullptr;
    int firstFrame = 0;
    int frameCount = -1; // -1: to the end of the motion
    bool withEndSites = false;
    Poses* output = nullptr;

    Status validate() const;
    // Returns validate()'s error without touching the output when the job is invalid.
    Status run() const;
};

// Convenience: FK of the whole clip (clip must be valid).
Poses computePoses(const Clip& clip, bool withEndSites = false);
// The same for a motion of a skeleton (empty poses when they do not fit).
Poses computePoses(const Skeleton& skeleton, const Motion& motion, bool withEndSites = false);
// Only `joints` and their ancestors, for callers that read a few chains (the planted feet's
// legs): the other joints' entries are left zero. Empty poses when the motion does not fit.
Poses computeChainPoses(const Skeleton& skeleton, const Motion& motion, const std::vector<int>& joints);

} // namespace evo
