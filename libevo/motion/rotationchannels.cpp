#include "libevo/motion/rotationchannels.h"

#include <algorithm>

namespace evo {

RotationChannels RotationChannels::of(const Skeleton& skeleton, int joint)
{
    RotationChannels out;
    const Joint& j = skeleton.joint(joint);
    int count = 0;
    for (size_t c = 0; c < j.channels.size() && count < 3; ++c)
        if (isRotation(j.channels[c])) {
            out.order[size_t(count++)] = channelAxis(j.channels[c]);
            out.channels.push_back(skeleton.firstChannel(joint) + int(c));
        }
    for (int a = 0; a < 3 && count < 3; ++a)
        if (std::find(out.order.begin(), out.order.begin() + count, a) == out.order.begin() + count)
            out.order[size_t(count++)] = a;
    return out;
}

Eigen::Vector3d RotationChannels::read(const Motion& motion, int f) const
{
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < channels.size(); ++i)
        angles[Eigen::Index(i)] = motion.value(f, channels[i]);
    return angles;
}

Eigen::Vector3d RotationChannels::write(Motion& motion, int f, const Eigen::Matrix3d& local, const Eigen::Vector3d& previous) const
{
    const Eigen::Vector3d angles = matrixToEuler(order, local, previous);
    for (size_t i = 0; i < channels.size(); ++i)
        motion.setValue(f, channels[i], angles[Eigen::Index(i)]);
    return angles;
}

} // namespace evo
