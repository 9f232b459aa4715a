// Commands on one motion file: info, positions, body, convert, loop, mirror, retarget.

#include "app/cli/command.h"
#include "app/cli/common.h"

#include "libevo/deform/loop.h"
#include "libevo/evolve/footlock.h"
#include "libevo/io/bodyreport.h"
#include "libevo/io/jsonreport.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/retargetmap.h"
#include "libevo/motion/mirror.h"
#include "sketch/wrapchart.h"

#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

namespace cli {
namespace {

int info(const Invocation& call)
{
    if (call.args().size() != 1)
        return call.usage(QStringLiteral("expected one FILE"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    printLine(call.command().name == QLatin1String("info") ? evo::clipInfoJson(*clip) : evo::positionsJson(*clip));
    return kDone;
}

int body(const Invocation& call)
{
    if (call.args().size() != 1)
        return call.usage(QStringLiteral("expected one FILE"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    const evo::BodyRoles roles = evo::findBodyRoles(*clip);
    if (call.isSet(QStringLiteral("json")))
        printLine(evo::bodyRolesJson(roles, clip->skeleton));
    else
        std::fputs(evo::bodyRolesText(roles, clip->skeleton).constData(), stdout);
    return kDone;
}

int convert(const Invocation& call)
{
    if (call.args().size() != 2)
        return call.usage(QStringLiteral("expected IN and OUT"));
    const ProfileArguments engine = parseProfile(call);
    if (!engine.ok)
        return kUsage;
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    if (!engine.profile)
        return writeClip(call.arg(1), *clip);
    const auto plan = planAndNote(*clip, *engine.profile, call.arg(0));
    if (!plan)
        return kFailed;
    auto profiled = evo::applyProfile(*clip, *plan);
    if (!profiled) {
        printError(QStringLiteral("%1: %2").arg(call.arg(0), profiled.error().message));
        return kFailed;
    }
    return writeClip(call.arg(1), profiled.value());
}

// The raw cycle's frame steps and then the loop's, each with its wrap step last, as a PNG.
bool plotWrap(const evo::Clip& clip, const evo::LoopResult& loop, const QString& path)
{
    const evo::LoopMetric raw(clip), closed(loop.clip);
    const double height = raw.bodyHeight();
    evo::WrapSeries before{QStringLiteral("Before: frames %1–%2 as captured, played twice").arg(loop.start).arg(loop.end - 1), {}};
    for (int f = loop.start; f + 1 < loop.end; ++f)
        before.steps.push_back(raw.distance(f, f + 1) / height);
    before.steps.push_back(loop.wrapBefore);
    evo::WrapSeries after{QStringLiteral("After: the loop, played twice"), {}};
    for (double s : closed.steps())
        after.steps.push_back(s / height);
    after.steps.push_back(loop.wrapAfter);
    return evo::drawWrapChart({before, after}, loop.typicalStep).save(path);
}

int loop(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected IN and --out OUT"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    auto loop = evo::makeLoop(*clip);
    if (!loop) {
        printError(QStringLiteral("%1: %2").arg(call.arg(0), loop.error().message));
        return kFailed;
    }
    if (const int written = writeClip(call.value(QStringLiteral("out")), loop->clip); written != kDone)
        return written;
    const QString plot = call.value(QStringLiteral("plot"));
    if (!plot.isEmpty() && !plotWrap(*clip, loop.value(), plot)) {
        printError(QStringLiteral("%1: cannot write the picture").arg(plot));
        return kFailed;
    }
    const QJsonObject report{{QStringLiteral("start"), loop->start},
                             {QStringLiteral("end"), loop->end},
                             {QStringLiteral("frames"), loop->frames},
                             {QStringLiteral("wrap_before"), loop->wrapBefore},
                             {QStringLiteral("wrap_after"), loop->wrapAfter},
                             {QStringLiteral("typical_step"), loop->typicalStep}};
    if (call.isSet(QStringLiteral("json")))
        printLine(QJsonDocument(report).toJson(QJsonDocument::Compact));
    else
        std::printf("frames %d-%d (%d frames): wrap step %.4f of body height before, %.4f after (typical step %.4f)\n",
                    loop->start, loop->end - 1, loop->frames, loop->wrapBefore, loop->wrapAfter, loop->typicalStep);
    return kDone;
}

int mirror(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected IN and --out OUT"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    if (!clip)
        return kFailed;
    auto map = evo::mirrorJointMap(*clip);
    auto mirrored = map ? evo::mirrorClip(*clip) : evo::Result<evo::Clip>(map.error());
    if (!mirrored) {
        printError(QStringLiteral("%1: %2").arg(call.arg(0), mirrored.error().message));
        return kFailed;
    }
    if (const int written = writeClip(call.value(QStringLiteral("out")), mirrored.value()); written != kDone)
        return written;
    printLine(evo::mirrorMapJson(clip->skeleton, map.value()));
    return kDone;
}

int retarget(const Invocation& call)
{
    const QString to = call.value(QStringLiteral("to"));
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")) || to.isEmpty())
        return call.usage(QStringLiteral("expected IN, --to TARGET and --out OUT"));
    const auto clip = loadClip(call.arg(0), call.value(QStringLiteral("take")));
    const auto target = clip ? loadClip(to) : std::nullopt;
    if (!clip || !target)
        return kFailed;
    auto map = jointMapFor(*clip, *target, QStringLiteral("%1 onto %2").arg(call.arg(0), to), call.value(QStringLiteral("map")));
    if (!map)
        return kFailed;
    auto retargeter = evo::Retargeter::prepare(*clip, *target, map.value());
    if (!retargeter) {
        printError(QStringLiteral("%1 onto %2: %3").arg(call.arg(0), to, retargeter.error().message));
        return kFailed;
    }
    const evo::Clip onTarget = evo::retargetWithFeet(retargeter.value(), *clip);
    if (const int written = writeClip(call.value(QStringLiteral("out")), onTarget); written != kDone)
        return written;
    if (const QString saveMap = call.value(QStringLiteral("save-map")); !saveMap.isEmpty())
        if (evo::Status s = saveBytes(saveMap, evo::retargetMapJson(clip->skeleton, target->skeleton, map.value())); !s) {
            printError(s.error().toString());
            return kFailed;
        }
    const std::vector<evo::LimbAngle> limbs = evo::limbAngles(*clip, onTarget, map.value());
    if (call.isSet(QStringLiteral("json"))) {
        printLine(evo::retargetReportJson(clip->skeleton, target->skeleton, map.value(), retargeter->legRatio(), limbs,
                                          retargeter->note()));
        return kDone;
    }
    std::printf("leg ratio %.4f\n", retargeter->legRatio());
    for (const evo::LimbAngle& l : limbs)
        std::printf("%-16s %.2f deg from the source on average (at most %.2f)\n", qUtf8Printable(l.limb), l.meanDegrees, l.maxDegrees);
    if (!retargeter->note().isEmpty())
        std::printf("note: %s\n", qUtf8Printable(retargeter->note()));
    return kDone;
}

} // namespace

std::vector<Command> clipCommands()
{
    const QCommandLineOption take = takeOption(), json = jsonOption();
    std::vector<Command> list;
    list.push_back({QStringLiteral("info"), QStringLiteral("FILE [--take T]"),
                    QStringLiteral("joints, frames, frame time, channels and End Sites as JSON"), {take}, info});
    list.push_back({QStringLiteral("positions"), QStringLiteral("FILE [--take T]"),
                    QStringLiteral("world joint positions per frame as JSON (file units)"), {take}, info});
    list.push_back({QStringLiteral("body"), QStringLiteral("FILE [--take T] [--json]"),
                    QStringLiteral("the body found by its shape: kind, up and forward axes, height\n"
                                   "and which joint plays which role"),
                    {take, json}, body});
    QList<QCommandLineOption> convertOptions{take};
    convertOptions += profileOptions();
    list.push_back({QStringLiteral("convert"),
                    QStringLiteral("IN OUT [--take T] [--profile blender|unity|unreal|maya [--root-motion keep|in-place|root-bone]\n"
                                   "          [--height M]]"),
                    QStringLiteral("write IN (a motion file or a project's clip) as OUT, in the format\n"
                                   "its extension names (.%1); --profile: in that engine's units, up\n"
                                   "and forward axes and root motion, sized by the file's units, else\n"
                                   "a person 1.75 m tall (--height M sets it)")
                        .arg(evo::writableFormatKeys().join(QStringLiteral(", ."))),
                    convertOptions, convert});
    list.push_back({QStringLiteral("loop"), QStringLiteral("IN --out OUT [--take T] [--json] [--plot WRAP.png]"),
                    QStringLiteral("the best cycle of IN (at least 0.8 s, the body travels, each foot\n"
                                   "has a stance) closed into a seamless loop; prints start, end,\n"
                                   "frames and the wrap step before and after (fractions of body height)"),
                    {take, outOption(QStringLiteral("The looped clip.")), json,
                     {QStringLiteral("plot"), QStringLiteral("Draw the wrap before and after as a PNG."), QStringLiteral("WRAP.png")}},
                    loop, false, QStringLiteral("plot")});
    list.push_back({QStringLiteral("mirror"), QStringLiteral("IN --out OUT [--take T]"),
                    QStringLiteral("IN mirrored left to right (across the body's up-forward plane\n"
                                   "through the origin, sides swapped by body role); prints the joint\n"
                                   "pairs as JSON"),
                    {take, outOption(QStringLiteral("The mirrored clip."))}, mirror});
    list.push_back({QStringLiteral("retarget"), QStringLiteral("IN --to TARGET --out OUT [--map MAP.json] [--save-map MAP.json] [--json]"),
                    QStringLiteral("IN's motion on TARGET's skeleton (a motion file whose skeleton and\n"
                                   "rest pose are used): joints matched by body role (MAP.json\n"
                                   "overrides; --save-map writes the map used, to edit), each limb\n"
                                   "pointing as IN's, travel scaled by the legs' length; prints the\n"
                                   "leg ratio and how far each limb points from IN's"),
                    {take, outOption(QStringLiteral("The clip on TARGET's skeleton.")),
                     {QStringLiteral("to"), QStringLiteral("The motion file whose skeleton the motion goes onto."), QStringLiteral("TARGET")},
                     {QStringLiteral("map"), QStringLiteral("A joint map (JSON) that overrides the body roles."), QStringLiteral("MAP.json")},
                     {QStringLiteral("save-map"), QStringLiteral("Write the joint map used (JSON)."), QStringLiteral("MAP.json")}, json},
                    retarget});
    return list;
}

} // namespace cli
