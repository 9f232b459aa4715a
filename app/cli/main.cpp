// motionevo-cli: the engine, scripted. JSON on stdout, errors on stderr, exit code 1 on
// failure and 2 on a usage error. Argument parsing only; the work is libevo's.

#include "libevo/deform/loop.h"
#include "libevo/deform/starterspace.h"
#include "libevo/evolve/benchmark.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/bodyreport.h"
#include "libevo/io/exportprofile.h"
#include "libevo/io/filterreport.h"
#include "libevo/io/jsonreport.h"
#include "libevo/io/pipeline.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"
#include "libevo/motion/mirror.h"
#include "libevo/motion/retarget.h"
#include "libevo/evolve/footlock.h"
#include "libevo/io/retargetmap.h"
#include "libevo/io/amplifymerge.h"
#include "libevo/io/atomicsave.h"
#include "ui/render/sheet.h"
#include "ui/render/wrapchart.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QGuiApplication>
#include <QImage>
#include <QSaveFile>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>

namespace {

void printError(const QString& message)
{
    std::fprintf(stderr, "motionevo-cli: %s\n", qUtf8Printable(message));
}

void printLine(const QByteArray& json)
{
    std::fwrite(json.constData(), 1, size_t(json.size()), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
}

bool isProject(const QString& path)
{
    return QFileInfo(path).suffix().compare(QLatin1String("motionevo"), Qt::CaseInsensitive) == 0;
}

std::optional<evo::Project> loadProject(const QString& path)
{
    auto project = evo::loadProject(path);
    if (!project) {
        printError(project.error().toString());
        return std::nullopt;
    }
    return std::move(project.value());
}

// Reads a motion file, or a project's input clip; prints warnings to stderr; nullopt after
// printing the error.
std::optional<evo::Clip> load(const QString& path, const QString& take)
{
    if (isProject(path)) {
        auto project = loadProject(path);
        return project ? std::optional<evo::Clip>(std::move(project->input)) : std::nullopt;
    }
    evo::ReadOptions options;
    options.take = take;
    auto loaded = evo::readMotionFile(path, options);
    if (!loaded) {
        printError(loaded.error().toString());
        return std::nullopt;
    }
    for (const QString& warning : loaded->warnings)
        std::fprintf(stderr, "warning: %s\n", qUtf8Printable(warning));
    return std::move(loaded.value().clip);
}

// "0.5,1,-0.25" → numbers; nullopt after printing what is wrong.
std::optional<evo::Genome> parseGenome(const QString& text)
{
    evo::Genome genome;
    const QStringList parts = text.split(QLatin1Char(','), Qt::KeepEmptyParts);
    for (qsizetype i = 0; i < parts.size(); ++i) {
        bool ok = false;
        const double v = parts[i].trimmed().toDouble(&ok);
        if (!ok) {
            printError(QStringLiteral("--genome: value %1 (\"%2\") is not a number").arg(i + 1).arg(parts[i]));
            return std::nullopt;
        }
        genome.push_back(v);
    }
    return genome;
}

// The joint map from `source` onto `target` by body role, overridden by the file at `mapPath`
// when it is not empty; nullopt after printing why not (`context` starts the message).
std::optional<evo::RetargetMap> jointMapFor(const evo::Clip& source, const evo::Clip& target, const QString& context,
                                            const QString& mapPath)
{
    auto map = evo::matchByRole(source, target);
    if (!map) {
        printError(QStringLiteral("%1: %2").arg(context, map.error().message));
        return std::nullopt;
    }
    if (!mapPath.isEmpty())
        if (evo::Status s = evo::applyRetargetMap(mapPath, source.skeleton, target.skeleton, map.value()); !s) {
            printError(s.error().toString());
            return std::nullopt;
        }
    return std::move(map.value());
}

// Writes `bytes` to `path` atomically (the previous file stays on any error).
evo::Status saveBytes(const QString& path, const QByteArray& bytes)
{
    return evo::saveAtomically(path, [&](QIODevice& device) -> evo::Status {
        if (device.write(bytes) != bytes.size())
            return evo::Error{path, 0, device.errorString()};
        return evo::Ok{};
    });
}

// --profile, with --root-motion and --height: nullopt without --profile; false after printing
// what is wrong.
struct ProfileArguments {
    bool ok = true;
    std::optional<evo::ExportProfile> profile;
};
ProfileArguments parseProfile(const QCommandLineParser& parser, const QCommandLineOption& profile,
                              const QCommandLineOption& rootMotion, const QCommandLineOption& height)
{
    ProfileArguments result;
    if (!parser.isSet(profile)) {
        if (parser.isSet(rootMotion) || parser.isSet(height)) {
            printError(QStringLiteral("--root-motion and --height go with --profile"));
            result.ok = false;
        }
        return result;
    }
    result.profile = evo::findExportProfile(parser.value(profile));
    if (!result.profile) {
        printError(QStringLiteral("--profile: \"%1\" is not one of %2").arg(parser.value(profile), evo::exportProfileNames().join(QStringLiteral(", "))));
        result.ok = false;
        return result;
    }
    if (parser.isSet(rootMotion)) {
        const auto mode = evo::parseRootMotion(parser.value(rootMotion));
        if (!mode) {
            printError(QStringLiteral("--root-motion: \"%1\" is not keep, in-place or root-bone").arg(parser.value(rootMotion)));
            result.ok = false;
            return result;
        }
        result.profile->rootMotion = *mode;
    }
    if (parser.isSet(height)) {
        bool number = false;
        const double metres = parser.value(height).toDouble(&number);
        if (!number || !(metres > 0.0) || metres > 1000.0) {
            printError(QStringLiteral("--height: \"%1\" is not a height in metres (more than 0, at most 1000)").arg(parser.value(height)));
            result.ok = false;
            return result;
        }
        result.profile->heightMetres = metres;
    }
    return result;
}

// The plan of a profile for `input`, its note (how big the character was taken to be) on
// stderr; nullopt after printing the error.
std::optional<evo::ProfilePlan> planAndNote(const evo::Clip& input, const evo::ExportProfile& profile, const QString& what)
{
    auto plan = evo::planProfile(input, profile);
    if (!plan) {
        printError(QStringLiteral("%1: %2").arg(what, plan.error().message));
        return std::nullopt;
    }
    if (!plan->size.note.isEmpty())
        std::fprintf(stderr, "note: %s: %s\n", qUtf8Printable(what), qUtf8Printable(plan->size.note));
    return std::move(plan.value());
}

constexpr const char* kUsage =
    "Commands:\n"
    "  info FILE                    joints, frames, frame time, channels and End Sites as JSON\n"
    "  positions FILE               world joint positions per frame as JSON (file units)\n"
    "  body FILE [--json]           the body found by its shape: kind, up and forward axes,\n"
    "                               height and which joint plays which role\n"
    "  convert IN OUT [--profile blender|unity|unreal|maya [--root-motion keep|in-place|root-bone]\n"
    "          [--height M]]        write IN (a motion file or a project's clip) as OUT\n"
    "                               (.bvh, .fbx, .glb, .gltf or .dae); --profile: in that engine's\n"
    "                               units, up and forward axes and root motion, sized by the\n"
    "                               file's units, else a person 1.75 m tall (--height M sets it)\n"
    "  loop IN --out OUT [--json] [--plot WRAP.png]\n"
    "                               the best cycle of IN (at least 0.8 s, the body travels, each\n"
    "                               foot has a stance) closed into a seamless loop; prints start,\n"
    "                               end, frames and the wrap step before and after (fractions of\n"
    "                               body height)\n"
    "  mirror IN --out OUT          IN mirrored left to right (across the body's up-forward plane\n"
    "                               through the origin, sides swapped by body role); prints the\n"
    "                               joint pairs as JSON\n"
    "  retarget IN --to TARGET --out OUT [--map MAP.json] [--save-map MAP.json] [--json]\n"
    "                               IN's motion on TARGET's skeleton (a motion file whose skeleton\n"
    "                               and rest pose are used): joints matched by body role (MAP.json\n"
    "                               overrides; --save-map writes the map used, to edit), each limb\n"
    "                               pointing as IN's, travel scaled by the legs' length; prints the\n"
    "                               leg ratio and how far each limb points from IN's\n"
    "  init CLIP --out P.motionevo [--symmetric] [--mirror-gene]\n"
    "                               a project with a starter search space for CLIP: a lattice\n"
    "                               per joint of the arms, legs, spine and head found by shape,\n"
    "                               step timing and tempo; --symmetric: one gene per left/right\n"
    "                               pair, mirrored; --mirror-gene: a boolean gene \"mirror\"\n"
    "                               (0 as it is, 1 left and right swapped)\n"
    "  genes P.motionevo            the project's genes as JSON (ranges in each gene's unit)\n"
    "  phenotype P.motionevo [--genome v1,v2,...] --out FILE\n"
    "                               the motion for a genome (all defaults when omitted)\n"
    "  filters FILE [--reference INPUT] [--json]\n"
    "                               balance (cm), self-collision (cm3) and foot skate (cm/s) of a\n"
    "                               clip at the default thresholds (or --balance-tolerance,\n"
    "                               --support-scale, --collision-tolerance, --skate-tolerance);\n"
    "                               with --reference, only what FILE adds over INPUT (same\n"
    "                               skeleton and frame count, frames compared by index)\n"
    "  evolve P.motionevo --generations N --population P --select K --filters a,b --seed S --out DIR\n"
    "                               breed N generations with a scripted selection\n"
    "  (evolve and amplify: the feet are held over the input's ground contacts unless\n"
    "   --foot-lock off; amplify follows the project's setting, on for new projects; the\n"
    "   manifest gives each variant's \"contacts\" spans, glTF and FBX carry them too)\n"
    "  amplify P.motionevo --count N [--from-library] [--filters a,b] [--format bvh|fbx|glb|dae]\n"
    "          [--seed S] [--shard i/n] [--timing offset=F,speed=A:B] [--profile P [--root-motion R]\n"
    "          [--height M]] [--target TARGET [--map MAP.json]] [--progress text|json] --out DIR\n"
    "                               breed N variants around the library motions (or the\n"
    "                               current generation) into DIR with a manifest.json\n"
    "  merge OUT [--json]           check every shard of a sharded amplify run in OUT (each file\n"
    "                               present with the bytes its shard manifest records) and write\n"
    "                               OUT/manifest.json, equal to a single run's; otherwise name each\n"
    "                               missing or damaged file and the shard to re-run (exit 1)\n"
    "  sheet FILE_OR_DIR --out sheet.png [--columns N] [--cell WxH] [--limit N]\n"
    "                               contact sheet: every 4th frame of each motion along its path\n"
    "                               (a file, a project's library, or a folder of files)\n"
    "  bench [P.motionevo] [--json] [--foot-lock on|off]\n"
    "                               time one generation of 25 (bundled sample by default), the\n"
    "                               feet planted unless --foot-lock off\n"
    "\nExit codes: 0 done, 1 an input or run error (the message says which), 2 a usage error.\n";

} // namespace

int main(int argc, char* argv[])
{
    // `sheet` draws text, which needs a QGuiApplication; it needs no display (offscreen).
    bool drawing = false;
    for (int i = 1; i < argc; ++i)
        drawing = drawing || std::strcmp(argv[i], "sheet") == 0 || std::strcmp(argv[i], "--plot") == 0;
    if (drawing && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    if (drawing) {
        // stderr is for our errors: Qt's note that it made a runtime folder itself is noise here.
        qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
            if (!message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
                std::fprintf(stderr, "%s\n", qUtf8Printable(qFormatLogMessage(type, context, message)));
        });
    }
    std::unique_ptr<QCoreApplication> application(drawing ? new QGuiApplication(argc, argv) : new QCoreApplication(argc, argv));
    QCoreApplication& app = *application;
    QCoreApplication::setApplicationName(QStringLiteral("motionevo-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONEVO_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("MotionEvo engine on the command line.\n\n") + QLatin1String(kUsage));
    const QCommandLineOption helpOption = parser.addHelpOption();
    const QCommandLineOption versionOption = parser.addVersionOption();
    const QCommandLineOption take({QStringLiteral("t"), QStringLiteral("take")},
                                  QStringLiteral("Animation to read from files with several (name or 0-based index)."),
                                  QStringLiteral("take"));
    const QCommandLineOption out({QStringLiteral("o"), QStringLiteral("out")}, QStringLiteral("Output file."),
                                 QStringLiteral("file"));
    const QCommandLineOption genome(QStringLiteral("genome"), QStringLiteral("Gene values, comma-separated, in gene order."),
                                    QStringLiteral("v1,v2,..."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    const QCommandLineOption symmetric(QStringLiteral("symmetric"), QStringLiteral("init: one gene drives both sides, mirrored."));
    const QCommandLineOption mirrorGene(QStringLiteral("mirror-gene"),
                                        QStringLiteral("init: a boolean gene \"mirror\" that swaps left and right."));
    const QCommandLineOption reference(QStringLiteral("reference"),
                                       QStringLiteral("filters: judge FILE against this input (same skeleton and frame count)."),
                                       QStringLiteral("INPUT"));
    std::vector<QCommandLineOption> tolerances; // --balance-tolerance, … one per row of the filter table
    for (const evo::FilterDescriptor& d : evo::filterTable())
        tolerances.emplace_back(QStringLiteral("%1-tolerance").arg(QLatin1String(d.key)),
                                QStringLiteral("%1 tolerance, %2 a child may add over its input.")
                                    .arg(QString::fromUtf8(d.label), QString::fromUtf8(d.unit)),
                                QStringLiteral("value"));
    const QCommandLineOption supportScale(QStringLiteral("support-scale"), QStringLiteral("Support polygon scale K."), QStringLiteral("K"));
    const QCommandLineOption generations(QStringLiteral("generations"), QStringLiteral("Generations to breed."), QStringLiteral("N"), QStringLiteral("3"));
    const QCommandLineOption population(QStringLiteral("population"), QStringLiteral("Population size."), QStringLiteral("P"), QStringLiteral("25"));
    const QCommandLineOption select(QStringLiteral("select"), QStringLiteral("Parents picked per generation."), QStringLiteral("K"), QStringLiteral("3"));
    const QCommandLineOption footLock(QStringLiteral("foot-lock"), QStringLiteral("Hold the feet (ankles and toes) over the input's contacts before the filters judge: on (default for "
                                                     "evolve; amplify: the project's setting, on for new projects) or off."),
                                      QStringLiteral("on|off"));
    const QCommandLineOption filterList(QStringLiteral("filters"), QStringLiteral("Filters on: balance,collision,skate,dispersion."), QStringLiteral("list"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption count(QStringLiteral("count"), QStringLiteral("Variants to breed."), QStringLiteral("N"));
    const QCommandLineOption fromLibrary(QStringLiteral("from-library"), QStringLiteral("Breed from the library motions."));
    const QCommandLineOption format(QStringLiteral("format"), QStringLiteral("Output format: bvh, fbx, glb or dae."),
                                    QStringLiteral("format"), QStringLiteral("bvh"));
    const QCommandLineOption shard(QStringLiteral("shard"), QStringLiteral("Write only shard i of n (1-based)."), QStringLiteral("i/n"));
    const QCommandLineOption timing(QStringLiteral("timing"), QStringLiteral("Per-variant start offset and speed ratio."),
                                    QStringLiteral("offset=F,speed=A:B"));
    const QCommandLineOption columns(QStringLiteral("columns"), QStringLiteral("Contact sheet columns (0: as square as fits)."),
                                     QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption cell(QStringLiteral("cell"), QStringLiteral("Contact sheet cell size in pixels."), QStringLiteral("WxH"),
                                  QStringLiteral("320x220"));
    const QCommandLineOption limit(QStringLiteral("limit"), QStringLiteral("Most motions on a contact sheet."), QStringLiteral("N"),
                                   QStringLiteral("100"));
    const QCommandLineOption profile(QStringLiteral("profile"),
                                     QStringLiteral("convert, amplify: write for this engine: %1.").arg(evo::exportProfileNames().join(QStringLiteral(", "))),
                                     QStringLiteral("engine"));
    const QCommandLineOption rootMotion(QStringLiteral("root-motion"),
                                        QStringLiteral("With --profile: keep, in-place or root-bone (the profile's own by default)."),
                                        QStringLiteral("mode"));
    const QCommandLineOption height(QStringLiteral("height"), QStringLiteral("With --profile: the character's height in metres."),
                                    QStringLiteral("M"));
    const QCommandLineOption progress(QStringLiteral("progress"),
                                      QStringLiteral("amplify: progress on stderr as text (default) or json (one line per block)."),
                                      QStringLiteral("text|json"), QStringLiteral("text"));
    const QCommandLineOption plot(QStringLiteral("plot"), QStringLiteral("loop: draw the wrap before and after as a PNG."),
                                  QStringLiteral("WRAP.png"));
    const QCommandLineOption to(QStringLiteral("to"), QStringLiteral("retarget: the motion file whose skeleton the motion goes onto."),
                                QStringLiteral("TARGET"));
    const QCommandLineOption jointMap(QStringLiteral("map"), QStringLiteral("retarget: a joint map (JSON) that overrides the body roles."),
                                      QStringLiteral("MAP.json"));
    const QCommandLineOption saveMap(QStringLiteral("save-map"), QStringLiteral("retarget: write the joint map used (JSON)."),
                                     QStringLiteral("MAP.json"));
    const QCommandLineOption targetOption(QStringLiteral("target"),
                                          QStringLiteral("amplify: write every variant on this motion file's skeleton (retargeted)."),
                                          QStringLiteral("TARGET"));
    for (const QCommandLineOption& o : tolerances)
        parser.addOption(o);
    parser.addOptions({take, out, genome, json, symmetric, reference, supportScale,
                       generations, population, select, filterList, footLock, seed, count, fromLibrary, format, shard, timing,
                       columns, cell, limit, profile, rootMotion, height, to, jointMap, saveMap, targetOption, mirrorGene, plot, progress});
    parser.addPositionalArgument(QStringLiteral("command"), QStringLiteral("info, positions, convert, init, genes or phenotype"));
    // Exit codes: 0 done, 1 an input or run error, 2 a usage error (an unknown option too).
    if (!parser.parse(app.arguments())) {
        printError(parser.errorText());
        std::fputs(kUsage, stderr);
        return 2;
    }
    if (parser.isSet(helpOption))
        parser.showHelp(0);
    if (parser.isSet(versionOption))
        parser.showVersion();

    const QStringList args = parser.positionalArguments();
    const QString command = args.value(0);
    auto usage = [&](const char* message) {
        printError(QString::fromLatin1(message));
        std::fputs(kUsage, stderr);
        return 2;
    };
    auto writeClip = [&](const QString& path, const evo::Clip& clip) {
        if (evo::Status s = evo::writeMotionFile(path, clip); !s) {
            printError(s.error().toString());
            return 1;
        }
        return 0;
    };

    // --foot-lock on|off (evolve, amplify); nullopt when not given, else whether it is on.
    std::optional<bool> footLockValue;
    if (parser.isSet(footLock)) {
        const QString v = parser.value(footLock);
        if (v != QLatin1String("on") && v != QLatin1String("off"))
            return usage("--foot-lock: expected on or off");
        footLockValue = v == QLatin1String("on");
    }
    if (command == QLatin1String("info") || command == QLatin1String("positions")) {
        if (args.size() != 2)
            return usage("expected one FILE");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        printLine(command == QLatin1String("info") ? evo::clipInfoJson(*clip) : evo::positionsJson(*clip));
        return 0;
    }
    if (command == QLatin1String("body")) {
        if (args.size() != 2)
            return usage("expected one FILE");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        const evo::BodyRoles roles = evo::findBodyRoles(*clip);
        if (parser.isSet(json))
            printLine(evo::bodyRolesJson(roles, clip->skeleton));
        else
            std::fputs(evo::bodyRolesText(roles, clip->skeleton).constData(), stdout);
        return 0;
    }
    if (command == QLatin1String("convert")) {
        if (args.size() != 3)
            return usage("expected IN and OUT");
        const ProfileArguments engine = parseProfile(parser, profile, rootMotion, height);
        if (!engine.ok)
            return 2;
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        if (!engine.profile)
            return writeClip(args[2], *clip);
        const auto plan = planAndNote(*clip, *engine.profile, args[1]);
        if (!plan)
            return 1;
        auto profiled = evo::applyProfile(*clip, *plan);
        if (!profiled) {
            printError(QStringLiteral("%1: %2").arg(args[1], profiled.error().message));
            return 1;
        }
        return writeClip(args[2], profiled.value());
    }
    if (command == QLatin1String("loop")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected IN and --out OUT");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        auto loop = evo::makeLoop(*clip);
        if (!loop) {
            printError(QStringLiteral("%1: %2").arg(args[1], loop.error().message));
            return 1;
        }
        if (const int written = writeClip(parser.value(out), loop->clip); written != 0)
            return written;
        if (parser.isSet(plot)) {
            // The raw cycle's steps and then the loop's, each with its wrap step last.
            const evo::LoopMetric raw(*clip), closed(loop->clip);
            const double height = raw.bodyHeight();
            evo::WrapSeries before{QStringLiteral("Before: frames %1–%2 as captured, played twice").arg(loop->start).arg(loop->end - 1), {}};
            for (int f = loop->start; f + 1 < loop->end; ++f)
                before.steps.push_back(raw.distance(f, f + 1) / height);
            before.steps.push_back(loop->wrapBefore);
            evo::WrapSeries after{QStringLiteral("After: the loop, played twice"), {}};
            for (double s : closed.steps())
                after.steps.push_back(s / height);
            after.steps.push_back(loop->wrapAfter);
            if (!evo::drawWrapChart({before, after}, loop->typicalStep).save(parser.value(plot))) {
                printError(QStringLiteral("%1: cannot write the picture").arg(parser.value(plot)));
                return 1;
            }
        }
        const QJsonObject report{{QStringLiteral("start"), loop->start},
                                 {QStringLiteral("end"), loop->end},
                                 {QStringLiteral("frames"), loop->frames},
                                 {QStringLiteral("wrap_before"), loop->wrapBefore},
                                 {QStringLiteral("wrap_after"), loop->wrapAfter},
                                 {QStringLiteral("typical_step"), loop->typicalStep}};
        if (parser.isSet(json))
            printLine(QJsonDocument(report).toJson(QJsonDocument::Compact));
        else
            std::printf("frames %d-%d (%d frames): wrap step %.4f of body height before, %.4f after (typical step %.4f)\n",
                        loop->start, loop->end - 1, loop->frames, loop->wrapBefore, loop->wrapAfter, loop->typicalStep);
        return 0;
    }
    if (command == QLatin1String("mirror")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected IN and --out OUT");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        auto map = evo::mirrorJointMap(*clip);
        auto mirrored = map ? evo::mirrorClip(*clip) : evo::Result<evo::Clip>(map.error());
        if (!mirrored) {
            printError(QStringLiteral("%1: %2").arg(args[1], mirrored.error().message));
            return 1;
        }
        if (const int written = writeClip(parser.value(out), mirrored.value()); written != 0)
            return written;
        printLine(evo::mirrorMapJson(clip->skeleton, map.value()));
        return 0;
    }
    if (command == QLatin1String("retarget")) {
        if (args.size() != 2 || !parser.isSet(out) || !parser.isSet(to))
            return usage("expected IN, --to TARGET and --out OUT");
        const auto clip = load(args[1], parser.value(take));
        const auto target = clip ? load(parser.value(to), QString()) : std::nullopt;
        if (!clip || !target)
            return 1;
        auto map = jointMapFor(*clip, *target, QStringLiteral("%1 onto %2").arg(args[1], parser.value(to)), parser.value(jointMap));
        if (!map)
            return 1;
        auto retargeter = evo::Retargeter::prepare(*clip, *target, map.value());
        if (!retargeter) {
            printError(QStringLiteral("%1 onto %2: %3").arg(args[1], parser.value(to), retargeter.error().message));
            return 1;
        }
        const evo::Clip onTarget = evo::retargetWithFeet(retargeter.value(), *clip);
        if (const int written = writeClip(parser.value(out), onTarget); written != 0)
            return written;
        if (parser.isSet(saveMap))
            if (evo::Status s = saveBytes(parser.value(saveMap), evo::retargetMapJson(clip->skeleton, target->skeleton, map.value())); !s) {
                printError(s.error().toString());
                return 1;
            }
        const std::vector<evo::LimbAngle> limbs = evo::limbAngles(*clip, onTarget, map.value());
        if (parser.isSet(json)) {
            printLine(evo::retargetReportJson(clip->skeleton, target->skeleton, map.value(), retargeter->legRatio(), limbs,
                                              retargeter->note()));
        } else {
            std::printf("leg ratio %.4f\n", retargeter->legRatio());
            for (const evo::LimbAngle& l : limbs)
                std::printf("%-16s %.2f deg from the source on average (at most %.2f)\n", qPrintable(l.limb), l.meanDegrees, l.maxDegrees);
            if (!retargeter->note().isEmpty())
                std::printf("note: %s\n", qPrintable(retargeter->note()));
        }
        return 0;
    }
    if (command == QLatin1String("init")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected CLIP and --out P.motionevo");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        evo::StarterOptions options;
        options.symmetric = parser.isSet(symmetric);
        options.mirror = parser.isSet(mirrorGene);
        auto space = evo::starterSearchSpace(*clip, options);
        if (!space) {
            printError(QStringLiteral("%1: %2").arg(args[1], space.error().message));
            return 1;
        }
        evo::Project project;
        project.input = *clip;
        project.space = std::move(space.value());
        if (evo::Status s = evo::saveProject(parser.value(out), project); !s) {
            printError(s.error().toString());
            return 1;
        }
        return 0;
    }
    if (command == QLatin1String("genes")) {
        if (args.size() != 2)
            return usage("expected P.motionevo");
        const auto project = loadProject(args[1]);
        if (!project)
            return 1;
        printLine(evo::genesJson(project->space));
        return 0;
    }
    if (command == QLatin1String("phenotype")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected P.motionevo and --out FILE");
        const auto project = loadProject(args[1]);
        if (!project)
            return 1;
        evo::Genome values = project->space.defaultGenome();
        if (parser.isSet(genome)) {
            auto parsed = parseGenome(parser.value(genome));
            if (!parsed)
                return 1;
            values = std::move(*parsed);
        }
        auto motion = evo::applySearchSpace(project->space, values, project->input);
        if (!motion) {
            printError(QStringLiteral("%1: %2").arg(args[1], motion.error().message));
            return 1;
        }
        evo::Clip result = project->input;
        result.motion = std::move(motion.value());
        return writeClip(parser.value(out), result);
    }
    auto number = [&](const QCommandLineOption& option, double& target) {
        if (!parser.isSet(option))
            return true;
        bool ok = false;
        target = parser.value(option).toDouble(&ok);
        if (!ok)
            printError(QStringLiteral("--%1: \"%2\" is not a number").arg(option.names().constLast(), parser.value(option)));
        return ok;
    };
    auto integer = [&](const QCommandLineOption& option, int& target) {
        bool ok = false;
        target = parser.value(option).toInt(&ok);
        if (!ok)
            printError(QStringLiteral("--%1: \"%2\" is not a whole number").arg(option.names().constLast(), parser.value(option)));
        return ok;
    };
    if (command == QLatin1String("filters")) {
        if (args.size() != 2)
            return usage("expected one FILE");
        const auto clip = load(args[1], parser.value(take));
        if (!clip)
            return 1;
        std::optional<evo::Clip> input;
        if (parser.isSet(reference)) {
            input = load(parser.value(reference), parser.value(take));
            if (!input)
                return 1;
        }
        // Defaults are the input's: the tolerances of the clip a variant is judged against.
        evo::FilterSettings settings = evo::FilterSettings::defaults(input ? *input : *clip);
        if (!number(supportScale, settings.balance.supportScale))
            return 2;
        for (size_t i = 0; i < tolerances.size(); ++i) {
            double tolerance = evo::filterTable()[i].tolerance(settings);
            if (!number(tolerances[i], tolerance))
                return 2;
            evo::filterTable()[i].setTolerance(settings, tolerance);
        }
        const auto report = evo::filterReport(*clip, settings, input ? &*input : nullptr);
        if (!report) {
            printError(QStringLiteral("%1 against %2: %3").arg(args[1], parser.value(reference), report.error().message));
            return 1;
        }
        if (parser.isSet(json))
            printLine(evo::filterReportJson(report.value()));
        else
            std::fputs(evo::filterReportText(report.value()).constData(), stdout);
        return 0;
    }
    if (command == QLatin1String("evolve")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected P.motionevo and --out DIR");
        const auto project = loadProject(args[1]);
        if (!project)
            return 1;
        evo::ScriptedEvolution run;
        run.outDir = parser.value(out);
        run.filters = parser.value(filterList).split(QLatin1Char(','), Qt::SkipEmptyParts);
        run.footLock = footLockValue.value_or(true);
        bool seeded = false;
        run.seed = parser.value(seed).toULongLong(&seeded);
        if (!seeded) {
            printError(QStringLiteral("--seed: \"%1\" is not a whole number from 0 to 18446744073709551615").arg(parser.value(seed)));
            return 2;
        }
        if (!integer(generations, run.generations) || !integer(population, run.population) || !integer(select, run.select))
            return 2;
        const evo::Status s = evo::runScriptedEvolution(*project, QFileInfo(args[1]).completeBaseName(), run, printLine);
        if (!s) {
            printError(s.error().toString());
            return 1;
        }
        return 0;
    }
    if (command == QLatin1String("amplify")) {
        if (args.size() != 2 || !parser.isSet(out) || !parser.isSet(count))
            return usage("expected P.motionevo, --count N and --out DIR");
        evo::AmplifyOptions options;
        if (!integer(count, options.count))
            return 2;
        options.fromLibrary = parser.isSet(fromLibrary);
        if (parser.isSet(filterList))
            options.enabledFilters = parser.value(filterList).split(QLatin1Char(','), Qt::SkipEmptyParts);
        options.footLock = footLockValue;
        bool seeded = false;
        options.seed = parser.value(seed).toULongLong(&seeded);
        if (!seeded) {
            printError(QStringLiteral("--seed: \"%1\" is not a whole number from 0 to 18446744073709551615").arg(parser.value(seed)));
            return 2;
        }
        if (parser.isSet(shard)) {
            const QStringList parts = parser.value(shard).split(QLatin1Char('/'));
            bool okIndex = false, okCount = false;
            if (parts.size() == 2) {
                options.shardIndex = parts[0].toInt(&okIndex);
                options.shardCount = parts[1].toInt(&okCount);
            }
            if (!okIndex || !okCount || options.shardCount < 1 || options.shardIndex < 1 || options.shardIndex > options.shardCount) {
                printError(QStringLiteral("--shard: \"%1\" is not i/n with 1 ≤ i ≤ n (shard i of n, e.g. 2/4)").arg(parser.value(shard)));
                return 2;
            }
        }
        if (parser.isSet(timing)) {
            // "offset=F,speed=A:B", either part optional; speed=A alone is the fixed ratio A.
            const QString text = parser.value(timing);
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
            if (!ok) {
                printError(QStringLiteral("--timing: \"%1\" is not offset=F,speed=A:B (F a fraction of the clip, A:B speed ratios)")
                               .arg(text));
                return 2;
            }
        }
        const ProfileArguments engine = parseProfile(parser, profile, rootMotion, height);
        if (!engine.ok)
            return 2;
        const auto project = loadProject(args[1]);
        if (!project)
            return 1;
        evo::AmplifyOutput output;
        output.outDir = parser.value(out);
        output.format = parser.value(format);
        output.projectName = QFileInfo(args[1]).fileName();
        output.profile = engine.profile;
        if (parser.isSet(targetOption)) {
            const auto target = load(parser.value(targetOption), QString());
            if (!target)
                return 1;
            auto map = jointMapFor(project->input, *target, QStringLiteral("--target %1").arg(parser.value(targetOption)),
                                   parser.value(jointMap));
            if (!map)
                return 1;
            output.target = *target;
            output.targetMap = std::move(map.value());
            output.targetName = QFileInfo(parser.value(targetOption)).fileName();
        } else if (parser.isSet(jointMap)) {
            return usage("--map goes with --target (amplify) or --to (retarget)");
        }
        if (engine.profile && !output.target && !planAndNote(project->input, *engine.profile, args[1]))
            return 1;
        // Text: at most one progress line every half second, from whichever worker reports.
        // JSON (--progress json, for schedulers and wrappers): one line per finished block.
        const QString progressMode = parser.value(progress);
        if (progressMode != QLatin1String("text") && progressMode != QLatin1String("json"))
            return usage("--progress: expected text or json");
        const bool jsonProgress = progressMode == QLatin1String("json");
        std::mutex progressLock;
        QElapsedTimer clock, sinceLine;
        clock.start();
        sinceLine.start();
        evo::BreedControl control;
        control.progress = [&](int done, int total) {
            const std::lock_guard lock(progressLock);
            if (jsonProgress) {
                const QJsonObject line{{"command", "amplify"},
                                       {"done", done},
                                       {"total", total},
                                       {"shard", QStringLiteral("%1/%2").arg(options.shardIndex).arg(options.shardCount)},
                                       {"seconds", double(clock.elapsed()) / 1000.0}};
                std::fprintf(stderr, "%s\n", QJsonDocument(line).toJson(QJsonDocument::Compact).constData());
                return;
            }
            if (sinceLine.elapsed() < 500 || done == total)
                return;
            sinceLine.restart();
            std::fprintf(stderr, "amplify: %d/%d variants\n", done, total);
        };
        QStringList warnings; // e.g. a version 1 project's tolerances replaced by the defaults
        auto session = evo::openSession(*project, 1, &warnings);
        if (!session) {
            printError(session.error().toString());
            return 1;
        }
        for (const QString& w : warnings)
            printError(QStringLiteral("%1: %2").arg(args[1], w));
        const auto report = evo::amplifyToFolder(session.value(), options, output, control);
        if (!report) {
            printError(report.error().toString());
            return 1;
        }
        const int written = report->endVariant - report->firstVariant;
        const double seconds = double(clock.elapsed()) / 1000.0;
        std::fprintf(stderr, "amplify: %d variants (%d best effort, %d rejected tries) in %.1f s, shard %d/%d, to %s\n", written,
                     report->bestEffort, report->rejected, seconds, options.shardIndex, options.shardCount,
                     qUtf8Printable(QDir::toNativeSeparators(output.outDir)));
        printLine(QJsonDocument(QJsonObject{{"variants", written},
                                            {"first", report->firstVariant + 1},
                                            {"last", report->endVariant},
                                            {"best_effort", report->bestEffort},
                                            {"rejected", report->rejected},
                                            {"dispersed", report->dispersed},
                                            {"not_looping", report->notLooping},
                                            {"seconds", seconds},
                                            {"manifest", QDir(output.outDir).filePath(evo::manifestFileName(options.shardIndex, options.shardCount))}})
                      .toJson(QJsonDocument::Compact));
        return 0;
    }
    if (command == QLatin1String("sheet")) {
        if (args.size() != 2 || !parser.isSet(out))
            return usage("expected: sheet FILE_OR_DIR --out sheet.png");
        bool ok = false;
        const int columnCount = parser.value(columns).toInt(&ok);
        if (!ok || columnCount < 0 || columnCount > 1000)
            return usage("--columns: expected a number from 0 to 1000");
        const QStringList size = parser.value(cell).split(QLatin1Char('x'));
        const int width = size.value(0).toInt(&ok), height = ok ? size.value(1).toInt(&ok) : 0;
        if (size.size() != 2 || !ok || width < 40 || height < 40 || width > 4000 || height > 4000)
            return usage("--cell: expected WIDTHxHEIGHT in pixels, each from 40 to 4000 (e.g. 320x220)");
        const int most = parser.value(limit).toInt(&ok);
        if (!ok || most < 1 || most > 10000)
            return usage("--limit: expected a number from 1 to 10000");
        QStringList warnings;
        auto motions = evo::gatherSheetMotions(args[1], most, &warnings);
        for (const QString& w : warnings)
            std::fprintf(stderr, "sheet: %s\n", qUtf8Printable(w));
        if (!motions) {
            printError(motions.error().toString());
            return 1;
        }
        const QImage image = evo::drawSheet(motions.value(), QSize(width, height), columnCount);
        QSaveFile file(parser.value(out));
        if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
            printError(QStringLiteral("%1: cannot write the picture (%2)").arg(parser.value(out), file.errorString()));
            return 1;
        }
        printLine(QJsonDocument(QJsonObject{{"motions", int(motions.value().size())},
                                            {"width", image.width()},
                                            {"height", image.height()},
                                            {"out", parser.value(out)}})
                      .toJson(QJsonDocument::Compact));
        return 0;
    }
    if (command == QLatin1String("merge")) {
        if (args.size() != 2)
            return usage("expected OUT, the folder the shards wrote");
        const auto merged = evo::mergeShards(args[1]);
        if (!merged) {
            printError(merged.error().toString());
            return 1;
        }
        if (parser.isSet(json)) {
            printLine(evo::mergeReportJson(merged.value()));
        } else if (merged->ok()) {
            std::printf("merged %d shards, %d variants, into %s\n", merged->shards, merged->variants,
                        qUtf8Printable(QDir(args[1]).filePath(QStringLiteral("manifest.json"))));
        } else {
            for (const evo::MergeProblem& p : merged->problems)
                std::printf("shard %d/%d (array task %d): %s: %s\n", p.shard, merged->shards, p.shard, qUtf8Printable(p.file),
                            qUtf8Printable(p.problem));
            QStringList tasks;
            for (int i : merged->rerun)
                tasks << QString::number(i);
            std::printf("re-run array task(s) %s, then merge again\n", qUtf8Printable(tasks.join(QLatin1Char(','))));
        }
        return merged->ok() ? 0 : 1;
    }
    if (command == QLatin1String("bench")) {
        if (args.size() > 2)
            return usage("expected at most one project");
        const auto project = loadProject(args.value(1, QStringLiteral(":/samples/walk.motionevo")));
        if (!project)
            return 1;
        auto t = evo::benchmarkGeneration(project->space, project->input, 25, 15, footLockValue.value_or(true));
        if (!t) {
            printError(t.error().toString());
            return 1;
        }
        const QJsonObject o{{"population", t->population}, {"genes", t->genes}, {"frames", t->frames}, {"foot_lock", footLockValue.value_or(true)},
                            {"phenotype_ms", t->phenotypeMs}, {"none_ms", t->noneMs}, {"balance_ms", t->balanceMs},
                            {"collision_ms", t->collisionMs}, {"skate_ms", t->skateMs},
                            {"dispersion_ms", t->dispersionMs}, {"all_ms", t->allMs}, {"evaluate_ms", t->evaluateMs}};
        if (parser.isSet(json)) {
            printLine(QJsonDocument(o).toJson(QJsonDocument::Compact));
        } else {
            std::printf("one generation of %d, %d genes, %d frames (median wall time)\n", t->population, t->genes, t->frames);
            for (const char* key : {"phenotype_ms", "none_ms", "balance_ms", "collision_ms", "skate_ms", "dispersion_ms", "all_ms",
                                    "evaluate_ms"})
                std::printf("  %-14s %8.2f ms\n", key, o[QLatin1String(key)].toDouble());
        }
        return 0;
    }
    return usage(command.isEmpty() ? "no command given" : "unknown command");
}
