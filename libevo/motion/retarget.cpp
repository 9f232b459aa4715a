#include "libevo/motion/retarget.h"

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotationchannels.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evo {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Error refused(const QString& message)
{
    return Error{QString(), 0, message};
}

// One frame's world pose.
struct Pose {
    std::vector<Vector3d> positions, endSites;
    std::vector<Matrix3d> rotations;
};

bool hasPositionChannel(const Skeleton& s, int joint)
{
    const std::vector<Channel>& channels = s.joint(joint).channels;
    return std::any_of(channels.begin(), channels.end(), [](Channel c) { return !isRotation(c); });
}

// Every joint's local rotation and translation in one frame of channel values.
void localTransforms(const Skeleton& s, const std::vector<double>& frame, std::vector<Matrix3d>& rotations,
                     std::vector<Vector3d>& translations)
{
    rotations.resize(size_t(s.jointCount()));
    translations.resize(size_t(s.jointCount()));
    for (int k = 0; k < s.jointCount(); ++k)
        localTransform(s.joint(k), std::span<const double>(frame).subspan(size_t(s.firstChannel(k)), s.joint(k).channels.size()),
                       rotations[size_t(k)], translations[size_t(k)]);
}

Pose poseOf(const Skeleton& s, std::span<const double> frame)
{
    Pose p;
    const size_t n = size_t(s.jointCount());
    p.positions.resize(n);
    p.rotations.resize(n);
    p.endSites.resize(n);
    computeFramePose(s, frame, p.positions, p.rotations, p.endSites);
    return p;
}

// Columns left, up, forward: the body's frame in its file's axes (right-handed: left = up × forward).
Matrix3d bodyFrame(const BodyRoles& roles)
{
    const Vector3d up = roles.up.vector(), forward = roles.forward.vector();
    Matrix3d b;
    b.col(0) = up.cross(forward).normalized();
    b.col(1) = up;
    b.col(2) = forward;
    return b;
}

double legLength(const BodyRoles& roles, const Pose& pose)
{
    double sum = 0.0;
    int n = 0;
    for (const BodyRoles::Leg& leg : roles.groundLegs()) {
        if (leg.thigh < 0 || leg.shin < 0 || leg.foot < 0)
            continue;
        sum += (pose.positions[size_t(leg.shin)] - pose.positions[size_t(leg.thigh)]).norm()
               + (pose.positions[size_t(leg.foot)] - pose.positions[size_t(leg.shin)]).norm();
        ++n;
    }
    return n > 0 ? sum / n : 0.0;
}

// The joint's longest bone in the world of `pose`: to a child, or its End Site; zero when none.
Vector3d ownBone(const Skeleton& s, const Pose& pose, int joint)
{
    Vector3d best = Vector3d::Zero();
    for (int c : s.children(joint)) {
        const Vector3d v = pose.positions[size_t(c)] - pose.positions[size_t(joint)];
        if (v.norm() > best.norm())
            best = v;
    }
    if (s.joint(joint).endSite) {
        const Vector3d v = pose.endSites[size_t(joint)] - pose.positions[size_t(joint)];
        if (v.norm() > best.norm())
            best = v;
    }
    return best;
}

// The rotation that best lays the directions of `a` along those of `b` (Kabsch, every pair
// counting the same, so that laying `b` along `a` gives the transpose: there and back is the
// identity; one pair: the shortest turn); identity when there is none.
Matrix3d laying(const std::vector<Vector3d>& a, const std::vector<Vector3d>& b)
{
    if (a.size() == 1)
        return Eigen::Quaterniond::FromTwoVectors(a[0], b[0]).toRotationMatrix();
    if (a.empty())
        return Matrix3d::Identity();
    Matrix3d h = Matrix3d::Zero();
    for (size_t i = 0; i < a.size(); ++i)
        h += a[i].normalized() * b[i].normalized().transpose();
    const Eigen::JacobiSVD<Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3d d = Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
    return svd.matrixV() * d * svd.matrixU().transpose();
}

void pair(RetargetMap& map, const std::vector<QString>& labels, int target, int source)
{
    if (target < 0 || source < 0)
        return;
    map.sourceOf[size_t(target)] = source;
    map.role[size_t(target)] = labels[size_t(target)];
}

void pairLeg(RetargetMap& map, const std::vector<QString>& labels, const BodyRoles::Leg& t, const BodyRoles::Leg& s)
{
    pair(map, labels, t.thigh, s.thigh);
    pair(map, labels, t.shin, s.shin);
    pair(map, labels, t.foot, s.foot);
    pair(map, labels, t.toe, s.toe);
}

// Two chains of joints by their place along them: the first ones together, the last ones
// together, and each joint between of the shorter chain with the joint of the longer at the same
// fraction (the longer's other joints keep their reference pose: the bone over them stays rigid).
void pairChains(RetargetMap& map, const std::vector<QString>& labels, const std::vector<int>& t, const std::vector<int>& s)
{
    const size_t shorter = std::min(t.size(), s.size()), longer = std::max(t.size(), s.size());
    for (size_t i = 0; i < shorter; ++i) {
        const size_t j = shorter == 1 ? longer - 1 : size_t(std::lround(double(i) * double(longer - 1) / double(shorter - 1)));
        if (t.size() <= s.size())
            pair(map, labels, t[i], s[j]);
        else
            pair(map, labels, t[j], s[i]);
    }
}

// The joints from `first` down to `last` (inclusive), or just `first` when `last` is not below it.
std::vector<int> chainDown(const Skeleton& sk, int first, int last)
{
    std::vector<int> up;
    for (int j = last; j >= 0; j = sk.joint(j).parent) {
        up.push_back(j);
        if (j == first)
            return {up.rbegin(), up.rend()};
    }
    return {first};
}

int subtreeSize(const Skeleton& sk, int joint)
{
    int n = 1;
    for (int c : sk.children(joint))
        n += subtreeSize(sk, c);
    return n;
}

// Joints without a role, matched by shape: an unmatched target joint whose parent is matched
// takes the unused child of that parent's source with as many joints below it and as many
// children, in child order; the roots go together when neither has a role. So a skeleton
// retargeted onto itself is carried whole (fingers, rig helpers), and a hand onto a hand of the
// same shape keeps its fingers.
void matchByShape(RetargetMap& map, const Skeleton& t, const Skeleton& s)
{
    std::vector<bool> used(size_t(s.jointCount()), false);
    for (int x : map.sourceOf)
        if (x >= 0)
            used[size_t(x)] = true;
    if (map.sourceOf[0] < 0 && !used[0]) {
        map.sourceOf[0] = 0;
        used[0] = true;
    }
    for (int j = 1; j < t.jointCount(); ++j) { // pre-order: a parent is matched first
        const int q = map.sourceOf[size_t(t.joint(j).parent)];
        if (map.sourceOf[size_t(j)] >= 0 || q < 0)
            continue;
        const int size = subtreeSize(t, j);
        const size_t kids = t.children(j).size();
        for (int c : s.children(q))
            if (!used[size_t(c)] && subtreeSize(s, c) == size && s.children(c).size() == kids) {
                map.sourceOf[size_t(j)] = c;
                used[size_t(c)] = true;
                break;
            }
    }
}

} // namespace

