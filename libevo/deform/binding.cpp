#include "libevo/deform/binding.h"

#include "libevo/deform/bodyaxes.h"
#include "libevo/deform/channelref.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace evo {

namespace {

Error refused(const QString& message)
{
    return Error{QString(), 0, message};
}

enum class AttributeKind { Value, Time, Scale, Tempo, Switch };

AttributeKind kindOf(const Deformer& d, const QString& attribute)
{
    if (std::holds_alternative<TempoDeformer>(d))
        return AttributeKind::Tempo;
    if (std::holds_alternative<MirrorDeformer>(d))
        return AttributeKind::Switch;
    if (attribute == QLatin1String("scale") || (std::holds_alternative<ScaleOffsetDeformer>(d) && attribute.endsWith(QLatin1String(".s"))))
        return AttributeKind::Scale;
    if (std::holds_alternative<LatticeDeformer>(d) && (attribute == QLatin1String("shift") || attribute.startsWith(QLatin1Char('t'))))
        return AttributeKind::Time;
    return AttributeKind::Value;
}

// One decimal place: ranges a person reads ("± 7.5°", not "± 7.4831°").
double rounded(double x)
{
    return std::round(x * 10.0) / 10.0;
}

// The deformer alone on the clip, with attribute `a` at `value`: frame channel values.
Result<Motion> applyAlone(const Deformer& d, int a, double value, const Clip& clip)
{
    SearchSpace alone;
    alone.deformers.push_back(d);
    attributeValues(alone.deformers.front())[size_t(a)] = value;
    return applySearchSpace(alone, {}, clip);
}

struct Response {
    double peak = 0.0;      // largest change of any channel, in its units, per unit of attribute
    bool rotation = true;   // measured on rotation channels (else positions)
    double valueRange = 0.0; // the measured channels' largest range of values over the clip
};

// How far a value attribute moves the deformer's curves, per unit of the attribute, at the
// frame and channel where it moves them most (all deformers here are linear in their value
// attributes, so one step measures it exactly). Rotation channels when the deformer has any.
Result<Response> valueResponse(const Deformer& d, int a, const Clip& clip)
{
    std::vector<int> channels;
    bool anyRotation = false;
    for (const ChannelRef& ref : deformerChannels(d)) {
        auto index = resolveChannel(clip.skeleton, ref);
        if (!index)
            return index.error();
        channels.push_back(index.value());
        anyRotation = anyRotation || isRotation(ref.channel);
    }
    const double base = attributeValues(d)[size_t(a)];
    constexpr double kStep = 0.25;
    auto before = applyAlone(d, a, base, clip);
    auto after = before ? applyAlone(d, a, base + kStep, clip) : before;
    if (!after)
        return after.error();
    Response r;
    r.rotation = anyRotation;
    for (int ch : channels) {
        if (isRotation(channelRefAt(clip.skeleton, ch).channel) != anyRotation)
            continue;
        double lo = clip.motion.value(0, ch), hi = lo;
        for (int f = 0; f < clip.motion.frameCount(); ++f) {
            double change = after->value(f, ch) - before->value(f, ch);
            if (anyRotation)
                change = std::remainder(change, 360.0);
            r.peak = std::max(r.peak, std::abs(change) / kStep);
            lo = std::min(lo, clip.motion.value(f, ch));
            hi = std::max(hi, clip.motion.value(f, ch));
        }
        r.valueRange = std::max(r.valueRange, hi - lo);
    }
    return r;
}

Gene makeGene(const QString& name, int deformer, const QString& attribute, double lo, double hi, double value,
              const QString& unit, double factor)
{
    return Gene{name, deformer, attribute, lo, hi, value, unit, factor, {}};
}

} // namespace

