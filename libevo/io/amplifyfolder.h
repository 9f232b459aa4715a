#pragma once

#include "libevo/evolve/amplify.h"
#include "libevo/io/exportprofile.h"
#include "libevo/io/projectfile.h"
#include "libevo/motion/retarget.h"

#include <QByteArray>
#include <QString>

namespace evo {

// `motionevo-cli amplify` and the GUI's crowd export: evolve/amplify.h's variants written to
// a folder, one motion file per variant as it is bred (in parallel, not gathered in memory),
// then the shard's manifest. Each file carries its variant's foot contacts where the format can
// (Clip::contacts: glTF extras, FBX user properties). The files of a variant are byte-identical in every run that
// writes it (sharded or not, any thread count); existing files of the same names are replaced,
// unless they hold exactly those bytes already (a re-run rewrites only what is missing or
// damaged).
struct AmplifyOutput {
    QString outDir;
    QString format = QStringLiteral("bvh"); // a key of writableFormatKeys(), case-insensitive
    QString projectName;                    // the manifest's "project", e.g. "walk.motionevo"
    // When set, every variant is written through this engine profile (planned once on the
    // input, so all variants share one size and axes).
    std::optional<ExportProfile> profile;
    // When set, every variant is written on this clip's skeleton (retargeted: Retargeter, prepared
    // once from the input, with `targetMap` when it is not empty, else by body role), before the
    // profile; `targetName` names it in the manifest.
    std::optional<Clip> target;
    RetargetMap targetMap;
    QString targetName;
    // Also return every variant in the report (AmplifyReport::variants), memory growing with the
    // count: for tests and small runs. Off, memory stays bounded whatever the count.
    bool keepVariants = false;
};

// "variant_<k + 1>.<format>", the number zero-padded to as many digits as `count` has
// (variant 0 of 10000 is "variant_00001.bvh"). `index` is 0-based.
QString variantFileName(int index, int count, const QString& format);
// "manifest.json" for an unsharded run, else "manifest.shard-<i>-of-<n>.json".
QString manifestFileName(int shardIndex, int shardCount);

// The manifest (JSON, indented):
//   {"project", "count", "seed", "format", "block": 25, ["shard": "i/n" when sharded,]
//    "filters": [names on], "applicable": {filter: bool}, "notes": {filter: why not},
//    "units": {"balance": "cm", "collision": "cm3", "skate": "cm/s"},
//    "timing": {"maxOffset", "minSpeed", "maxSpeed"},
//    ["profile": profilePlanJson() when written through a profile,]
//    ["target": {"skeleton": targetName, "joints": N, "legRatio": r} when retargeted,]
//    "parents": [sources],
//    "variants": [{"file", "genome": [...], "parents": [sources], "seed",
//                  "scores": {"balance", "collision", "skate", "pass", "tries", "bestEffort"},
//                  "timing": {"offset": frames, "speed": ratio, "frames": count[, "wrap": fraction of
//                             body height, "loops": bool — when a timing offset asked for a loop]},
//                  "sha256": the file's SHA-256 in hex (what `merge` checks),
//                  ["contacts": contactsJson(): {"leftFoot": [[first, last], …], …} when the
//                   feet were locked: AmplifiedVariant::contacts, frames of the written file]}]}
// 64-bit seeds are decimal strings (JSON numbers are doubles). Scores are the bred motion's,
// before timing. Merge rule: the shards' manifests have the same fields but "shard", and
// their "variants" concatenated in shard order are the unsharded run's "variants".
// `hashes`: each written file's SHA-256 (hex), by its place in the shard, recorded as "sha256".
// This builds the whole document in memory (QJsonDocument) from report.variants; amplifyToFolder
// streams the same bytes to the file instead (JsonArrayWriter), a variant at a time.
QByteArray amplifyManifest(const AmplifyReport& report, const AmplifyOptions& options, const AmplifyOutput& output,
                           const ProfilePlan* plan = nullptr, const Retargeter* retargeter = nullptr,
                           const std::vector<QByteArray>* hashes = nullptr);

// Amplifies and writes: the output folder is created; a format this build cannot write, or
// not one of the three, or a target the input's motion cannot go onto, is refused before any work ("unknown format \"obj\"; expected bvh,
// fbx or glb"). Errors of amplify() and of writing (naming the file) are returned; files
// written before an error or a cancel stay, and no manifest is written then (it is written to a
// temporary file as the blocks finish and renamed over its name at the end: a killed run leaves
// the previous manifest, if any, as it was). Memory does not grow with the count (but see
// keepVariants).
Result<AmplifyReport> amplifyToFolder(const EvolutionSession& session, const AmplifyOptions& options,
                                      const AmplifyOutput& output, const BreedControl& control = {});
// The same for a project: its session (openSession) first.
Result<AmplifyReport> amplifyToFolder(const Project& project, const AmplifyOptions& options, const AmplifyOutput& output,
                                      const BreedControl& control = {});

} // namespace evo
