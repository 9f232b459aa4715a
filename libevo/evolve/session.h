#pragma once

#include "libevo/evolve/breeding.h"

#include <QString>

#include <vector>

namespace evo {

// The designer's engine, one per open project, used by the GUI and the CLI alike: the
// history tree of generations, the library, the GA and filter settings, and the one seeded
// generator every random draw comes from. Not a QObject and not thread-safe: the GUI calls it
// from its thread and runs makeJob()'s job elsewhere.
class EvolutionSession {
public:
    // A new session for a search space and its input clip, its generator seeded with `seed`,
    // with the default filter settings for the clip (FilterSettings::defaults).
    static Result<EvolutionSession> create(const SearchSpace& space, const Clip& input, std::uint64_t seed = 1);
    // Puts back a saved state (io/sessionfile.h reads it from a project): checked for
    // consistency — generation ids in order, parents before children, genomes that fit the
    // space, library motions of the clip's shape — and left unchanged on error.
    Status restore(std::vector<Generation> generations, std::vector<LibraryEntry> library, int current, Rng rng);
    const Rng& rng() const { return mRng; }
    // Everything restore() and the settings put back: what a project keeps.
    EvolutionState state() const;

    const std::vector<Generation>& generations() const { return mGenerations; }
    // The generation on screen, or -1 before the first was bred.
    int current() const { return mCurrent; }
    const Generation& currentGeneration() const { return mGenerations[size_t(mCurrent)]; }
    const std::vector<LibraryEntry>& library() const { return mLibrary; }
    const IndividualEvaluator& evaluator() const { return mEvaluator; }

    GaSettings ga;
    FilterSettings filters;

    // A breeding job: everything it needs, copied, so it can run on another thread while
    // the session stays usable; commit() adds its result (a cancelled job is simply dropped).
    struct Job {
        std::vector<Parent> parents;
        int parentGeneration = -1;
        GaSettings ga;
        FilterSettings filters;
        Rng rng;
    };
    // The first generation (mutated clones of the default genome) when none exists, or the
    // children of the selected individuals of the current generation and the named library
    // entries. Errors name a bad index, an unknown library entry or a frozen joint
    // (ga.frozenJoints) the skeleton does not have.
    Result<Job> makeJob(const std::vector<int>& selected, const QStringList& fromLibrary = {}) const;
    Result<Generation> run(Job& job, const BreedControl& control = {}) const;
    // Adds the generation as a child of its parent generation and makes it current; the
    // session generator continues from the job's.
    int commit(const Job& job, Generation generation);
    // makeJob + run + commit.
    Result<int> breed(const std::vector<int>& selected, const QStringList& fromLibrary = {}, const BreedControl& control = {});

    // Goes back to any generation (seed 1's backstep): the next breed branches from it.
    Status backstep(int generation);

    // Saves an individual of the current generation with its baked motion under a new name.
    Status addToLibrary(int individual, const QString& name, const QStringList& tags = {});
    Status renameInLibrary(const QString& name, const QString& newName);
    Status removeFromLibrary(const QString& name);

    // The motion of an individual of the current generation.
    Motion motionOf(int individual) const;
    // Where its feet are held (footLock), empty when the filters do not lock them.
    std::vector<FootContacts> contactsOf(int individual) const;

private:
    EvolutionSession() = default;

    IndividualEvaluator mEvaluator;
    std::vector<Generation> mGenerations;
    std::vector<LibraryEntry> mLibrary;
    int mCurrent = -1;
    Rng mRng;
};

} // namespace evo