Result<Gene> suggestGene(const SearchSpace& space, const Clip& clip, int deformer, const QString& attribute)
{
    if (deformer < 0 || deformer >= int(space.deformers.size()))
        return refused(QStringLiteral("there is no deformer %1").arg(deformer));
    const Deformer& d = space.deformers[size_t(deformer)];
    const qsizetype a = attributeNames(d).indexOf(attribute);
    if (a < 0)
        return refused(QStringLiteral("%1 has no attribute \"%2\"").arg(deformerName(d), attribute));
    if (const int bound = space.findGene(deformer, attribute); bound >= 0)
        return refused(QStringLiteral("%1 of %2 is bound to the gene %3 already").arg(attribute, deformerName(d), space.genes[size_t(bound)].name));
    const QString name = deformerName(d) + QLatin1Char('.') + attribute;
    const double value = attributeValues(d)[size_t(a)];
    switch (kindOf(d, attribute)) {
    case AttributeKind::Tempo:
        return makeGene(name, deformer, attribute, 80.0, 125.0, rounded(100.0 * value), QStringLiteral("%"), 0.01);
    case AttributeKind::Switch: // off below 0.5, on from it: as likely either way
        return makeGene(name, deformer, attribute, 0.0, 1.0, value, QStringLiteral("on/off"), 1.0);
    case AttributeKind::Scale:
        return makeGene(name, deformer, attribute, 50.0, 150.0, rounded(100.0 * value), QStringLiteral("%"), 0.01);
    case AttributeKind::Time: {
        const auto& lattice = std::get<LatticeDeformer>(d);
        const double reach = rounded(0.45 * (lattice.endFrame - lattice.startFrame) / (lattice.columns - 1));
        return makeGene(name, deformer, attribute, value - reach, value + reach, value, QStringLiteral("frames"), 1.0);
    }
    case AttributeKind::Value:
        break;
    }
    auto response = valueResponse(d, int(a), clip);
    if (!response)
        return response.error();
    if (!(response->peak > 1e-9))
        return refused(QStringLiteral("%1 of %2 does not move the clip: no curve comes near that point").arg(attribute, deformerName(d)));
    const double peak = response->peak;
    const QString unit = response->rotation ? QStringLiteral("°") : QStringLiteral("units");
    double reach = 0.0;
    if (std::holds_alternative<LatticeDeformer>(d))
        reach = 0.5 * peak; // half a box height, where the attribute pulls hardest
    else
        reach = response->rotation ? 10.0 : 0.05 * std::max(response->valueRange, 1e-6);
    reach = std::max(rounded(reach), 0.1);
    return makeGene(name, deformer, attribute, -reach, reach, 0.0, unit, 1.0 / peak);
}

namespace {

// The channel label ("LeftArm.Zrotation") an attribute starts with, for deformers whose
// attributes are per channel; empty for a lattice's.
QString channelPrefix(const Deformer& d, const QString& attribute)
{
    if (std::holds_alternative<LatticeDeformer>(d) || std::holds_alternative<TempoDeformer>(d) || std::holds_alternative<MirrorDeformer>(d))
        return QString();
    for (const ChannelRef& ref : deformerChannels(d))
        if (attribute.startsWith(ref.label() + QLatin1Char('.')))
            return ref.label();
    return QString();
}

bool sameGrid(const Deformer& a, const Deformer& b)
{
    if (a.index() != b.index())
        return false;
    if (const auto* la = std::get_if<LatticeDeformer>(&a)) {
        const auto& lb = std::get<LatticeDeformer>(b);
        return la->columns == lb.columns && la->rows == lb.rows && std::abs(la->startFrame - lb.startFrame) < 0.5
               && std::abs(la->endFrame - lb.endFrame) < 0.5;
    }
    if (const auto* da = std::get_if<DisplacementDeformer>(&a))
        return da->harmonics == std::get<DisplacementDeformer>(b).harmonics;
    return true;
}

int firstChild(const Skeleton& skeleton, int joint)
{
    const std::vector<int> children = skeleton.children(joint);
    return children.empty() ? -1 : children.front();
}

} // namespace

