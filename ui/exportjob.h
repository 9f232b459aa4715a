#pragma once

#include "ui/exportdialog.h"

#include "libevo/io/exportprofile.h"
#include "libevo/motion/retarget.h"

#include <QStringList>

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

namespace evo {

// The files an export would write: each item's path in `folder` (exportFileNames()), and which
// of them exist already (the view asks before replacing any).
struct ExportPlan {
    std::vector<ExportItem> items;
    QStringList paths;
    QStringList existing; // paths that exist now
    std::optional<Retargeter> retargeter; // onto the request's target skeleton, prepared on the input
    std::optional<ProfilePlan> profile;   // the request's engine profile, planned on the input (retargeted)
};
// `input`: the clip the items were bred from, which the profile is planned on (the same size
// and axes for every item) and the retargeter prepared from. Errors: an unknown profile, one
// that cannot be planned on it, a target skeleton that cannot be read or take the motion.
Result<ExportPlan> planExport(std::vector<ExportItem> items, const ExportRequest& request, const QString& project,
                              const Clip& input);

// What an export did.
struct ExportOutcome {
    int written = 0;
    int skipped = 0;     // existing files kept
    bool cancelled = false;
    QStringList errors;  // one per file that could not be written ("path: reason")
};

// Writes the plan's files (each atomically, writeMotionFile); existing files are replaced only
// when `overwrite`, otherwise kept and counted as skipped. Safe on a worker thread; polls
// `cancel` between files (files already written stay) and calls `progress` after each.
ExportOutcome runExport(const ExportPlan& plan, bool overwrite, const std::atomic<bool>* cancel = nullptr,
                        const std::function<void(int done, int total)>& progress = {});

} // namespace evo
