#include "libevo/filters/selfcollision.h"

#include "libevo/filters/judging.h"
#include "libevo/motion/bodyparts.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <initializer_list>
#include <limits>
#include <numeric>

namespace evo {

namespace {

using Part = SelfCollisionModel::Part;

// Bones shorter than this fraction of the body size get no box.
constexpr double kZeroLength = 1e-6;

Part partFromName(const QString& jointName, bool manyLeaves)
{
    const QString n = jointName.toLower();
    auto has = [&n](std::initializer_list<const char*> words) {
        return std::any_of(words.begin(), words.end(),
                           [&n](const char* w) { return n.contains(QLatin1String(w)); });
    };
    // Most specific first: "LeftHandIndex" is a hand, "LeftForeArm" an arm, "Hips" trunk
    // but "LHipJoint" / "LeftHip" (the top of a leg chain) a leg.
    if (has({"hand", "finger", "thumb", "index", "middle", "ring", "pinky", "wrist", "palm"}))
        return Part::Hand;
    if (has({"foot", "toe", "ankle", "heel"}))
        return Part::Foot;
    if (has({"head", "jaw", "eye", "skull", "tongue"}))
        return Part::Head;
    if (has({"neck"}))
        return Part::Neck;
    if (has({"shoulder", "clavicle", "collar"}))
        return Part::Collar;
    if (has({"arm", "elbow", "humerus", "radius", "ulna"}))
        return Part::Arm;
    if (has({"hips", "pelvis", "spine", "chest", "back", "torso", "abdomen", "waist", "root"}))
        return Part::Trunk;
    if (has({"leg", "thigh", "knee", "shin", "calf", "femur", "tibia", "hip"}))
        return Part::Leg;
    // Unknown names: the trunk is where the limbs branch off.
    return manyLeaves ? Part::Trunk : Part::Limb;
}

double halfThickness(Part part, double length, double size)
{
    double t = 0.0;
    switch (part) {
    case Part::Trunk: t = 0.05 * size; break;
    case Part::Head: t = std::max(0.45 * length, 0.04 * size); break;
    case Part::Neck: t = std::max(0.3 * length, 0.025 * size); break;
    case Part::Collar: t = 0.25 * length; break;
    case Part::Arm:
    case Part::Limb: t = 0.12 * length; break;
    case Part::Leg: t = 0.10 * length; break;
    case Part::Hand: t = 0.15 * length; break;
    case Part::Foot: t = 0.2 * length; break;
    }
    return std::clamp(t, 0.005 * size, 0.06 * size);
}

// A unit vector ⊥ d (d ≠ 0).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& d)
{
    int k = 0;
    d.cwiseAbs().minCoeff(&k);
    return d.cross(Eigen::Vector3d::Unit(k)).normalized();
}

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
    int find(int x)
    {
        while (parent[size_t(x)] != x)
            x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
        return x;
    }
    void unite(int a, int b) { parent[size_t(find(a))] = find(b); }
};

} // namespace

CollisionSettings defaultCollisionSettings(const Skeleton& skeleton, double frameTime, int frameCount)
{
    (void)skeleton, (void)frameTime, (void)frameCount;
    CollisionSettings settings;
    settings.tolerance = kCollisionToleranceCm3;
    return settings;
}

