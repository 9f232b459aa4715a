#include "libevo/deform/searchspace.h"

#include "libevo/motion/mirror.h"

#include "libevo/deform/apply.h"
#include "libevo/motion/rotation.h"

#include <algorithm>
#include <cmath>

namespace evo {

Genome SearchSpace::defaultGenome() const
{
    Genome genome;
    genome.reserve(genes.size());
    for (const Gene& g : genes)
        genome.push_back(g.defaultValue);
    return genome;
}

std::vector<GeneLink> Gene::bindings() const
{
    std::vector<GeneLink> out{{deformer, attribute, factor}};
    out.insert(out.end(), links.begin(), links.end());
    return out;
}

double Gene::attributeValue(double base, double bindingFactor, double value) const
{
    if (value == defaultValue)
        return base;
    if (bindingFactor == 1.0 && base == defaultValue)
        return value;
    return base + (value - defaultValue) * bindingFactor;
}

int SearchSpace::findGene(int deformer, const QString& attribute) const
{
    for (size_t g = 0; g < genes.size(); ++g) {
        if (genes[g].deformer == deformer && genes[g].attribute == attribute)
            return int(g);
        for (const GeneLink& link : genes[g].links) {
            if (link.deformer == deformer && link.attribute == attribute)
                return int(g);
        }
    }
    return -1;
}

std::vector<double> SearchSpace::effectiveAttributes(int deformer, std::span<const double> genome) const
{
    const Deformer& d = deformers[size_t(deformer)];
    const std::vector<double>& base = attributeValues(d);
    std::vector<double> values = base;
    const QStringList names = attributeNames(d);
    for (size_t g = 0; g < genes.size() && g < genome.size(); ++g) {
        for (const GeneLink& b : genes[g].bindings()) {
            const qsizetype a = b.deformer == deformer ? names.indexOf(b.attribute) : -1;
            if (a >= 0)
                values[size_t(a)] = genes[g].attributeValue(base[size_t(a)], b.factor, genome[g]);
        }
    }
    return values;
}

void SearchSpace::setGeneDefault(int gene, double value)
{
    Gene& g = genes[size_t(gene)];
    for (const GeneLink& b : g.bindings()) {
        if (b.deformer < 0 || b.deformer >= int(deformers.size()))
            continue;
        std::vector<double>& values = attributeValues(deformers[size_t(b.deformer)]);
        const qsizetype a = attributeNames(deformers[size_t(b.deformer)]).indexOf(b.attribute);
        if (a >= 0)
            values[size_t(a)] = g.attributeValue(values[size_t(a)], b.factor, value);
    }
    g.defaultValue = value;
}

namespace {

Error spaceError(const QString& message)
{
    return Error{QString(), 0, message};
}

QString describe(const SearchSpace& space, int d)
{
    return QStringLiteral("deformer %1 (\"%2\")").arg(d).arg(deformerName(space.deformers[size_t(d)]));
}

Status validateStructure(const SearchSpace& space, int index, const Clip& input)
{
    const Deformer& deformer = space.deformers[size_t(index)];
    const QString what = describe(space, index);
    if (attributeValues(deformer).size() != size_t(attributeNames(deformer).size()))
        return spaceError(QStringLiteral("%1 has %2 attribute values for %3 attributes")
                              .arg(what).arg(attributeValues(deformer).size()).arg(attributeNames(deformer).size()));
    for (double v : attributeValues(deformer)) {
        if (!std::isfinite(v))
            return spaceError(QStringLiteral("%1 has a non-finite attribute value").arg(what));
    }
    if (const auto* tempo = std::get_if<TempoDeformer>(&deformer)) {
        if (!(tempo->attributes[0] > 0.0))
            return spaceError(QStringLiteral("%1: the tempo %2 must be above 0").arg(what).arg(tempo->attributes[0]));
        return Ok{};
    }
    if (std::holds_alternative<MirrorDeformer>(deformer)) {
        if (auto map = mirrorJointMap(input); !map)
            return spaceError(QStringLiteral("%1: %2").arg(what, map.error().message));
        return Ok{};
    }
    const std::vector<ChannelRef> channels = deformerChannels(deformer);
    if (channels.empty())
        return spaceError(QStringLiteral("%1 deforms no channels").arg(what));
    for (size_t c = 0; c < channels.size(); ++c) {
        auto resolved = resolveChannel(input.skeleton, channels[c]);
        if (!resolved)
            return spaceError(QStringLiteral("%1: %2").arg(what, resolved.error().message));
        for (size_t e = 0; e < c; ++e) {
            if (channels[e] == channels[c])
                return spaceError(QStringLiteral("%1 lists %2 twice").arg(what, channels[c].label()));
        }
    }
    if (const auto* lattice = std::get_if<LatticeDeformer>(&deformer)) {
        if (lattice->columns < 2 || lattice->rows < 2 || lattice->columns > 64 || lattice->rows > 64)
            return spaceError(QStringLiteral("%1: a lattice needs 2 to 64 columns and rows, not %2 × %3")
                                  .arg(what).arg(lattice->columns).arg(lattice->rows));
        const double lastFrame = input.motion.frameCount() - 1;
        if (!(lattice->startFrame >= 0 && lattice->endFrame <= lastFrame && lattice->endFrame - lattice->startFrame >= 1))
            return spaceError(QStringLiteral("%1: the time window %2–%3 must lie within frames 0–%4 and span at least one frame")
                                  .arg(what).arg(lattice->startFrame).arg(lattice->endFrame).arg(lastFrame));
        for (const LatticeChannel& c : lattice->channels) {
            if (!(c.maxValue > c.minValue) || !std::isfinite(c.maxValue - c.minValue))
                return spaceError(QStringLiteral("%1: the value range of %2 is empty").arg(what, c.ref.label()));
        }
    }
    if (const auto* displacement = std::get_if<DisplacementDeformer>(&deformer)) {
        if (displacement->harmonics < 0 || displacement->harmonics > 16)
            return spaceError(QStringLiteral("%1: 0 to 16 harmonics, not %2").arg(what).arg(displacement->harmonics));
        for (const Pin& pin : displacement->pins) {
            if (!resolveChannel(input.skeleton, pin.ref))
                return spaceError(QStringLiteral("%1: the pin's channel %2 does not exist").arg(what, pin.ref.label()));
            if (displacement->maskedJoints.contains(pin.ref.joint))
                return spaceError(QStringLiteral("%1: the pin on %2 is on a masked joint, which is never changed; "
                                                 "unmask the joint or remove the pin").arg(what, pin.ref.label()));
            if (pin.frame < 0 || pin.frame >= input.motion.frameCount() || !std::isfinite(pin.value))
                return spaceError(QStringLiteral("%1: the pin on %2 at frame %3 is outside the clip")
                                      .arg(what, pin.ref.label()).arg(pin.frame));
        }
    }
    return Ok{};
}

// Whether a binding before binding `k` of gene `g` (in gene order, then binding order) names
// this attribute.
bool boundBefore(const SearchSpace& space, size_t g, size_t k, const GeneLink& b)
{
    for (size_t e = 0; e <= g; ++e) {
        const std::vector<GeneLink> bindings = space.genes[e].bindings();
        for (size_t i = 0; i < (e < g ? bindings.size() : k); ++i) {
            if (bindings[i].deformer == b.deformer && bindings[i].attribute == b.attribute)
                return true;
        }
    }
    return false;
}

} // namespace

Status validateSearchSpace(const SearchSpace& space, const Clip& input)
{
    for (int d = 0; d < int(space.deformers.size()); ++d) {
        if (Status s = validateStructure(space, d, input); !s)
            return s;
    }
    for (size_t g = 0; g < space.genes.size(); ++g) {
        const Gene& gene = space.genes[g];
        const QString what = QStringLiteral("gene %1 (\"%2\")").arg(g).arg(gene.name);
        if (gene.name.isEmpty())
            return spaceError(QStringLiteral("gene %1 has no name").arg(g));
        for (size_t e = 0; e < g; ++e) {
            if (space.genes[e].name == gene.name)
                return spaceError(QStringLiteral("%1: another gene has the same name").arg(what));
        }
        const std::vector<GeneLink> bindings = gene.bindings();
        for (size_t k = 0; k < bindings.size(); ++k) {
            const GeneLink& b = bindings[k];
            if (b.deformer < 0 || b.deformer >= int(space.deformers.size()))
                return spaceError(QStringLiteral("%1 binds deformer %2, which does not exist").arg(what).arg(b.deformer));
            const Deformer& deformer = space.deformers[size_t(b.deformer)];
            if (attributeNames(deformer).indexOf(b.attribute) < 0)
                return spaceError(QStringLiteral("%1: %2 has no attribute \"%3\"").arg(what, describe(space, b.deformer), b.attribute));
            if (boundBefore(space, g, k, b))
                return spaceError(QStringLiteral("%1: attribute \"%2\" of %3 is bound twice")
                                      .arg(what, b.attribute, describe(space, b.deformer)));
            if (!std::isfinite(b.factor) || b.factor == 0.0)
                return spaceError(QStringLiteral("%1: the factor %2 on \"%3\" must be finite and not 0").arg(what).arg(b.factor).arg(b.attribute));
        }
        const Deformer& deformer = space.deformers[size_t(gene.deformer)];
        const qsizetype attribute = attributeNames(deformer).indexOf(gene.attribute);
        if (!(gene.minimum < gene.maximum) || !std::isfinite(gene.maximum - gene.minimum))
            return spaceError(QStringLiteral("%1: the minimum %2 must be below the maximum %3").arg(what).arg(gene.minimum).arg(gene.maximum));
        if (!(gene.defaultValue >= gene.minimum && gene.defaultValue <= gene.maximum))
            return spaceError(QStringLiteral("%1: the default %2 is outside %3 to %4")
                                  .arg(what).arg(gene.defaultValue).arg(gene.minimum).arg(gene.maximum));
        if (gene.factor == 1.0 && gene.defaultValue != attributeValues(deformer)[size_t(attribute)])
            return spaceError(QStringLiteral("%1: the default %2 differs from the attribute's value %3")
                                  .arg(what).arg(gene.defaultValue).arg(attributeValues(deformer)[size_t(attribute)]));
        for (const GeneLink& b : gene.bindings()) {
            const Deformer& bound = space.deformers[size_t(b.deformer)];
            if (!std::holds_alternative<TempoDeformer>(bound))
                continue;
            const double base = attributeValues(bound)[0];
            if (!(gene.attributeValue(base, b.factor, gene.minimum) > 0.0 && gene.attributeValue(base, b.factor, gene.maximum) > 0.0))
                return spaceError(QStringLiteral("%1: the tempo of %2 must stay above 0 over the gene's range")
                                      .arg(what, describe(space, b.deformer)));
        }
    }
    return Ok{};
}

Status validateGenome(const SearchSpace& space, std::span<const double> genome)
{
    if (genome.size() != space.genes.size())
        return spaceError(QStringLiteral("the genome has %1 values but the search space %2 genes").arg(genome.size()).arg(space.genes.size()));
    for (size_t g = 0; g < genome.size(); ++g) {
        const Gene& gene = space.genes[g];
        if (!(genome[g] >= gene.minimum && genome[g] <= gene.maximum))
            return spaceError(QStringLiteral("gene %1 (\"%2\"): %3 is outside its range %4 to %5")
                                  .arg(g).arg(gene.name).arg(genome[g]).arg(gene.minimum).arg(gene.maximum));
    }
    return Ok{};
}

Result<Phenotyper> Phenotyper::prepare(SearchSpace space, Clip input)
{
    if (Status s = input.validate(); !s)
        return Error{QString(), 0, QStringLiteral("input clip: %1").arg(s.error().message)};
    if (Status s = validateSearchSpace(space, input); !s)
        return s.error();
    Phenotyper p;
    const Skeleton& skeleton = input.skeleton;
    for (size_t d = 0; d < space.deformers.size(); ++d) {
        const Deformer& deformer = space.deformers[d];
        Bound bound;
        for (const ChannelRef& ref : deformerChannels(deformer))
            bound.channels.push_back(resolveChannel(skeleton, ref).value());
        bound.identity = std::visit([](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, LatticeDeformer>)
                return LatticeDeformer::create({}, {}, 0, 1, x.columns, x.rows).attributes;
            else if constexpr (std::is_same_v<T, ScaleOffsetDeformer>)
                return ScaleOffsetDeformer::create({}, x.channels).attributes;
            else if constexpr (std::is_same_v<T, DisplacementDeformer>)
                return DisplacementDeformer::create({}, x.channels, x.harmonics).attributes;
            else if constexpr (std::is_same_v<T, TempoDeformer>)
                return TempoDeformer::create({}).attributes;
            else
                return MirrorDeformer::create({}).attributes;
        }, deformer);
        const QStringList names = attributeNames(deformer);
        for (const QString& name : names) {
            const int gene = space.findGene(int(d), name);
            bound.geneOf.push_back(gene);
            double factor = 1.0;
            if (gene >= 0) {
                for (const GeneLink& b : space.genes[size_t(gene)].bindings()) {
                    if (b.deformer == int(d) && b.attribute == name)
                        factor = b.factor;
                }
            }
            bound.factorOf.push_back(factor);
        }
        if (const auto* displacement = std::get_if<DisplacementDeformer>(&deformer)) {
            for (const ChannelRef& ref : displacement->channels)
                bound.masked.push_back(displacement->maskedJoints.contains(ref.joint));
            for (const Pin& pin : displacement->pins) {
                bound.pinChannels.push_back(resolveChannel(skeleton, pin.ref).value());
                bound.pinValues.push_back(pin.value); // made continuous below, once the input is unwrapped
            }
        }
        p.mDeformable.insert(p.mDeformable.end(), bound.channels.begin(), bound.channels.end());
        p.mDeformable.insert(p.mDeformable.end(), bound.pinChannels.begin(), bound.pinChannels.end());
        p.mBound.push_back(std::move(bound));
    }
    if (std::any_of(space.deformers.begin(), space.deformers.end(), [](const Deformer& d) { return std::holds_alternative<MirrorDeformer>(d); }))
        p.mMirror = std::make_shared<const Mirrorer>(Mirrorer::prepare(input).value()); // validated above
    std::sort(p.mDeformable.begin(), p.mDeformable.end());
    p.mDeformable.erase(std::unique(p.mDeformable.begin(), p.mDeformable.end()), p.mDeformable.end());
    // Unwrap rotation channels once; apply() works on continuous values and puts the input's
    // own turns back at the end.
    p.mUnwrapped = input.motion;
    const int frames = input.motion.frameCount();
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        for (size_t k = 0; k < skeleton.joint(j).channels.size(); ++k) {
            if (!isRotation(skeleton.joint(j).channels[k]))
                continue;
            const int ch = skeleton.firstChannel(j) + int(k);
            for (int f = 1; f < frames; ++f) {
                const double previous = p.mUnwrapped.value(f - 1, ch);
                const double unwrapped = unwrapDegrees(input.motion.value(f, ch), previous);
                p.mUnwrapped.setValue(f, ch, unwrapped);
            }
        }
    }
    // A pin on a rotation means its pose: take the turn of it nearest the channel there, so
    // warping never spins the joint a full turn to reach the number as written.
    for (size_t d = 0; d < space.deformers.size(); ++d) {
        Bound& bound = p.mBound[d];
        for (size_t k = 0; k < bound.pinChannels.size(); ++k) {
            const auto& pin = std::get<DisplacementDeformer>(space.deformers[d]).pins[k];
            if (isRotation(pin.ref.channel))
                bound.pinValues[k] = unwrapDegrees(bound.pinValues[k], p.mUnwrapped.value(pin.frame, bound.pinChannels[k]));
        }
    }
    p.mSpace = std::move(space);
    p.mInput = std::move(input);
    return p;
}

