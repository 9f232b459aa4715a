#include "libevo/evolve/benchmark.h"

#include <QElapsedTimer>

#include <algorithm>

namespace evo {

namespace {
template <typename F>
double medianMs(int runs, F&& work)
{
    std::vector<double> ms;
    for (int r = 0; r < runs; ++r) {
        QElapsedTimer timer;
        timer.start();
        work();
        ms.push_back(double(timer.nsecsElapsed()) / 1e6);
    }
    std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
    return ms[ms.size() / 2];
}
} // namespace

Result<GenerationTimings> benchmarkGeneration(const SearchSpace& space, const Clip& input, int population, int runs, bool footLock)
{
    if (population < 1 || runs < 1)
        return Error{QString(), 0, QStringLiteral("the benchmark needs a population and a number of runs of at least 1")};
    auto opened = EvolutionSession::create(space, input, 1);
    if (!opened)
        return opened.error();
    EvolutionSession& session = opened.value();
    session.ga.populationSize = population;
    session.filters.footLock = footLock;
    const FilterSettings defaults = session.filters;
    const FilterSettings none = defaults.none();
    session.filters = none;
    if (auto first = session.breed({}); !first)
        return first.error();
    std::vector<int> parents; // three parents, as a designer typically picks (fewer in tiny populations)
    for (int i = 0; i < std::min(3, population); ++i)
        parents.push_back(i);

    GenerationTimings t;
    t.population = population;
    t.genes = int(space.genes.size());
    t.frames = input.motion.frameCount();
    const Phenotyper& phenotyper = session.evaluator().phenotyper();
    std::vector<Genome> genomes;
    for (const Individual& i : session.currentGeneration().individuals)
        genomes.push_back(i.genome);
    Motion scratch;
    t.phenotypeMs = medianMs(runs, [&] {
        for (const Genome& g : genomes)
            phenotyper.applyInto(g, scratch);
    });
    FilterSettings judged = defaults;
    judged.balance.enabled = judged.collision.enabled = judged.skate.enabled = true;
    judged.dispersion.enabled = false;
    t.evaluateMs = medianMs(runs, [&] {
        for (const Genome& g : genomes)
            (void)session.evaluator().evaluate(g, judged);
    });
    auto timeWith = [&](FilterSettings filters) {
        return medianMs(runs, [&] {
            auto job = session.makeJob(parents).value();
            job.filters = filters;
            (void)session.run(job);
        });
    };
    FilterSettings f = none;
    t.noneMs = timeWith(f);
    f = none, f.balance.enabled = true;
    t.balanceMs = timeWith(f);
    f = none, f.collision.enabled = true;
    t.collisionMs = timeWith(f);
    f = none, f.skate.enabled = true;
    t.skateMs = timeWith(f);
    f = none, f.dispersion.enabled = true;
    t.dispersionMs = timeWith(f);
    f = defaults;
    f.balance.enabled = f.collision.enabled = f.skate.enabled = f.dispersion.enabled = true;
    t.allMs = timeWith(f);
    return t;
}

} // namespace evo