SelfCollisionModel SelfCollisionModel::prepare(const Skeleton& skeleton, const Poses& inputPoses)
{
    SelfCollisionModel model;
    const int jointCount = skeleton.jointCount();
    model.mJointCount = jointCount;
    if (jointCount == 0)
        return model;
    const double cm = centimetresPerUnit(skeleton);
    model.mCm3PerUnit3 = cm * cm * cm;
    const double size = skeleton.restSize();
    const bool withEndSites = !inputPoses.endSites.empty();

    // Leaves under each joint (pre-order: children come after their parent).
    std::vector<int> leaves(size_t(jointCount), 0);
    for (int j = jointCount - 1; j >= 0; --j) {
        const Joint& joint = skeleton.joint(j);
        leaves[size_t(j)] += (leaves[size_t(j)] == 0 || joint.endSite) ? 1 : 0;
        if (joint.parent >= 0)
            leaves[size_t(joint.parent)] += leaves[size_t(j)];
    }

    // Nodes: joints 0..J-1 and End Sites J + j. Zero-length bones merge their two nodes.
    const int nodeCount = 2 * jointCount;
    UnionFind merged(nodeCount);
    struct Edge { int a, b; };
    std::vector<Edge> edges; // one per boxed bone, same order as mBones
    std::vector<Edge> links; // every bone, boxed or not: what adjacency is measured along
    auto addBone = [&](int start, int end, const Eigen::Vector3d& offset) {
        const double length = offset.norm();
        const int endNode = end >= 0 ? end : jointCount + start;
        if (length < kZeroLength * size) {
            merged.unite(start, endNode);
            return;
        }
        links.push_back({start, endNode});
        // A rig helper at either end (an IK control, a roll pivot, a mesh helper) is no limb.
        if (isRigHelperName(skeleton.joint(start).name) || (end >= 0 && isRigHelperName(skeleton.joint(end).name)))
            return;
        Bone bone;
        bone.start = start;
        bone.end = end;
        bone.part = partFromName(skeleton.joint(start).name, leaves[size_t(start)] >= 3);
        bone.length = length;
        bone.halfThickness = halfThickness(bone.part, length, size);
        bone.localSide = perpendicular(offset);
        model.mBones.push_back(bone);
        model.mBoneNames.push_back(skeleton.joint(start).name + QChar(0x2192)
                                   + (end >= 0 ? skeleton.joint(end).name : QStringLiteral("End Site")));
        edges.push_back({start, endNode});
    };
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        if (joint.parent >= 0)
            addBone(joint.parent, j, joint.offset);
        if (joint.endSite && withEndSites)
            addBone(j, -1, *joint.endSite);
    }

    // Distances (in bones) between merged nodes: the bones form a forest over them.
    std::vector<std::vector<int>> adjacent(static_cast<size_t>(nodeCount));
    for (const Edge& e : links) {
        const int a = merged.find(e.a), b = merged.find(e.b);
        adjacent[size_t(a)].push_back(b);
        adjacent[size_t(b)].push_back(a);
    }
    constexpr int kFar = std::numeric_limits<int>::max();
    auto distancesFrom = [&](int source) {
        std::vector<int> dist(size_t(nodeCount), kFar);
        std::deque<int> queue{source};
        dist[size_t(source)] = 0;
        while (!queue.empty()) {
            const int n = queue.front();
            queue.pop_front();
            for (int m : adjacent[size_t(n)])
                if (dist[size_t(m)] == kFar) {
                    dist[size_t(m)] = dist[size_t(n)] + 1;
                    queue.push_back(m);
                }
        }
        return dist;
    };
    std::vector<std::vector<int>> nodeDistance(static_cast<size_t>(nodeCount));
    for (const Edge& e : edges)
        for (int n : {merged.find(e.a), merged.find(e.b)})
            if (nodeDistance[size_t(n)].empty())
                nodeDistance[size_t(n)] = distancesFrom(n);

    // Candidates: rules (1) and (2).
    const int boneCount = int(model.mBones.size());
    std::vector<std::pair<int, int>> candidates;
    for (int i = 0; i < boneCount; ++i) {
        const int ia = merged.find(edges[size_t(i)].a), ib = merged.find(edges[size_t(i)].b);
        for (int k = i + 1; k < boneCount; ++k) {
            const int ka = merged.find(edges[size_t(k)].a), kb = merged.find(edges[size_t(k)].b);
            const int gap = std::min({nodeDistance[size_t(ia)][size_t(ka)], nodeDistance[size_t(ia)][size_t(kb)],
                                      nodeDistance[size_t(ib)][size_t(ka)], nodeDistance[size_t(ib)][size_t(kb)]});
            if (gap <= 1) // 0: they share a joint; 1: one bone between them
                continue;
            if (model.mBones[size_t(i)].part == Part::Trunk && model.mBones[size_t(k)].part == Part::Trunk)
                continue;
            candidates.emplace_back(i, k);
        }
    }

    if (inputPoses.jointCount != jointCount)
        return model;
    model.mPairs = std::move(candidates);

    // The reference: the input's own intersection volume per pair and frame.
    model.mInputFrames = inputPoses.frameCount;
    model.mInputVolume.resize(model.mPairs.size());
    std::vector<Obb> boxes(static_cast<size_t>(boneCount));
    for (int f = 0; f < inputPoses.frameCount; ++f) {
        for (int b = 0; b < boneCount; ++b)
            boxes[size_t(b)] = model.boxAt(inputPoses, f, b);
        for (size_t c = 0; c < model.mPairs.size(); ++c) {
            const Obb& p = boxes[size_t(model.mPairs[c].first)];
            const Obb& q = boxes[size_t(model.mPairs[c].second)];
            if (!aabbOverlap(p, q) || !obbOverlap(p, q))
                continue;
            const double v = intersectionVolume(p, q);
            if (!(v > 0.0))
                continue;
            std::vector<double>& volumes = model.mInputVolume[c];
            if (volumes.empty())
                volumes.assign(size_t(inputPoses.frameCount), 0.0);
            volumes[size_t(f)] = v;
        }
    }
    for (size_t c = 0; c < model.mPairs.size(); ++c)
        if (!model.mInputVolume[c].empty())
            model.mInputCollisions.push_back(model.mPairs[c]);
    return model;
}

