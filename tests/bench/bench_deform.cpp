// Speed of apply(searchSpace, genome, input): microseconds per phenotype, for the bundled
// sample's 14-gene project and for the starter space on cmu_02_01_walk.bvh (344 frames).

#include "libevo/deform/searchspace.h"
#include "libevo/deform/starterspace.h"
#include "libevo/io/projectfile.h"
#include "tests/support/testdata.h"

#include <benchmark/benchmark.h>

#include <random>

using namespace evo;

namespace {

std::vector<Genome> randomGenomes(const SearchSpace& space, int count)
{
    std::mt19937_64 rng(1);
    std::vector<Genome> out(static_cast<size_t>(count));
    for (Genome& g : out)
        for (const Gene& gene : space.genes)
            g.push_back(std::uniform_real_distribution<double>(gene.minimum, gene.maximum)(rng));
    return out;
}

void run(benchmark::State& state, const Phenotyper& phenotyper)
{
    const std::vector<Genome> genomes = randomGenomes(phenotyper.space(), 64);
    size_t i = 0;
    Motion m; // reused, as a breeding loop does
    for (auto _ : state) {
        phenotyper.applyInto(genomes[i++ % genomes.size()], m);
        benchmark::DoNotOptimize(m.values().data());
    }
    state.counters["frames"] = phenotyper.input().motion.frameCount();
    state.counters["genes"] = double(phenotyper.space().genes.size());
}

void BM_ApplySampleProject(benchmark::State& state)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    if (!project) {
        state.SkipWithError(qPrintable(project.error().toString()));
        return;
    }
    run(state, Phenotyper::prepare(project->space, project->input).value());
}
BENCHMARK(BM_ApplySampleProject)->Unit(benchmark::kMicrosecond);

void BM_ApplyStarterSpaceCmuWalk(benchmark::State& state)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    run(state, Phenotyper::prepare(starterSearchSpace(clip).value(), clip).value());
}
BENCHMARK(BM_ApplyStarterSpaceCmuWalk)->Unit(benchmark::kMicrosecond);

// Seed 1's setup of the sample (six lattices, tests/data/projects/seed1_walk.motionevo) with
// every lattice's inner columns bound to time genes, so each phenotype takes the curve path
// (deform the Bezier geometry, solve time, resample).
void BM_ApplySampleWithTimeGenes(benchmark::State& state)
{
    auto project = loadProject(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"));
    if (!project) {
        state.SkipWithError(qPrintable(project.error().toString()));
        return;
    }
    SearchSpace space = project->space;
    for (int d = 0; d < int(space.deformers.size()); ++d) {
        for (const char* a : {"t1", "t2", "t3"})
            space.genes.push_back({QStringLiteral("%1.%2").arg(d).arg(QLatin1String(a)), d, QLatin1String(a), -3.0, 3.0, 0.0});
    }
    run(state, Phenotyper::prepare(space, project->input).value());
}
BENCHMARK(BM_ApplySampleWithTimeGenes)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
