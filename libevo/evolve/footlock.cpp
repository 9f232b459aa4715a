#include "libevo/evolve/footlock.h"

#include "libevo/filters/balance.h"
#include "libevo/filters/contacts.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotation.h"

#include <Eigen/Geometry>

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

// The joint's three rotation channels (frame channel indices, listed order) and their order;
// false when it has fewer or more.
bool rotationChannels(const Skeleton& s, int joint, std::array<int, 3>& channels, RotationOrder& order)
{
    int n = 0;
    const Joint& j = s.joint(joint);
    for (size_t c = 0; c < j.channels.size(); ++c) {
        if (!isRotation(j.channels[c]))
            continue;
        if (n == 3)
            return false;
        channels[size_t(n)] = s.firstChannel(joint) + int(c);
        order[size_t(n)] = channelAxis(j.channels[c]);
        ++n;
    }
    return n == 3;
}

double smoothstep(double x)
{
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

Eigen::Vector3d flat(const Eigen::Vector3d& v, const Eigen::Vector3d& up)
{
    return v - v.dot(up) * up;
}

void writeRotation(Motion& motion, int frame, const std::array<int, 3>& channels, const RotationOrder& order, const Eigen::Matrix3d& local)
{
    const Eigen::Vector3d previous(motion.value(frame, channels[0]), motion.value(frame, channels[1]), motion.value(frame, channels[2]));
    const Eigen::Vector3d angles = matrixToEuler(order, local, previous);
    for (int i = 0; i < 3; ++i)
        motion.setValue(frame, channels[size_t(i)], angles[i]);
}

} // namespace

FootLock FootLock::prepare(const Clip& input)
{
    FootLock lock;
    lock.mSkeleton = std::make_shared<const Skeleton>(input.skeleton);
    const BodyRoles roles = findBodyRoles(input);
    lock.mUp = roles.up.vector();
    if (roles.kind == BodyKind::Other) {
        lock.mNote = QStringLiteral("no legs found (%1): feet are not locked").arg(roles.note);
        return lock;
    }
    const Poses poses = computePoses(input, true);
    const FootPoints points = footPoints(input.skeleton, bodyParts(input.skeleton, roles));
    const BalanceSettings settings = defaultBalanceSettings(input.skeleton, input.motion.frameTime(), input.motion.frameCount());
    const GroundContacts contacts = detectContacts(points, poses, input.motion.frameTime(), settings.contactSettings());
    std::vector<BodyRoles::Leg> legs = roles.groundLegs();
    const char* const bipedNames[2] = {"leftFoot", "rightFoot"};
    const char* const quadrupedNames[4] = {"leftHindFoot", "rightHindFoot", "leftForeFoot", "rightForeFoot"};
    QStringList skipped;
    for (size_t k = 0; k < legs.size(); ++k) {
        const BodyRoles::Leg& leg = legs[k];
        LegContacts out;
        out.thigh = leg.thigh;
        out.shin = leg.shin;
        out.foot = leg.foot;
        out.name = QString::fromLatin1(roles.kind == BodyKind::Quadruped && k < 4 ? quadrupedNames[k] : bipedNames[k % 2]);
        std::array<int, 3> channels{};
        RotationOrder order{};
        if (leg.thigh < 0 || leg.shin < 0 || leg.foot < 0 || !rotationChannels(input.skeleton, leg.thigh, channels, order)
            || !rotationChannels(input.skeleton, leg.shin, channels, order) || !rotationChannels(input.skeleton, leg.foot, channels, order)) {
            skipped << out.name;
            continue;
        }
        const auto ankle = std::find(points.ids.begin(), points.ids.end(), leg.foot);
        if (ankle == points.ids.end()) {
            skipped << out.name;
            continue;
        }
        const int point = int(ankle - points.ids.begin());
        int start = -1;
        for (int f = 0; f <= poses.frameCount; ++f) {
            const bool touching = f < poses.frameCount
                                  && std::find(contacts.frames[size_t(f)].begin(), contacts.frames[size_t(f)].end(), point)
                                         != contacts.frames[size_t(f)].end();
            if (touching && start < 0)
                start = f;
            if (!touching && start >= 0) {
                out.spans.emplace_back(start, f - 1);
                start = -1;
            }
        }
        std::vector<Eigen::Vector3d> ankles(size_t(poses.frameCount));
        for (int f = 0; f < poses.frameCount; ++f) {
            out.reach = std::max(out.reach, (poses.position(f, leg.foot) - poses.position(f, leg.thigh)).norm());
            ankles[size_t(f)] = poses.position(f, leg.foot);
        }
        lock.mLegs.push_back(std::move(out));
        lock.mInputAnkles.push_back(std::move(ankles));
    }
    if (!skipped.isEmpty())
        lock.mNote = QStringLiteral("not locked: %1 (a hip, knee or ankle without three rotation channels, or no ankle contact point)")
                         .arg(skipped.join(QStringLiteral(", ")));
    return lock;
}

