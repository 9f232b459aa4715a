#include "libevo/deform/starterspace.h"

#include "libevo/deform/genotypes.h"

#include "libevo/deform/bodyaxes.h"

#include "libevo/curves/channelcurve.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace evo {

namespace {

using detail::bodyFrames;
using detail::JointAxes;
using detail::jointAxes;

constexpr int kColumns = 5;
constexpr int kRows = 2;
// The middle column's Bernstein weight at its peak, B_{2,4}(1/2) = 6/16: a point offset of Δ
// box heights on every row of that column moves the curve by 0.375 Δ box heights there.
constexpr double kMiddlePeak = 0.375;
constexpr double kTimingFraction = 0.2; // of the column spacing: 5 % of the window

struct Range {
    double lo = 0, hi = 0;
    bool empty() const { return !(hi > lo); }
};

// What a joint of the starter space gets, in the genes' units.
struct JointSpec {
    QString role;  // "leftThigh"; symmetric genes drop the side
    int joint = -1;
    int next = -1; // the joint the bone runs to (-1: its End Site, or up)
    int side = -1; // 0 left, 1 right, -1 on the midline
    bool hinge = false;
    Range swing;   // fraction of the input's amplitude
    Range pitch, bend, spread; // degrees
    // Joints of one group (the spine) share their genes: the first joint's genes drive the
    // others too, `share` of the degrees each, so the group leans as a whole.
    QString group;
    double share = 1.0;
};

JointSpec jointSpec(QString role, int joint, int next, int side, bool hinge, Range swing, Range pitch, Range bend, Range spread)
{
    JointSpec s;
    s.role = std::move(role);
    s.joint = joint;
    s.next = next;
    s.side = side;
    s.hinge = hinge;
    s.swing = swing;
    s.pitch = pitch;
    s.bend = bend;
    s.spread = spread;
    return s;
}

// The values of one channel over the clip, unwrapped when a rotation.
std::vector<double> channelValues(const Clip& clip, int channel)
{
    std::vector<double> values(size_t(clip.motion.frameCount()));
    for (int f = 0; f < clip.motion.frameCount(); ++f)
        values[size_t(f)] = clip.motion.value(f, channel);
    if (isRotation(channelRefAt(clip.skeleton, channel).channel))
        unwrapAngles(values);
    return values;
}

LatticeChannel boxed(const ChannelRef& ref, double lo, double hi)
{
    const double range = std::max(hi - lo, 1.0);
    const double centre = 0.5 * (lo + hi);
    return {ref, centre - 0.6 * range, centre + 0.6 * range};
}

// The rotation channel (index within the joint) with the largest alignment, skipping
// `except`; -1 when the joint has none.
int mostAligned(const Joint& joint, const std::vector<double>& alignment, int except = -1)
{
    int best = -1;
    for (size_t c = 0; c < alignment.size(); ++c) {
        if (int(c) != except && isRotation(joint.channels[c]) && (best < 0 || alignment[c] > alignment[size_t(best)]))
            best = int(c);
    }
    return best;
}

double signOf(double x) { return x < 0 ? -1.0 : 1.0; }

class Builder {
public:
    Builder(const Clip& clip, const BodyRoles& roles, const StarterOptions& options)
        : mClip(clip), mOptions(options), mLastFrame(clip.motion.frameCount() - 1)
    {
        mPoses = computePoses(clip);
        mBody = bodyFrames(mPoses, roles);
    }

    // Adds the lattice (and side swing) of one joint; pairs share genes when symmetric.
    void addJoint(const JointSpec& spec, const JointSpec* mirrorOf = nullptr)
    {
        Placed placed = place(spec);
        if (placed.lattice < 0)
            return;
        if (mirrorOf) {
            auto it = std::find_if(mPlaced.begin(), mPlaced.end(), [&](const Placed& p) { return p.joint == mirrorOf->joint; });
            if (it != mPlaced.end() && mOptions.symmetric) {
                link(*it, placed, 1.0);
                return;
            }
        }
        placed.group = spec.group;
        if (!spec.group.isEmpty()) {
            auto it = std::find_if(mPlaced.begin(), mPlaced.end(), [&](const Placed& p) { return p.group == spec.group; });
            if (it != mPlaced.end()) {
                link(*it, placed, spec.share);
                return;
            }
        }
        addGenes(spec, placed);
        mPlaced.push_back(placed);
    }

