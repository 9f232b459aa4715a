#pragma once

#include "libevo/core/error.h"

#include <QString>

#include <functional>
#include <memory>

class QIODevice;

namespace evo {

// A fault-injection seam for tests of atomic saves; the application never sets one. Both are
// optional. `through` receives the QSaveFile the save writes to and returns the device the
// writer fills instead (a wrapper that forwards to it and fails on cue: after n bytes, on its
// k-th write). `beforeCommit` runs after the writer succeeded, just before the temporary file
// is renamed over the target; returning false makes the commit fail as a failed rename would.
struct SaveFaults {
    std::function<std::unique_ptr<QIODevice>(QIODevice& file)> through;
    std::function<bool()> beforeCommit;
};

// Writes `path` atomically: `write` fills a temporary file beside it (QSaveFile), which is
// flushed to disk and renamed over `path` only if `write` returned Ok. On any error the previous
// file is untouched and the temporary is removed. Errors name `path`.
Status saveAtomically(const QString& path, const std::function<Status(QIODevice&)>& write,
                      const SaveFaults& faults = {});

} // namespace evo
