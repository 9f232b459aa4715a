// Commands on a project and its search space: init, genes, phenotype, filters.

#include "app/cli/command.h"
#include "app/cli/common.h"

#include "libevo/deform/starterspace.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/io/filterreport.h"
#include "libevo/io/jsonreport.h"

#include <cstdio>

namespace cli {
namespace {

int init(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected CLIP and --out P.motionevo"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    evo::StarterOptions options;
    options.symmetric = call.isSet(QStringLiteral("symmetric"));
    options.mirror = call.isSet(QStringLiteral("mirror-gene"));
    auto space = evo::starterSearchSpace(*clip, options);
    if (!space) {
        printError(QStringLiteral("%1: %2").arg(call.arg(0), space.error().message));
        return kFailed;
    }
    evo::Project project;
    project.input = *clip;
    project.space = std::move(space.value());
    if (evo::Status s = evo::saveProject(call.value(QStringLiteral("out")), project); !s) {
        printError(s.error().toString());
        return kFailed;
    }
    return kDone;
}

int genes(const Invocation& call)
{
    if (call.args().size() != 1)
        return call.usage(QStringLiteral("expected P.motionevo"));
    const auto project = loadProject(call.arg(0));
    if (!project)
        return kFailed;
    printLine(evo::genesJson(project->space));
    return kDone;
}

// "0.5,1,-0.25" → numbers; nullopt after printing a usage error.
std::optional<evo::Genome> parseGenome(const Invocation& call)
{
    evo::Genome genome;
    const QStringList parts = call.value(QStringLiteral("genome")).split(QLatin1Char(','), Qt::KeepEmptyParts);
    for (qsizetype i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const double v = parts[i].trimmed().toDouble(&ok);
        if (!ok) {
            call.usage(QStringLiteral("--genome: value %1 (\"%2\") is not a number").arg(i + 1).arg(parts[i]));
            return std::nullopt;
        }
        genome.push_back(v);
    }
    return genome;
}

int phenotype(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected P.motionevo and --out FILE"));
    std::optional<evo::Genome> values;
    if (call.isSet(QStringLiteral("genome")) && !(values = parseGenome(call)))
        return kUsage;
    const auto project = loadProject(call.arg(0));
    if (!project)
        return kFailed;
    auto motion = evo::applySearchSpace(project->space, values.value_or(project->space.defaultGenome()), project->input);
    if (!motion) {
        printError(QStringLiteral("%1: %2").arg(call.arg(0), motion.error().message));
        return kFailed;
    }
    evo::Clip result = project->input;
    result.motion = std::move(motion.value());
    return writeClip(call.value(QStringLiteral("out")), result);
}

QString toleranceOption(const evo::FilterDescriptor& d)
{
    return QStringLiteral("%1-tolerance").arg(QLatin1String(d.key));
}

int filters(const Invocation& call)
{
    if (call.args().size() != 1)
        return call.usage(QStringLiteral("expected one FILE"));
    const QString take = call.value(QStringLiteral("take")), reference = call.value(QStringLiteral("reference"));
    const auto clip = loadClip(call.arg(0), take);
    if (!clip)
        return kFailed;
    std::optional<evo::Clip> input;
    if (!reference.isEmpty() && !(input = loadClip(reference, take)))
        return kFailed;
    // Defaults are the input's: the tolerances of the clip a variant is judged against.
    evo::FilterSettings settings = evo::FilterSettings::defaults(input ? *input : *clip);
    if (!call.number(QStringLiteral("support-scale"), settings.balance.supportScale))
        return kUsage;
    for (const evo::FilterDescriptor& d : evo::filterTable()) {
        double tolerance = d.tolerance(settings);
        if (!call.number(toleranceOption(d), tolerance))
            return kUsage;
        d.setTolerance(settings, tolerance);
    }
    const auto report = evo::filterReport(*clip, settings, input ? &*input : nullptr);
    if (!report) {
        printError(QStringLiteral("%1 against %2: %3").arg(call.arg(0), reference, report.error().message));
        return kFailed;
    }
    if (call.isSet(QStringLiteral("json")))
        printLine(evo::filterReportJson(report.value()));
    else
        std::fputs(evo::filterReportText(report.value()).constData(), stdout);
    return kDone;
}

} // namespace

std::vector<Command> projectCommands()
{
    const QCommandLineOption take = takeOption();
    std::vector<Command> list;
    list.push_back({QStringLiteral("init"), QStringLiteral("CLIP --out P.motionevo [--take T] [--symmetric] [--mirror-gene]"),
                    QStringLiteral("a project with a starter search space for CLIP: a lattice per joint\n"
                                   "of the arms, legs, spine and head found by shape, step timing and\n"
                                   "tempo; --symmetric: one gene per left/right pair, mirrored;\n"
                                   "--mirror-gene: a boolean gene \"mirror\" (0 as it is, 1 left and\n"
                                   "right swapped)"),
                    {take, outOption(QStringLiteral("The project to write.")),
                     {QStringLiteral("symmetric"), QStringLiteral("One gene drives both sides, mirrored.")},
                     {QStringLiteral("mirror-gene"), QStringLiteral("A boolean gene \"mirror\" that swaps left and right.")}},
                    init});
    list.push_back({QStringLiteral("genes"), QStringLiteral("P.motionevo"),
                    QStringLiteral("the project's genes as JSON (ranges in each gene's unit)"), {}, genes});
    list.push_back({QStringLiteral("phenotype"), QStringLiteral("P.motionevo [--genome v1,v2,...] --out FILE"),
                    QStringLiteral("the motion for a genome (all defaults when omitted)"),
                    {{QStringLiteral("genome"), QStringLiteral("Gene values, comma-separated, in gene order."), QStringLiteral("v1,v2,...")},
                     outOption(QStringLiteral("The motion file to write."))},
                    phenotype});
    QList<QCommandLineOption> filterOptions{
        take, jsonOption(),
        {QStringLiteral("reference"), QStringLiteral("Judge FILE against this input (same skeleton and frame count)."), QStringLiteral("INPUT")},
        {QStringLiteral("support-scale"), QStringLiteral("Support polygon scale K."), QStringLiteral("K")}};
    for (const evo::FilterDescriptor& d : evo::filterTable())
        filterOptions.append({toleranceOption(d),
                              QStringLiteral("%1 tolerance, %2 a child may add over its input.")
                                  .arg(QString::fromUtf8(d.label), QString::fromUtf8(d.unit)),
                              QStringLiteral("value")});
    list.push_back({QStringLiteral("filters"), QStringLiteral("FILE [--reference INPUT] [--json] [--support-scale K] [--KIND-tolerance V]"),
                    QStringLiteral("balance (cm), self-collision (cm3) and foot skate (cm/s) of a clip at\n"
                                   "the default thresholds (or --balance-tolerance, --support-scale,\n"
                                   "--collision-tolerance, --skate-tolerance); with --reference, only\n"
                                   "what FILE adds over INPUT (same skeleton and frame count, frames\n"
                                   "compared by index)"),
                    filterOptions, filters});
    return list;
}

} // namespace cli