Result<MirrorTarget> mirrorTarget(const SearchSpace& space, const Clip& clip, const Gene& gene)
{
    if (gene.deformer < 0 || gene.deformer >= int(space.deformers.size()))
        return refused(QStringLiteral("the gene %1 drives no deformer of this space").arg(gene.name));
    const Deformer& d = space.deformers[size_t(gene.deformer)];
    if (std::holds_alternative<TempoDeformer>(d))
        return refused(QStringLiteral("%1 times the whole body: it has no other side").arg(deformerName(d)));
    if (std::holds_alternative<MirrorDeformer>(d))
        return refused(QStringLiteral("%1 swaps the sides itself: it has no other side").arg(deformerName(d)));
    const BodyRoles roles = findBodyRoles(clip);
    const Skeleton& s = clip.skeleton;
    // The mirrored channel of each channel the deformer covers, in its order.
    std::vector<ChannelRef> mine = deformerChannels(d), theirs;
    bool sided = false;
    for (const ChannelRef& ref : mine) {
        const int joint = s.findJoint(ref.joint);
        const int other = mirroredJoint(roles, joint);
        if (other < 0)
            return refused(QStringLiteral("%1 has no joint on the other side of the body").arg(ref.joint));
        if (!isRotation(ref.channel) && other != joint)
            return refused(QStringLiteral("%1 moves a position channel of %2: only rotations are mirrored").arg(deformerName(d), ref.joint));
        sided = sided || other != joint;
        theirs.push_back(ChannelRef{s.joint(other).name, ref.channel});
    }
    if (!sided)
        return refused(QStringLiteral("%1 is on the body's midline: it has no other side").arg(deformerName(d)));
    int target = -1;
    for (int e = 0; e < int(space.deformers.size()); ++e) {
        if (e != gene.deformer && sameGrid(d, space.deformers[size_t(e)]) && deformerChannels(space.deformers[size_t(e)]) == theirs) {
            target = e;
            break;
        }
    }
    const QString part = bodyPartName(clip, {s.findJoint(theirs.front().joint)});
    if (target < 0)
        return refused(QStringLiteral("no %1 on the %2's channels (%3) with the same grid and window to mirror %4 on")
                           .arg(deformerKind(d), part, theirs.front().label(), deformerName(d)));
    const Deformer& e = space.deformers[size_t(target)];
    MirrorTarget out;
    out.deformer = target;
    out.attribute = gene.attribute;
    if (const QString prefix = channelPrefix(d, gene.attribute); !prefix.isEmpty()) {
        const auto at = std::find_if(mine.begin(), mine.end(), [&](const ChannelRef& r) { return r.label() == prefix; });
        out.attribute = theirs[size_t(at - mine.begin())].label() + gene.attribute.mid(prefix.size());
    }
    if (const int bound = space.findGene(target, out.attribute); bound >= 0)
        return refused(QStringLiteral("%1 of %2 is bound to the gene %3 already").arg(out.attribute, deformerName(e), space.genes[size_t(bound)].name));
    const AttributeKind kind = kindOf(d, gene.attribute);
    if (kind != AttributeKind::Value) {
        out.factor = gene.factor; // the same frames, the same percentage
        return out;
    }
    // The sign: a positive turn of this side's channel moves its bone's end along `tip`; the
    // other side mirrors that when its own tip, mirrored across the body's plane of up and
    // forward (left negated), points the same way.
    const Poses poses = computePoses(clip);
    const std::vector<Eigen::Matrix3d> body = detail::bodyFrames(poses, roles);
    std::vector<size_t> pairs;
    if (const QString prefix = channelPrefix(d, gene.attribute); !prefix.isEmpty()) {
        for (size_t c = 0; c < mine.size(); ++c)
            if (mine[c].label() == prefix)
                pairs.push_back(c);
    } else {
        for (size_t c = 0; c < mine.size(); ++c)
            pairs.push_back(c);
    }
    double sign = 0.0;
    for (size_t c : pairs) {
        auto tipOf = [&](const ChannelRef& ref) {
            const int joint = s.findJoint(ref.joint);
            const detail::JointAxes axes = detail::jointAxes(clip, poses, body, joint, firstChild(s, joint));
            const auto& channels = s.joint(joint).channels;
            const size_t k = size_t(std::find(channels.begin(), channels.end(), ref.channel) - channels.begin());
            return axes.tip[k];
        };
        Eigen::Vector3d left = tipOf(mine[c]);
        left.y() = -left.y();
        const Eigen::Vector3d right = tipOf(theirs[c]);
        const double agreement = left.dot(right);
        if (std::abs(agreement) < 0.2 * left.norm() * right.norm())
            return refused(QStringLiteral("%1 and %2 turn about axes that are not mirror images: bind them to separate genes")
                               .arg(mine[c].label(), theirs[c].label()));
        const double pairSign = agreement < 0 ? -1.0 : 1.0;
        if (sign != 0.0 && pairSign != sign)
            return refused(QStringLiteral("the channels of %1 mirror onto %2 with different signs: bind them to separate genes")
                               .arg(deformerName(d), deformerName(e)));
        sign = pairSign;
    }
    double factor = gene.factor;
    if (!gene.unit.isEmpty()) { // in the designer's units: the other side's own scale
        SearchSpace unbound = space;
        unbound.genes.clear();
        auto there = suggestGene(unbound, clip, target, out.attribute);
        if (!there)
            return there.error();
        factor = there->factor;
    }
    out.factor = sign * factor;
    return out;
}

