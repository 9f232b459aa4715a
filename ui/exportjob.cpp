#include "ui/exportjob.h"

#include "libevo/evolve/footlock.h"
#include "libevo/io/motionformat.h"

#include <QDir>
#include <QFileInfo>

namespace evo {

Result<ExportPlan> planExport(std::vector<ExportItem> items, const ExportRequest& request, const QString& project,
                              const Clip& input)
{
    ExportPlan plan;
    if (!request.targetSkeleton.isEmpty()) {
        auto target = readMotionFile(request.targetSkeleton);
        if (!target)
            return target.error();
        auto prepared = Retargeter::prepare(input, target->clip);
        if (!prepared)
            return Error{request.targetSkeleton, 0, prepared.error().message};
        plan.retargeter = std::move(prepared.value());
    }
    if (!request.profile.isEmpty()) {
        const std::optional<ExportProfile> profile = findExportProfile(request.profile);
        if (!profile)
            return Error{QString(), 0, QStringLiteral("there is no engine profile \"%1\"").arg(request.profile)};
        auto planned = planProfile(plan.retargeter ? plan.retargeter->apply(input.motion, input.name) : input, *profile);
        if (!planned)
            return planned.error();
        plan.profile = std::move(planned.value());
    }
    const QDir folder(request.folder);
    for (const QString& name : exportFileNames(request.pattern, project, items, request.extension, request.keepSpaces)) {
        const QString path = folder.filePath(name);
        plan.paths << path;
        if (QFileInfo::exists(path))
            plan.existing << path;
    }
    plan.items = std::move(items);
    return plan;
}

namespace {

// The item as it goes to the file: on the target skeleton, then through the profile.
Result<Clip> written(const ExportPlan& plan, const Clip& clip)
{
    const Clip onTarget = plan.retargeter ? retargetWithFeet(*plan.retargeter, clip) : clip;
    return plan.profile ? applyProfile(onTarget, *plan.profile) : Result<Clip>(onTarget);
}

} // namespace

ExportOutcome runExport(const ExportPlan& plan, bool overwrite, const std::atomic<bool>* cancel,
                        const std::function<void(int, int)>& progress)
{
    ExportOutcome outcome;
    const int total = int(plan.items.size());
    if (total > 0 && !QDir().mkpath(QFileInfo(plan.paths.front()).absolutePath())) {
        outcome.errors << QStringLiteral("%1: cannot create the folder").arg(QFileInfo(plan.paths.front()).absolutePath());
        return outcome;
    }
    for (int i = 0; i < total; ++i) {
        if (cancel && cancel->load()) {
            outcome.cancelled = true;
            break;
        }
        const QString& path = plan.paths[i];
        if (!overwrite && QFileInfo::exists(path)) {
            ++outcome.skipped;
        } else if (auto clip = written(plan, plan.items[size_t(i)].clip); !clip) {
            outcome.errors << QStringLiteral("%1: %2").arg(path, clip.error().message);
        } else if (Status s = writeMotionFile(path, clip.value()); !s) {
            outcome.errors << QStringLiteral("%1: %2").arg(path, s.error().message);
        } else {
            ++outcome.written;
        }
        if (progress)
            progress(i + 1, total);
    }
    return outcome;
}

} // namespace evo