Result<RetargetMap> matchByRole(const Clip& source, const Clip& target)
{
    const BodyRoles rs = findBodyRoles(source), rt = findBodyRoles(target);
    if (rs.kind == BodyKind::Other)
        return refused(QStringLiteral("the source is not a biped or a quadruped (%1): joints are matched by body role").arg(rs.note));
    if (rt.kind == BodyKind::Other)
        return refused(QStringLiteral("the target is not a biped or a quadruped (%1): joints are matched by body role").arg(rt.note));
    if (rs.kind != rt.kind)
        return refused(QStringLiteral("the source is a %1 and the target a %2: a motion goes only onto a body of its own kind")
                           .arg(bodyKindName(rs.kind), bodyKindName(rt.kind)));
    const int n = target.skeleton.jointCount();
    const std::vector<QString> labels = roleLabels(rt, n);
    RetargetMap map;
    map.sourceOf.assign(size_t(n), -1);
    map.role.assign(size_t(n), QString());
    pair(map, labels, rt.pelvis, rs.pelvis);
    for (int side = 0; side < 2; ++side) {
        pairLeg(map, labels, rt.legs[side], rs.legs[side]);
        if (rt.kind == BodyKind::Quadruped) {
            pairLeg(map, labels, rt.foreLegs[side], rs.foreLegs[side]);
            continue;
        }
        const BodyRoles::Arm& a = rt.arms[side];
        const BodyRoles::Arm& b = rs.arms[side];
        pair(map, labels, a.clavicle, b.clavicle);
        pair(map, labels, a.upperArm, b.upperArm);
        pair(map, labels, a.forearm, b.forearm);
        pair(map, labels, a.hand, b.hand);
    }
    // The spines, and the necks up to the heads, by their place along the chain.
    if (!rt.spine.empty() && !rs.spine.empty())
        pairChains(map, labels, rt.spine, rs.spine);
    if (rt.neck >= 0 && rs.neck >= 0)
        pairChains(map, labels, chainDown(target.skeleton, rt.neck, rt.head), chainDown(source.skeleton, rs.neck, rs.head));
    else
        pair(map, labels, rt.head, rs.head);
    matchByShape(map, target.skeleton, source.skeleton);
    return map;
}

