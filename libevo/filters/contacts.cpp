#include "libevo/filters/contacts.h"

#include "libevo/filters/judging.h"

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

// Speeds: central differences over about 1/60 s either side of a frame (one frame at 30 fps,
// two at 120 fps), so a planted foot's mocap jitter does not read as motion.
int speedHalfWindow(double frameTime)
{
    return std::max(1, int(std::lround((1.0 / 60.0) / frameTime)));
}

} // namespace

FootPoints footPoints(const Skeleton& skeleton)
{
    FootPoints out;
    out.jointCount = skeleton.jointCount();
    const std::vector<JointPart> parts = bodyParts(skeleton);
    const double eps = 1e-6 * skeleton.restSize();
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const JointPart part = parts[size_t(j)];
        if (part.part != BodyPart::Foot && part.part != BodyPart::Toe)
            continue;
        out.ids.push_back(j);
        out.sides.push_back(part.side);
        const auto& e = skeleton.joint(j).endSite;
        if (e && e->norm() > eps) { // a zero End Site would only repeat the joint
            out.ids.push_back(out.jointCount + j);
            out.sides.push_back(part.side);
        }
    }
    return out;
}

GroundContacts detectContacts(const FootPoints& points, const Poses& poses, double frameTime,
                              const ContactSettings& settings)
{
    GroundContacts out;
    out.points = points;
    const int frames = poses.frameCount;
    const size_t n = points.ids.size();
    const int up = settings.upAxis;
    out.frames.resize(size_t(frames));
    out.soleOffset.assign(n, 0.0);
    out.groundLevel = std::isfinite(settings.groundLevel) ? settings.groundLevel : 0.0;
    if (n == 0 || frames == 0 || poses.endSites.empty())
        return out;

    // Standing heights (10th percentile) and sole offsets.
    std::vector<double> values(static_cast<size_t>(frames));
    std::vector<double> standing(n);
    for (size_t i = 0; i < n; ++i) {
        for (int f = 0; f < frames; ++f)
            values[size_t(f)] = contactPointPosition(poses, f, points.ids[i])[up];
        standing[i] = quantile(values, 0.1);
    }
    for (size_t i = 0; i < n; ++i) {
        double lowest = standing[i];
        for (size_t k = 0; k < n; ++k) {
            if (points.sides[k] == points.sides[i])
                lowest = std::min(lowest, standing[k]);
        }
        out.soleOffset[i] = std::clamp(standing[i] - lowest, 0.0, std::max(settings.maxSoleOffset, 0.0));
    }

    // Sole points: down the foot's rest-pose down direction (the world's -up in the rest pose,
    // where every world rotation is the identity), turned with the joint.
    out.soles.resize(size_t(frames) * n);
    for (int f = 0; f < frames; ++f) {
        for (size_t i = 0; i < n; ++i) {
            const int id = points.ids[i];
            const int joint = id < points.jointCount ? id : id - points.jointCount;
            out.soles[size_t(f) * n + i] = contactPointPosition(poses, f, id)
                                           - out.soleOffset[i] * poses.rotation(f, joint).col(up);
        }
    }

    if (!std::isfinite(settings.groundLevel)) {
        values.resize(out.soles.size());
        for (size_t k = 0; k < out.soles.size(); ++k)
            values[k] = out.soles[k][up];
        out.groundLevel = quantile(values, 0.05);
    }

    const int k = speedHalfWindow(frameTime);
    for (int f = 0; f < frames; ++f) {
        const int lo = std::max(0, f - k), hi = std::min(frames - 1, f + k);
        std::vector<int>& touching = out.frames[size_t(f)];
        for (size_t i = 0; i < n; ++i) {
            if (out.sole(f, i)[up] - out.groundLevel > settings.contactHeight)
                continue;
            const double speed = hi > lo ? (out.sole(hi, i) - out.sole(lo, i)).norm() / (double(hi - lo) * frameTime) : 0.0;
            if (speed <= settings.contactSpeed)
                touching.push_back(int(i));
        }
    }
    return out;
}

GroundContacts detectContacts(const Skeleton& skeleton, const Poses& poses, double frameTime,
                              const ContactSettings& settings)
{
    return detectContacts(footPoints(skeleton), poses, frameTime, settings);
}

} // namespace evo
