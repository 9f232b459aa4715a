#include "libevo/motion/bodyroles.h"

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace evo {

QString bodyKindName(BodyKind kind)
{
    switch (kind) {
    case BodyKind::Biped: return QStringLiteral("biped");
    case BodyKind::Quadruped: return QStringLiteral("quadruped");
    case BodyKind::Other: break;
    }
    return QStringLiteral("other");
}

std::vector<BodyRoles::Leg> BodyRoles::groundLegs() const
{
    std::vector<Leg> out;
    if (kind == BodyKind::Other)
        return out;
    out = {legs[0], legs[1]};
    if (kind == BodyKind::Quadruped)
        out.insert(out.end(), {foreLegs[0], foreLegs[1]});
    return out;
}

int mirroredJoint(const BodyRoles& roles, int joint)
{
    if (joint < 0)
        return -1;
    for (int side = 0; side < 2; ++side) {
        const int other = 1 - side;
        const BodyRoles::Arm& a = roles.arms[side];
        const BodyRoles::Arm& b = roles.arms[other];
        const std::pair<int, int> arm[] = {{a.clavicle, b.clavicle}, {a.upperArm, b.upperArm}, {a.forearm, b.forearm}, {a.hand, b.hand}};
        for (const auto& [mine, theirs] : arm)
            if (mine == joint)
                return theirs;
        for (const BodyRoles::Leg* legs : {roles.legs, roles.foreLegs}) {
            const BodyRoles::Leg& l = legs[side];
            const BodyRoles::Leg& r = legs[other];
            const std::pair<int, int> leg[] = {{l.thigh, r.thigh}, {l.shin, r.shin}, {l.foot, r.foot}, {l.toe, r.toe}};
            for (const auto& [mine, theirs] : leg)
                if (mine == joint)
                    return theirs;
        }
    }
    return joint;
}

std::vector<QString> roleLabels(const BodyRoles& roles, int jointCount)
{
    std::vector<QString> out(size_t(std::max(jointCount, 0)));
    auto label = [&](int j, const QString& text) {
        if (j >= 0 && j < jointCount && out[size_t(j)].isEmpty())
            out[size_t(j)] = text;
    };
    label(roles.pelvis, QStringLiteral("pelvis"));
    for (size_t i = 0; i < roles.spine.size(); ++i)
        label(roles.spine[i], i + 1 == roles.spine.size() ? QStringLiteral("chest") : QStringLiteral("spine %1").arg(i + 1));
    label(roles.neck, QStringLiteral("neck"));
    label(roles.head, QStringLiteral("head"));
    const char* const sides[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
        const QString side = QLatin1String(sides[k]);
        auto leg = [&](const BodyRoles::Leg& l, const QString& prefix) {
            label(l.thigh, prefix + QStringLiteral("thigh"));
            label(l.shin, prefix + QStringLiteral("shin"));
            label(l.foot, prefix + QStringLiteral("foot"));
            label(l.toe, prefix + QStringLiteral("toe"));
        };
        if (roles.kind == BodyKind::Quadruped) {
            leg(roles.legs[k], side + QStringLiteral(" hind "));
            leg(roles.foreLegs[k], side + QStringLiteral(" fore "));
        } else {
            leg(roles.legs[k], side + QLatin1Char(' '));
            const BodyRoles::Arm& a = roles.arms[k];
            label(a.clavicle, side + QStringLiteral(" clavicle"));
            label(a.upperArm, side + QStringLiteral(" upper arm"));
            label(a.forearm, side + QStringLiteral(" forearm"));
            label(a.hand, side + QStringLiteral(" hand"));
        }
    }
    return out;
}

namespace {

using Eigen::Vector3d;


// The skeleton seen in a few poses: what the search below reads.
struct Shape {
    const Skeleton* skeleton = nullptr;
    std::vector<std::vector<Vector3d>> joints; // per sample, per joint: world position
    std::vector<std::vector<Vector3d>> ends;   // per sample, per joint: End Site, NaN where none
    std::vector<std::vector<int>> children;
    std::vector<double> length;  // bone length from the parent into the joint (0 for the root)
    std::vector<double> endLength; // End Site length, capped at twice the bone into the joint
    std::vector<double> down;    // longest path below the joint (bones, then a capped End Site)
    std::vector<int> next;       // the child that path goes through, -1 at a leaf
    double size = 1.0;           // the tree's longest leaf-to-leaf path: about the body height

    int count() const { return skeleton->jointCount(); }
    double branch(int child) const { return length[size_t(child)] + down[size_t(child)]; }
    // A child that is more than a point: it has children of its own or a real End Site.
    bool substantial(int j) const { return !children[size_t(j)].empty() || endLength[size_t(j)] > 1e-3 * size; }
};

Shape makeShape(const Skeleton& skeleton, std::vector<std::vector<Vector3d>> joints,
                std::vector<std::vector<Vector3d>> ends)
{
    Shape s;
    s.skeleton = &skeleton;
    s.joints = std::move(joints);
    s.ends = std::move(ends);
    const int n = skeleton.jointCount();
    s.children.resize(size_t(n));
    s.length.assign(size_t(n), 0.0);
    s.endLength.assign(size_t(n), 0.0);
    s.down.assign(size_t(n), 0.0);
    s.next.assign(size_t(n), -1);
    for (int j = 0; j < n; ++j) {
        const int p = skeleton.joint(j).parent;
        if (p >= 0) {
            s.children[size_t(p)].push_back(j);
            s.length[size_t(j)] = (s.joints[0][size_t(j)] - s.joints[0][size_t(p)]).norm();
        }
        const Vector3d& e = s.ends[0][size_t(j)];
        if (e.allFinite())
            s.endLength[size_t(j)] = (e - s.joints[0][size_t(j)]).norm();
    }
    // Bottom-up (pre-order reversed): longest paths down, and the longest leaf-to-leaf path.
    // A child that is only a point (a leaf without a real End Site: rig markers such as
    // MASS's "*_RIGMESH", some a body length off the bone) is followed only when every child
    // is one (MASS's toes end in a zero End Site too).
    auto point = [&](int j) { return s.children[size_t(j)].empty() && s.endLength[size_t(j)] <= 1e-9; };
    double diameter = 0.0;
    for (int j = n - 1; j >= 0; --j) {
        if (s.children[size_t(j)].empty())
            s.endLength[size_t(j)] = std::min(s.endLength[size_t(j)], 2.0 * s.length[size_t(j)]);
        bool anyReal = false;
        for (const int c : s.children[size_t(j)])
            anyReal = anyReal || !point(c);
        double best = 0.0, second = 0.0;
        for (const int c : s.children[size_t(j)]) {
            if (anyReal && point(c))
                continue;
            const double b = s.branch(c);
            if (s.next[size_t(j)] < 0 || b > best) {
                second = best;
                best = b;
                s.next[size_t(j)] = c;
            } else {
                second = std::max(second, b);
            }
        }
        // A leaf's End Site counts up to twice its own bone (a head is longer than its neck
        // bone): rigs leave stray End Sites
        // a body length off a hand.
        if (s.children[size_t(j)].empty())
            best = s.endLength[size_t(j)];
        s.down[size_t(j)] = best;
        diameter = std::max(diameter, best + second);
    }
    s.size = std::max(diameter, 1e-9);
    return s;
}

// Children of `j` that start a branch worth a limb: at least a fifth of the longest branch
// there and 5 % of the body, and more than a point. A child fork reached by a bone under a
// tenth of its own shortest branch (MakeHuman's "Hips", 0.54 from "Root" beside "Spine1") is
// looked through, one level: its branches count as `j`'s, so the legs and the spine meet at
// one joint.
std::vector<int> majorChildren(const Shape& s, int j)
{
    std::vector<int> out;
    double longest = 0.0;
    for (const int c : s.children[size_t(j)])
        longest = std::max(longest, s.branch(c));
    for (const int c : s.children[size_t(j)]) {
        const double b = s.branch(c);
        if (b >= 0.2 * longest && b >= 0.05 * s.size && s.substantial(c))
            out.push_back(c);
    }
    return out;
}

std::vector<int> branches(const Shape& s, int j)
{
    std::vector<int> out;
    for (const int c : majorChildren(s, j)) {
        const std::vector<int> inner = majorChildren(s, c);
        double shortest = INFINITY;
        for (const int k : inner)
            shortest = std::min(shortest, s.branch(k));
        if (inner.size() >= 2 && s.length[size_t(c)] < 0.1 * shortest) {
            out.insert(out.end(), inner.begin(), inner.end());
            continue;
        }
        out.push_back(c);
    }
    return out;
}

// The path from `start` down the longest branches to a leaf.
std::vector<int> pathFrom(const Shape& s, int start)
{
    std::vector<int> path;
    for (int j = start; j >= 0; j = s.next[size_t(j)])
        path.push_back(j);
    return path;
}

// A joint where the body branches into limbs: three or more branches (a pelvis, a chest).
bool isHub(const Shape& s, int j) { return branches(s, j).size() >= 3; }

// The chest: the first hub down the longest path from `start`, with no other hub before it.
int chestAlong(const Shape& s, int start)
{
    for (int j = start; j >= 0; j = s.next[size_t(j)]) {
        if (isHub(s, j))
            return j;
        if (branches(s, j).size() == 2)
            return -1; // a fork that is not a hub: not a spine
    }
    return -1;
}

// Groups a path's joints by position: a run of joints joined by zero-length bones is one
// place. Returns, per place, the indices into `path` of its first and last joint.
std::vector<std::pair<int, int>> places(const Shape& s, const std::vector<int>& path)
{
    std::vector<std::pair<int, int>> out;
    for (int i = 0; i < int(path.size()); ++i) {
        if (!out.empty() && s.length[size_t(path[size_t(i)])] < 1e-4 * s.size)
            out.back().second = i;
        else
            out.push_back({i, i});
    }
    return out;
}

// Places of a limb's path strictly beyond the hub's own position (a joint at the hub's place,
// CMU's "LeftShoulder" or "LHipJoint", is part of the girdle, not of the limb).
struct Limb {
    std::vector<int> path;                   // from the hub's child to the leaf
    std::vector<std::pair<int, int>> place;  // places beyond the hub
    int girdle = -1;                         // last path joint at the hub's place, or -1
};

Limb limbFrom(const Shape& s, int start)
{
    Limb limb;
    limb.path = pathFrom(s, start);
    std::vector<std::pair<int, int>> all = places(s, limb.path);
    if (!all.empty() && s.length[size_t(start)] < 1e-4 * s.size) {
        limb.girdle = limb.path[size_t(all.front().second)];
        all.erase(all.begin());
    }
    limb.place = std::move(all);
    return limb;
}

// Bone length leaving place k (to place k + 1), 0 for the last place.
double boneOut(const Shape& s, const Limb& limb, size_t k)
{
    return k + 1 < limb.place.size() ? s.length[size_t(limb.path[size_t(limb.place[k + 1].first)])] : 0.0;
}

// The place where a limb's long bones begin: the first whose bone out is at least `share` of
// the limb's longest joint-to-joint bone. -1 when the limb has no bone.
int firstLongPlace(const Shape& s, const Limb& limb, double share)
{
    double longest = 0.0;
    for (size_t k = 0; k < limb.place.size(); ++k)
        longest = std::max(longest, boneOut(s, limb, k));
    if (longest <= 0.0)
        return -1;
    for (size_t k = 0; k < limb.place.size(); ++k) {
        if (boneOut(s, limb, k) >= share * longest)
            return int(k);
    }
    return -1;
}

// A hand: a joint that splits into two or more fingers, or whose remaining reach is under half
// the bone into it, or the end of the path.
bool handLike(const Shape& s, int j)
{
    int fingers = 0;
    for (const int c : s.children[size_t(j)])
        fingers += s.substantial(c) ? 1 : 0;
    return fingers >= 2 || s.down[size_t(j)] < 0.5 * s.length[size_t(j)] || s.children[size_t(j)].empty();
}

std::optional<BodyRoles::Leg> legOf(const Shape& s, int start)
{
    const Limb limb = limbFrom(s, start);
    const int k = firstLongPlace(s, limb, 0.65);
    if (k < 0 || k + 2 >= int(limb.place.size()))
        return std::nullopt; // a leg has a hip, a knee and an ankle
    BodyRoles::Leg leg;
    leg.thigh = limb.path[size_t(limb.place[size_t(k)].second)];
    leg.shin = limb.path[size_t(limb.place[size_t(k + 1)].second)];
    leg.foot = limb.path[size_t(limb.place[size_t(k + 2)].first)];
    if (k + 3 < int(limb.place.size()))
        leg.toe = limb.path[size_t(limb.place[size_t(k + 3)].first)];
    return leg;
}

std::optional<BodyRoles::Arm> armOf(const Shape& s, int start)
{
    const Limb limb = limbFrom(s, start);
    if (limb.place.size() < 2)
        return std::nullopt;
    // Counted back from the hand where one is found past two bones; else the first long bone.
    int upper = -1;
    for (size_t k = 2; k < limb.place.size() && upper < 0; ++k) {
        if (handLike(s, limb.path[size_t(limb.place[k].first)]))
            upper = int(k) - 2;
    }
    if (upper < 0)
        upper = firstLongPlace(s, limb, 0.8);
    if (upper < 0 || upper + 1 >= int(limb.place.size()))
        return std::nullopt;
    BodyRoles::Arm arm;
    arm.upperArm = limb.path[size_t(limb.place[size_t(upper)].second)];
    arm.forearm = limb.path[size_t(limb.place[size_t(upper + 1)].second)];
    if (upper + 2 < int(limb.place.size()))
        arm.hand = limb.path[size_t(limb.place[size_t(upper + 2)].first)];
    const int before = limb.place[size_t(upper)].first - 1; // the path joint before the shoulder
    arm.clavicle = before >= 0 ? limb.path[size_t(before)] : limb.girdle;
    return arm;
}

// How alike two limbs are: 0 for equal bone lengths along their paths, larger otherwise.
double unlike(const Shape& s, int a, int b)
{
    const std::vector<int> pa = pathFrom(s, a), pb = pathFrom(s, b);
    double d = std::abs(double(pa.size()) - double(pb.size())) * 0.25;
    for (size_t i = 0; i < std::min(pa.size(), pb.size()); ++i)
        d += std::abs(s.length[size_t(pa[i])] - s.length[size_t(pb[i])]) / s.size;
    d += std::abs(s.branch(a) - s.branch(b)) / s.size;
    return d;
}

// The most alike pair among `options`, as indices into it; {-1, -1} with fewer than two.
std::pair<int, int> likestPair(const Shape& s, const std::vector<int>& options)
{
    std::pair<int, int> best{-1, -1};
    double bestScore = INFINITY;
    for (size_t i = 0; i < options.size(); ++i) {
        for (size_t k = i + 1; k < options.size(); ++k) {
            const double d = unlike(s, options[i], options[k]);
            if (d < bestScore) {
                bestScore = d;
                best = {int(i), int(k)};
            }
        }
    }
    return best;
}

Vector3d mean(const std::vector<Vector3d>& points)
{
    Vector3d m = Vector3d::Zero();
    for (const Vector3d& p : points)
        m += p;
    return points.empty() ? m : Vector3d(m / double(points.size()));
}

Vector3d horizontal(const Vector3d& v, const Vector3d& up) { return v - v.dot(up) * up; }

SignedAxis dominant(const Vector3d& v, const SignedAxis& fallback)
{
    if (!v.allFinite() || v.norm() < 1e-12)
        return fallback;
    int axis = 0;
    v.cwiseAbs().maxCoeff(&axis);
    return {axis, v[axis] < 0 ? -1 : 1};
}

// One candidate reading of the skeleton as a body, with what makes it plausible.
struct Reading {
    BodyRoles roles;
    double score = -INFINITY;
};

struct Search {
    const Shape& s;

    const Vector3d& at(size_t sample, int j) const { return s.joints[sample][size_t(j)]; }

    // Per sample: up from the legs' feet to their hips.
    Vector3d upAt(size_t sample, const std::vector<BodyRoles::Leg>& legs) const
    {
        Vector3d top = Vector3d::Zero(), low = Vector3d::Zero();
        for (const BodyRoles::Leg& leg : legs) {
            top += at(sample, leg.thigh);
            low += at(sample, leg.foot);
        }
        const Vector3d up = top - low;
        return up.norm() > 0 ? Vector3d(up.normalized()) : Vector3d::UnitY();
    }

    // Per sample: the way the feet point (heel to toe, or to the foot's End Site), else the
    // way the knees bend.
    Vector3d footForward(size_t sample, const std::vector<BodyRoles::Leg>& legs, const Vector3d& up) const
    {
        Vector3d toes = Vector3d::Zero(), knees = Vector3d::Zero();
        for (const BodyRoles::Leg& leg : legs) {
            const Vector3d& foot = at(sample, leg.foot);
            if (leg.toe >= 0)
                toes += horizontal(at(sample, leg.toe) - foot, up);
            else if (s.ends[sample][size_t(leg.foot)].allFinite())
                toes += horizontal(s.ends[sample][size_t(leg.foot)] - foot, up);
            const Vector3d mid = 0.5 * (at(sample, leg.thigh) + foot);
            knees += horizontal(at(sample, leg.shin) - mid, up);
        }
        const Vector3d f = toes.norm() > 1e-3 * s.size ? toes : knees;
        return f.norm() > 0 ? Vector3d(f.normalized()) : Vector3d::Zero();
    }

    // Puts `a` and `b` (left candidates of one pair) in left, right order: the one standing on
    // the up × forward side in most of the samples is left. Names break an exact tie.
    template <typename Limb>
    void order(Limb& left, Limb& right, int topLeft, int topRight, const std::vector<Vector3d>& ups,
               const std::vector<Vector3d>& forwards) const
    {
        double side = 0.0;
        for (size_t k = 0; k < ups.size(); ++k)
            side += (at(k, topLeft) - at(k, topRight)).dot(ups[k].cross(forwards[k]));
        if (std::abs(side) < 1e-9 * s.size) {
            const Side named = classifyJointName(s.skeleton->joint(topLeft).name).side;
            side = named == Side::Right ? -1.0 : 1.0;
        }
        if (side < 0)
            std::swap(left, right);
    }

    Reading read(int pelvis, int spineChild) const
    {
        Reading r;
        const int chest = chestAlong(s, spineChild);
        if (chest < 0)
            return r;
        std::vector<int> lower;
        for (const int b : branches(s, pelvis)) {
            if (b != spineChild)
                lower.push_back(b);
        }
        const auto [li, lk] = likestPair(s, lower);
        if (li < 0)
            return r;
        const auto legA = legOf(s, lower[size_t(li)]), legB = legOf(s, lower[size_t(lk)]);
        if (!legA || !legB)
            return r;
        BodyRoles& roles = r.roles;
        roles.pelvis = pelvis;
        roles.legs[0] = *legA;
        roles.legs[1] = *legB;
        for (int j = spineChild; j >= 0; j = s.next[size_t(j)]) {
            roles.spine.push_back(j);
            if (j == chest)
                break;
        }

        const size_t samples = s.joints.size();
        std::vector<Vector3d> ups(samples);
        for (size_t k = 0; k < samples; ++k)
            ups[k] = upAt(k, {roles.legs[0], roles.legs[1]});
        const Vector3d up = mean(ups).normalized();
        double legLength = 0.0;
        for (const BodyRoles::Leg& leg : roles.legs)
            legLength += 0.5 * (s.length[size_t(leg.shin)] + s.length[size_t(leg.foot)]);

        // The chest's branches: a pair of limbs and the neck.
        std::vector<int> upper = branches(s, chest);
        double chestHeight = 0.0;
        for (size_t k = 0; k < samples; ++k)
            chestHeight += (at(k, chest) - at(k, pelvis)).dot(ups[k]) / double(samples);
        const auto [ai, ak] = likestPair(s, upper);
        if (ai < 0)
            return r;
        const int limbA = upper[size_t(ai)], limbB = upper[size_t(ak)];
        std::vector<int> rest;
        for (const int b : upper) {
            if (b != limbA && b != limbB)
                rest.push_back(b);
        }
        // Fore legs: the chest's limbs come down to the feet's level at some time (every
        // gait puts each paw down), and the spine runs more along the ground than up.
        double reach = 0.0;
        for (const int b : {limbA, limbB}) {
            const std::vector<int> path = pathFrom(s, b);
            double lowest = INFINITY;
            for (size_t k = 0; k < samples; ++k) {
                const double feet = std::min(at(k, roles.legs[0].foot).dot(ups[k]), at(k, roles.legs[1].foot).dot(ups[k]));
                lowest = std::min(lowest, at(k, path.back()).dot(ups[k]) - feet);
            }
            reach = std::max(reach, lowest);
        }
        double along = 0.0;
        for (size_t k = 0; k < samples; ++k)
            along += horizontal(at(k, chest) - at(k, pelvis), ups[k]).norm() / double(samples);
        const bool fourLegs = reach < 0.25 * legLength && along > std::abs(chestHeight);
        if (!fourLegs && chestHeight < 0.1 * legLength)
            return r; // the "spine" does not rise above the hips: not this reading

        // The neck: of the other branches, the one rising most (biped) or reaching furthest
        // forward from the chest (quadruped); a name with "neck" or "head" breaks a near tie.
        int neck = -1;
        double neckScore = -INFINITY;
        for (const int b : rest) {
            const std::vector<int> path = pathFrom(s, b);
            double score = 0.0;
            for (size_t k = 0; k < samples; ++k) {
                const Vector3d d = at(k, path.back()) - at(k, chest);
                score += (fourLegs ? horizontal(at(k, chest) - at(k, pelvis), ups[k]).normalized().dot(d) : d.dot(ups[k]))
                         / double(samples);
            }
            const JointPart named = classifyJointName(s.skeleton->joint(b).name);
            if (named.part == BodyPart::Neck || named.part == BodyPart::Head)
                score += 0.05 * s.size;
            if (score > neckScore) {
                neckScore = score;
                neck = b;
            }
        }
        if (neck >= 0) {
            const std::vector<int> path = pathFrom(s, neck);
            size_t h = path.size() - 1;
            for (size_t i = path.size() > 1 ? 1 : 0; i < path.size(); ++i) {
                if (handLike(s, path[i]) && s.length[size_t(path[i])] > 1e-4 * s.size) {
                    h = i;
                    break;
                }
            }
            roles.head = path[h];
            roles.neck = h > 0 ? path[0] : -1;
        }

        std::vector<Vector3d> forwards(samples);
        if (fourLegs) {
            const auto foreA = legOf(s, limbA), foreB = legOf(s, limbB);
            if (!foreA || !foreB)
                return r;
            roles.kind = BodyKind::Quadruped;
            roles.foreLegs[0] = *foreA;
            roles.foreLegs[1] = *foreB;
            for (size_t k = 0; k < samples; ++k)
                forwards[k] = horizontal(at(k, chest) - at(k, pelvis), ups[k]).normalized();
            order(roles.foreLegs[0], roles.foreLegs[1], roles.foreLegs[0].thigh, roles.foreLegs[1].thigh, ups, forwards);
        } else {
            const auto armA = armOf(s, limbA), armB = armOf(s, limbB);
            if (!armA || !armB)
                return r;
            roles.kind = BodyKind::Biped;
            roles.arms[0] = *armA;
            roles.arms[1] = *armB;
            for (size_t k = 0; k < samples; ++k)
                forwards[k] = footForward(k, {roles.legs[0], roles.legs[1]}, ups[k]);
            order(roles.arms[0], roles.arms[1], roles.arms[0].upperArm, roles.arms[1].upperArm, ups, forwards);
        }
        order(roles.legs[0], roles.legs[1], roles.legs[0].thigh, roles.legs[1].thigh, ups, forwards);

        roles.up = dominant(up, {1, 1});
        Vector3d forward = mean(forwards);
        if (forward.norm() < 0.3)
            forward = forwards.front(); // a clip that turns round: the way it starts
        roles.forward = dominant(horizontal(forward, roles.up.vector().cast<double>()), {roles.up.axis == 2 ? 1 : 2, 1});
        // Plausible: long legs well below a chest well above (or ahead of) the hips.
        r.score = legLength + std::abs(chestHeight) + s.branch(limbA) + s.branch(limbB);
        return r;
    }
};

void collectChains(const Shape& s, std::vector<std::vector<int>>& chains, const std::vector<bool>& used)
{
    for (int j = 0; j < s.count(); ++j) {
        const int p = s.skeleton->joint(j).parent;
        if (used[size_t(j)] || !s.substantial(j))
            continue;
        if (p >= 0) { // a chain starts at a fork, on one of its branches
            const std::vector<int> forks = branches(s, p);
            if (forks.size() < 2 || std::find(forks.begin(), forks.end(), j) == forks.end())
                continue;
        }
        std::vector<int> chain;
        for (int k = j; k >= 0 && !used[size_t(k)]; k = s.next[size_t(k)]) {
            chain.push_back(k);
            if (branches(s, k).size() >= 2)
                break;
        }
        if (chain.size() >= 2) // a lone fork is where chains start, not a chain
            chains.push_back(std::move(chain));
    }
    std::stable_sort(chains.begin(), chains.end(), [&](const std::vector<int>& a, const std::vector<int>& b) {
        return s.branch(a.front()) > s.branch(b.front());
    });
}

// The standing height: the extent along up of the joints the body stands on and holds up
// (and their End Sites, capped as in Shape), at the 90th percentile of the samples: the most
// upright moments of a walk (one leg straight), not a crouch or a tucked jump.
double standingHeight(const Shape& s, const BodyRoles& roles, const std::vector<bool>& inBody)
{
    const Vector3d up = roles.up.vector();
    std::vector<double> extents;
    for (size_t k = 0; k < s.joints.size(); ++k) {
        double lo = INFINITY, hi = -INFINITY;
        for (int j = 0; j < s.count(); ++j) {
            if (!inBody[size_t(j)])
                continue;
            const double h = s.joints[k][size_t(j)].dot(up);
            lo = std::min(lo, h);
            hi = std::max(hi, h);
            const Vector3d& e = s.ends[k][size_t(j)];
            if (e.allFinite() && s.endLength[size_t(j)] > 0) {
                const Vector3d tip = s.joints[k][size_t(j)] + (e - s.joints[k][size_t(j)]).normalized() * s.endLength[size_t(j)];
                lo = std::min(lo, tip.dot(up));
                hi = std::max(hi, tip.dot(up));
            }
        }
        if (hi >= lo)
            extents.push_back(hi - lo);
    }
    if (extents.empty())
        return 1e-9;
    const size_t at = std::min(extents.size() - 1, size_t(0.9 * double(extents.size() - 1) + 0.5));
    std::nth_element(extents.begin(), extents.begin() + std::ptrdiff_t(at), extents.end());
    return std::max(extents[at], 1e-9);
}

BodyRoles find(const Shape& s)
{
    BodyRoles best;
    double bestScore = -INFINITY;
    const Search search{s};
    for (int j = 0; j < s.count(); ++j) {
        const std::vector<int> out = branches(s, j);
        if (out.size() < 3)
            continue;
        for (const int spine : out) {
            Reading r = search.read(j, spine);
            if (r.score > bestScore) {
                bestScore = r.score;
                best = std::move(r.roles);
            }
        }
    }
    std::vector<bool> inBody(size_t(s.count()), false);
    auto mark = [&](int j) {
        if (j >= 0)
            inBody[size_t(j)] = true;
    };
    if (std::isfinite(bestScore)) {
        // The body: the pelvis, the spine, the neck to the head, and every limb's path.
        mark(best.pelvis);
        for (const int j : best.spine)
            mark(j);
        if (best.head >= 0) {
            for (int j = best.neck >= 0 ? best.neck : best.head; j >= 0 && j != best.head; j = s.next[size_t(j)])
                mark(j);
            // The head and all it carries (jaw, eyes, the top of the skull's End Site).
            for (int j = best.head; j < s.count() && (j == best.head || inBody[size_t(s.skeleton->joint(j).parent)]); ++j)
                mark(j);
        }
        for (const BodyRoles::Arm& a : best.arms)
            for (const int j : {a.clavicle, a.upperArm, a.forearm, a.hand})
                mark(j);
        for (const BodyRoles::Leg& l : best.groundLegs())
            for (const int j : {l.thigh, l.shin, l.foot, l.toe})
                mark(j);
        collectChains(s, best.chains, inBody);
        if (best.kind == BodyKind::Quadruped)
            best.note = QStringLiteral("four legs reach the ground");
    } else {
        best = BodyRoles{};
        best.kind = BodyKind::Other;
        collectChains(s, best.chains, inBody);
        best.note = QStringLiteral("no two legs and a spine branch from one joint; %1 chain(s)").arg(best.chains.size());
        // No legs to stand on: +Y up, as in BVH and glTF.
        std::fill(inBody.begin(), inBody.end(), true);
        best.up = {1, 1};
        best.forward = {2, 1};
    }
    // A biped's arms can rise above its head: they do not count towards its height.
    std::vector<bool> standing = inBody;
    if (best.kind == BodyKind::Biped) {
        for (const BodyRoles::Arm& a : best.arms) {
            if (a.upperArm < 0)
                continue;
            for (int j = a.upperArm; j < s.count(); ++j) {
                bool under = false;
                for (int k = j; k >= 0 && !under; k = s.skeleton->joint(k).parent)
                    under = k == a.upperArm;
                if (!under)
                    break; // pre-order: the arm's subtree is the run after its first joint
                standing[size_t(j)] = false;
            }
        }
    }
    best.height = standingHeight(s, best, standing);
    return best;
}

} // namespace

namespace {

constexpr int kSamples = 16;

int sampleFrame(int k, int samples, int frames)
{
    return samples == 1 ? 0 : int(std::lround(double(k) * (frames - 1) / (samples - 1)));
}

BodyRoles findFromSamples(const Skeleton& skeleton, std::vector<std::vector<Vector3d>> joints,
                          std::vector<std::vector<Vector3d>> ends)
{
    BodyRoles roles = find(makeShape(skeleton, std::move(joints), std::move(ends)));
    // Where the rest pose stands as the frames do (BVH's bind pose), its height is the
    // standing height itself; frames only ever show a walk's slightly bent one.
    const BodyRoles rest = findBodyRoles(skeleton);
    if (roles.kind != BodyKind::Other && rest.kind == roles.kind && rest.up == roles.up && rest.legs[0] == roles.legs[0])
        roles.height = rest.height;
    return roles;
}

} // namespace

BodyRoles findBodyRoles(const Clip& clip)
{
    const Skeleton& skeleton = clip.skeleton;
    const int frames = clip.motion.frameCount();
    if (skeleton.jointCount() == 0 || frames == 0 || clip.motion.channelCount() != skeleton.channelCount())
        return findBodyRoles(skeleton);
    const int samples = std::min(frames, kSamples);
    const size_t n = size_t(skeleton.jointCount());
    std::vector<std::vector<Vector3d>> joints(size_t(samples), std::vector<Vector3d>(n, Vector3d::Zero()));
    std::vector<std::vector<Vector3d>> ends(size_t(samples), std::vector<Vector3d>(n, Vector3d::Zero()));
    std::vector<Eigen::Matrix3d> rotations(n);
    for (int k = 0; k < samples; ++k)
        computeFramePose(skeleton, clip.motion.frame(sampleFrame(k, samples, frames)), joints[size_t(k)], rotations, ends[size_t(k)]);
    return findFromSamples(skeleton, std::move(joints), std::move(ends));
}

BodyRoles findBodyRoles(const Skeleton& skeleton, const Poses& poses)
{
    const int frames = poses.frameCount;
    const size_t n = size_t(skeleton.jointCount());
    if (n == 0 || frames == 0 || poses.jointCount != skeleton.jointCount() || poses.positions.size() != size_t(frames) * n)
        return findBodyRoles(skeleton);
    const bool ends = poses.endSites.size() == poses.positions.size();
    const int samples = std::min(frames, kSamples);
    std::vector<std::vector<Vector3d>> joints(static_cast<size_t>(samples)), endSites(static_cast<size_t>(samples));
    for (int k = 0; k < samples; ++k) {
        const size_t f = size_t(sampleFrame(k, samples, frames));
        joints[size_t(k)].assign(poses.positions.begin() + std::ptrdiff_t(f * n), poses.positions.begin() + std::ptrdiff_t((f + 1) * n));
        if (ends)
            endSites[size_t(k)].assign(poses.endSites.begin() + std::ptrdiff_t(f * n), poses.endSites.begin() + std::ptrdiff_t((f + 1) * n));
        else
            endSites[size_t(k)].assign(n, Vector3d::Constant(NAN));
    }
    return findFromSamples(skeleton, std::move(joints), std::move(endSites));
}

BodyRoles findBodyRoles(const Skeleton& skeleton)
{
    if (skeleton.jointCount() == 0)
        return {};
    const RestPose rest = restPose(skeleton);
    return find(makeShape(skeleton, {rest.joints}, {rest.endSites}));
}

} // namespace evo
