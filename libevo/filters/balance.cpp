#include "libevo/filters/balance.h"

#include "libevo/filters/convexhull.h"

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

// File units are estimated from the skeleton's standing height, taken to be an adult's
// (judging.h, kAssumedBodyHeightCm).
constexpr double kGravity = 9.81; // m/s^2

} // namespace

// The defaults, all relative to the body height H (bodyHeight()) so that one default fits any
// clip:
//  - gravity: 9.81 m/s^2 with H taken as 1.75 m (file units per metre = H / 1.75);
//  - contactHeight 0.05 H (8.75 cm for a 1.75 m adult) between a sole point and the ground: the
//    sole points of a planted foot read within a cm or two of the ground, and a foot in
//    mid-swing (clearing the ground by a few cm, but fast) is told apart by its speed;
//  - contactSpeed 0.5 H per second (0.9 m/s): a planted sole point moves at a few cm/s and a
//    swinging foot at 2-5 m/s; in between are the instants a foot lands or leaves;
//  - footWidth 0.055 H, the foot breadth of Drillis and Contini's body-segment proportions;
//  - maxSoleOffset 0.1 H: an ankle stands about 0.05 H above its sole, and a joint held further
//    above the rest of its foot all clip long is not standing on a sole;
//  - smoothingTime 0.1 s: walking's ZMP moves with the step (about 2 Hz); mocap position noise
//    grows as 1 / dt^2 in the acceleration, and fits over +-0.05 s still put captured walks'
//    ZMPs tens of cm off;
//  - tolerance: kBalanceToleranceCm (balance.h) of ZMP distance outside the support beyond the
//    input's, at the 90th percentile of the frames (see balance.h for why and the figures).
BalanceSettings defaultBalanceSettings(const Skeleton& skeleton, double frameTime, int frameCount)
{
    (void)frameTime; // per-frame allowances need no frame rate; kept for a uniform filter API
    const double height = bodyHeight(skeleton);
    BalanceSettings s;
    s.upAxis = upAxis(skeleton);
    s.gravity = kGravity * 100.0 / centimetresPerUnit(skeleton);
    s.contactHeight = 0.05 * height;
    s.contactSpeed = 0.5 * height;
    s.footWidth = 0.055 * height;
    s.smoothingTime = 0.1;
    s.maxSoleOffset = 0.1 * height;
    (void)frameCount; // a mean over frames needs no clip length either
    s.tolerance = kBalanceToleranceCm;
    return s;
}

BalanceResult evaluateBalance(const Skeleton& skeleton, const Motion& motion, const Poses& poses,
                              const MassModel& model, const BalanceSettings& settings, const std::vector<double>& reference)
{
    if (!settings.enabled)
        return {};
    return evaluateBalance(detectContacts(skeleton, poses, motion.frameTime(), settings.contactSettings()),
                           motion, poses, model, settings, BalanceReference{reference, centimetresPerUnit(skeleton)});
}