Result<Motion> Phenotyper::apply(std::span<const double> genome) const
{
    if (Status s = validateGenome(mSpace, genome); !s)
        return s.error();
    return applyValid(genome);
}

bool Phenotyper::mirrored(std::span<const double> genome) const
{
    bool on = false;
    for (size_t d = 0; d < mSpace.deformers.size(); ++d) {
        const auto* mirror = std::get_if<MirrorDeformer>(&mSpace.deformers[d]);
        if (!mirror)
            continue;
        double value = mirror->attributes[0];
        if (const int g = mBound[d].geneOf[0]; g >= 0 && size_t(g) < genome.size())
            value = mSpace.genes[size_t(g)].attributeValue(value, mBound[d].factorOf[0], genome[size_t(g)]);
        on = on != mirror->on(value);
    }
    return on;
}

Motion Phenotyper::applyValid(std::span<const double> genome) const
{
    Motion out;
    applyInto(genome, out);
    return out;
}

void Phenotyper::applyInto(std::span<const double> genome, Motion& out) const
{
    // Start from the input, with the channels deformers may write in their continuous form.
    out = mInput.motion;
    const int channels = out.channelCount();
    const int frames = out.frameCount();
    auto at = [channels](int f, int ch) { return size_t(f) * size_t(channels) + size_t(ch); };
    for (int ch : mDeformable) {
        for (int f = 0; f < frames; ++f)
            out.values()[at(f, ch)] = mUnwrapped.values()[at(f, ch)];
    }
    std::vector<bool> touched(size_t(channels), false);
    std::vector<double> attributes;
    bool mirrored = false; // an odd number of mirror deformers on
    for (size_t d = 0; d < mSpace.deformers.size(); ++d) {
        const Deformer& deformer = mSpace.deformers[d];
        const Bound& bound = mBound[d];
        attributes = attributeValues(deformer);
        for (size_t a = 0; a < attributes.size(); ++a) {
            if (const int g = bound.geneOf[a]; g >= 0)
                attributes[a] = mSpace.genes[size_t(g)].attributeValue(attributes[a], bound.factorOf[a], genome[size_t(g)]);
        }
        if (std::holds_alternative<TempoDeformer>(deformer)) {
            if (attributes[0] != 1.0)
                out.setFrameTime(out.frameTime() / attributes[0]);
            continue;
        }
        if (const auto* mirror = std::get_if<MirrorDeformer>(&deformer)) {
            mirrored = mirrored != mirror->on(attributes[0]);
            continue;
        }
        if (attributes == bound.identity && !std::holds_alternative<DisplacementDeformer>(deformer))
            continue; // changes nothing: skip it, so untouched channels stay bit-exact
        if (const auto* lattice = std::get_if<LatticeDeformer>(&deformer))
            detail::applyLattice(*lattice, attributes, bound.channels, out);
        else if (const auto* scaleOffset = std::get_if<ScaleOffsetDeformer>(&deformer))
            detail::applyScaleOffset(*scaleOffset, attributes, bound.channels, out);
        else
            detail::applyDisplacement(std::get<DisplacementDeformer>(deformer), attributes, bound.channels,
                                      bound.masked, bound.pinChannels, bound.pinValues, out);
        for (int ch : bound.channels)
            touched[size_t(ch)] = true;
        for (int ch : bound.pinChannels)
            touched[size_t(ch)] = true;
    }
    // Back to the input's own turns: the input plus what the deformers changed, so an unchanged
    // value is the input's value bit for bit.
    for (int ch : mDeformable) {
        for (int f = 0; f < frames; ++f) {
            const size_t i = at(f, ch);
            out.values()[i] = touched[size_t(ch)] ? mInput.motion.values()[i] + (out.values()[i] - mUnwrapped.values()[i])
                                                  : mInput.motion.values()[i];
        }
    }
    if (mirrored)
        mMirror->apply(out);
}

Result<Motion> applySearchSpace(const SearchSpace& space, std::span<const double> genome, const Clip& input)
{
    auto phenotyper = Phenotyper::prepare(space, input);
    if (!phenotyper)
        return phenotyper.error();
    return phenotyper->apply(genome);
}

} // namespace evo
