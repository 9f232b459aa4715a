#include "libevo/motion/reframe.h"

#include <cmath>

namespace evo {

Clip reframeClip(const Clip& clip, const Eigen::Matrix3d& rotation, double scale)
{
    // Where each axis goes: R e_a = sign[a] · e_target[a].
    int target[3] = {0, 1, 2};
    double sign[3] = {1, 1, 1};
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            if (std::abs(rotation(b, a)) > 0.5) {
                target[a] = b;
                sign[a] = rotation(b, a) > 0 ? 1.0 : -1.0;
            }
        }
    }
    Clip out = clip;
    out.skeleton = Skeleton();
    std::vector<double> factor(size_t(clip.skeleton.channelCount()), 1.0);
    for (const Joint& joint : clip.skeleton.joints()) {
        Joint turned = joint;
        turned.offset = scale * (rotation * joint.offset);
        if (joint.endSite)
            turned.endSite = scale * (rotation * *joint.endSite);
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const Channel channel = joint.channels[c];
            const int axis = channelAxis(channel);
            const int base = isRotation(channel) ? int(Channel::Xrotation) : int(Channel::Xposition);
            turned.channels[c] = Channel(base + target[axis]);
            factor[size_t(clip.skeleton.firstChannel(out.skeleton.jointCount())) + c] =
                sign[axis] * (isRotation(channel) ? 1.0 : scale);
        }
        out.skeleton.addJoint(std::move(turned));
    }
    const int channels = clip.motion.channelCount();
    std::vector<double>& values = out.motion.values();
    for (size_t i = 0; i < values.size(); ++i)
        values[i] *= factor[i % size_t(channels)];
    return out;
}

} // namespace evo
