// Crowd amplification speed on the bundled sample (32 frames, 14 genes), balance and
// self-collision on: variants per second bred (no files), and bred and written as BVH and as FBX
// files with their manifest.
// The target is 10,000 filtered variants in under a minute on 2 cores.

#include "libevo/evolve/amplify.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/sessionfile.h"
#include "tests/support/testdata.h"

#include <QTemporaryDir>
#include <benchmark/benchmark.h>

using namespace evo;

namespace {

std::optional<EvolutionSession> sampleSession(benchmark::State& state)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    if (!project) {
        state.SkipWithError(qPrintable(project.error().toString()));
        return std::nullopt;
    }
    auto session = openSession(project.value());
    if (!session) {
        state.SkipWithError(qPrintable(session.error().toString()));
        return std::nullopt;
    }
    return std::move(session.value());
}

AmplifyOptions options(int count)
{
    AmplifyOptions o;
    o.count = count;
    o.enabledFilters = QStringList{QStringLiteral("balance"), QStringLiteral("collision")};
    return o;
}

// Breeding, filters and timing only: the sink drops the motions.
void BM_AmplifyBreed(benchmark::State& state)
{
    const auto session = sampleSession(state);
    if (!session)
        return;
    const int count = int(state.range(0));
    std::uint64_t seed = 1;
    for (auto _ : state) {
        AmplifyOptions o = options(count);
        o.seed = seed++;
        auto report = amplify(*session, o, {});
        benchmark::DoNotOptimize(report.ok());
    }
    state.SetItemsProcessed(state.iterations() * count);
}
BENCHMARK(BM_AmplifyBreed)->Arg(250)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole job, amplifyToFolder: files of `format` and the streamed manifest in a temporary
// folder; items_per_second is variants written per second (the README's throughput figures).
void amplifyToFiles(benchmark::State& state, const QString& format)
{
    const auto session = sampleSession(state);
    if (!session)
        return;
    const int count = int(state.range(0));
    QTemporaryDir dir;
    AmplifyOutput output;
    output.outDir = dir.path();
    output.format = format;
    output.projectName = QStringLiteral("walk.motionevo");
    std::uint64_t seed = 1;
    for (auto _ : state) {
        AmplifyOptions o = options(count);
        o.seed = seed++;
        auto report = amplifyToFolder(*session, o, output);
        if (!report) {
            state.SkipWithError(qPrintable(report.error().toString()));
            return;
        }
    }
    state.SetItemsProcessed(state.iterations() * count);
}

void BM_AmplifyToBvhFiles(benchmark::State& state)
{
    amplifyToFiles(state, QStringLiteral("bvh"));
}
BENCHMARK(BM_AmplifyToBvhFiles)->Arg(250)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AmplifyToFbxFiles(benchmark::State& state)
{
    amplifyToFiles(state, QStringLiteral("fbx"));
}
BENCHMARK(BM_AmplifyToFbxFiles)->Arg(250)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