std::vector<double> referenceFrame(const Clip& clip)
{
    const Skeleton& s = clip.skeleton;
    const BodyRoles rest = findBodyRoles(s), roles = findBodyRoles(clip);
    const bool restStands = rest.kind != BodyKind::Other && rest.kind == roles.kind && rest.up == roles.up && rest.legs[0] == roles.legs[0];
    if (!restStands && clip.motion.frameCount() > 0) {
        const auto f = clip.motion.frame(0);
        return {f.begin(), f.end()};
    }
    std::vector<double> frame(size_t(s.channelCount()), 0.0);
    for (int j = 0; j < s.jointCount(); ++j) {
        const Joint& joint = s.joint(j);
        for (size_t c = 0; c < joint.channels.size(); ++c)
            if (!isRotation(joint.channels[c]))
                frame[size_t(s.firstChannel(j)) + c] = joint.offset[channelAxis(joint.channels[c])];
    }
    return frame;
}

// Everything apply() needs, computed once by prepare().
struct Retargeter::State {
    Skeleton source, target;
    double metresPerUnit = 0.0;
    std::optional<ClipAxes> axes;
    RetargetMap map;
    Matrix3d c = Matrix3d::Identity();            // source body frame to target body frame
    std::vector<Matrix3d> sourceRefRotations;     // per source joint, world, in its reference pose
    std::vector<Matrix3d> targetRefRotations;     // per target joint, world, in its reference pose
    std::vector<Matrix3d> aligned;                // per matched target joint: A_k
    std::vector<Matrix3d> refLocal;               // per target joint, its reference local rotation
    std::vector<Vector3d> refTranslation;         // and translation
    std::vector<Vector3d> sourceRefTranslation;   // per source joint, its reference local translation
    std::vector<bool> stretches;                  // per target joint: carries its source's translation change
    int pelvis = -1, sourcePelvis = -1, carrier = -1;
    std::vector<double> refTargetValues;          // the target's reference frame
    double legRatio = 1.0;
    QString note;
};

double Retargeter::legRatio() const { return mState ? mState->legRatio : 1.0; }
Matrix3d Retargeter::bodyTurn() const { return mState ? mState->c : Matrix3d::Identity(); }
QString Retargeter::note() const { return mState ? mState->note : QString(); }
const RetargetMap& Retargeter::map() const
{
    static const RetargetMap none;
    return mState ? mState->map : none;
}

