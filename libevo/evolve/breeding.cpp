#include "libevo/evolve/breeding.h"

#include <QThreadPool>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <numeric>

namespace evo {

namespace {

struct Place {
    std::uint64_t seed = 0;
    bool elite = false;
    int eliteParent = -1;
    Individual result;
    PointCloud cloud;
};

} // namespace

bool Generation::operator==(const Generation& o) const
{
    return id == o.id && parentGeneration == o.parentGeneration && parents == o.parents && individuals == o.individuals
           && ga == o.ga && filters == o.filters && rngState == o.rngState && rejected == o.rejected && dispersed == o.dispersed;
}

TriedChild breedUntilPass(const IndividualEvaluator& evaluator, const std::vector<std::vector<int>>& units,
                          const std::vector<const Genome*>& parents, const GaSettings& ga, const std::vector<bool>& frozen,
                          const FilterSettings& filters, Rng& rng, const std::function<bool()>& cancelled)
{
    const SearchSpace& space = evaluator.phenotyper().space();
    TriedChild best;
    double bestExcess = 0.0;
    for (int attempt = 1; attempt <= std::max(1, filters.maxTries); ++attempt) {
        if (cancelled && cancelled())
            break;
        std::vector<int> chosen;
        Genome genome = makeChild(space, units, parents, ga, rng, &chosen, &frozen);
        Evaluated e = evaluator.evaluate(genome, filters);
        const double excess = e.scores.excess(filters);
        const bool pass = e.scores.pass();
        if (attempt == 1 || pass || excess < bestExcess) { // a pass always wins
            bestExcess = excess;
            best.genome = std::move(genome);
            best.parents = std::move(chosen);
            best.evaluated = std::move(e);
        }
        best.tries = attempt;
        if (pass)
            break;
    }
    return best;
}

Result<Generation> breedGeneration(const IndividualEvaluator& evaluator, const std::vector<Parent>& parents,
                                   const GaSettings& ga, const FilterSettings& filters, Rng& rng,
                                   const BreedControl& control)
{
    const SearchSpace& space = evaluator.phenotyper().space();
    if (parents.empty())
        return Error{QString(), 0, QStringLiteral("select at least one parent to breed from")};
    if (ga.populationSize < 1 || ga.populationSize > 10000)
        return Error{QString(), 0, QStringLiteral("the population size must be 1 to 10000, not %1").arg(ga.populationSize)};
    for (const Parent& p : parents) {
        if (Status s = validateGenome(space, p.genome); !s)
            return Error{QString(), 0, QStringLiteral("parent %1: %2").arg(p.source, s.error().message)};
    }

    Generation generation;
    generation.parents = parents;
    generation.ga = ga;
    generation.filters = filters;
    generation.rngState = rng.state();

    const int elites = ga.elitism ? std::min(int(parents.size()), ga.populationSize) : 0;
    const int children = ga.populationSize - elites;
    const int extra = children > 0 ? extraCandidates(filters.dispersion, children) : 0;
    std::vector<Place> places(size_t(elites + children + extra));
    for (size_t i = 0; i < places.size(); ++i) {
        places[i].seed = rng.next();
        places[i].elite = int(i) < elites;
        places[i].eliteParent = places[i].elite ? int(i) : -1;
    }

    const std::vector<std::vector<int>> units = crossoverUnits(space);
    const std::vector<bool> frozen = frozenGenes(space, ga.frozenJoints); // once, for every child
    std::vector<const Genome*> parentGenomes;
    for (const Parent& p : parents)
        parentGenomes.push_back(&p.genome);
    const bool dispersing = extra > 0;
    std::atomic<int> done{0};
    const int total = int(places.size());
    auto cancelled = [&] { return control.cancel && control.cancel->load(); };

    auto breedPlace = [&](Place& place) {
        if (cancelled())
            return;
        Rng local(place.seed);
        if (place.elite) {
            Evaluated e = evaluator.evaluate(parents[size_t(place.eliteParent)].genome, filters);
            place.result.genome = parents[size_t(place.eliteParent)].genome;
            place.result.scores = e.scores;
            place.result.elite = true;
            if (dispersing)
                place.cloud = pointCloud(e.poses, filters.dispersion.joints, evaluator.upAxis());
        } else {
            TriedChild child = breedUntilPass(evaluator, units, parentGenomes, ga, frozen, filters, local, cancelled);
            place.result.genome = std::move(child.genome);
            place.result.parents = std::move(child.parents);
            place.result.scores = child.evaluated.scores;
            place.result.tries = child.tries;
            if (dispersing && child.tries > 0)
                place.cloud = pointCloud(child.evaluated.poses, filters.dispersion.joints, evaluator.upAxis());
            place.result.bestEffort = !place.result.scores.pass();
        }
        const int now = ++done;
        if (control.progress)
            control.progress(now, total);
    };

    if (control.threads == 1) {
        for (Place& place : places)
            breedPlace(place);
    } else {
        QThreadPool pool;
        if (control.threads > 0)
            pool.setMaxThreadCount(control.threads);
        QtConcurrent::blockingMap(&pool, places, breedPlace);
    }
    if (cancelled())
        return Error{QString(), 0, QStringLiteral("cancelled")};

    for (const Place& place : places)
        generation.rejected += place.elite ? 0 : place.result.tries - (place.result.scores.pass() ? 1 : 0);

    // Dispersion: keep the `children` most spread candidates, measured from the parents.
    std::vector<int> keep(static_cast<size_t>(children));
    std::iota(keep.begin(), keep.end(), elites);
    if (dispersing) {
        std::vector<PointCloud> candidates, fixed;
        std::vector<bool> passes;
        for (int i = elites; i < total; ++i) {
            candidates.push_back(places[size_t(i)].cloud);
            passes.push_back(places[size_t(i)].result.scores.pass());
        }
        for (const Parent& p : parents)
            fixed.push_back(pointCloud(evaluator.evaluate(p.genome, filters.none()).poses, filters.dispersion.joints,
                                       evaluator.upAxis()));
        keep = passingFirstSubset(candidates, passes, fixed, children);
        for (int& k : keep)
            k += elites;
        generation.dispersed = extra;
    }
    for (int i = 0; i < elites; ++i)
        generation.individuals.push_back(places[size_t(i)].result);
    for (int k : keep)
        generation.individuals.push_back(places[size_t(k)].result);
    return generation;
}

} // namespace evo
