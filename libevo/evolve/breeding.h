#pragma once

#include "libevo/evolve/history.h"

#include <atomic>
#include <functional>

namespace evo {

// How a breeding job reports and stops. `progress` may be called from worker threads;
// `cancel` is polled between children. `threads` 0 = one per core; 1 = this thread only.
struct BreedControl {
    const std::atomic<bool>* cancel = nullptr;
    std::function<void(int done, int total)> progress;
    int threads = 0;
};

// One child of `parents` (makeChild with `frozen` genes), bred again while it fails an enabled
// filter, up to max(1, filters.maxTries) children; the least bad (smallest
// FilterScores::excess) is kept and a pass always wins. `cancelled`, when given, is polled
// before each try: then it stops with what it has (tries = 0 when nothing was bred).
struct TriedChild {
    Genome genome;
    std::vector<int> parents; // indices into `parents`
    Evaluated evaluated;      // its motion, poses and scores
    int tries = 0;
};
TriedChild breedUntilPass(const IndividualEvaluator& evaluator, const std::vector<std::vector<int>>& units,
                          const std::vector<const Genome*>& parents, const GaSettings& ga, const std::vector<bool>& frozen,
                          const FilterSettings& filters, Rng& rng, const std::function<bool()>& cancelled = {});

// Breeds one generation (seed 1 §3, §4.4–4.5): `ga.populationSize` places; with elitism the
// parents fill the first places unchanged; every other place gets a child of the parents
// (makeChild), evaluated, and while it fails an enabled filter bred again up to
// `filters.maxTries` times, keeping the least bad. With dispersion on, extra children are
// bred and the max–min most spread subset (seeded with the parents) is kept, chosen among the
// children that pass their filters first (passingFirstSubset()). Genes of
// `ga.frozenJoints` (frozenGenes(), computed once here) never mutate, in any child.
// Determinism: one seed per place is drawn from `rng` first, in order; everything else a place
// does uses its own generator, so the result is the same with 1 thread or many.
// Returns an Error "cancelled" when `control.cancel` was set; `rng` has then still advanced.
Result<Generation> breedGeneration(const IndividualEvaluator& evaluator, const std::vector<Parent>& parents,
                                   const GaSettings& ga, const FilterSettings& filters, Rng& rng,
                                   const BreedControl& control = {});

} // namespace evo