Result<Retargeter> Retargeter::prepare(const Clip& source, const Clip& target, RetargetMap map)
{
    const Skeleton& ts = target.skeleton;
    const Skeleton& ss = source.skeleton;
    const int n = ts.jointCount();
    if (map.sourceOf.empty()) {
        auto matched = matchByRole(source, target);
        if (!matched)
            return matched.error();
        map = std::move(matched.value());
    }
    if (map.sourceOf.size() != size_t(n))
        return refused(QStringLiteral("the joint map has %1 joints, the target %2").arg(map.sourceOf.size()).arg(n));
    for (int s : map.sourceOf)
        if (s < -1 || s >= ss.jointCount())
            return refused(QStringLiteral("the joint map names source joint %1 of %2").arg(s).arg(ss.jointCount()));

    const BodyRoles rs = findBodyRoles(source), rt = findBodyRoles(target);
    const Matrix3d c = bodyFrame(rt) * bodyFrame(rs).transpose();
    const std::vector<double> refSourceValues = referenceFrame(source), refTargetValues = referenceFrame(target);
    const Pose refS = poseOf(ss, refSourceValues), refT = poseOf(ts, refTargetValues);

    auto st = std::make_shared<State>();
    const double ls = legLength(rs, refS), lt = legLength(rt, refT);
    st->legRatio = ls > 0 && lt > 0 ? lt / ls : rt.height / std::max(rs.height, 1e-12);

    // Each target joint's nearest matched ancestor (-1 for none), and the bones from every
    // matched joint to the matched joints right below it, laid once along the source's.
    std::vector<int> matchedAbove(size_t(n), -1);
    for (int k = 1; k < n; ++k) {
        const int p = ts.joint(k).parent;
        matchedAbove[size_t(k)] = map.sourceOf[size_t(p)] >= 0 ? p : matchedAbove[size_t(p)];
    }
    auto sourceRefAt = [&](int k) -> const Vector3d& { return refS.positions[size_t(map.sourceOf[size_t(k)])]; };
    std::vector<std::vector<Vector3d>> mine(static_cast<size_t>(n)), theirs(static_cast<size_t>(n));
    for (int d = 0; d < n; ++d) {
        const int k = matchedAbove[size_t(d)];
        if (map.sourceOf[size_t(d)] < 0 || k < 0)
            continue;
        const Vector3d a = refT.positions[size_t(d)] - refT.positions[size_t(k)];
        const Vector3d b = c * (sourceRefAt(d) - sourceRefAt(k));
        if (a.norm() < 1e-9 * ts.restSize() || b.norm() < 1e-9 * ss.restSize())
            continue; // a bone of no length says nothing of the turn
        mine[size_t(k)].push_back(a);
        theirs[size_t(k)].push_back(b);
    }
    std::vector<Matrix3d> lay(size_t(n), Matrix3d::Identity()), aligned(static_cast<size_t>(n), Matrix3d::Identity());
    for (int k = 0; k < n; ++k) { // pre-order: an ancestor's laying is known
        const int s = map.sourceOf[size_t(k)];
        if (s < 0)
            continue;
        if (mine[size_t(k)].empty()) {
            const Vector3d a = ownBone(ts, refT, k), b = c * ownBone(ss, refS, s);
            if (a.norm() > 1e-9 && b.norm() > 1e-9)
                lay[size_t(k)] = laying({a}, {b});
            else if (matchedAbove[size_t(k)] >= 0)
                lay[size_t(k)] = lay[size_t(matchedAbove[size_t(k)])];
        } else {
            lay[size_t(k)] = laying(mine[size_t(k)], theirs[size_t(k)]);
        }
        aligned[size_t(k)] = lay[size_t(k)] * refT.rotations[size_t(k)];
    }

    // The reference's local rotations and translations, and where the pelvis's travel goes.
    std::vector<Matrix3d> refLocal;
    std::vector<Vector3d> refTranslation;
    localTransforms(ts, refTargetValues, refLocal, refTranslation);
    auto hasPosition = [&](int k) { return hasPositionChannel(ts, k); };
    // A matched joint with position channels whose source has them too moves off its reference
    // as its source does (the change in the world, scaled by legRatio): a rig whose bones
    // stretch, or the same rig carried whole.
    std::vector<Matrix3d> sourceRefLocal;
    std::vector<Vector3d> sourceRefTranslation;
    localTransforms(ss, refSourceValues, sourceRefLocal, sourceRefTranslation);
    std::vector<bool> stretches(size_t(n), false);
    for (int k = 1; k < n; ++k) {
        const int src = map.sourceOf[size_t(k)];
        stretches[size_t(k)] = src > 0 && hasPosition(k) && hasPositionChannel(ss, src);
    }
    const int pelvis = rt.pelvis, sourcePelvis = pelvis >= 0 ? map.sourceOf[size_t(pelvis)] : -1;
    // The travel goes to the topmost joint from the root down to the pelvis that has position
    // channels, so that a rig's root and the helpers hanging off it (Kenney's IK controls) come
    // along with the body instead of staying at the origin.
    int carrier = -1;
    for (int j = pelvis; j >= 0; j = ts.joint(j).parent)
        if (hasPosition(j))
            carrier = j;
    if (sourcePelvis < 0)
        st->note = QStringLiteral("the target's pelvis has no source joint: the body does not travel");
    else if (carrier < 0)
        st->note = QStringLiteral("no joint from the target's root to its pelvis has position channels: the body does not travel");

    st->source = ss;
    st->target = ts;
    st->metresPerUnit = target.metresPerUnit;
    st->axes = target.axes;
    st->map = std::move(map);
    st->c = c;
    st->sourceRefRotations = refS.rotations;
    st->targetRefRotations = refT.rotations;
    st->aligned = std::move(aligned);
    st->refLocal = std::move(refLocal);
    st->refTranslation = std::move(refTranslation);
    st->sourceRefTranslation = std::move(sourceRefTranslation);
    st->stretches = std::move(stretches);
    st->pelvis = pelvis;
    st->sourcePelvis = sourcePelvis;
    st->carrier = carrier;
    st->refTargetValues = refTargetValues;
    Retargeter out;
    out.mState = std::move(st);
    return out;
}

