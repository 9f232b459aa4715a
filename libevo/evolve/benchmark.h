#pragma once

#include "libevo/evolve/session.h"

namespace evo {

// seed 1's table 1, ours: median wall time (milliseconds) of breeding one generation of
// `population` on a project, with no filter, each filter alone, and all together
// (balance, self-collision, foot skate and dispersion), using every core. `phenotypeMs` is
// the phenotypes alone (apply() for each child). Each figure is the median of `runs`.
struct GenerationTimings {
    int population = 25;
    int genes = 0;
    int frames = 0;
    double phenotypeMs = 0, noneMs = 0, balanceMs = 0, collisionMs = 0, skateMs = 0, dispersionMs = 0, allMs = 0;
    // Evaluating `population` fixed children (phenotype, FK, balance + collision + skate) on
    // one thread, no replacement: the per-child cost, whatever the filters reject.
    double evaluateMs = 0;
};
// `footLock`: every row with the feet planted (FilterSettings::footLock, the default) or not.
Result<GenerationTimings> benchmarkGeneration(const SearchSpace& space, const Clip& input, int population = 25,
                                              int runs = 15, bool footLock = true);

} // namespace evo