SelfCollisionModel SelfCollisionModel::withoutReference() const
{
    SelfCollisionModel model = *this;
    model.mInputCollisions.clear();
    model.mInputVolume.assign(mPairs.size(), {});
    model.mInputFrames = 0;
    return model;
}

double SelfCollisionModel::inputVolume(size_t pair, int frame) const
{
    if (pair >= mInputVolume.size() || mInputVolume[pair].empty() || frame < 0 || frame >= mInputFrames)
        return 0.0;
    return mInputVolume[pair][size_t(frame)];
}

Obb SelfCollisionModel::boxAt(const Poses& poses, int frame, int boneIndex) const
{
    const Bone& bone = mBones[size_t(boneIndex)];
    const size_t row = size_t(frame) * size_t(poses.jointCount);
    const Eigen::Vector3d& p = poses.positions[row + size_t(bone.start)];
    const Eigen::Vector3d q = bone.end >= 0
        ? poses.positions[row + size_t(bone.end)]
        : (poses.endSites.empty() ? p : poses.endSites[row + size_t(bone.start)]);
    Obb box;
    const Eigen::Vector3d along = q - p;
    const double length = along.norm();
    box.centre = p + 0.5 * along;
    if (!(length > 0.0) || !std::isfinite(length))
        return box; // a zero box: overlaps nothing with positive volume
    const Eigen::Vector3d dir = along / length;
    // The side axis turns with the start joint; re-orthogonalised in case position channels
    // moved the bone off its rest direction.
    Eigen::Vector3d side = poses.rotations[row + size_t(bone.start)] * bone.localSide;
    side -= dir * dir.dot(side);
    const double sideNorm = side.norm();
    side = sideNorm > 1e-6 ? Eigen::Vector3d(side / sideNorm) : perpendicular(dir);
    box.axes.col(0) = dir;
    box.axes.col(1) = side;
    box.axes.col(2) = dir.cross(side);
    box.halfExtents = {0.5 * length, bone.halfThickness, bone.halfThickness};
    return box;
}

CollisionResult SelfCollisionModel::evaluate(const Poses& poses, const CollisionSettings& settings) const
{
    CollisionResult result;
    if (!settings.enabled)
        return result;
    if (mJointCount != 0 && poses.jointCount != mJointCount) {
        result.volume = std::numeric_limits<double>::infinity();
        result.pass = false;
        return result;
    }
    result.frameVolume.assign(size_t(std::max(poses.frameCount, 0)), 0.0);
    if (mPairs.empty())
        return result;
    const size_t boneCount = mBones.size();
    std::vector<Obb> boxes(boneCount);
    std::vector<Eigen::Vector3d> halfAabb(boneCount);
    std::vector<double> pairVolume(mPairs.size(), 0.0);
    for (int f = 0; f < poses.frameCount; ++f) {
        const int r = referenceFrame(f, poses.frameCount, mInputFrames);
        for (size_t b = 0; b < boneCount; ++b) {
            boxes[b] = boxAt(poses, f, int(b));
            halfAabb[b] = aabbHalfSize(boxes[b]);
        }
        double frameVolume = 0.0;
        for (size_t c = 0; c < mPairs.size(); ++c) {
            const size_t i = size_t(mPairs[c].first), k = size_t(mPairs[c].second);
            // World-aligned boxes first: most pairs end here.
            if (((boxes[i].centre - boxes[k].centre).cwiseAbs() - halfAabb[i] - halfAabb[k]).maxCoeff() > 0.0)
                continue;
            if (!obbOverlap(boxes[i], boxes[k]))
                continue;
            const double v = intersectionVolume(boxes[i], boxes[k]);
            const double added = mInputVolume[c].empty() ? v : std::max(0.0, v - inputVolume(c, r));
            pairVolume[c] += added;
            frameVolume += added;
        }
        result.frameVolume[size_t(f)] = frameVolume * mCm3PerUnit3;
        if (frameVolume > 0.0)
            ++result.collidingFrames;
    }
    const double frames = std::max(poses.frameCount, 1);
    result.volume = scoreOf(result.frameVolume);
    result.pass = result.volume <= settings.tolerance;

    std::vector<size_t> hit;
    for (size_t c = 0; c < mPairs.size(); ++c)
        if (pairVolume[c] > 0.0)
            hit.push_back(c);
    std::stable_sort(hit.begin(), hit.end(), [&](size_t x, size_t y) { return pairVolume[x] > pairVolume[y]; });
    for (size_t c : hit) {
        result.worstPair.push_back(mPairs[c]);
        result.worstPairVolume.push_back(pairVolume[c] * mCm3PerUnit3 / frames);
    }
    return result;
}

QString SelfCollisionModel::boneName(int bone) const
{
    return mBoneNames[size_t(bone)];
}

} // namespace evo