Clip Retargeter::apply(const Motion& motion, const QString& name) const
{
    const State& st = *mState;
    const Skeleton& ss = st.source;
    const Skeleton& ts = st.target;
    const int n = ts.jointCount();
    const RetargetMap& map = st.map;
    const Matrix3d& c = st.c;
    const auto& refTargetValues = st.refTargetValues;
    const auto& refLocal = st.refLocal;
    const auto& refTranslation = st.refTranslation;
    const auto& sourceRefTranslation = st.sourceRefTranslation;
    const auto& stretches = st.stretches;
    const auto& aligned = st.aligned;
    const int pelvis = st.pelvis, sourcePelvis = st.sourcePelvis, carrier = st.carrier;
    const int frames = motion.frameCount();
    const Poses sp = computePoses(ss, motion);
    if (sp.frameCount != frames)
        return {};
    Clip out;
    out.name = name;
    out.skeleton = ts;
    out.metresPerUnit = st.metresPerUnit;
    out.axes = st.axes;
    std::vector<double> values;
    values.reserve(refTargetValues.size() * size_t(frames));
    for (int f = 0; f < frames; ++f)
        values.insert(values.end(), refTargetValues.begin(), refTargetValues.end());
    out.motion = Motion(ts.channelCount(), motion.frameTime(), std::move(values));

    std::vector<RotationChannels> writers;
    std::vector<Vector3d> previous(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        writers.push_back(RotationChannels::of(ts, k));
        previous[size_t(k)] = writers.back().read(out.motion, 0);
    }
    std::vector<Matrix3d> world(static_cast<size_t>(n));
    std::vector<Vector3d> at(static_cast<size_t>(n)), translation(static_cast<size_t>(n));
    for (int f = 0; f < frames; ++f) {
        for (int k = 0; k < n; ++k) {
            const int s = map.sourceOf[size_t(k)], p = ts.joint(k).parent;
            if (s >= 0)
                world[size_t(k)] = c * sp.rotation(f, s) * st.sourceRefRotations[size_t(s)].transpose() * c.transpose() * aligned[size_t(k)];
            else
                world[size_t(k)] = p < 0 ? st.targetRefRotations[size_t(k)] : Matrix3d(world[size_t(p)] * refLocal[size_t(k)]);
            translation[size_t(k)] = refTranslation[size_t(k)];
            if (stretches[size_t(k)]) {
                const int sParent = ss.joint(s).parent;
                const Vector3d moved = sp.position(f, s) - sp.position(f, sParent) - sp.rotation(f, sParent) * sourceRefTranslation[size_t(s)];
                translation[size_t(k)] += world[size_t(p)].transpose() * (st.legRatio * (c * moved));
            }
            at[size_t(k)] = p < 0 ? translation[size_t(k)] : Vector3d(at[size_t(p)] + world[size_t(p)] * translation[size_t(k)]);
        }
        Vector3d carried = Vector3d::Zero(); // the carrier's translation change, in its parent's frame
        if (sourcePelvis >= 0 && carrier >= 0) {
            const Vector3d want = st.legRatio * (c * sp.position(f, sourcePelvis));
            const int p = ts.joint(carrier).parent;
            const Vector3d delta = want - at[size_t(pelvis)];
            carried = p < 0 ? delta : Vector3d(world[size_t(p)].transpose() * delta);
        }
        for (int k = 0; k < n; ++k) {
            const int p = ts.joint(k).parent;
            if (!writers[size_t(k)].empty()) {
                const Matrix3d local = p < 0 ? world[size_t(k)] : Matrix3d(world[size_t(p)].transpose() * world[size_t(k)]);
                previous[size_t(k)] = writers[size_t(k)].write(out.motion, f, local, previous[size_t(k)]);
            }
            if (k != carrier && !stretches[size_t(k)])
                continue;
            const Vector3d t = k == carrier ? Vector3d(translation[size_t(k)] + carried) : translation[size_t(k)];
            const Joint& joint = ts.joint(k);
            for (size_t ch = 0; ch < joint.channels.size(); ++ch)
                if (!isRotation(joint.channels[ch]))
                    out.motion.setValue(f, ts.firstChannel(k) + int(ch), t[channelAxis(joint.channels[ch])]);
        }
    }
    return out;
}

