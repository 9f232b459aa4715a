#include "libevo/motion/rotation.h"

#include <cmath>
#include <numbers>

namespace evo {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
} // namespace

Eigen::Matrix3d axisRotation(int axis, double degrees)
{
    const double a = degrees * kDegToRad;
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix3d m;
    switch (axis) {
    case 0: m << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case 1: m << c, 0, s, 0, 1, 0, -s, 0, c; break;
    default: m << c, -s, 0, s, c, 0, 0, 0, 1; break;
    }
    return m;
}

void rotateColumns(Eigen::Matrix3d& m, int axis, double degrees)
{
    const double a = degrees * kDegToRad;
    double s = 0.0, c = 1.0;
    ::sincos(a, &s, &c); // one call for both (glibc: the same values as std::sin and std::cos)
    // Columns of R(axis): X (1,0,0) (0,c,s) (0,−s,c); Y (c,0,−s) (0,1,0) (s,0,c); Z (c,s,0) (−s,c,0) (0,0,1).
    const int i = axis == 0 ? 1 : (axis == 1 ? 2 : 0); // the pair (i, j) turns like a plane rotation
    const int j = axis == 0 ? 2 : (axis == 1 ? 0 : 1);
    const Eigen::Vector3d ci = m.col(i), cj = m.col(j);
    m.col(i) = c * ci + s * cj;
    m.col(j) = c * cj - s * ci;
}

Eigen::Matrix3d eulerToMatrix(const RotationOrder& order, const Eigen::Vector3d& degrees)
{
    return axisRotation(order[0], degrees[0]) * axisRotation(order[1], degrees[1])
           * axisRotation(order[2], degrees[2]);
}

double unwrapDegrees(double degrees, double reference)
{
    return degrees - 360.0 * std::round((degrees - reference) / 360.0);
}

Eigen::Vector3d matrixToEuler(const RotationOrder& order, const Eigen::Matrix3d& r,
                              const Eigen::Vector3d& previous)
{
    // Eigen's eulerAngles(a0, a1, a2) returns angles with r = R(a0)·R(a1)·R(a2): our convention.
    const Eigen::Vector3d first = r.eulerAngles(order[0], order[1], order[2]) * kRadToDeg;
    // The other Tait–Bryan solution: (a + 180, 180 - b, c + 180).
    const Eigen::Vector3d second(first[0] + 180.0, 180.0 - first[1], first[2] + 180.0);
    auto nearest = [&](const Eigen::Vector3d& a) {
        return Eigen::Vector3d(unwrapDegrees(a[0], previous[0]), unwrapDegrees(a[1], previous[1]),
                               unwrapDegrees(a[2], previous[2]));
    };
    Eigen::Vector3d best = nearest(first);
    if (const Eigen::Vector3d y = nearest(second); (y - previous).squaredNorm() < (best - previous).squaredNorm())
        best = y;
    // Near gimbal lock (middle angle ±90°) only a0 ± a2 is determined, and the split the two
    // solutions above pick is arbitrary: keep a0 where it was and solve a2 for the rest.
    if (std::abs(std::cos(first[1] * kDegToRad)) < 1e-3) {
        const Eigen::Matrix3d rest = (axisRotation(order[0], previous[0]) * axisRotation(order[1], first[1])).transpose() * r;
        const int k = order[2], i = (k + 1) % 3, j = (k + 2) % 3;
        const Eigen::Vector3d locked = nearest({previous[0], first[1], std::atan2(rest(j, i), rest(i, i)) * kRadToDeg});
        if ((eulerToMatrix(order, locked) - r).cwiseAbs().maxCoeff() < 1e-6
            && (locked - previous).squaredNorm() < (best - previous).squaredNorm())
            best = locked;
    }
    return best;
}

} // namespace evo
