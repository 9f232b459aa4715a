#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace evo {

// Whether a value survives being stored as a 32-bit float (the glTF and Collada writers store
// floats) without becoming infinite. NaN does not fit either.
inline bool fitsFloat(double v)
{
    return std::abs(v) < double(std::numeric_limits<float>::max());
}

inline bool fitsFloat(const Eigen::Vector3d& v)
{
    return fitsFloat(v.x()) && fitsFloat(v.y()) && fitsFloat(v.z());
}

} // namespace evo