Result<RetargetResult> retarget(const Clip& source, const Clip& target, RetargetMap map)
{
    auto prepared = Retargeter::prepare(source, target, std::move(map));
    if (!prepared)
        return prepared.error();
    RetargetResult result;
    result.clip = prepared->apply(source.motion, source.name);
    result.legRatio = prepared->legRatio();
    result.note = prepared->note();
    return result;
}

std::vector<LimbAngle> limbAngles(const Clip& source, const Clip& retargeted, const RetargetMap& map)
{
    const BodyRoles rs = findBodyRoles(source), rt = findBodyRoles(retargeted);
    const Matrix3d c = bodyFrame(rt) * bodyFrame(rs).transpose();
    const Poses sp = computePoses(source), tp = computePoses(retargeted);
    const std::vector<QString> labels = roleLabels(rt, retargeted.skeleton.jointCount());
    std::vector<std::pair<int, int>> bones; // (joint, next joint of its limb) on the target
    for (int side = 0; side < 2; ++side) {
        const BodyRoles::Leg& leg = rt.legs[side];
        bones.emplace_back(leg.thigh, leg.shin);
        bones.emplace_back(leg.shin, leg.foot);
        if (rt.isBiped()) {
            const BodyRoles::Arm& arm = rt.arms[side];
            bones.emplace_back(arm.upperArm, arm.forearm);
            bones.emplace_back(arm.forearm, arm.hand);
        }
    }
    std::vector<LimbAngle> out;
    const int frames = std::min(sp.frameCount, tp.frameCount);
    for (const auto& [joint, next] : bones) {
        if (joint < 0 || next < 0 || size_t(next) >= map.sourceOf.size())
            continue;
        const int s1 = map.sourceOf[size_t(joint)], s2 = map.sourceOf[size_t(next)];
        if (s1 < 0 || s2 < 0 || frames == 0)
            continue;
        LimbAngle angle;
        angle.limb = labels[size_t(joint)];
        for (int f = 0; f < frames; ++f) {
            const Vector3d a = tp.position(f, next) - tp.position(f, joint);
            const Vector3d b = c * (sp.position(f, s2) - sp.position(f, s1));
            const double degrees = std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
            angle.meanDegrees += degrees / frames;
            angle.maxDegrees = std::max(angle.maxDegrees, degrees);
        }
        out.push_back(angle);
    }
    return out;
}

} // namespace evo
