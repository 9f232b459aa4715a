#pragma once

#include "libevo/evolve/evaluation.h"
#include "libevo/evolve/filtertable.h"

#include <QByteArray>
#include <QStringList>

namespace evo {

// Every filter on one clip, for `motionevo-cli filters`: balance (with per-frame ZMP and
// support polygon), self-collision and foot skate, at the given settings (enabled or not;
// a filter that does not apply to the skeleton stays off and says why).
// With a reference (the input a variant was bred from) the clip is judged against it, as the
// evolution does: only what the clip adds over the reference counts, frame f against the
// reference's frame f. Without one the figures are absolute (the reference is zero), with
// every non-adjacent bone pair tested.
struct FilterReport {
    FilterJudgement judgement;
    FilterSettings settings;
    int frames = 0;
    bool againstReference = false;
    QStringList worstPairNames; // judgement.collision.worstPair as "A→B × C→D"
};
// Errors: a reference with another skeleton layout (joint names, hierarchy or channels differ)
// or another frame count (frames are compared by index; resample one of them first).
Result<FilterReport> filterReport(const Clip& clip, const FilterSettings& settings, const Clip* reference = nullptr);

// How many worst frames and pairs the reports list.
constexpr int kReportedWorst = 5;

// {"balance_error" (cm), "collision_volume" (cm³), "foot_skate" (cm/s), "balance_pass",
//  "collision_pass", "skate_pass", "frames", "flight_frames", "judged": "reference"|"absolute",
//  "applicable": {"balance", "collision", "skate": bool}, "notes": {filter: reason} (only the
//  filters that do not apply), "units": {"balance": "cm", "collision": "cm3", "skate": "cm/s"},
//  "tolerances": {... in those units, "support_scale"}, "worst_frames": {filter: [{"frame",
//  "value"}…] (the kReportedWorst largest added terms: cm, cm³, cm of slide)},
//  "worst_pairs": [{"pair": "A→B × C→D", "volume": cm³}…], "added": {filter: [per frame: the
//  added term, cm, cm³ or cm of slide; empty when the filter does not apply]}, "zmp": [[u, v] or null per frame],
//  "support": [[[u, v], …] per frame]} — ground-plane coordinates in file units (Y up: x, z).
QByteArray filterReportJson(const FilterReport& report);
// A run of frames where one filter's added term is over its tolerance: what a timeline marks.
struct FailingSpan {
    FilterId filter = FilterId::Balance;
    int first = 0; // frames of the report's clip, inclusive
    int last = 0;
    bool operator==(const FailingSpan&) const = default;
};
// Every such run, by filter (in filterTable() order), then by frame, for the filters that are
// enabled and apply. Balance compares a frame's added distance (cm) and self-collision its added
// volume (cm³) with the tolerance; foot skate a frame's added slide as a speed (cm over
// `frameTime` seconds, cm/s). The scores are quantiles and averages of these terms, so a clip
// can pass with a few frames marked, and fail with none only through skate's average.
std::vector<FailingSpan> failingSpans(const FilterReport& report, double frameTime);

// A few readable lines for a terminal.
QByteArray filterReportText(const FilterReport& report);

} // namespace evo
