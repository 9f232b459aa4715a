#pragma once

// A joint's rotation channels as a writer: turns a local rotation matrix back into the joint's
// own Euler angles, frame after frame without ±180° or ±360° jumps. Pure value.

#include "libevo/motion/motion.h"
#include "libevo/motion/rotation.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <vector>

namespace evo {

struct RotationChannels {
    // The joint's rotation channels (frame channel indices, listed order).
    std::vector<int> channels;
    // Their axes in listed order, completed to three distinct axes for the decomposition.
    RotationOrder order{0, 1, 2};

    static RotationChannels of(const Skeleton& skeleton, int joint);
    bool empty() const { return channels.empty(); }

    // The joint's current angles in frame `f` of `motion`, completed with zeros to three.
    Eigen::Vector3d read(const Motion& motion, int f) const;
    // Writes the angles nearest to `previous` (read() of the frame before, or of this frame for
    // the first) with eulerToMatrix(order, angles) == local; a joint with one or two rotation
    // channels keeps the nearest rotation it can express (the missing axes' angles dropped).
    // Returns all three angles, to pass as `previous` for the next frame.
    Eigen::Vector3d write(Motion& motion, int f, const Eigen::Matrix3d& local, const Eigen::Vector3d& previous) const;
};

} // namespace evo
