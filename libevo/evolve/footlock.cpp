#include "libevo/evolve/footlock.h"

#include "libevo/filters/balance.h"
#include "libevo/filters/contacts.h"
#include "libevo/deform/loop.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotationchannels.h"

#include <Eigen/Geometry>

#include <QStringList>

#include <algorithm>
#include <array>
#include <cmath>

namespace evo {

namespace {

// Whether the joint has exactly three rotation channels (what the IK writes).
bool threeRotations(const Skeleton& s, int joint)
{
    const std::vector<Channel>& channels = s.joint(joint).channels;
    return std::count_if(channels.begin(), channels.end(), isRotation) == 3;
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

// The joint's local rotation written as its angles nearest to the frame's own.
void writeRotation(Motion& motion, int frame, const RotationChannels& channels, const Eigen::Matrix3d& local)
{
    channels.write(motion, frame, local, channels.read(motion, frame));
}

// How close to the ground (body heights) a foot that has touched it is still down: lowFootSlide's
// band.
constexpr double kLowFoot = 0.02;

// Whether `joint` is `ancestor` or below it.
bool within(const Skeleton& s, int joint, int ancestor)
{
    for (; joint >= 0; joint = s.joint(joint).parent)
        if (joint == ancestor)
            return true;
    return false;
}

// Where one span holds a foot: the input's foot carried by a turn about up and a shift.
struct Placement {
    Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
    Eigen::Vector3d inputMean = Eigen::Vector3d::Zero(), childMean = Eigen::Vector3d::Zero();
    Eigen::Vector3d ankle(const Eigen::Vector3d& input) const { return childMean + turn * (input - inputMean); }
};

} // namespace

FootLock FootLock::prepare(const Clip& input)
{
    FootLock lock;
    lock.mSkeleton = std::make_shared<const Skeleton>(input.skeleton);
    const BodyRoles roles = findBodyRoles(input);
    lock.mUp = roles.up.vector();
    lock.mLoops = clipLoops(input);
    if (roles.kind == BodyKind::Other) {
        lock.mNote = QStringLiteral("no legs found (%1): feet are not locked").arg(roles.note);
        return lock;
    }
    const Skeleton& s = input.skeleton;
    const Poses poses = computePoses(input, true);
    const FootPoints points = footPoints(s, bodyParts(s, roles));
    const BalanceSettings settings = defaultBalanceSettings(s, input.motion.frameTime(), input.motion.frameCount());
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
        if (leg.thigh < 0 || leg.shin < 0 || leg.foot < 0 || !threeRotations(s, leg.thigh) || !threeRotations(s, leg.shin)
            || !threeRotations(s, leg.foot)
            || std::find(points.ids.begin(), points.ids.end(), leg.foot) == points.ids.end()) {
            skipped << out.name;
            continue;
        }
        if (leg.toe >= 0 && s.joint(leg.toe).parent == leg.foot && threeRotations(s, leg.toe))
            out.toe = leg.toe;
        // The foot's own contact points: the ankle, the toe and everything below them.
        std::vector<int> mine;
        for (size_t p = 0; p < points.ids.size(); ++p) {
            const int id = points.ids[p];
            if (within(s, id < points.jointCount ? id : id - points.jointCount, leg.foot))
                mine.push_back(int(p));
        }
        // Frames in contact, grown to the frames around them in which the foot is still down
        // (a sole point within kLowFoot body heights of the ground however fast it moves:
        // landing and toe-off), so that the lock lets go in the air, not while the foot skims
        // the ground.
        const ContactSettings cs = settings.contactSettings();
        std::vector<char> down(size_t(poses.frameCount), 0), low(size_t(poses.frameCount), 0);
        for (int f = 0; f < poses.frameCount; ++f) {
            const std::vector<int>& touching = contacts.frames[size_t(f)];
            for (int p : mine) {
                down[size_t(f)] |= std::find(touching.begin(), touching.end(), p) != touching.end();
                low[size_t(f)] |= contacts.sole(f, size_t(p))[cs.upAxis] - contacts.groundLevel <= kLowFoot * roles.height;
            }
        }
        for (int f = 1; f < poses.frameCount; ++f) // forwards, then backwards
            down[size_t(f)] |= down[size_t(f - 1)] && low[size_t(f)];
        for (int f = poses.frameCount - 2; f >= 0; --f)
            down[size_t(f)] |= down[size_t(f + 1)] && low[size_t(f)];
        int start = -1;
        for (int f = 0; f <= poses.frameCount; ++f) {
            const bool held = f < poses.frameCount && down[size_t(f)];
            if (held && start < 0)
                start = f;
            if (!held && start >= 0) {
                out.spans.emplace_back(start, f - 1);
                start = -1;
            }
        }
        std::vector<InputFoot> feet(size_t(poses.frameCount));
        for (int f = 0; f < poses.frameCount; ++f) {
            out.reach = std::max(out.reach, (poses.position(f, leg.foot) - poses.position(f, leg.thigh)).norm());
            feet[size_t(f)] = {poses.position(f, leg.foot), poses.rotation(f, leg.foot),
                               out.toe >= 0 ? poses.rotation(f, out.toe) : Eigen::Matrix3d::Identity()};
        }
        lock.mLegs.push_back(std::move(out));
        lock.mInputFeet.push_back(std::move(feet));
    }
    if (!skipped.isEmpty())
        lock.mNote = QStringLiteral("not locked: %1 (a hip, knee or ankle without three rotation channels, or no ankle contact point)")
                         .arg(skipped.join(QStringLiteral(", ")));
    return lock;
}

FootLock FootLock::following(const std::vector<FootContacts>& contacts, const std::vector<std::vector<Eigen::Vector3d>>& ankles) const
{
    FootLock out = *this;
    for (size_t l = 0; l < out.mLegs.size(); ++l) {
        const auto it = std::find_if(contacts.begin(), contacts.end(), [&](const FootContacts& c) { return c.foot == out.mLegs[l].name; });
        out.mLegs[l].spans = it != contacts.end() ? it->spans : std::vector<std::pair<int, int>>{};
        if (l < ankles.size() && ankles[l].size() == out.mInputFeet[l].size())
            for (size_t f = 0; f < ankles[l].size(); ++f)
                out.mInputFeet[l][f].ankle = ankles[l][f];
    }
    return out;
}

void holdRetargetedFeet(const Retargeter& retargeter, const Clip& source, Clip& retargeted)
{
    const FootLock sourceLock = FootLock::prepare(source);
    const FootLock targetLock = FootLock::prepare(retargeted);
    if (sourceLock.empty() || targetLock.empty())
        return;
    const Poses poses = computePoses(source);
    const Eigen::Matrix3d turn = retargeter.legRatio() * retargeter.bodyTurn();
    std::vector<std::vector<Eigen::Vector3d>> ankles;
    for (const LegContacts& leg : targetLock.legs()) {
        std::vector<Eigen::Vector3d> path;
        const auto it = std::find_if(sourceLock.legs().begin(), sourceLock.legs().end(), [&](const LegContacts& l) { return l.name == leg.name; });
        if (it != sourceLock.legs().end())
            for (int f = 0; f < poses.frameCount; ++f)
                path.push_back(turn * poses.position(f, it->foot));
        ankles.push_back(std::move(path));
    }
    const std::vector<FootContacts> contacts = sourceLock.contacts();
    targetLock.following(contacts, ankles).apply(retargeted.motion);
    retargeted.contacts = contacts;
}

Clip retargetWithFeet(const Retargeter& retargeter, const Clip& source)
{
    Clip out = retargeter.apply(source.motion, source.name);
    holdRetargetedFeet(retargeter, source, out);
    if (!source.contacts.empty())
        out.contacts = source.contacts; // the spans it is known by (a variant's locked ones), on the same frames
    return out;
}

void FootLock::apply(Motion& motion, double blendSeconds) const
{
    if (mLegs.empty() || !mSkeleton)
        return;
    const Skeleton& s = *mSkeleton;
    const int frames = motion.frameCount();
    const int blend = std::max(1, int(std::lround(blendSeconds / motion.frameTime())));
    // One forward kinematics for all legs: they share no joint, and no leg's joints lie below
    // another's, so a leg's IK never moves what the next one reads.
    std::vector<int> ends; // the legs' last joints: their chains are all the lock reads
    for (const LegContacts& leg : mLegs)
        ends.push_back(leg.toe >= 0 ? leg.toe : leg.foot);
    const Poses poses = computeChainPoses(s, motion, ends);
    // Two horizontal axes, for headings about up.
    const Eigen::Vector3d side = std::abs(mUp.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d h1 = flat(side, mUp).normalized(), h2 = mUp.cross(h1);
    for (size_t l = 0; l < mLegs.size(); ++l) {
        const LegContacts& leg = mLegs[l];
        const std::vector<InputFoot>& input = mInputFeet[l];
        // Per frame: the lock's weight and the placement of the span that holds it most.
        std::vector<double> weight(size_t(frames), 0.0);
        std::vector<Placement> placement(static_cast<size_t>(frames));
        for (const auto& [first, last] : leg.spans) {
            if (first >= frames)
                continue; // a motion shorter than the input: only the spans it shares
            const int end = std::min(last, frames - 1);
            // The child's own foot over the span, against the input's: mean ankle positions and
            // the mean heading of the child's foot relative to the input's (a child equal to
            // the input gets the identity and is left as it is).
            Placement p;
            double sine = 0.0, cosine = 0.0;
            for (int f = first; f <= end; ++f) {
                p.childMean += poses.position(f, leg.foot);
                p.inputMean += input[size_t(f)].ankle;
                const Eigen::Vector3d turned = poses.rotation(f, leg.foot) * input[size_t(f)].foot.transpose() * h1;
                sine += turned.dot(h2);
                cosine += turned.dot(h1);
            }
            p.childMean /= double(end - first + 1);
            p.inputMean /= double(end - first + 1);
            p.turn = Eigen::AngleAxisd(std::atan2(sine, cosine), mUp).toRotationMatrix();
            for (int f = std::max(0, first - blend); f <= std::min({frames - 1, end + blend, int(input.size()) - 1}); ++f) {
                const double w = f < first ? smoothstep(double(f - (first - blend)) / blend)
                                 : f > end ? smoothstep(double(end + blend - f) / blend)
                                           : 1.0;
                if (w > weight[size_t(f)]) {
                    weight[size_t(f)] = w;
                    placement[size_t(f)] = p;
                }
            }
        }
        const RotationChannels hipChannels = RotationChannels::of(s, leg.thigh), kneeChannels = RotationChannels::of(s, leg.shin),
                               footChannels = RotationChannels::of(s, leg.foot),
                               toeChannels = leg.toe >= 0 ? RotationChannels::of(s, leg.toe) : RotationChannels{};
        const int hipParent = s.joint(leg.thigh).parent;
        for (int f = 0; f < frames; ++f) {
            // On a loop the lock lets go towards both ends, so the frame after the last is still
            // the first (a held foot's placement differs from span to span).
            const double w = weight[size_t(f)] * (mLoops ? smoothstep(double(std::min(f, frames - 1 - f)) / blend) : 1.0);
            if (w <= 0.0)
                continue;
            const Placement& p = placement[size_t(f)];
            const InputFoot& held = input[size_t(f)];
            const Eigen::Vector3d hip = poses.position(f, leg.thigh), knee = poses.position(f, leg.shin), ankle = poses.position(f, leg.foot);
            const Eigen::Quaterniond footWas(poses.rotation(f, leg.foot));
            const Eigen::Quaterniond footHeld(Eigen::Matrix3d(p.turn * held.foot));
            Eigen::Vector3d target = ankle + w * (p.ankle(held.ankle) - ankle);
            const double upper = (knee - hip).norm(), lower = (ankle - knee).norm();
            if (upper < 1e-9 || lower < 1e-9)
                continue;
            const bool turned = footWas.angularDistance(footHeld) > 1e-9
                                || (leg.toe >= 0 && Eigen::Quaterniond(poses.rotation(f, leg.toe))
                                                            .angularDistance(Eigen::Quaterniond(Eigen::Matrix3d(p.turn * held.toe)))
                                                        > 1e-9);
            if ((target - ankle).norm() < 1e-7 * (upper + lower) && !turned)
                continue; // already there (the input's own feet)
            // Never past the input's own reach, nor folded shut.
            const double longest = std::min(leg.reach, upper + lower) * (1.0 - 1e-9);
            const double shortest = std::abs(upper - lower) + 1e-6 * (upper + lower);
            Eigen::Vector3d toTarget = target - hip;
            if (toTarget.norm() < 1e-12)
                continue;
            const double d = std::clamp(toTarget.norm(), shortest, std::max(shortest, longest));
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
            // 3. The foot and toe turn to the held orientations, eased by the same weight.
            const Eigen::Matrix3d footWorld = footWas.slerp(w, footHeld).toRotationMatrix();
            writeRotation(motion, f, hipChannels, parent.transpose() * hipWorld);
            writeRotation(motion, f, kneeChannels, hipWorld.transpose() * kneeWorld);
            writeRotation(motion, f, footChannels, kneeWorld.transpose() * footWorld);
            if (leg.toe >= 0) {
                const Eigen::Quaterniond toeWas(poses.rotation(f, leg.toe));
                const Eigen::Matrix3d toeWorld = toeWas.slerp(w, Eigen::Quaterniond(Eigen::Matrix3d(p.turn * held.toe))).toRotationMatrix();
                writeRotation(motion, f, toeChannels, footWorld.transpose() * toeWorld);
            }
        }
    }
}

std::vector<FootContacts> FootLock::contacts() const
{
    std::vector<FootContacts> out;
    for (const LegContacts& leg : mLegs)
        out.push_back({leg.name, leg.spans});
    return out;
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