    void addTiming()
    {
        // Every channel that moves, so the whole body (the root's travel included) keeps in step.
        std::vector<LatticeChannel> boxes;
        for (int ch = 0; ch < mClip.skeleton.channelCount(); ++ch) {
            const std::vector<double> v = channelValues(mClip, ch);
            const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
            if (*hi - *lo > 1e-9)
                boxes.push_back(boxed(channelRefAt(mClip.skeleton, ch), *lo, *hi));
        }
        if (boxes.empty())
            return;
        const int d = int(mSpace.deformers.size());
        mSpace.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("timing"), std::move(boxes), 0.0, mLastFrame, kColumns, kRows));
        const double shift = kTimingFraction * mLastFrame / (kColumns - 1);
        for (int i = 1; i + 1 < kColumns; ++i)
            gene(QStringLiteral("timing.t%1").arg(i), d, QStringLiteral("t%1").arg(i), {-shift, shift}, 0.0, QStringLiteral("frames"), 1.0);
        const int t = int(mSpace.deformers.size());
        mSpace.deformers.emplace_back(TempoDeformer::create(QStringLiteral("tempo")));
        gene(QStringLiteral("tempo"), t, QStringLiteral("tempo"), {80.0, 125.0}, 100.0, QStringLiteral("%"), 0.01);
    }

    SearchSpace take() { return std::move(mSpace); }
    int latticeCount() const { return int(mPlaced.size()); }

private:
    struct Placed {
        int joint = -1;
        int lattice = -1, spread = -1; // deformer indices (-1: none)
        double height = 1.0;           // the lattice box height, degrees
        double pitchSign = 1.0, spreadSign = 1.0;
        int firstGene = -1;
        QString group;
    };

    Placed place(const JointSpec& spec)
    {
        Placed p;
        p.joint = spec.joint;
        const Skeleton& s = mClip.skeleton;
        if (spec.joint < 0)
            return p;
        const Joint& j = s.joint(spec.joint);
        const JointAxes axes = jointAxes(mClip, mPoses, mBody, spec.joint, spec.next);
        const int sagittal = mostAligned(j, axes.left);
        if (sagittal < 0)
            return p;
        const int ch = s.firstChannel(spec.joint) + sagittal;
        const std::vector<double> values = channelValues(mClip, ch);
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        const ChannelRef ref{j.name, j.channels[size_t(sagittal)]};
        LatticeChannel box = boxed(ref, *lo, *hi);
        if (spec.hinge) {
            // Scale about the straight end (the one nearer the rest pose, 0), so it stays straight.
            const double pivot = std::abs(unwrapDegrees(*lo, 0.0)) <= std::abs(unwrapDegrees(*hi, 0.0)) ? *lo : *hi;
            const double reach = 1.2 * std::max({*hi - pivot, pivot - *lo, 1.0});
            box = {ref, pivot - reach, pivot + reach};
            p.pitchSign = signOf(0.5 * (*lo + *hi) - pivot); // + bends further
        } else {
            const Eigen::Vector3d tip = axes.tip[size_t(sagittal)]; // (forward, left, up)
            p.pitchSign = signOf(tip.x() + tip.z()); // + moves the far end forward (or up)
        }
        p.height = box.maxValue - box.minValue;
        p.lattice = int(mSpace.deformers.size());
        mSpace.deformers.emplace_back(LatticeDeformer::create(spec.role, {box}, 0.0, mLastFrame, kColumns, kRows));
        if (!spec.spread.empty()) {
            const int lateral = mostAligned(j, axes.forward, sagittal);
            if (lateral >= 0) {
                const Eigen::Vector3d tip = axes.tip[size_t(lateral)];
                p.spreadSign = signOf((spec.side == 1 ? -tip.y() : tip.y()) + tip.z()); // + moves the far end outward (or up)
                const int lch = s.firstChannel(spec.joint) + lateral;
                const std::vector<double> lv = channelValues(mClip, lch);
                const double mean = std::accumulate(lv.begin(), lv.end(), 0.0) / double(lv.size());
                p.spread = int(mSpace.deformers.size());
                mSpace.deformers.emplace_back(ScaleOffsetDeformer::create(
                    spec.role + QStringLiteral("Spread"), {{ChannelRef{j.name, j.channels[size_t(lateral)]}, mean}}));
            }
        }
        return p;
    }

    void gene(const QString& name, int deformer, const QString& attribute, Range range, double value, const QString& unit,
              double factor)
    {
        mSpace.genes.push_back(Gene{name, deformer, attribute, range.lo, range.hi, value, unit, factor, {}});
    }

    static QString spreadAttribute(const SearchSpace& space, int deformer)
    {
        return std::get<ScaleOffsetDeformer>(space.deformers[size_t(deformer)]).attributeNames()[1]; // "<label>.o"
    }

    void addGenes(const JointSpec& spec, Placed& p)
    {
        const QString role = !spec.group.isEmpty()                 ? spec.group
                             : mOptions.symmetric && spec.side >= 0 ? symmetricName(spec.role)
                                                                    : spec.role;
        const double share = spec.share;
        const QString degrees = QStringLiteral("°");
        p.firstGene = int(mSpace.genes.size());
        gene(role + QStringLiteral(".swing"), p.lattice, QStringLiteral("scale"), {std::round(100 * spec.swing.lo), std::round(100 * spec.swing.hi)}, 100.0,
             QStringLiteral("%"), 0.01);
        gene(role + QStringLiteral(".pitch"), p.lattice, QStringLiteral("offset"), spec.pitch, 0.0, degrees, share * p.pitchSign / p.height);
        const double bendFactor = share * p.pitchSign / (p.height * kMiddlePeak);
        gene(role + QStringLiteral(".bend"), p.lattice, QStringLiteral("p2_0"), spec.bend, 0.0, degrees, bendFactor);
        mSpace.genes.back().links.push_back({p.lattice, QStringLiteral("p2_1"), bendFactor}); // every row: the same degrees
        if (p.spread >= 0)
            gene(role + (spec.side < 0 ? QStringLiteral(".tilt") : QStringLiteral(".spread")), p.spread, spreadAttribute(mSpace, p.spread), spec.spread, 0.0, degrees, share * p.spreadSign);
    }

    // Another joint's attributes join the genes of `left` (its mirror, or the first joint of its
    // group), each with its own factor, `share` of the degrees.
    void link(const Placed& left, const Placed& right, double share)
    {
        int g = left.firstGene;
        mSpace.genes[size_t(g++)].links.push_back({right.lattice, QStringLiteral("scale"), 0.01});
        mSpace.genes[size_t(g++)].links.push_back({right.lattice, QStringLiteral("offset"), share * right.pitchSign / right.height});
        const double bend = share * right.pitchSign / (right.height * kMiddlePeak);
        mSpace.genes[size_t(g)].links.push_back({right.lattice, QStringLiteral("p2_0"), bend});
        mSpace.genes[size_t(g++)].links.push_back({right.lattice, QStringLiteral("p2_1"), bend});
        if (left.spread >= 0 && right.spread >= 0)
            mSpace.genes[size_t(g)].links.push_back({right.spread, spreadAttribute(mSpace, right.spread), share * right.spreadSign});
    }

    static QString symmetricName(const QString& role)
    {
        for (const char* side : {"left", "right"}) {
            if (role.startsWith(QLatin1String(side))) {
                QString rest = role.mid(qsizetype(std::strlen(side)));
                rest[0] = rest[0].toLower();
                return rest;
            }
        }
        return role;
    }

    const Clip& mClip;
    StarterOptions mOptions;
    double mLastFrame;
    Poses mPoses;
    std::vector<Eigen::Matrix3d> mBody; // per frame: forward, left, up
    SearchSpace mSpace;
    std::vector<Placed> mPlaced;
};

