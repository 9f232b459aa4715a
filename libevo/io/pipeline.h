#pragma once

#include "libevo/evolve/session.h"
#include "libevo/io/projectfile.h"

#include <QStringList>

#include <functional>

namespace evo {

// `motionevo-cli evolve`: N generations bred without a person, for pipelines and tests, as a
// fresh run (a history already in the project is replaced). The first generation comes from
// the default genome; each next one from `select` parents chosen
// by a seeded rule (distinct random members of the current generation, drawn from a generator
// of their own seeded by `seed`, so the session's draws are as they would be in the GUI).
// Only the named filters are on ("balance", "collision", "skate", "dispersion"; others off,
// at their default thresholds). Every generation's motions are written as
// DIR/gen_<g>/ind_<i>.bvh, and the project with its history as DIR/<project name>.motionevo.
// `report` gets one JSON line per generation: {"generation", "ms", "rejected", "best_effort",
// "dispersed", "parents":[...], "variety": {"median", "most", "spread16", "distinct3"}} (the
// generation's measureVariety() against the input, in body heights; evolve/variety.h).
struct ScriptedEvolution {
    int generations = 3;
    int population = 25;
    int select = 3;
    QStringList filters;
    bool footLock = true; // FilterSettings::footLock: the feet held over the input's contacts
    std::uint64_t seed = 1;
    QString outDir;
};
Status runScriptedEvolution(const Project& project, const QString& projectName, const ScriptedEvolution& run,
                            const std::function<void(const QByteArray&)>& report);

} // namespace evo
