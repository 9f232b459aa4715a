#pragma once

#include "libevo/evolve/evaluation.h"
#include "libevo/evolve/reproduction.h"

#include <QString>
#include <QStringList>

#include <optional>

#include <vector>

namespace evo {

// One member of a generation.
struct Individual {
    Genome genome;
    std::vector<int> parents; // indices into the generation's `parents`; empty for elites
    FilterScores scores;
    int tries = 1;            // children bred for this place (1 = the first passed)
    bool bestEffort = false;  // every try failed: the least bad one was kept
    bool elite = false;       // a selected parent carried over unchanged
    bool operator==(const Individual&) const = default;
};

// A parent of a generation: its genome and where it came from ("g3:7" = generation 3,
// individual 7; "library:Name").
struct Parent {
    Genome genome;
    QString source;
    bool operator==(const Parent&) const = default;
};

// One node of the history tree: what was bred, from what, with which settings, and the
// generator state before breeding (so it can be replayed).
struct Generation {
    int id = 0;
    int parentGeneration = -1;       // the generation its parents were selected in; -1 for the first
    std::vector<Parent> parents;     // the selection it was bred from (generation 0: the default genome)
    std::vector<Individual> individuals;
    GaSettings ga;
    FilterSettings filters;
    QString rngState;                // the session generator before this generation was bred
    int rejected = 0;                // children that failed a filter (each try counts)
    int dispersed = 0;               // candidates dropped by dispersion
    bool operator==(const Generation& o) const;
};

// A saved individual (seed 1 §3): its genome, baked motion, name and tags, and where it came
// from: the generation and place it was saved from (-1 when unknown: saved by an older version)
// and its filter scores there (valid when `generation` >= 0).
struct LibraryEntry {
    QString name;
    Genome genome;
    Motion motion;
    QStringList tags;
    int generation = -1;
    int individual = -1;
    FilterScores scores;
    bool operator==(const LibraryEntry&) const = default;
};

// The designer's evolution state as a project keeps it: what an EvolutionSession holds besides
// its evaluator (EvolutionSession::state() and restore()). Typed, so that an edit, an undo or a
// save copies values rather than writing and parsing JSON; io/sessionfile.h reads and writes it.
struct EvolutionState {
    struct Settings {
        GaSettings ga;
        FilterSettings filters;
        Rng rng;
        bool operator==(const Settings&) const = default;
    };
    // None: a new session's defaults for the clip (a project never evolved).
    std::optional<Settings> settings;
    std::vector<Generation> generations;
    int current = -1; // the generation on screen, -1 before the first
    std::vector<LibraryEntry> library;

    bool empty() const { return !settings && generations.empty() && library.empty(); }
    bool operator==(const EvolutionState&) const = default;
};

} // namespace evo
