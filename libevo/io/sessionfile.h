#pragma once

#include "libevo/evolve/session.h"
#include "libevo/io/projectfile.h"

#include <QStringList>

namespace evo {

// The evolution state inside a project file's "settings", "history" and "library" objects:
//   settings: {"ga": {...}, "filters": {...}, "rng": "<64 hex digits>"}
//   history:  {"current": n, "generations": [{"id", "parentGeneration", "rngState", "ga",
//              "filters", "parents": [{"source", "genome"}], "individuals": [{"genome",
//              "parents", "tries", "bestEffort", "elite", "scores": {...}}], "rejected",
//              "dispersed"}]}
//   library:  {"entries": [{"name", "tags", "genome", "values", "frameTime", "generation",
//              "individual", "scores"}]} (values: the baked motion, frame-major, in the project
//              clip's layout; "frameTime" in seconds only when it differs from the clip's — a
//              tempo gene — else the clip's; "generation", "individual" and "scores" say where
//              it was saved from, absent for entries saved before they were kept)
// A "ga" object has "populationSize", "crossoverProbability", "mutationProbability",
// "mutationAmount", "elitism" and, only when some joints are frozen, "frozenJoints": [names]
// (missing: none frozen).
// "scores" has "balance" (cm), "collision" (cm³), "skate" (cm/s), the three "…Pass" flags and,
// only when there is one, the why: "balanceFrame", "collisionFrame", "skateFrame" and
// "collisionPair" (version 1 files have none).
// A ground level of NaN ("estimate it from each clip") and a tolerance of infinity ("no
// limit") are written as null.

// The JSON objects of a project file that hold its evolution state (EvolutionJson), and back. readEvolution()
// checks shapes and ranges (errors name the JSON path); whether the genomes fit the search space
// is openSession()'s to check. Empty objects read as the empty state; the empty state writes
// empty objects.
EvolutionJson writeEvolution(const EvolutionState& state, const Clip& input);
Result<EvolutionState> readEvolution(const EvolutionJson& json, const Clip& input, const QString& fileName = {});

// A session for the project's search space and clip, with its saved state when the project
// has one (empty objects start a new session whose generator is seeded with `seed`). Errors
// name the JSON path of what is wrong.
// A version 1 project's filter tolerances were absolute sums in file units: they are replaced
// by this clip's defaults (in the settings and in every generation), and its history's scores
// are judged again against the input in the new units (tries and best-effort flags stay as
// they were bred); `warnings`, when given, gets a sentence saying so.
Result<EvolutionSession> openSession(const Project& project, std::uint64_t seed = 1, QStringList* warnings = nullptr);
// Puts the session's history, library, settings and generator into the project.
void storeSession(const EvolutionSession& session, Project& project);

} // namespace evo