void FootLock::apply(Motion& motion, double blendSeconds) const
{
    if (mLegs.empty() || !mSkeleton)
        return;
    const Skeleton& s = *mSkeleton;
    const int frames = motion.frameCount();
    const int blend = std::max(1, int(std::lround(blendSeconds / motion.frameTime())));
    Clip clip{QString(), s, motion, 0.0, std::nullopt};
    Poses poses = computePoses(clip);
    for (const LegContacts& leg : mLegs) {
        // Per frame: the lock's weight and where the ankle is held (horizontally).
        std::vector<double> weight(size_t(frames), 0.0);
        std::vector<Eigen::Vector3d> anchor(size_t(frames), Eigen::Vector3d::Zero());
        for (const auto& [first, last] : leg.spans) {
            if (first >= frames || last >= int(mInputAnkles[size_t(&leg - mLegs.data())].size()))
                continue; // a motion longer or shorter than the input: only the spans it shares
            const int end = std::min(last, frames - 1);
            // Where the child stands on average over the span, moving as the input's own ankle
            // moves about its average there (a child equal to the input is left as it is).
            Eigen::Vector3d mean = Eigen::Vector3d::Zero(), inputMean = Eigen::Vector3d::Zero();
            for (int f = first; f <= end; ++f) {
                mean += flat(poses.position(f, leg.foot), mUp);
                inputMean += flat(mInputAnkles[size_t(&leg - mLegs.data())][size_t(f)], mUp);
            }
            mean /= double(end - first + 1);
            inputMean /= double(end - first + 1);
            for (int f = std::max(0, first - blend); f <= std::min(frames - 1, end + blend); ++f) {
                const double w = f < first ? smoothstep(double(f - (first - blend)) / blend)
                                 : f > end ? smoothstep(double(end + blend - f) / blend)
                                           : 1.0;
                const std::vector<Eigen::Vector3d>& input = mInputAnkles[size_t(&leg - mLegs.data())];
                const int at = std::min(f, int(input.size()) - 1);
                if (w > weight[size_t(f)]) {
                    weight[size_t(f)] = w;
                    anchor[size_t(f)] = mean + flat(input[size_t(at)], mUp) - inputMean;
                }
            }
        }
        std::array<int, 3> hipChannels{}, kneeChannels{}, footChannels{};
        RotationOrder hipOrder{}, kneeOrder{}, footOrder{};
        rotationChannels(s, leg.thigh, hipChannels, hipOrder);
        rotationChannels(s, leg.shin, kneeChannels, kneeOrder);
        rotationChannels(s, leg.foot, footChannels, footOrder);
        const int hipParent = s.joint(leg.thigh).parent;
        for (int f = 0; f < frames; ++f) {
            const double w = weight[size_t(f)];
            if (w <= 0.0)
                continue;
            const Eigen::Vector3d hip = poses.position(f, leg.thigh), knee = poses.position(f, leg.shin), ankle = poses.position(f, leg.foot);
            // The target: the anchor over the ground, the ankle's own height.
            const Eigen::Vector3d own = flat(ankle, mUp);
            Eigen::Vector3d target = ankle + w * (anchor[size_t(f)] - own);
            const double upper = (knee - hip).norm(), lower = (ankle - knee).norm();
            if (upper < 1e-9 || lower < 1e-9 || (target - ankle).norm() < 1e-7 * (upper + lower))
                continue; // already there (the input's own feet)
            // Never past the input's own reach, nor folded shut.
            const double longest = std::min(leg.reach, upper + lower) * (1.0 - 1e-9);
            const double shortest = std::abs(upper - lower) + 1e-6 * (upper + lower);
            Eigen::Vector3d toTarget = target - hip;
            const double d = std::clamp(toTarget.norm(), shortest, std::max(shortest, longest));
            if (toTarget.norm() < 1e-12)
                continue;
            toTarget = toTarget.normalized() * d;
            target = hip + toTarget;
            // 1. The knee bends to the angle that makes the hip-ankle distance d, in the leg's
            //    own plane (its normal from the thigh and shin; straight legs bend forward).
            const Eigen::Vector3d thighDir = (hip - knee).normalized(), shinDir = (ankle - knee).normalized();
            Eigen::Vector3d normal = thighDir.cross(shinDir);
            if (normal.norm() < 1e-6)
                normal = thighDir.cross(poses.rotation(f, leg.shin) * Eigen::Vector3d::UnitX());
            normal.normalize();
            const double current = std::acos(std::clamp(thighDir.dot(shinDir), -1.0, 1.0));
            const double wanted = std::acos(std::clamp((upper * upper + lower * lower - d * d) / (2 * upper * lower), -1.0, 1.0));
            const Eigen::Matrix3d bend = Eigen::AngleAxisd(wanted - current, normal).toRotationMatrix();
            const Eigen::Vector3d bentAnkle = knee + bend * (ankle - knee);
            // 2. The hip turns the bent leg so that the ankle reaches the target.
            const Eigen::Matrix3d swing = Eigen::Quaterniond::FromTwoVectors(bentAnkle - hip, target - hip).toRotationMatrix();
            const Eigen::Matrix3d parent = hipParent >= 0 ? poses.rotation(f, hipParent) : Eigen::Matrix3d::Identity();
            const Eigen::Matrix3d hipWorld = swing * poses.rotation(f, leg.thigh);
            const Eigen::Matrix3d kneeWorld = swing * bend * poses.rotation(f, leg.shin);
            // The foot keeps its world orientation, eased by the same weight.
            const Eigen::Quaterniond footWas(poses.rotation(f, leg.foot));
            const Eigen::Quaterniond footCarried(Eigen::Matrix3d(swing * bend * poses.rotation(f, leg.foot)));
            const Eigen::Matrix3d footWorld = footCarried.slerp(w, footWas).toRotationMatrix();
            writeRotation(motion, f, hipChannels, hipOrder, parent.transpose() * hipWorld);
            writeRotation(motion, f, kneeChannels, kneeOrder, hipWorld.transpose() * kneeWorld);
            writeRotation(motion, f, footChannels, footOrder, kneeWorld.transpose() * footWorld);
        }
        clip.motion = motion;
        poses = computePoses(clip); // the next leg sees this one's result (they share no joint)
    }
}

double lowFootSlide(const Clip& clip)
{
    const BodyRoles roles = findBodyRoles(clip);
    if (roles.kind == BodyKind::Other || clip.motion.frameCount() < 2)
        return 0.0;
    const Poses poses = computePoses(clip);
    const Eigen::Vector3d up = roles.up.vector();
    double slide = 0.0;
    for (const BodyRoles::Leg& leg : roles.groundLegs()) {
        for (int j : {leg.foot, leg.toe}) {
            if (j < 0)
                continue;
            double lowest = INFINITY;
            for (int f = 0; f < poses.frameCount; ++f)
                lowest = std::min(lowest, poses.position(f, j).dot(up));
            for (int f = 0; f + 1 < poses.frameCount; ++f) {
                const Eigen::Vector3d a = poses.position(f, j), b = poses.position(f + 1, j);
                if (a.dot(up) - lowest <= 0.02 * roles.height && b.dot(up) - lowest <= 0.02 * roles.height)
                    slide += flat(b - a, up).norm();
            }
        }
    }
    return slide / clip.motion.duration();
}

} // namespace evo
