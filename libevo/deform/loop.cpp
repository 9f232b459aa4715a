#include "libevo/deform/loop.h"

#include "libevo/deform/channelref.h"
#include "libevo/filters/balance.h"
#include "libevo/filters/contacts.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evo {

namespace {

Error refused(const QString& message)
{
    return Error{QString(), 0, message};
}

// The body's heading frame at a frame (columns forward, left, up; up fixed): left from the
// right hip to the left one (else the shoulders, else the root's own left) laid on the ground.
Eigen::Matrix3d headingFrame(const Poses& poses, int f, const BodyRoles& roles, int root)
{
    const Eigen::Vector3d up = roles.up.vector();
    Eigen::Vector3d left = poses.rotation(f, root) * up.cross(roles.forward.vector());
    const int pairs[2][2] = {{roles.legs[0].thigh, roles.legs[1].thigh}, {roles.arms[0].upperArm, roles.arms[1].upperArm}};
    for (const auto& pair : pairs) {
        if (pair[0] >= 0 && pair[1] >= 0) {
            left = poses.position(f, pair[0]) - poses.position(f, pair[1]);
            break;
        }
    }
    left -= left.dot(up) * up;
    if (left.norm() < 1e-9)
        left = up.cross(roles.forward.vector());
    left.normalize();
    Eigen::Matrix3d h;
    h.col(0) = left.cross(up);
    h.col(1) = left;
    h.col(2) = up;
    return h;
}

int rootJoint(const BodyRoles& roles)
{
    return roles.pelvis >= 0 ? roles.pelvis : 0;
}

// Per frame, whether each side has a foot on the ground.
struct Stances {
    std::vector<int> left, right; // prefix counts: frames [0, f) with a left / right contact
    bool any(const std::vector<int>& prefix, int a, int b) const { return prefix[size_t(b)] - prefix[size_t(a)] > 0; }
};

Stances stances(const Clip& clip, const BodyRoles& roles)
{
    const Poses poses = computePoses(clip, true);
    const FootPoints points = footPoints(clip.skeleton, bodyParts(clip.skeleton, roles));
    const BalanceSettings settings = defaultBalanceSettings(clip.skeleton, clip.motion.frameTime(), clip.motion.frameCount());
    const GroundContacts contacts = detectContacts(points, poses, clip.motion.frameTime(), settings.contactSettings());
    Stances s;
    s.left.assign(size_t(poses.frameCount) + 1, 0);
    s.right.assign(size_t(poses.frameCount) + 1, 0);
    for (int f = 0; f < poses.frameCount; ++f) {
        bool l = false, r = false;
        for (int i : contacts.frames[size_t(f)]) {
            l = l || points.sides[size_t(i)] == Side::Left;
            r = r || points.sides[size_t(i)] == Side::Right;
        }
        s.left[size_t(f) + 1] = s.left[size_t(f)] + l;
        s.right[size_t(f) + 1] = s.right[size_t(f)] + r;
    }
    return s;
}

// The joint that carries the body over the ground: on the path from the skeleton's root to the
// pelvis, the one whose position channels vary most over the clip (the root when none do).
int travellingJoint(const Clip& clip, int pelvis)
{
    const Skeleton& s = clip.skeleton;
    int best = 0;
    double most = 0.0;
    for (int j = pelvis; j >= 0; j = s.joint(j).parent) {
        const int first = s.firstChannel(j);
        for (size_t c = 0; c < s.joint(j).channels.size(); ++c) {
            if (isRotation(s.joint(j).channels[c]))
                continue;
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (int f = 0; f < clip.motion.frameCount(); ++f) {
                lo = std::min(lo, clip.motion.value(f, first + int(c)));
                hi = std::max(hi, clip.motion.value(f, first + int(c)));
            }
            if (hi - lo > most) {
                most = hi - lo;
                best = j;
            }
        }
    }
    return best;
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    const size_t k = std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

} // namespace

LoopMetric::LoopMetric(const Clip& clip)
{
    const BodyRoles roles = findBodyRoles(clip);
    const Poses poses = computePoses(clip);
    mFrames = poses.frameCount;
    mJoints = poses.jointCount;
    mHeight = roles.height > 0 ? roles.height : 1.0;
    const int root = rootJoint(roles);
    const Eigen::Vector3d up = roles.up.vector();
    const size_t width = size_t(mJoints) * 3 + 1;
    mFeatures.resize(size_t(mFrames) * width);
    for (int f = 0; f < mFrames; ++f) {
        const Eigen::Matrix3d toBody = headingFrame(poses, f, roles, root).transpose();
        float* out = mFeatures.data() + size_t(f) * width;
        for (int j = 0; j < mJoints; ++j) {
            const Eigen::Vector3d q = toBody * (poses.position(f, j) - poses.position(f, root));
            for (int k = 0; k < 3; ++k)
                out[3 * j + k] = float(q[k]);
        }
        out[width - 1] = float(poses.position(f, root).dot(up));
    }
}

double LoopMetric::distance(int a, int b) const
{
    const size_t width = size_t(mJoints) * 3 + 1;
    const float* x = mFeatures.data() + size_t(a) * width;
    const float* y = mFeatures.data() + size_t(b) * width;
    float largest = 0.0f;
    for (int j = 0; j < mJoints; ++j) {
        const float dx = x[3 * j] - y[3 * j], dy = x[3 * j + 1] - y[3 * j + 1], dz = x[3 * j + 2] - y[3 * j + 2];
        largest = std::max(largest, dx * dx + dy * dy + dz * dz);
    }
    return double(std::sqrt(largest)) + std::abs(double(x[width - 1] - y[width - 1]));
}

std::vector<double> LoopMetric::steps() const
{
    std::vector<double> out;
    for (int f = 0; f + 1 < mFrames; ++f)
        out.push_back(distance(f, f + 1));
    return out;
}

double LoopMetric::typicalStep() const
{
    return percentile(steps(), 0.95);
}

Result<LoopResult> makeLoop(const Clip& clip, const LoopOptions& options)
{
    const int frames = clip.motion.frameCount();
    const double dt = clip.motion.frameTime();
    const int minFrames = std::max(2, int(std::ceil(options.minSeconds / dt - 1e-9)));
    const int maxFrames = std::max(2 * minFrames, int(std::floor(options.maxSeconds / dt + 1e-9)));
    double wrap = 0.0;
    const bool loopsAlready = clipLoops(clip, &wrap);
    const QString already = loopsAlready ? QStringLiteral(" (it already loops: its wrap step is %1 of body height)").arg(wrap, 0, 'f', 4) : QString();
    if (frames < minFrames + 1)
        return refused(QStringLiteral("the clip lasts %1 s: a loop needs a cycle of at least %2 s%3")
                           .arg(dt * std::max(0, frames - 1), 0, 'f', 2)
                           .arg(options.minSeconds, 0, 'f', 2)
                           .arg(already));
    const BodyRoles roles = findBodyRoles(clip);
    const LoopMetric metric(clip);
    const Stances stance = stances(clip, roles);
    const Poses poses = computePoses(clip);
    const int root = rootJoint(roles);
    const Eigen::Vector3d up = roles.up.vector();
    auto travel = [&](int a, int b) {
        Eigen::Vector3d d = poses.position(b, root) - poses.position(a, root);
        d -= d.dot(up) * up;
        return d.norm();
    };
    const double minTravel = 0.1 * metric.bodyHeight();
    int bestStart = -1, bestEnd = -1;
    double best = std::numeric_limits<double>::infinity();
    bool travelled = false, stood = false;
    for (int s = 0; s + minFrames < frames; ++s) {
        for (int e = s + minFrames; e < frames && e - s <= maxFrames; ++e) {
            if (travel(s, e) < minTravel)
                continue;
            travelled = true;
            if (!stance.any(stance.left, s, e) || !stance.any(stance.right, s, e))
                continue;
            stood = true;
            const double d = metric.distance(s, e);
            if (d < best - 1e-12) {
                best = d;
                bestStart = s;
                bestEnd = e;
            }
        }
    }
    if (bestStart < 0) {
        if (!travelled)
            return refused(QStringLiteral("no cycle found: the body does not travel a tenth of its height in any %1 s "
                                          "(a walk in place or a standing clip does not loop by travelling)%2")
                               .arg(options.minSeconds, 0, 'f', 2)
                               .arg(already));
        return refused(QStringLiteral("no cycle found: no stretch of at least %1 s has both feet on the ground in turn%2%3")
                           .arg(options.minSeconds, 0, 'f', 2)
                           .arg(stood ? QString() : QStringLiteral(" (no foot contact found on one side)"))
                           .arg(already));
    }

    // Close the cycle: each channel moves by the fraction elapsed of its end-to-start difference,
    // except on the joint that carries the body over the ground (the one between the skeleton's
    // root and the pelvis whose position channels move most): its travel over the ground and its
    // heading carry on, its height and tilt close.
    const int n = bestEnd - bestStart;
    const Skeleton& skeleton = clip.skeleton;
    const int mover = travellingJoint(clip, root);
    Clip out = clip;
    out.motion = Motion(skeleton.channelCount(), n, dt);
    const int moverFirst = skeleton.firstChannel(mover);
    const Joint& moving = skeleton.joint(mover);
    const int moverParent = moving.parent;
    // Up in the mover's parent frame (its channels' axes), from the first frame of the cycle.
    const Eigen::Matrix3d parentRotation = moverParent >= 0 ? poses.rotation(bestStart, moverParent) : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d localUp = parentRotation.transpose() * up;
    // One channel of the cycle, moved by the elapsed fraction of `difference`.
    auto ramp = [&](int ch, double difference) {
        for (int k = 0; k < n; ++k)
            out.motion.setValue(k, ch, clip.motion.value(bestStart + k, ch) - difference * double(k) / double(n));
    };
    for (int ch = 0; ch < skeleton.channelCount(); ++ch) {
        const Channel c = channelRefAt(skeleton, ch).channel;
        const bool moverChannel = ch >= moverFirst && ch < moverFirst + int(moving.channels.size());
        double difference = clip.motion.value(bestEnd, ch) - clip.motion.value(bestStart, ch);
        if (isRotation(c))
            difference = std::remainder(difference, 360.0);
        if (moverChannel) {
            if (isRotation(c))
                continue; // below
            difference *= localUp[channelAxis(c)] * localUp[channelAxis(c)]; // only the height closes
        }
        ramp(ch, difference);
    }
    // The mover's rotation: heading (the turn about up) kept, tilt closed by a growing turn.
    std::vector<int> turns;
    RotationOrder order{};
    for (size_t c = 0; c < moving.channels.size(); ++c)
        if (isRotation(moving.channels[c])) {
            if (turns.size() < 3)
                order[turns.size()] = channelAxis(moving.channels[c]);
            turns.push_back(moverFirst + int(c));
        }
    if (turns.size() == 3) {
        auto worldAt = [&](int f) {
            const Eigen::Matrix3d parent = moverParent >= 0 ? poses.rotation(f, moverParent) : Eigen::Matrix3d::Identity();
            return Eigen::Matrix3d(parent * eulerToMatrix(order, Eigen::Vector3d(clip.motion.value(f, turns[0]), clip.motion.value(f, turns[1]),
                                                                                 clip.motion.value(f, turns[2]))));
        };
        // Heading: the turn about up that lays the body's rest forward along the joint's own
        // forward on the ground.
        const Eigen::Matrix3d rest = worldAt(bestStart);
        const Eigen::Vector3d restForward = rest.transpose() * roles.forward.vector(); // the joint's forward, in its frame
        auto heading = [&](const Eigen::Matrix3d& world) {
            Eigen::Vector3d forward = world * restForward;
            forward -= forward.dot(up) * up;
            if (forward.norm() < 1e-9)
                return Eigen::Matrix3d(Eigen::Matrix3d::Identity());
            return Eigen::Matrix3d(Eigen::Quaterniond::FromTwoVectors(roles.forward.vector(), forward.normalized()).toRotationMatrix());
        };
        const Eigen::Matrix3d a = worldAt(bestStart), b = worldAt(bestEnd);
        const Eigen::Quaterniond tiltStart(Eigen::Matrix3d(heading(a).transpose() * a)), tiltEnd(Eigen::Matrix3d(heading(b).transpose() * b));
        const Eigen::Quaterniond closing = tiltStart * tiltEnd.inverse(); // turns the end's tilt into the start's
        Eigen::Vector3d previous(clip.motion.value(bestStart, turns[0]), clip.motion.value(bestStart, turns[1]),
                                 clip.motion.value(bestStart, turns[2]));
        for (int k = 0; k < n; ++k) {
            const Eigen::Matrix3d world = worldAt(bestStart + k);
            const Eigen::Matrix3d h = heading(world);
            const Eigen::Quaterniond part = Eigen::Quaterniond::Identity().slerp(double(k) / double(n), closing);
            const Eigen::Matrix3d closed = h * part.toRotationMatrix() * h.transpose() * world;
            const Eigen::Matrix3d parent = moverParent >= 0 ? poses.rotation(bestStart + k, moverParent) : Eigen::Matrix3d::Identity();
            previous = matrixToEuler(order, parent.transpose() * closed, previous);
            for (int i = 0; i < 3; ++i)
                out.motion.setValue(k, turns[size_t(i)], previous[i]);
        }
    } else {
        for (int ch : turns)
            ramp(ch, std::remainder(clip.motion.value(bestEnd, ch) - clip.motion.value(bestStart, ch), 360.0));
    }
    LoopResult result;
    result.start = bestStart;
    result.end = bestEnd;
    result.frames = n;
    result.wrapBefore = metric.distance(bestEnd - 1, bestStart) / metric.bodyHeight();
    result.typicalStep = metric.typicalStep() / metric.bodyHeight();
    const LoopMetric looped(out);
    result.wrapAfter = looped.distance(n - 1, 0) / metric.bodyHeight();
    result.clip = std::move(out);
    return result;
}

Result<SearchSpace> spaceOnExcerpt(const SearchSpace& space, int frames, int start, int end)
{
    SearchSpace out = space;
    const double last = end - start - 1;
    for (Deformer& d : out.deformers) {
        if (auto* lattice = std::get_if<LatticeDeformer>(&d)) {
            const bool whole = lattice->startFrame <= 0.0 && lattice->endFrame >= frames - 1;
            const double a = whole ? 0.0 : std::max(0.0, lattice->startFrame - start);
            const double b = whole ? last : std::min(last, lattice->endFrame - start);
            if (!(b - a >= 1.0))
                return refused(QStringLiteral("the lattice %1 (frames %2–%3) lies outside the cycle (frames %4–%5): "
                                              "move its window or delete it first")
                                   .arg(lattice->name)
                                   .arg(lattice->startFrame)
                                   .arg(lattice->endFrame)
                                   .arg(start)
                                   .arg(end - 1));
            lattice->startFrame = a;
            lattice->endFrame = b;
        } else if (auto* displacement = std::get_if<DisplacementDeformer>(&d)) {
            std::vector<Pin> kept;
            for (Pin pin : displacement->pins) {
                pin.frame -= start;
                if (pin.frame >= 0 && pin.frame <= int(last))
                    kept.push_back(pin);
            }
            displacement->pins = std::move(kept);
        }
    }
    return out;
}

bool clipLoops(const Clip& clip, double* wrap)
{
    const LoopMetric metric(clip);
    if (metric.frameCount() < 3)
        return false;
    const double step = metric.distance(metric.frameCount() - 1, 0);
    if (wrap)
        *wrap = step / metric.bodyHeight();
    return step <= 1.5 * metric.typicalStep();
}

} // namespace evo
