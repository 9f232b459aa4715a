#include "app/cli/common.h"

#include "app/cli/command.h"
#include "libevo/io/atomicsave.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/retargetmap.h"

#include <QFileInfo>
#include <QIODevice>

#include <cstdio>

namespace cli {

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

std::optional<evo::Project> loadProject(const QString& path)
{
    auto project = evo::loadProject(path);
    if (!project) {
        printError(project.error().toString());
        return std::nullopt;
    }
    return std::move(project.value());
}

std::optional<evo::Clip> loadClip(const QString& path, const QString& take)
{
    if (QFileInfo(path).suffix().compare(QLatin1String("motionevo"), Qt::CaseInsensitive) == 0) {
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

int writeClip(const QString& path, const evo::Clip& clip)
{
    if (evo::Status s = evo::writeMotionFile(path, clip); !s) {
        printError(s.error().toString());
        return kFailed;
    }
    return kDone;
}

evo::Status saveBytes(const QString& path, const QByteArray& bytes)
{
    return evo::saveAtomically(path, [&](QIODevice& device) -> evo::Status {
        if (device.write(bytes) != bytes.size())
            return evo::Error{path, 0, device.errorString()};
        return evo::Ok{};
    });
}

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

QCommandLineOption takeOption()
{
    return {{QStringLiteral("t"), QStringLiteral("take")},
            QStringLiteral("Animation to read from files with several (name or 0-based index)."),
            QStringLiteral("take")};
}

QCommandLineOption outOption(const QString& description)
{
    return {{QStringLiteral("o"), QStringLiteral("out")}, description, QStringLiteral("path")};
}

QCommandLineOption jsonOption()
{
    return {QStringLiteral("json"), QStringLiteral("Print JSON.")};
}

QCommandLineOption footLockOption(const QString& description)
{
    return {QStringLiteral("foot-lock"), description, QStringLiteral("on|off")};
}

QCommandLineOption seedOption()
{
    return {QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("S"), QStringLiteral("1")};
}

QCommandLineOption filtersOption()
{
    return {QStringLiteral("filters"), QStringLiteral("Filters on: balance,collision,skate,dispersion."), QStringLiteral("list")};
}

QList<QCommandLineOption> profileOptions()
{
    return {{QStringLiteral("profile"),
             QStringLiteral("Write for this engine: %1.").arg(evo::exportProfileNames().join(QStringLiteral(", "))),
             QStringLiteral("engine")},
            {QStringLiteral("root-motion"), QStringLiteral("With --profile: keep, in-place or root-bone (the profile's own by default)."),
             QStringLiteral("mode")},
            {QStringLiteral("height"), QStringLiteral("With --profile: the character's height in metres."), QStringLiteral("M")}};
}

ProfileArguments parseProfile(const Invocation& call)
{
    const QString profile = QStringLiteral("profile"), rootMotion = QStringLiteral("root-motion"), height = QStringLiteral("height");
    ProfileArguments result;
    if (!call.isSet(profile)) {
        if (call.isSet(rootMotion) || call.isSet(height)) {
            call.usage(QStringLiteral("--root-motion and --height go with --profile"));
            result.ok = false;
        }
        return result;
    }
    result.profile = evo::findExportProfile(call.value(profile));
    if (!result.profile) {
        call.usage(QStringLiteral("--profile: \"%1\" is not one of %2")
                       .arg(call.value(profile), evo::exportProfileNames().join(QStringLiteral(", "))));
        result.ok = false;
        return result;
    }
    if (call.isSet(rootMotion)) {
        const auto mode = evo::parseRootMotion(call.value(rootMotion));
        if (!mode) {
            call.usage(QStringLiteral("--root-motion: \"%1\" is not keep, in-place or root-bone").arg(call.value(rootMotion)));
            result.ok = false;
            return result;
        }
        result.profile->rootMotion = *mode;
    }
    if (call.isSet(height)) {
        bool number = false;
        const double metres = call.value(height).toDouble(&number);
        if (!number || !(metres > 0.0) || metres > 1000.0) {
            call.usage(QStringLiteral("--height: \"%1\" is not a height in metres (more than 0, at most 1000)").arg(call.value(height)));
            result.ok = false;
            return result;
        }
        result.profile->heightMetres = metres;
    }
    return result;
}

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

FootLockArgument parseFootLock(const Invocation& call)
{
    FootLockArgument result;
    const QString option = QStringLiteral("foot-lock");
    if (!call.isSet(option))
        return result;
    const QString v = call.value(option);
    if (v != QLatin1String("on") && v != QLatin1String("off")) {
        call.usage(QStringLiteral("--foot-lock: expected on or off"));
        result.ok = false;
        return result;
    }
    result.on = v == QLatin1String("on");
    return result;
}

bool parseSeed(const Invocation& call, std::uint64_t& seed)
{
    bool ok = false;
    seed = call.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        call.usage(QStringLiteral("--seed: \"%1\" is not a whole number from 0 to 18446744073709551615").arg(call.value(QStringLiteral("seed"))));
    return ok;
}

} // namespace cli
