#pragma once

// `motionevo-cli merge OUT`: the shards of a sharded `amplify` run (one folder, one
// manifest.shard-<i>-of-<n>.json per shard, written by farm tasks) checked and joined into the
// single run's manifest.json.

#include "libevo/core/error.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace evo {

// One thing that keeps the shards from being merged, and the shard (1-based; the array task of
// packaging/slurm/amplify.sbatch) that must be re-run to mend it.
struct MergeProblem {
    int shard = 0;
    QString file;    // the file's name in the folder (a variant, or the shard's manifest)
    QString problem; // "missing", "damaged (12034 bytes, its manifest says sha256 …)", "no manifest"
};

struct MergeReport {
    int shards = 0;   // n
    int variants = 0; // over all shards
    std::vector<MergeProblem> problems; // in shard order, then file order
    std::vector<int> rerun;             // the shards to re-run, ascending, once each
    bool ok() const { return problems.empty(); }
};

// Checks every shard of the run in `dir`: each of the n shard manifests present (n read from any
// of them), each variant file present and holding the bytes its manifest's "sha256" names. When
// nothing is wrong and `write`, writes dir/manifest.json: the shards' common fields and their
// variants concatenated in shard order — byte for byte what the same run unsharded writes.
// Errors (not problems): no shard manifest in `dir`, a manifest that cannot be read, shards from
// different runs (their count, seed or settings differ: named), manifest.json that cannot be
// written.
Result<MergeReport> mergeShards(const QString& dir, bool write = true);

// {"ok", "shards", "variants", "problems": [{"shard", "file", "problem"}], "rerun": [i, …]}.
QByteArray mergeReportJson(const MergeReport& report);

} // namespace evo
