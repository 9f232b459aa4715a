#pragma once

#include "libevo/core/random.h"
#include "libevo/deform/searchspace.h"

#include <QStringList>

#include <vector>

namespace evo {

// The genetic algorithm's settings (seed 1 §3). Probabilities in [0, 1]; `mutationAmount`
// is a fraction of each gene's range.
struct GaSettings {
    int populationSize = 25;
    double crossoverProbability = 0.25; // chance to switch parents at each gene (or channel)
    double mutationProbability = 0.3;   // chance that a gene mutates
    double mutationAmount = 0.25;       // U(−1, 1) × amount × range is added
    bool elitism = false;               // keep the selected parents in the next generation
    // Seed 2's pro-active control (figure 2): joints, by skeleton name, whose genes do not
    // mutate (see frozenGenes()). Empty: every gene mutates.
    QStringList frozenJoints;

    // Seed 3's preset: a population of 5; select one to mutate or two to mate.
    static GaSettings seed3Preset();
    bool operator==(const GaSettings&) const = default;
};

// Genes that cross over together: each gene alone, except the coefficients of one
// displacement channel, which travel as a whole curve (seed 2 §3.3: each channel's curve
// comes from one parent or the other). Indices into the genome, in gene order.
std::vector<std::vector<int>> crossoverUnits(const SearchSpace& space);

// Reflects a value back into [lo, hi] (as a mirror at each end, repeatedly).
double reflectIntoRange(double value, double lo, double hi);

// Which genes `frozenJoints` switches off, one flag per gene in gene order: a frozen joint
// never changes (seed 2), so a gene is frozen when any attribute it drives (its primary
// binding or a link) deforms a channel of a frozen joint. The channels an attribute deforms
// (deformers.h layouts):
//   lattice        every attribute (scale, offset, shift, t<i>, p<i>_<j>): all its channels;
//   scale–offset   "<label>.s" / "<label>.o" (attribute index i): channel i / 2;
//   displacement   "<label>.a0" … "<label>.bH" (attribute index i): channel
//                  i / coefficientsPerChannel();
//   tempo          every joint: frozen whenever `frozenJoints` is not empty;
// a binding whose deformer or attribute does not exist deforms nothing. So on a space of
// per-joint lattices (the starter space) freezing every joint but one mutates only that
// joint's genes. Names in `frozenJoints` that match no channel freeze nothing but a tempo
// (EvolutionSession::makeJob refuses names the skeleton does not have).
std::vector<bool> frozenGenes(const SearchSpace& space, const QStringList& frozenJoints);

// One child (seed 1 §3): with two or more parents, two distinct ones are drawn; genes are
// copied from one, switching to the other with the crossover probability at each unit; then
// it mutates (see mutate(): per unit, a displacement curve as a whole), each gene reflected
// back into range. With one parent: mutation only. `parents` must not be empty.
// Frozen genes (see mutate()) are crossed over like any other but never mutate.
Genome makeChild(const SearchSpace& space, const std::vector<std::vector<int>>& units,
                 const std::vector<const Genome*>& parents, const GaSettings& settings, Rng& rng,
                 std::vector<int>* chosenParents = nullptr, const std::vector<bool>* frozen = nullptr);

// Mutation only, of the given genome (generation 0 mutates the default genome): each unit of
// crossoverUnits() (`units` when the caller has them, else computed) mutates with the mutation
// probability — a displacement channel's coefficients as one curve, every other gene alone —
// and each gene of a mutating unit moves by U(−1, 1) × amount × (max − min). `frozen` is
// frozenGenes(space, settings.frozenJoints) computed once by the caller (one flag per gene),
// or null to compute it here. A frozen gene keeps its value, but its random numbers are still
// drawn and discarded: the draw pattern is the same whatever is frozen, so freezing joints
// changes a child on its frozen genes only, and with no frozen joints the results are those
// of a GA without the mask.
Genome mutate(const SearchSpace& space, const Genome& genome, const GaSettings& settings, Rng& rng,
              const std::vector<bool>* frozen = nullptr, const std::vector<std::vector<int>>* units = nullptr);

} // namespace evo
