#include "libevo/evolve/reproduction.h"

#include <QHash>

#include <algorithm>
#include <cmath>

namespace evo {

GaSettings GaSettings::seed3Preset()
{
    GaSettings s;
    s.populationSize = 5;
    s.crossoverProbability = 0.5; // seed 3: each parameter from either parent
    s.mutationProbability = 0.3;
    s.mutationAmount = 0.25;
    return s;
}

std::vector<std::vector<int>> crossoverUnits(const SearchSpace& space)
{
    std::vector<std::vector<int>> units;
    QHash<QString, int> displacementUnit; // "<deformer>/<channel label>" → unit
    for (int g = 0; g < int(space.genes.size()); ++g) {
        const Gene& gene = space.genes[size_t(g)];
        const bool displacement = gene.deformer >= 0 && gene.deformer < int(space.deformers.size())
                                  && std::holds_alternative<DisplacementDeformer>(space.deformers[size_t(gene.deformer)]);
        if (displacement) {
            const QString key = QString::number(gene.deformer) + QLatin1Char('/')
                                + gene.attribute.left(gene.attribute.lastIndexOf(QLatin1Char('.')));
            if (auto it = displacementUnit.find(key); it != displacementUnit.end()) {
                units[size_t(*it)].push_back(g);
                continue;
            }
            displacementUnit.insert(key, int(units.size()));
        }
        units.push_back({g});
    }
    return units;
}

std::vector<bool> frozenGenes(const SearchSpace& space, const QStringList& frozenJoints)
{
    std::vector<bool> frozen(space.genes.size(), false);
    if (frozenJoints.isEmpty())
        return frozen;
    auto isFrozen = [&](const ChannelRef& ref) { return frozenJoints.contains(ref.joint); };
    std::vector<QStringList> names(space.deformers.size()); // attribute names, per deformer
    for (size_t d = 0; d < space.deformers.size(); ++d)
        names[d] = attributeNames(space.deformers[d]);
    // Whether one binding deforms a frozen joint.
    auto bindingFrozen = [&](const GeneLink& b) {
        if (b.deformer < 0 || b.deformer >= int(space.deformers.size()))
            return false;
        const Deformer& deformer = space.deformers[size_t(b.deformer)];
        const int attribute = int(names[size_t(b.deformer)].indexOf(b.attribute));
        if (attribute < 0)
            return false;
        if (std::holds_alternative<TempoDeformer>(deformer) || std::holds_alternative<MirrorDeformer>(deformer))
            return true; // moves every joint (in time, or to the other side)
        const std::vector<ChannelRef> channels = deformerChannels(deformer);
        int own = -1; // the one channel a per-channel attribute deforms
        if (std::holds_alternative<ScaleOffsetDeformer>(deformer))
            own = attribute / 2;
        else if (const auto* x = std::get_if<DisplacementDeformer>(&deformer))
            own = attribute / x->coefficientsPerChannel();
        if (own >= 0)
            return own < int(channels.size()) && isFrozen(channels[size_t(own)]);
        return std::any_of(channels.begin(), channels.end(), isFrozen);
    };
    for (size_t g = 0; g < space.genes.size(); ++g) {
        const std::vector<GeneLink> bindings = space.genes[g].bindings();
        frozen[g] = std::any_of(bindings.begin(), bindings.end(), bindingFrozen);
    }
    return frozen;
}

double reflectIntoRange(double value, double lo, double hi)
{
    const double width = hi - lo;
    if (!(width > 0) || !std::isfinite(value))
        return lo;
    // Fold onto [0, 2·width) and mirror the upper half.
    double t = std::fmod(value - lo, 2.0 * width);
    if (t < 0)
        t += 2.0 * width;
    if (t > width)
        t = 2.0 * width - t;
    return lo + t;
}

Genome mutate(const SearchSpace& space, const Genome& genome, const GaSettings& settings, Rng& rng,
              const std::vector<bool>* frozen, const std::vector<std::vector<int>>* units)
{
    std::vector<bool> computed;
    if (!frozen && !settings.frozenJoints.isEmpty()) {
        computed = frozenGenes(space, settings.frozenJoints);
        frozen = &computed;
    }
    std::vector<std::vector<int>> ownUnits;
    if (!units) {
        ownUnits = crossoverUnits(space);
        units = &ownUnits;
    }
    Genome child = genome;
    // One draw of the mutation probability per unit: a gene alone, or a displacement channel's
    // whole curve (seed 2 mutates curves, not coefficients); then every gene of a chosen unit
    // moves. For a space of single genes this is the per-gene draw it always was.
    for (const std::vector<int>& unit : *units) {
        if (!rng.chance(settings.mutationProbability))
            continue;
        for (int g : unit) {
            const Gene& gene = space.genes[size_t(g)];
            const double step = rng.uniform(-1.0, 1.0) * settings.mutationAmount * (gene.maximum - gene.minimum);
            // A frozen gene's draws are made and discarded, so the other genes get the same numbers.
            if (frozen && size_t(g) < frozen->size() && (*frozen)[size_t(g)])
                continue;
            child[size_t(g)] = reflectIntoRange(child[size_t(g)] + step, gene.minimum, gene.maximum);
        }
    }
    return child;
}

Genome makeChild(const SearchSpace& space, const std::vector<std::vector<int>>& units,
                 const std::vector<const Genome*>& parents, const GaSettings& settings, Rng& rng,
                 std::vector<int>* chosenParents, const std::vector<bool>* frozen)
{
    if (parents.size() == 1) {
        if (chosenParents)
            *chosenParents = {0};
        return mutate(space, *parents.front(), settings, rng, frozen, &units);
    }
    const int a = int(rng.below(parents.size()));
    int b = int(rng.below(parents.size() - 1));
    if (b >= a)
        ++b; // distinct from a
    if (chosenParents)
        *chosenParents = {a, b};
    const Genome* from[2] = {parents[size_t(a)], parents[size_t(b)]};
    int current = 0;
    Genome child(space.genes.size());
    for (const std::vector<int>& unit : units) {
        if (&unit != &units.front() && rng.chance(settings.crossoverProbability))
            current = 1 - current;
        for (int g : unit)
            child[size_t(g)] = (*from[current])[size_t(g)];
    }
    return mutate(space, child, settings, rng, frozen, &units);
}

} // namespace evo