// The joints a body's starter space varies, left before right.
std::vector<JointSpec> jointSpecs(const Clip& clip, const BodyRoles& roles)
{
    std::vector<JointSpec> out;
    const char* sides[2] = {"left", "right"};
    auto name = [&](int side, const char* part) { return QLatin1String(sides[side]) + QLatin1String(part); };
    const Range swing{0.4, 2.2}, legSwing{0.85, 1.25};
    auto legs = [&](const BodyRoles::Leg (&pair)[2], const char* prefix) {
        for (int side = 0; side < 2; ++side) {
            const BodyRoles::Leg& l = pair[side];
            const QString p = QLatin1String(prefix);
            out.push_back(jointSpec(name(side, "Thigh") + p, l.thigh, l.shin, side, false, legSwing, {-8, 8}, {-8, 8}, {-2, 4}));
            out.push_back(jointSpec(name(side, "Shin") + p, l.shin, l.foot, side, true, legSwing, {-2, 8}, {-8, 8}, {}));
            out.push_back(jointSpec(name(side, "Foot") + p, l.foot, l.toe, side, false, {0.85, 1.2}, {-8, 8}, {-6, 6}, {}));
        }
    };
    if (roles.kind == BodyKind::Quadruped) {
        legs(roles.foreLegs, "Fore");
        legs(roles.legs, "");
    } else if (roles.kind == BodyKind::Biped) {
        for (int side = 0; side < 2; ++side) {
            const BodyRoles::Arm& a = roles.arms[side];
            out.push_back(jointSpec(name(side, "Clavicle"), a.clavicle, a.upperArm, side, false, {0.5, 2.0}, {-15, 15}, {-10, 10}, {-5, 20}));
            out.push_back(jointSpec(name(side, "UpperArm"), a.upperArm, a.forearm, side, false, swing, {-30, 30}, {-25, 25}, {-5, 40}));
            out.push_back(jointSpec(name(side, "Forearm"), a.forearm, a.hand, side, true, swing, {-10, 45}, {-25, 25}, {}));
        }
        legs(roles.legs, "");
    }
    // The trunk: the spine leans, bends and tilts as a whole (genes "spine.*" in total degrees,
    // shared out evenly over its joints).
    const int n = int(roles.spine.size());
    for (int i = 0; i < n; ++i) {
        const int next = i + 1 < n ? roles.spine[size_t(i + 1)] : roles.neck;
        JointSpec spine = jointSpec(QStringLiteral("spine%1").arg(i + 1), roles.spine[size_t(i)], next, -1, false, {0.5, 2.0},
                                    {-25, 25}, {-20, 20}, {-12, 12});
        spine.group = QStringLiteral("spine");
        spine.share = 1.0 / n;
        out.push_back(spine);
    }
    out.push_back(jointSpec(QStringLiteral("neck"), roles.neck, roles.head, -1, false, {0.5, 2.0}, {-20, 20}, {-10, 10}, {-10, 10}));
    out.push_back(jointSpec(QStringLiteral("head"), roles.head, -1, -1, false, {0.5, 2.0}, {-15, 15}, {-10, 10}, {}));
    if (roles.kind == BodyKind::Other) {
        // Not a body we know: the first three joints of the (at most six) longest chains.
        int chains = 0;
        for (const std::vector<int>& chain : roles.chains) {
            if (chains++ == 6)
                break;
            for (size_t k = 0; k < chain.size() && k < 3; ++k) {
                const int next = k + 1 < chain.size() ? chain[k + 1] : -1;
                out.push_back(jointSpec(clip.skeleton.joint(chain[k]).name, chain[k], next, -1, false, {0.6, 1.5}, {-15, 15}, {-15, 15}, {}));
            }
        }
    }
    // A joint serves one role only (a neck that is also the last spine joint, say).
    std::vector<JointSpec> unique;
    for (const JointSpec& s : out) {
        if (s.joint >= 0 && std::none_of(unique.begin(), unique.end(), [&](const JointSpec& u) { return u.joint == s.joint; }))
            unique.push_back(s);
    }
    return unique;
}

} // namespace

