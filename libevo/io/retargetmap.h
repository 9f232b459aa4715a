#pragma once

// The retarget joint map as a file a person edits (`motionevo-cli retarget --map`), and the
// retarget report. In skeleton order, one entry per target joint:
//   {"version": 1, "joints": [{"target": "LeftUpLeg", "source": "lfemur", "role": "left thigh"},
//                             {"target": "LHipJoint", "source": null}, ...]}
// "source" null: the joint keeps its reference pose. "role" is for reading only.

#include "libevo/core/error.h"
#include "libevo/motion/retarget.h"

#include <QByteArray>
#include <QString>

namespace evo {

QByteArray retargetMapJson(const Skeleton& source, const Skeleton& target, const RetargetMap& map);

// Overrides `map` (the target's size) with every entry of the file: a listed target joint takes
// the named source joint, or none for null; joints the file does not list keep theirs. Errors
// name the file and the entry: unreadable JSON, a joint neither skeleton has, a source joint
// named twice.
Status applyRetargetMap(const QString& path, const Skeleton& source, const Skeleton& target, RetargetMap& map);

// `motionevo-cli retarget --json`: {"leg_ratio", "limbs": [{"limb", "mean_degrees",
// "max_degrees"}], "note", "map": [...as above]}.
QByteArray retargetReportJson(const Skeleton& source, const Skeleton& target, const RetargetMap& map, double legRatio,
                              const std::vector<LimbAngle>& limbs, const QString& note);

} // namespace evo
