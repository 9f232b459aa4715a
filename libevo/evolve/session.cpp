#include "libevo/evolve/session.h"

#include <algorithm>

namespace evo {

Result<EvolutionSession> EvolutionSession::create(const SearchSpace& space, const Clip& input, std::uint64_t seed)
{
    auto phenotyper = Phenotyper::prepare(space, input);
    if (!phenotyper)
        return phenotyper.error();
    auto evaluator = IndividualEvaluator::prepare(phenotyper.value());
    if (!evaluator)
        return evaluator.error();
    EvolutionSession session;
    session.mEvaluator = std::move(evaluator.value());
    session.mRng = Rng(seed);
    session.filters = FilterSettings::defaults(input);
    return session;
}

Status EvolutionSession::restore(std::vector<Generation> generations, std::vector<LibraryEntry> library, int current, Rng rng)
{
    const SearchSpace& space = mEvaluator.phenotyper().space();
    const Motion& input = mEvaluator.phenotyper().input().motion;
    auto fail = [](const QString& m) { return Error{QString(), 0, m}; };
    for (size_t g = 0; g < generations.size(); ++g) {
        const Generation& gen = generations[g];
        if (gen.id != int(g) || gen.parentGeneration >= int(g) || gen.parentGeneration < -1)
            return fail(QStringLiteral("generation %1: its id or parent generation is out of order").arg(g));
        for (const Parent& p : gen.parents)
            if (Status s = validateGenome(space, p.genome); !s)
                return fail(QStringLiteral("generation %1, parent %2: %3").arg(g).arg(p.source, s.error().message));
        for (size_t i = 0; i < gen.individuals.size(); ++i) {
            const Individual& ind = gen.individuals[i];
            if (Status s = validateGenome(space, ind.genome); !s)
                return fail(QStringLiteral("generation %1, individual %2: %3").arg(g).arg(i).arg(s.error().message));
            for (int p : ind.parents)
                if (p < 0 || p >= int(gen.parents.size()))
                    return fail(QStringLiteral("generation %1, individual %2: parent %3 does not exist").arg(g).arg(i).arg(p));
        }
    }
    if (current < -1 || current >= int(generations.size()) || (current < 0 && !generations.empty()))
        return fail(QStringLiteral("the current generation %1 does not exist").arg(current));
    for (const LibraryEntry& e : library) {
        if (Status s = validateGenome(space, e.genome); !s)
            return fail(QStringLiteral("library motion \"%1\": %2").arg(e.name, s.error().message));
        if (e.motion.channelCount() != input.channelCount() || e.motion.frameCount() != input.frameCount())
            return fail(QStringLiteral("library motion \"%1\" does not have the clip's frames and channels").arg(e.name));
    }
    mGenerations = std::move(generations);
    mLibrary = std::move(library);
    mCurrent = current;
    mRng = rng;
    return Ok{};
}

Result<EvolutionSession::Job> EvolutionSession::makeJob(const std::vector<int>& selected, const QStringList& fromLibrary) const
{
    const Skeleton& skeleton = mEvaluator.phenotyper().input().skeleton;
    for (const QString& joint : ga.frozenJoints) {
        if (skeleton.findJoint(joint) < 0)
            return Error{QString(), 0, QStringLiteral("no joint named \"%1\" to freeze").arg(joint)};
    }
    Job job;
    job.ga = ga;
    job.filters = filters;
    job.rng = mRng;
    job.parentGeneration = mCurrent;
    if (mCurrent < 0) {
        if (!selected.empty() || !fromLibrary.isEmpty())
            return Error{QString(), 0, QStringLiteral("there is no generation to select from yet")};
        job.parents.push_back({mEvaluator.phenotyper().space().defaultGenome(), QStringLiteral("default")});
        return job;
    }
    const Generation& g = currentGeneration();
    for (int i : selected) {
        if (i < 0 || i >= int(g.individuals.size()))
            return Error{QString(), 0, QStringLiteral("generation %1 has no individual %2").arg(g.id).arg(i)};
        job.parents.push_back({g.individuals[size_t(i)].genome, QStringLiteral("g%1:%2").arg(g.id).arg(i)});
    }
    for (const QString& name : fromLibrary) {
        const auto it = std::find_if(mLibrary.begin(), mLibrary.end(), [&](const LibraryEntry& e) { return e.name == name; });
        if (it == mLibrary.end())
            return Error{QString(), 0, QStringLiteral("the library has no motion \"%1\"").arg(name)};
        job.parents.push_back({it->genome, QStringLiteral("library:%1").arg(name)});
    }
    if (job.parents.empty())
        return Error{QString(), 0, QStringLiteral("select at least one parent to breed from")};
    return job;
}

Result<Generation> EvolutionSession::run(Job& job, const BreedControl& control) const
{
    return breedGeneration(mEvaluator, job.parents, job.ga, job.filters, job.rng, control);
}

int EvolutionSession::commit(const Job& job, Generation generation)
{
    generation.id = int(mGenerations.size());
    generation.parentGeneration = job.parentGeneration;
    mGenerations.push_back(std::move(generation));
    mCurrent = mGenerations.back().id;
    mRng = job.rng;
    return mCurrent;
}

Result<int> EvolutionSession::breed(const std::vector<int>& selected, const QStringList& fromLibrary, const BreedControl& control)
{
    auto job = makeJob(selected, fromLibrary);
    if (!job)
        return job.error();
    auto generation = run(job.value(), control);
    if (!generation)
        return generation.error();
    return commit(job.value(), std::move(generation.value()));
}

Status EvolutionSession::backstep(int generation)
{
    if (generation < 0 || generation >= int(mGenerations.size()))
        return Error{QString(), 0, QStringLiteral("there is no generation %1").arg(generation)};
    mCurrent = generation;
    return Ok{};
}

Motion EvolutionSession::motionOf(int individual) const
{
    return mEvaluator.phenotype(currentGeneration().individuals[size_t(individual)].genome, filters);
}

std::vector<FootContacts> EvolutionSession::contactsOf(int individual) const
{
    if (!filters.footLock)
        return {};
    return mEvaluator.footLockFor(currentGeneration().individuals[size_t(individual)].genome).contacts();
}

EvolutionState EvolutionSession::state() const
{
    EvolutionState s;
    s.settings = EvolutionState::Settings{ga, filters, mRng};
    s.generations = mGenerations;
    s.current = mCurrent;
    s.library = mLibrary;
    return s;
}

Status EvolutionSession::addToLibrary(int individual, const QString& name, const QStringList& tags)
{
    if (mCurrent < 0 || individual < 0 || individual >= int(currentGeneration().individuals.size()))
        return Error{QString(), 0, QStringLiteral("there is no individual %1 to save").arg(individual)};
    if (name.trimmed().isEmpty())
        return Error{QString(), 0, QStringLiteral("a library motion needs a name")};
    if (std::any_of(mLibrary.begin(), mLibrary.end(), [&](const LibraryEntry& e) { return e.name == name; }))
        return Error{QString(), 0, QStringLiteral("the library already has a motion \"%1\"").arg(name)};
    const Individual& saved = currentGeneration().individuals[size_t(individual)];
    mLibrary.push_back({name, saved.genome, motionOf(individual), tags, currentGeneration().id, individual, saved.scores});
    return Ok{};
}

Status EvolutionSession::renameInLibrary(const QString& name, const QString& newName)
{
    if (newName.trimmed().isEmpty())
        return Error{QString(), 0, QStringLiteral("a library motion needs a name")};
    auto it = std::find_if(mLibrary.begin(), mLibrary.end(), [&](const LibraryEntry& e) { return e.name == name; });
    if (it == mLibrary.end())
        return Error{QString(), 0, QStringLiteral("the library has no motion \"%1\"").arg(name)};
    if (newName != name && std::any_of(mLibrary.begin(), mLibrary.end(), [&](const LibraryEntry& e) { return e.name == newName; }))
        return Error{QString(), 0, QStringLiteral("the library already has a motion \"%1\"").arg(newName)};
    it->name = newName;
    return Ok{};
}

Status EvolutionSession::removeFromLibrary(const QString& name)
{
    auto it = std::find_if(mLibrary.begin(), mLibrary.end(), [&](const LibraryEntry& e) { return e.name == name; });
    if (it == mLibrary.end())
        return Error{QString(), 0, QStringLiteral("the library has no motion \"%1\"").arg(name)};
    mLibrary.erase(it);
    return Ok{};
}

} // namespace evo