Result<Gene> withMirror(const SearchSpace& space, const Clip& clip, Gene gene)
{
    auto target = mirrorTarget(space, clip, gene);
    if (!target)
        return target.error();
    gene.links.push_back({target->deformer, target->attribute, target->factor});
    return gene;
}

QString bodyPartName(const Clip& clip, const std::vector<int>& joints)
{
    const Skeleton& s = clip.skeleton;
    std::vector<int> unique;
    for (int j : joints)
        if (j >= 0 && j < s.jointCount() && std::find(unique.begin(), unique.end(), j) == unique.end())
            unique.push_back(j);
    if (unique.empty())
        return QStringLiteral("deformer");
    const BodyRoles roles = findBodyRoles(clip);
    const std::vector<QString> labels = roleLabels(roles, s.jointCount());
    auto named = [&](int j) { return labels[size_t(j)].isEmpty() ? s.joint(j).name : labels[size_t(j)]; };
    if (unique.size() == 1)
        return named(unique.front());
    // The part each joint belongs to.
    std::map<int, QString> part;
    const bool quadruped = roles.kind == BodyKind::Quadruped;
    const char* const sides[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
        const QString side = QLatin1String(sides[k]);
        for (int j : {roles.legs[k].thigh, roles.legs[k].shin, roles.legs[k].foot, roles.legs[k].toe})
            part[j] = side + (quadruped ? QStringLiteral(" hind leg") : QStringLiteral(" leg"));
        for (int j : {roles.foreLegs[k].thigh, roles.foreLegs[k].shin, roles.foreLegs[k].foot, roles.foreLegs[k].toe})
            part[j] = side + QStringLiteral(" fore leg");
        for (int j : {roles.arms[k].clavicle, roles.arms[k].upperArm, roles.arms[k].forearm, roles.arms[k].hand})
            part[j] = side + QStringLiteral(" arm");
    }
    part[roles.pelvis] = QStringLiteral("spine");
    for (int j : roles.spine)
        part[j] = QStringLiteral("spine");
    part[roles.neck] = QStringLiteral("neck");
    part[roles.head] = QStringLiteral("neck");
    part.erase(-1);
    QStringList parts;
    for (int j : unique) {
        const auto it = part.find(j);
        const QString p = it == part.end() ? QString() : it->second;
        if (p.isEmpty()) {
            parts.clear();
            break;
        }
        if (!parts.contains(p))
            parts << p;
    }
    if (parts.size() == 1)
        return parts.front();
    if (parts.size() == 2) {
        for (const QString& limb : {QStringLiteral("leg"), QStringLiteral("hind leg"), QStringLiteral("fore leg"), QStringLiteral("arm")}) {
            if (parts.contains(QStringLiteral("left ") + limb) && parts.contains(QStringLiteral("right ") + limb))
                return limb + QLatin1Char('s');
        }
    }
    return QStringLiteral("%1 + %2").arg(named(unique.front())).arg(unique.size() - 1);
}

QString freeDeformerName(const SearchSpace& space, const QString& base)
{
    auto taken = [&](const QString& name) {
        return std::any_of(space.deformers.begin(), space.deformers.end(), [&](const Deformer& d) { return deformerName(d) == name; });
    };
    QString name = base;
    for (int k = 2; taken(name); ++k)
        name = QStringLiteral("%1 %2").arg(base).arg(k);
    return name;
}

} // namespace evo