BalanceResult evaluateBalance(const GroundContacts& contacts, const Motion& motion, const Poses& poses,
                              const MassModel& model, const BalanceSettings& settings,
                              const BalanceReference& reference)
{
    BalanceResult result;
    if (!settings.enabled)
        return result;
    const int frames = poses.frameCount;
    const size_t segments = model.segments.size();
    const double dt = motion.frameTime();
    const int up = settings.upAxis;
    const int a0 = up == 0 ? 1 : 0, a1 = up == 2 ? 1 : 2;

    const double ground = contacts.groundLevel;
    result.groundLevel = ground;

    // Segment centres, frame-major.
    std::vector<Eigen::Vector3d> centre(size_t(frames) * segments);
    for (int f = 0; f < frames; ++f)
        segmentCentres(model, poses, f, std::span(centre).subspan(size_t(f) * segments, segments));

    // Savitzky-Golay second-derivative weights: for a quadratic fit over k = -m..m, the k^2
    // coefficient is sum (k^2 - mu) y_k / sum (k^2 - mu)^2 with mu = m (m + 1) / 3.
    const int wanted = std::max(1, int(std::lround(settings.smoothingTime / dt)));
    const int m = std::min(wanted, (frames - 1) / 2);
    std::vector<double> weight(size_t(2 * std::max(m, 0) + 1), 0.0);
    if (m >= 1) {
        const double mu = m * (m + 1) / 3.0;
        double norm = 0.0;
        for (int k = -m; k <= m; ++k)
            norm += (k * k - mu) * (k * k - mu);
        for (int k = -m; k <= m; ++k)
            weight[size_t(k + m)] = 2.0 * (k * k - mu) / norm / (dt * dt);
    }

    double totalMass = 0.0;
    for (const Segment& s : model.segments)
        totalMass += s.mass;
    const double g = settings.gravity;
    const double weightForce = totalMass * g;

    // Each foot: its first and last candidate (ankle and toe tip), for the foot's axis.
    const size_t n = contacts.points.ids.size();
    std::vector<size_t> footFirst(n), footLast(n);
    for (size_t i = 0; i < n; ++i) {
        footFirst[i] = footLast[i] = i;
        for (size_t k = 0; k < n; ++k) {
            if (contacts.points.sides[k] == contacts.points.sides[i]) {
                footFirst[i] = std::min(footFirst[i], k);
                footLast[i] = std::max(footLast[i], k);
            }
        }
    }
    const double halfWidth = 0.5 * settings.footWidth;

    result.zmp.resize(size_t(frames));
    result.support.resize(size_t(frames));
    result.contacts.resize(size_t(frames));
    result.frameError.assign(size_t(frames), 0.0);
    std::vector<int> all(n);
    for (size_t i = 0; i < n; ++i)
        all[i] = int(i);
    std::vector<Eigen::Vector2d> points;
    points.reserve(3 * n);
    for (int f = 0; f < frames; ++f) {
        const int fit = m >= 1 ? std::clamp(f, m, frames - 1 - m) : f;
        double num0 = 0.0, num1 = 0.0, den = 0.0;
        for (size_t i = 0; i < segments; ++i) {
            Eigen::Vector3d acc = Eigen::Vector3d::Zero();
            if (m >= 1) {
                for (int k = -m; k <= m; ++k)
                    acc += weight[size_t(k + m)] * centre[size_t(fit + k) * segments + i];
            }
            const Eigen::Vector3d& c = centre[size_t(f) * segments + i];
            const double mass = model.segments[i].mass;
            const double vertical = mass * (acc[up] + g);
            const double h = c[up] - ground;
            den += vertical;
            num0 += vertical * c[a0] - mass * acc[a0] * h;
            num1 += vertical * c[a1] - mass * acc[a1] * h;
        }
        const double carried = weightForce > 0.0 ? den / weightForce : 0.0;
        if (carried >= 0.01)
            result.zmp[size_t(f)] = Eigen::Vector2d(num0 / den, num1 / den);

        const std::vector<int>& touching = contacts.frames[size_t(f)];
        for (const int i : touching)
            result.contacts[size_t(f)].push_back(contacts.points.ids[size_t(i)]);
        const bool airborne = touching.empty() ? carried < 0.5 : !result.zmp[size_t(f)];
        if (airborne) {
            ++result.flightFrames;
            continue;
        }
        if (touching.empty())
            ++result.unsupportedFrames;
        points.clear();
        for (const int i : touching.empty() ? all : touching) {
            const Eigen::Vector2d p = groundPlane(contacts.sole(f, size_t(i)), up);
            points.push_back(p);
            const Eigen::Vector2d axis = groundPlane(contacts.sole(f, footLast[size_t(i)]), up)
                                         - groundPlane(contacts.sole(f, footFirst[size_t(i)]), up);
            const double length = axis.norm();
            if (halfWidth > 0.0 && length > 1e-3 * halfWidth) {
                const Eigen::Vector2d across = Eigen::Vector2d(-axis.y(), axis.x()) * (halfWidth / length);
                points.push_back(p + across);
                points.push_back(p - across);
            }
        }
        std::vector<Eigen::Vector2d> hull = convexHull(points);
        if (settings.supportScale != 1.0)
            hull = scaleAbout(hull, hullCentroid(hull), settings.supportScale);
        const double d = hull.empty() ? 0.0 : distanceToHull(*result.zmp[size_t(f)], hull);
        result.frameError[size_t(f)] = d;
        if (!touching.empty())
            result.support[size_t(f)] = std::move(hull);
    }

    // Judged against the input: only the distance beyond the input's own counts.
    result.addedError.assign(size_t(frames), 0.0);
    const int inputFrames = int(reference.frameError.size());
    for (int f = 0; f < frames; ++f) {
        const int r = referenceFrame(f, frames, inputFrames);
        const double own = r >= 0 ? reference.frameError[size_t(r)] : 0.0;
        const double added = std::max(0.0, result.frameError[size_t(f)] - own) * reference.cmPerUnit;
        result.addedError[size_t(f)] = added;
    }
    result.error = scoreOf(result.addedError);
    result.pass = result.error <= settings.tolerance;
    return result;
}

} // namespace evo
