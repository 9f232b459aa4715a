#pragma once

#include <Eigen/Core>
#include <QString>

namespace evo {

// A world axis with its direction: +X, -Y, …
struct SignedAxis {
    int axis = 1;  // 0 = X, 1 = Y, 2 = Z
    int sign = 1;  // +1 or -1
    Eigen::Vector3d vector() const { Eigen::Vector3d v = Eigen::Vector3d::Zero(); v[axis] = sign; return v; }
    QString name() const; // "+Y", "-Z"
    bool operator==(const SignedAxis&) const = default;
};

// The axes a clip's numbers are in: which way is up and which way the body faces (left is
// up × forward). The two must be different axes.
struct ClipAxes {
    SignedAxis up{1, 1};
    SignedAxis forward{2, 1};
    bool operator==(const ClipAxes&) const = default;
};

// The rotation taking `from` onto `to` (up onto up, forward onto forward, left onto left): a
// signed permutation matrix with determinant +1.
Eigen::Matrix3d axesRotation(const ClipAxes& from, const ClipAxes& to);

} // namespace evo
