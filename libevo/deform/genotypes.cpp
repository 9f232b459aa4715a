#include "libevo/deform/genotypes.h"

#include "libevo/deform/channelref.h"
#include "libevo/motion/mirror.h"

#include <algorithm>
#include <numeric>

namespace evo {

namespace {

Error refused(const QString& message)
{
    return Error{QString(), 0, message};
}

Status checkName(const SearchSpace& space, const QString& name)
{
    if (name.trimmed().isEmpty())
        return refused(QStringLiteral("a deformer needs a name"));
    for (const Deformer& d : space.deformers)
        if (deformerName(d) == name)
            return refused(QStringLiteral("there is a deformer \"%1\" already").arg(name));
    return Ok{};
}

} // namespace

Result<SearchSpace> addBlueprintGenotype(const SearchSpace& space, const Clip& clip, const QStringList& joints,
                                         const QString& name, int harmonics, double amplitudeDegrees)
{
    if (joints.isEmpty())
        return refused(QStringLiteral("choose the joints the blueprint moves"));
    if (harmonics < 1 || harmonics > 8)
        return refused(QStringLiteral("a blueprint has 1 to 8 harmonics, not %1").arg(harmonics));
    if (!(amplitudeDegrees > 0.0))
        return refused(QStringLiteral("a blueprint's amplitude must be above 0°"));
    if (Status s = checkName(space, name); !s)
        return s.error();
    const Skeleton& skeleton = clip.skeleton;
    for (const QString& j : joints)
        if (skeleton.findJoint(j) < 0)
            return refused(QStringLiteral("the clip has no joint \"%1\"").arg(j));
    std::vector<ChannelRef> channels;
    for (int j = 0; j < skeleton.jointCount(); ++j) { // skeleton order, whatever order they were chosen in
        const Joint& joint = skeleton.joint(j);
        if (!joints.contains(joint.name))
            continue;
        for (Channel c : joint.channels)
            if (isRotation(c))
                channels.push_back({joint.name, c});
    }
    if (channels.empty())
        return refused(QStringLiteral("%1 has no rotation channels").arg(joints.join(QStringLiteral(", "))));
    SearchSpace out = space;
    const int d = int(out.deformers.size());
    const DisplacementDeformer deformer = DisplacementDeformer::create(name, channels, harmonics);
    const QStringList attributes = deformer.attributeNames();
    out.deformers.emplace_back(deformer);
    const int perChannel = deformer.coefficientsPerChannel();
    for (int a = 0; a < int(attributes.size()); ++a) {
        const int k = (a % perChannel + 1) / 2; // a0: 0; a1, b1: 1; a2, b2: 2 …
        const double reach = amplitudeDegrees / std::max(1, k);
        out.genes.push_back(Gene{name + QLatin1Char('.') + attributes[a], d, attributes[a], -reach, reach, 0.0, QStringLiteral("°"), 1.0, {}});
    }
    if (Status s = validateSearchSpace(out, clip); !s)
        return s.error();
    return out;
}

Result<SearchSpace> addScaleOffsetGenotype(const SearchSpace& space, const Clip& clip, const std::vector<ChannelRef>& channels,
                                           const QString& name)
{
    if (channels.empty())
        return refused(QStringLiteral("choose the channels to scale and offset"));
    if (Status s = checkName(space, name); !s)
        return s.error();
    std::vector<ScaleOffsetChannel> placed;
    std::vector<double> reach;
    for (const ChannelRef& ref : channels) {
        auto index = resolveChannel(clip.skeleton, ref);
        if (!index)
            return index.error();
        double lo = 0.0, hi = 0.0, sum = 0.0;
        const int frames = clip.motion.frameCount();
        for (int f = 0; f < frames; ++f) {
            const double v = clip.motion.value(f, index.value());
            lo = f == 0 ? v : std::min(lo, v);
            hi = f == 0 ? v : std::max(hi, v);
            sum += v;
        }
        placed.push_back({ref, frames > 0 ? sum / frames : 0.0});
        reach.push_back(isRotation(ref.channel) ? 10.0 : std::max(0.05 * (hi - lo), 1e-3));
    }
    SearchSpace out = space;
    const int d = int(out.deformers.size());
    const ScaleOffsetDeformer deformer = ScaleOffsetDeformer::create(name, placed);
    const QStringList attributes = deformer.attributeNames(); // "<label>.s", "<label>.o" per channel
    out.deformers.emplace_back(deformer);
    for (size_t c = 0; c < channels.size(); ++c) {
        const QString s = attributes[int(2 * c)], o = attributes[int(2 * c + 1)];
        out.genes.push_back(Gene{name + QLatin1Char('.') + s, d, s, 80.0, 125.0, 100.0, QStringLiteral("%"), 0.01, {}});
        out.genes.push_back(Gene{name + QLatin1Char('.') + o, d, o, -reach[c], reach[c], 0.0,
                                 isRotation(channels[c].channel) ? QStringLiteral("°") : QStringLiteral("units"), 1.0, {}});
    }
    if (Status s = validateSearchSpace(out, clip); !s)
        return s.error();
    return out;
}

Result<SearchSpace> addMirrorGene(const SearchSpace& space, const Clip& clip, const QString& name)
{
    if (Status s = checkName(space, name); !s)
        return s.error();
    for (const Deformer& d : space.deformers)
        if (std::holds_alternative<MirrorDeformer>(d))
            return refused(QStringLiteral("%1 mirrors the motion already; a second mirror would undo it").arg(deformerName(d)));
    if (auto map = mirrorJointMap(clip); !map)
        return refused(QStringLiteral("no mirror gene: %1").arg(map.error().message));
    SearchSpace out = space;
    const int d = int(out.deformers.size());
    out.deformers.emplace_back(MirrorDeformer::create(name));
    out.genes.push_back(Gene{name, d, QStringLiteral("mirror"), 0.0, 1.0, 0.0, QStringLiteral("on/off"), 1.0, {}});
    return out;
}

} // namespace evo
