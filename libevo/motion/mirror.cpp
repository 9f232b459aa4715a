#include "libevo/motion/mirror.h"

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotationchannels.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evo {

namespace {

Error refused(const QString& message)
{
    return Error{QString(), 0, message};
}

int subtreeSize(const Skeleton& s, int joint)
{
    int n = 1;
    for (int c : s.children(joint))
        n += subtreeSize(s, c);
    return n;
}

constexpr int kUnset = -2;

// Per joint k with counterpart s, the constant turn Q_k of k's own frame that lays its bones
// (the offsets of its children, or its End Site) along the reflection of s's: Q_k b_k = M b_s
// in direction, so that W'_k = M · W_s · M · Q_k points k's bones where s's mirror image points.
// The identity on a rig whose sides are mirror images in its axes (most BVH files); on rigs
// whose joint frames carry their rest orientation (glTF, FBX) it is what makes the mirror stand
// right. Several bones: the rotation that best lays them (longer bones count more; Kabsch).
// Q_s = M Q_kᵀ M, so that mirroring twice is the identity exactly.
std::vector<Eigen::Matrix3d> alignments(const Skeleton& s, const std::vector<int>& map, const Eigen::Matrix3d& m)
{
    const int n = s.jointCount();
    std::vector<Eigen::Matrix3d> q(size_t(n), Eigen::Matrix3d::Identity());
    auto bones = [&](int j) {
        std::vector<std::pair<int, Eigen::Vector3d>> out; // (child or -1 for the End Site, offset)
        for (int c : s.children(j))
            out.emplace_back(c, s.joint(c).offset);
        if (s.joint(j).endSite)
            out.emplace_back(-1, *s.joint(j).endSite);
        return out;
    };
    for (int k = 0; k < n; ++k) {
        const int t = map[size_t(k)];
        if (t < k)
            continue; // set from its counterpart
        Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
        int pairs = 0;
        Eigen::Vector3d onlyA = Eigen::Vector3d::Zero(), onlyB = Eigen::Vector3d::Zero();
        const auto mine = bones(k), theirs = bones(t);
        for (const auto& [child, a] : mine) {
            const int want = child < 0 ? -1 : map[size_t(child)];
            const auto it = std::find_if(theirs.begin(), theirs.end(), [&](const auto& b) { return b.first == want; });
            if (it == theirs.end() || a.norm() < 1e-9 || it->second.norm() < 1e-9)
                continue;
            const Eigen::Vector3d b = m * it->second;
            h += a * b.transpose(); // weighted by length: a short helper bone barely counts
            onlyA = a.normalized();
            onlyB = b.normalized();
            ++pairs;
        }
        Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
        if (pairs == 1) {
            r = Eigen::Quaterniond::FromTwoVectors(onlyA, onlyB).toRotationMatrix();
        } else if (pairs > 1) {
            const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
            Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
            d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
            r = svd.matrixV() * d * svd.matrixU().transpose();
        }
        q[size_t(k)] = r;
        if (t != k)
            q[size_t(t)] = m * r.transpose() * m;
    }
    return q;
}

} // namespace

Eigen::Matrix3d mirrorReflection(const Clip& clip)
{
    const BodyRoles roles = findBodyRoles(clip);
    const Eigen::Vector3d left = roles.up.vector().cross(roles.forward.vector()).normalized();
    return Eigen::Matrix3d::Identity() - 2.0 * left * left.transpose();
}

Result<std::vector<int>> mirrorJointMap(const Clip& clip)
{
    const Skeleton& s = clip.skeleton;
    const int n = s.jointCount();
    const BodyRoles roles = findBodyRoles(clip);
    if (roles.kind == BodyKind::Other)
        return refused(QStringLiteral("no left and right side found (%1): mirroring swaps sides by body role").arg(roles.note));
    const std::vector<QString> labels = roleLabels(roles, n);
    std::vector<int> map(size_t(n), kUnset);
    for (int j = 0; j < n; ++j) {
        if (labels[size_t(j)].isEmpty())
            continue;
        const int other = mirroredJoint(roles, j);
        if (other >= 0)
            map[size_t(j)] = other;
    }
    // Up from each pair found by role to where the two sides meet: helpers between the pelvis
    // and a thigh, or the chest and a clavicle, pair up too.
    for (int j = 0; j < n; ++j) {
        if (map[size_t(j)] == kUnset || map[size_t(j)] == j)
            continue;
        int a = s.joint(j).parent, b = s.joint(map[size_t(j)]).parent;
        while (a >= 0 && b >= 0 && a != b && map[size_t(a)] == kUnset && map[size_t(b)] == kUnset) {
            map[size_t(a)] = b;
            map[size_t(b)] = a;
            a = s.joint(a).parent;
            b = s.joint(b).parent;
        }
    }
    const Eigen::Matrix3d m = mirrorReflection(clip);
    Poses first;
    if (clip.motion.frameCount() > 0) {
        first.frameCount = 1;
        first.jointCount = n;
        first.positions.resize(size_t(n));
        first.rotations.resize(size_t(n));
        computeFramePose(s, clip.motion.frame(0), first.positions, first.rotations);
    }
    auto position = [&](int j) { return first.positions.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : first.positions[size_t(j)]; };
    // Where a joint's part of the body stands: the mean of its joint and every joint below it
    // (so a helper at its parent's very place still shows which side it is on).
    std::vector<Eigen::Vector3d> centre(size_t(n), Eigen::Vector3d::Zero());
    std::vector<int> below(size_t(n), 0);
    for (int j = n - 1; j >= 0; --j) { // children after parents: sum bottom-up
        centre[size_t(j)] += position(j);
        below[size_t(j)] += 1;
        if (const int p = s.joint(j).parent; p >= 0) {
            centre[size_t(p)] += centre[size_t(j)];
            below[size_t(p)] += below[size_t(j)];
        }
    }
    for (int j = 0; j < n; ++j)
        centre[size_t(j)] /= double(below[size_t(j)]);
    for (int j = 0; j < n; ++j) { // pre-order: a parent is mapped before its children
        if (map[size_t(j)] != kUnset)
            continue;
        const int p = s.joint(j).parent;
        if (p < 0) {
            map[size_t(j)] = j;
            continue;
        }
        const int q = map[size_t(p)];
        int best = -1;
        double bestScore = std::numeric_limits<double>::infinity();
        if (q == p) {
            // Below the midline: the sibling nearest to this joint's mirror image (itself when it
            // stands on the midline).
            const Eigen::Vector3d mirrored = m * (centre[size_t(j)] - position(p));
            for (int c : s.children(p)) {
                if (c != j && map[size_t(c)] != kUnset)
                    continue;
                const double score = (centre[size_t(c)] - position(p) - mirrored).norm();
                if (score < bestScore - 1e-12 || (c == j && score <= bestScore + 1e-12)) {
                    bestScore = score;
                    best = c;
                }
            }
        } else {
            // Below the other side: the child shaped like this one (as many joints below it, the
            // nearest bone length), in child order when they tie.
            const int size = subtreeSize(s, j);
            const double length = s.joint(j).offset.norm();
            for (int c : s.children(q)) {
                if (map[size_t(c)] != kUnset || subtreeSize(s, c) != size)
                    continue;
                const double score = std::abs(s.joint(c).offset.norm() - length);
                if (score < bestScore - 1e-12) {
                    bestScore = score;
                    best = c;
                }
            }
        }
        if (best < 0)
            return refused(QStringLiteral("%1 has no counterpart on the other side of the body").arg(s.joint(j).name));
        map[size_t(j)] = best;
        map[size_t(best)] = j;
    }
    for (int j = 0; j < n; ++j) {
        const int p = s.joint(j).parent, k = map[size_t(j)];
        const int kp = s.joint(k).parent;
        if ((p < 0) != (kp < 0) || (p >= 0 && map[size_t(p)] != kp))
            return refused(QStringLiteral("%1 mirrors onto %2, whose parent %3 is not the counterpart of %4: the sides differ in shape")
                               .arg(s.joint(j).name, s.joint(k).name, kp >= 0 ? s.joint(kp).name : QStringLiteral("(none)"),
                                    p >= 0 ? s.joint(p).name : QStringLiteral("(none)")));
    }
    return map;
}

struct Mirrorer::State {
    Skeleton skeleton;
    std::vector<int> map;
    Eigen::Matrix3d reflection;
    std::vector<Eigen::Matrix3d> align;
    std::vector<RotationChannels> writers;
};

Result<Mirrorer> Mirrorer::prepare(const Clip& clip)
{
    auto mapped = mirrorJointMap(clip);
    if (!mapped)
        return mapped.error();
    auto st = std::make_shared<State>();
    st->skeleton = clip.skeleton;
    st->map = std::move(mapped.value());
    st->reflection = mirrorReflection(clip);
    st->align = alignments(st->skeleton, st->map, st->reflection);
    for (int k = 0; k < st->skeleton.jointCount(); ++k)
        st->writers.push_back(RotationChannels::of(st->skeleton, k));
    Mirrorer out;
    out.mState = std::move(st);
    return out;
}

const std::vector<int>& Mirrorer::map() const
{
    return mState->map;
}

void Mirrorer::apply(Motion& motion) const
{
    const State& st = *mState;
    const Skeleton& s = st.skeleton;
    const std::vector<int>& map = st.map;
    const Eigen::Matrix3d& m = st.reflection;
    const int n = s.jointCount(), frames = motion.frameCount();
    const Poses poses = computePoses(s, motion);
    if (poses.frameCount != frames)
        return;
    std::vector<Eigen::Matrix3d> world(static_cast<size_t>(n));
    std::vector<Eigen::Vector3d> at(static_cast<size_t>(n));
    std::vector<Eigen::Vector3d> previous(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
        previous[size_t(k)] = st.writers[size_t(k)].read(motion, 0);
    for (int f = 0; f < frames; ++f) {
        for (int k = 0; k < n; ++k) {
            const int src = map[size_t(k)];
            world[size_t(k)] = m * poses.rotation(f, src) * m * st.align[size_t(k)];
            at[size_t(k)] = m * poses.position(f, src);
        }
        for (int k = 0; k < n; ++k) {
            const Joint& joint = s.joint(k);
            const int p = joint.parent;
            const Eigen::Matrix3d local = p < 0 ? world[size_t(k)] : Eigen::Matrix3d(world[size_t(p)].transpose() * world[size_t(k)]);
            // The counterpart's bone (from its parent) reflected, in this joint's mirrored parent
            // frame: an involution, so mirroring twice restores every translation exactly.
            const int src = map[size_t(k)], srcParent = s.joint(src).parent;
            const Eigen::Vector3d translation =
                p < 0 ? at[size_t(k)]
                      : Eigen::Vector3d(world[size_t(p)].transpose() * m * (poses.position(f, src) - poses.position(f, srcParent)));
            if (!st.writers[size_t(k)].empty())
                previous[size_t(k)] = st.writers[size_t(k)].write(motion, f, local, previous[size_t(k)]);
            const int first = s.firstChannel(k);
            // A bone's own translation stays when its counterpart cannot carry this one's (it has
            // no position channel on that axis): each side keeps its length, and mirroring twice
            // still restores it.
            const Joint& counterpart = s.joint(src);
            for (size_t c = 0; c < joint.channels.size(); ++c) {
                if (isRotation(joint.channels[c]))
                    continue;
                const bool shared = p < 0 || std::find(counterpart.channels.begin(), counterpart.channels.end(), joint.channels[c]) != counterpart.channels.end();
                if (shared)
                    motion.setValue(f, first + int(c), translation[channelAxis(joint.channels[c])]);
            }
        }
    }
}

Result<Clip> mirrorClip(const Clip& clip)
{
    auto mirrorer = Mirrorer::prepare(clip);
    if (!mirrorer)
        return mirrorer.error();
    Clip out = clip;
    mirrorer->apply(out.motion);
    return out;
}

} // namespace evo