LatticeChannel latticeChannelFor(const Clip& clip, int channel)
{
    const std::vector<double> values = channelValues(clip, channel);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    return boxed(channelRefAt(clip.skeleton, channel), *lo, *hi);
}

Result<SearchSpace> starterSearchSpace(const Clip& clip, const StarterOptions& options)
{
    if (clip.motion.frameCount() < 2)
        return Error{QString(), 0, QStringLiteral("the clip has a single frame; there is no motion to vary")};
    const BodyRoles roles = findBodyRoles(clip);
    std::vector<JointSpec> specs = jointSpecs(clip, roles);
    if (specs.empty()) {
        // No roles at all: vary the six joints whose rotations move most.
        std::vector<std::pair<double, int>> moving;
        for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
            double range = 0;
            for (size_t c = 0; c < clip.skeleton.joint(j).channels.size(); ++c) {
                if (!isRotation(clip.skeleton.joint(j).channels[c]))
                    continue;
                const std::vector<double> v = channelValues(clip, clip.skeleton.firstChannel(j) + int(c));
                const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
                range = std::max(range, *hi - *lo);
            }
            if (range > 0)
                moving.push_back({range, j});
        }
        std::sort(moving.begin(), moving.end(), std::greater<>());
        for (size_t k = 0; k < moving.size() && k < 6; ++k) {
            const int j = moving[k].second;
            specs.push_back(jointSpec(clip.skeleton.joint(j).name, j, -1, -1, false, {0.6, 1.5}, {-15, 15}, {-15, 15}, {}));
        }
    }
    Builder builder(clip, roles, options);
    for (size_t k = 0; k < specs.size(); ++k) {
        // The right side follows the left one of the same role (jointSpecs lists left first).
        const JointSpec* left = nullptr;
        if (specs[k].side == 1) {
            const QString leftRole = QStringLiteral("left") + specs[k].role.mid(5);
            for (const JointSpec& s : specs) {
                if (s.side == 0 && s.role == leftRole)
                    left = &s;
            }
        }
        builder.addJoint(specs[k], left);
    }
    if (builder.latticeCount() == 0)
        return Error{QString(), 0, QStringLiteral("no rotation channel of the clip moves; there is nothing to vary")};
    if (options.timing)
        builder.addTiming();
    SearchSpace space = builder.take();
    if (options.mirror)
        return addMirrorGene(space, clip);
    return space;
}

} // namespace evo
