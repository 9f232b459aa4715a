#pragma once

#include "libevo/motion/motion.h"

#include <Eigen/Core>

namespace evo {

// The clip in other axes and units: every world joint position p (End Sites too) becomes
// scale · R p and every world rotation W becomes R W Rᵀ, exactly (to rounding), on the same
// skeleton shape. `rotation` must be a signed permutation matrix with determinant +1 (an axis
// change, e.g. axesRotation()); `scale` > 0. Done by renaming channels — a rotation about X
// becomes one about the axis R turns X onto, its value negated when that axis is reversed, and
// the same for positions (scaled) — and turning offsets and End Sites, so each joint keeps its
// rotation order and channel count. Keeps name, axes and metresPerUnit (callers set them). Pure.
Clip reframeClip(const Clip& clip, const Eigen::Matrix3d& rotation, double scale);

} // namespace evo
