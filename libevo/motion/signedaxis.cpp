#include "libevo/motion/signedaxis.h"

#include <Eigen/Geometry>

namespace evo {

QString SignedAxis::name() const
{
    return QStringLiteral("%1%2").arg(sign < 0 ? QLatin1Char('-') : QLatin1Char('+')).arg(QLatin1Char(char('X' + axis)));
}

Eigen::Matrix3d axesRotation(const ClipAxes& from, const ClipAxes& to)
{
    // Columns: the frame (up, forward, left) of each system; R · fromFrame = toFrame.
    auto frame = [](const ClipAxes& a) {
        Eigen::Matrix3d m;
        m.col(0) = a.up.vector();
        m.col(1) = a.forward.vector();
        m.col(2) = a.up.vector().cross(a.forward.vector());
        return m;
    };
    return (frame(to) * frame(from).transpose()).array().round().matrix();
}

} // namespace evo
