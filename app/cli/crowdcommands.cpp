// Commands that breed: evolve, amplify (and merge for its shards), bench.

#include "app/cli/command.h"
#include "app/cli/common.h"

#include "libevo/evolve/benchmark.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/amplifymerge.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/pipeline.h"
#include "libevo/io/sessionfile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <mutex>

namespace cli {
namespace {

int evolve(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected P.motionevo and --out DIR"));
    const FootLockArgument footLock = parseFootLock(call);
    evo::ScriptedEvolution run;
    if (!footLock.ok || !parseSeed(call, run.seed) || !call.integer(QStringLiteral("generations"), run.generations) ||
        !call.integer(QStringLiteral("population"), run.population) || !call.integer(QStringLiteral("select"), run.select))
        return kUsage;
    run.outDir = call.value(QStringLiteral("out"));
    run.filters = call.value(QStringLiteral("filters")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    run.footLock = footLock.on.value_or(true);
    const auto project = loadProject(call.arg(0));
    if (!project)
        return kFailed;
    const evo::Status s = evo::runScriptedEvolution(*project, QFileInfo(call.arg(0)).completeBaseName(), run, printLine);
    if (!s) {
        printError(s.error().toString());
        return kFailed;
    }
    return kDone;
}

// --shard i/n into `options`; false after printing a usage error.
bool parseShard(const Invocation& call, evo::AmplifyOptions& options)
{
    if (!call.isSet(QStringLiteral("shard")))
        return true;
    const QString text = call.value(QStringLiteral("shard"));
    const QStringList parts = text.split(QLatin1Char('/'));
    bool okIndex = false, okCount = false;
    if (parts.size() == 2) {
        options.shardIndex = parts[0].toInt(&okIndex);
        options.shardCount = parts[1].toInt(&okCount);
    }
    if (!okIndex || !okCount || options.shardCount < 1 || options.shardIndex < 1 || options.shardIndex > options.shardCount) {
        call.usage(QStringLiteral("--shard: \"%1\" is not i/n with 1 ≤ i ≤ n (shard i of n, e.g. 2/4)").arg(text));
        return false;
    }
    return true;
}

// --timing "offset=F,speed=A:B" (either part optional; speed=A alone is the fixed ratio A)
// into `options`; false after printing a usage error. The ranges are checked by amplify.
bool parseTiming(const Invocation& call, evo::AmplifyOptions& options)
{
    if (!call.isSet(QStringLiteral("timing")))
        return true;
    const QString text = call.value(QStringLiteral("timing"));
    bool ok = !text.isEmpty();
    for (const QString& part : text.split(QLatin1Char(','))) {
        const QString key = part.section(QLatin1Char('='), 0, 0).trimmed();
        const QString value = part.section(QLatin1Char('='), 1);
        bool a = false, b = true;
        if (key == QLatin1String("offset")) {
            options.timing.maxOffset = value.toDouble(&a);
        } else if (key == QLatin1String("speed")) {
            const QStringList range = value.split(QLatin1Char(':'));
            options.timing.minSpeed = range[0].toDouble(&a);
            options.timing.maxSpeed = range.size() == 2 ? range[1].toDouble(&b) : options.timing.minSpeed;
            b = b && range.size() <= 2;
        }
        ok = ok && a && b;
    }
    if (!ok)
        call.usage(QStringLiteral("--timing: \"%1\" is not offset=F,speed=A:B (F a fraction of the clip, A:B speed ratios)").arg(text));
    return ok;
}

// Progress on stderr. Text: at most one line every half second, from whichever worker
// reports. JSON (for schedulers and wrappers): one line per finished block.
class ProgressPrinter {
public:
    ProgressPrinter(bool json, const evo::AmplifyOptions& options) : mJson(json), mOptions(options)
    {
        mClock.start();
        mSinceLine.start();
    }
    double seconds() const { return double(mClock.elapsed()) / 1000.0; }
    void report(int done, int total)
    {
        const std::lock_guard lock(mLock);
        if (mJson) {
            const QJsonObject line{{QStringLiteral("command"), QStringLiteral("amplify")},
                                   {QStringLiteral("done"), done},
                                   {QStringLiteral("total"), total},
                                   {QStringLiteral("shard"), QStringLiteral("%1/%2").arg(mOptions.shardIndex).arg(mOptions.shardCount)},
                                   {QStringLiteral("seconds"), seconds()}};
            std::fprintf(stderr, "%s\n", QJsonDocument(line).toJson(QJsonDocument::Compact).constData());
            return;
        }
        if (mSinceLine.elapsed() < 500 || done == total)
            return;
        mSinceLine.restart();
        std::fprintf(stderr, "amplify: %d/%d variants\n", done, total);
    }

private:
    const bool mJson;
    const evo::AmplifyOptions& mOptions;
    std::mutex mLock;
    QElapsedTimer mClock, mSinceLine;
};

// --target TARGET [--map MAP.json] into `output`; kDone, or the exit code after printing why not.
int parseTarget(const Invocation& call, const evo::Project& project, evo::AmplifyOutput& output)
{
    const QString targetPath = call.value(QStringLiteral("target")), mapPath = call.value(QStringLiteral("map"));
    if (targetPath.isEmpty())
        return mapPath.isEmpty() ? kDone : call.usage(QStringLiteral("--map goes with --target"));
    const auto target = loadClip(targetPath);
    if (!target)
        return kFailed;
    auto map = jointMapFor(project.input, *target, QStringLiteral("--target %1").arg(targetPath), mapPath);
    if (!map)
        return kFailed;
    output.target = *target;
    output.targetMap = std::move(map.value());
    output.targetName = QFileInfo(targetPath).fileName();
    return kDone;
}

int amplify(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")) || !call.isSet(QStringLiteral("count")))
        return call.usage(QStringLiteral("expected P.motionevo, --count N and --out DIR"));
    evo::AmplifyOptions options;
    const FootLockArgument footLock = parseFootLock(call);
    if (!call.integer(QStringLiteral("count"), options.count) || !footLock.ok || !parseSeed(call, options.seed) ||
        !parseShard(call, options) || !parseTiming(call, options))
        return kUsage;
    options.fromLibrary = call.isSet(QStringLiteral("from-library"));
    if (call.isSet(QStringLiteral("filters")))
        options.enabledFilters = call.value(QStringLiteral("filters")).split(QLatin1Char(','), Qt::SkipEmptyParts);
    options.footLock = footLock.on;
    const QString progressMode = call.value(QStringLiteral("progress"));
    if (progressMode != QLatin1String("text") && progressMode != QLatin1String("json"))
        return call.usage(QStringLiteral("--progress: expected text or json"));
    const ProfileArguments engine = parseProfile(call);
    if (!engine.ok)
        return kUsage;

    const QString projectPath = call.arg(0);
    const auto project = loadProject(projectPath);
    if (!project)
        return kFailed;
    evo::AmplifyOutput output;
    output.outDir = call.value(QStringLiteral("out"));
    output.format = call.value(QStringLiteral("format"));
    output.projectName = QFileInfo(projectPath).fileName();
    output.profile = engine.profile;
    if (const int targeted = parseTarget(call, *project, output); targeted != kDone)
        return targeted;
    if (engine.profile && !output.target && !planAndNote(project->input, *engine.profile, projectPath))
        return kFailed;

    ProgressPrinter progress(progressMode == QLatin1String("json"), options);
    evo::BreedControl control;
    control.progress = [&](int done, int total) { progress.report(done, total); };
    QStringList warnings; // e.g. a version 1 project's tolerances replaced by the defaults
    auto session = evo::openSession(*project, 1, &warnings);
    if (!session) {
        printError(session.error().toString());
        return kFailed;
    }
    for (const QString& w : warnings)
        printError(QStringLiteral("%1: %2").arg(projectPath, w));
    const auto report = evo::amplifyToFolder(session.value(), options, output, control);
    if (!report) {
        printError(report.error().toString());
        return kFailed;
    }
    const int written = report->endVariant - report->firstVariant;
    std::fprintf(stderr, "amplify: %d variants (%d best effort, %d rejected tries) in %.1f s, shard %d/%d, to %s\n", written,
                 report->bestEffort, report->rejected, progress.seconds(), options.shardIndex, options.shardCount,
                 qUtf8Printable(QDir::toNativeSeparators(output.outDir)));
    const QString manifest = QDir(output.outDir).filePath(evo::manifestFileName(options.shardIndex, options.shardCount));
    printLine(QJsonDocument(QJsonObject{{QStringLiteral("variants"), written},
                                        {QStringLiteral("first"), report->firstVariant + 1},
                                        {QStringLiteral("last"), report->endVariant},
                                        {QStringLiteral("best_effort"), report->bestEffort},
                                        {QStringLiteral("rejected"), report->rejected},
                                        {QStringLiteral("dispersed"), report->dispersed},
                                        {QStringLiteral("not_looping"), report->notLooping},
                                        {QStringLiteral("seconds"), progress.seconds()},
                                        {QStringLiteral("manifest"), manifest}})
                  .toJson(QJsonDocument::Compact));
    return kDone;
}

int merge(const Invocation& call)
{
    if (call.args().size() != 1)
        return call.usage(QStringLiteral("expected OUT, the folder the shards wrote"));
    const QString folder = call.arg(0);
    const auto merged = evo::mergeShards(folder);
    if (!merged) {
        printError(merged.error().toString());
        return kFailed;
    }
    if (call.isSet(QStringLiteral("json"))) {
        printLine(evo::mergeReportJson(merged.value()));
    } else if (merged->ok()) {
        std::printf("merged %d shards, %d variants, into %s\n", merged->shards, merged->variants,
                    qUtf8Printable(QDir(folder).filePath(QStringLiteral("manifest.json"))));
    } else {
        for (const evo::MergeProblem& p : merged->problems)
            std::printf("shard %d/%d (array task %d): %s: %s\n", p.shard, merged->shards, p.shard, qUtf8Printable(p.file),
                        qUtf8Printable(p.problem));
        QStringList tasks;
        for (int i : merged->rerun)
            tasks << QString::number(i);
        std::printf("re-run array task(s) %s, then merge again\n", qUtf8Printable(tasks.join(QLatin1Char(','))));
    }
    return merged->ok() ? kDone : kFailed;
}

int bench(const Invocation& call)
{
    if (call.args().size() > 1)
        return call.usage(QStringLiteral("expected at most one project"));
    const FootLockArgument footLock = parseFootLock(call);
    if (!footLock.ok)
        return kUsage;
    const bool locked = footLock.on.value_or(true);
    const auto project = loadProject(call.args().value(0, QStringLiteral(":/samples/walk.motionevo")));
    if (!project)
        return kFailed;
    auto t = evo::benchmarkGeneration(project->space, project->input, 25, 15, locked);
    if (!t) {
        printError(t.error().toString());
        return kFailed;
    }
    const QJsonObject o{{QStringLiteral("population"), t->population}, {QStringLiteral("genes"), t->genes},
                        {QStringLiteral("frames"), t->frames},         {QStringLiteral("foot_lock"), locked},
                        {QStringLiteral("phenotype_ms"), t->phenotypeMs}, {QStringLiteral("none_ms"), t->noneMs},
                        {QStringLiteral("balance_ms"), t->balanceMs},     {QStringLiteral("collision_ms"), t->collisionMs},
                        {QStringLiteral("skate_ms"), t->skateMs},         {QStringLiteral("dispersion_ms"), t->dispersionMs},
                        {QStringLiteral("all_ms"), t->allMs},             {QStringLiteral("evaluate_ms"), t->evaluateMs}};
    if (call.isSet(QStringLiteral("json"))) {
        printLine(QJsonDocument(o).toJson(QJsonDocument::Compact));
        return kDone;
    }
    std::printf("one generation of %d, %d genes, %d frames (median wall time)\n", t->population, t->genes, t->frames);
    for (const char* key : {"phenotype_ms", "none_ms", "balance_ms", "collision_ms", "skate_ms", "dispersion_ms", "all_ms", "evaluate_ms"})
        std::printf("  %-14s %8.2f ms\n", key, o[QLatin1String(key)].toDouble());
    return kDone;
}

} // namespace

std::vector<Command> crowdCommands()
{
    const QString lockHelp = QStringLiteral("Hold the feet (ankles and toes) over the input's contacts before the filters judge: on or off");
    const QCommandLineOption out = outOption(QStringLiteral("The folder to write into."));
    const QStringList formats = evo::writableFormatKeys();
    std::vector<Command> list;
    list.push_back({QStringLiteral("evolve"),
                    QStringLiteral("P.motionevo --out DIR [--generations N] [--population P] [--select K] [--filters a,b]\n"
                                   "          [--seed S] [--foot-lock on|off]"),
                    QStringLiteral("breed N generations with a scripted selection (the feet held over\n"
                                   "the input's ground contacts unless --foot-lock off)"),
                    {out, filtersOption(), seedOption(), footLockOption(lockHelp + QStringLiteral(" (default on).")),
                     {QStringLiteral("generations"), QStringLiteral("Generations to breed."), QStringLiteral("N"), QStringLiteral("3")},
                     {QStringLiteral("population"), QStringLiteral("Population size."), QStringLiteral("P"), QStringLiteral("25")},
                     {QStringLiteral("select"), QStringLiteral("Parents picked per generation."), QStringLiteral("K"), QStringLiteral("3")}},
                    evolve});
    QList<QCommandLineOption> amplifyOptions{
        out, filtersOption(), seedOption(),
        footLockOption(lockHelp + QStringLiteral(" (default: the project's setting, on for new projects).")),
        {QStringLiteral("count"), QStringLiteral("Variants to breed."), QStringLiteral("N")},
        {QStringLiteral("from-library"), QStringLiteral("Breed from the library motions.")},
        {QStringLiteral("format"), QStringLiteral("Output format: %1.").arg(formats.join(QStringLiteral(", "))), QStringLiteral("format"),
         QStringLiteral("bvh")},
        {QStringLiteral("shard"), QStringLiteral("Write only shard i of n (1-based)."), QStringLiteral("i/n")},
        {QStringLiteral("timing"), QStringLiteral("Per-variant start offset and speed ratio."), QStringLiteral("offset=F,speed=A:B")},
        {QStringLiteral("target"), QStringLiteral("Write every variant on this motion file's skeleton (retargeted)."), QStringLiteral("TARGET")},
        {QStringLiteral("map"), QStringLiteral("With --target: a joint map (JSON) that overrides the body roles."), QStringLiteral("MAP.json")},
        {QStringLiteral("progress"), QStringLiteral("Progress on stderr as text (default) or json (one line per block)."),
         QStringLiteral("text|json"), QStringLiteral("text")}};
    amplifyOptions += profileOptions();
    list.push_back({QStringLiteral("amplify"),
                    QStringLiteral("P.motionevo --count N --out DIR [--from-library] [--filters a,b] [--format %1]\n"
                                   "          [--seed S] [--shard i/n] [--timing offset=F,speed=A:B] [--profile P [--root-motion R]\n"
                                   "          [--height M]] [--target TARGET [--map MAP.json]] [--foot-lock on|off]\n"
                                   "          [--progress text|json]")
                        .arg(formats.join(QLatin1Char('|'))),
                    QStringLiteral("breed N variants around the library motions (or the current\n"
                                   "generation) into DIR with a manifest.json; the feet are held as the\n"
                                   "project says, the manifest gives each variant's \"contacts\" spans"),
                    amplifyOptions, amplify});
    list.push_back({QStringLiteral("merge"), QStringLiteral("OUT [--json]"),
                    QStringLiteral("check every shard of a sharded amplify run in OUT (each file present\n"
                                   "with the bytes its shard manifest records) and write\n"
                                   "OUT/manifest.json, equal to a single run's; otherwise name each\n"
                                   "missing or damaged file and the shard to re-run (exit 1)"),
                    {jsonOption()}, merge});
    list.push_back({QStringLiteral("bench"), QStringLiteral("[P.motionevo] [--json] [--foot-lock on|off]"),
                    QStringLiteral("time one generation of 25 (bundled sample by default), the feet\n"
                                   "planted unless --foot-lock off"),
                    {jsonOption(), footLockOption(lockHelp + QStringLiteral(" (default on)."))}, bench});
    return list;
}

} // namespace cli
