#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>
#include <vector>

class QIODevice;

namespace evo {

struct SaveFaults;

struct ReadOptions {
    // How errors name the input: usually its path. Readers that follow references to other
    // files (glTF buffers) resolve them relative to this path.
    QString fileName = QStringLiteral("<input>");
    // For files with several animations: a name, or a 0-based index written as digits.
    // Empty: the first.
    QString take;
    // When set and true (from any thread), a read that can take long stops and returns an
    // Error saying it was cancelled: the import helper is ended. Others finish as usual.
    std::shared_ptr<const std::atomic<bool>> cancel;
};

struct LoadedClip {
    Clip clip;
    QStringList warnings; // what was tolerated, one sentence each, naming the line if any
    QStringList takes;    // every animation in the file, in order (one entry for BVH)
};

// One file format. Readers take the whole device and return a valid Clip (Clip::validate()
// holds) or an Error naming file, line and what was expected; they never throw, abort, or
// pass on NaN. Writers write the clip or return an Error; they leave a partial device on
// error (writeMotionFile() makes saving atomic).
class MotionFormat {
public:
    virtual ~MotionFormat() = default;

    virtual QString name() const = 0;            // "BVH"
    virtual QStringList extensions() const = 0;  // lower case, no dot: {"bvh"}
    virtual bool canRead() const { return true; }
    virtual bool canWrite() const { return false; }

    virtual Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const = 0;
    // Default: an error saying the format cannot be written.
    virtual Status write(QIODevice& device, const Clip& clip, const QString& fileName) const;
};

// All formats, BVH first.
const std::vector<const MotionFormat*>& motionFormats();
// The format for a path's extension (case-insensitive), or nullptr.
const MotionFormat* formatForPath(const QString& path);

// Opens and reads a file with the format its extension names.
Result<LoadedClip> readMotionFile(const QString& path, ReadOptions options = {});
// Writes atomically (QSaveFile): on any error the previous file is left untouched.
Status writeMotionFile(const QString& path, const Clip& clip);
// The same with faults injected (tests only; libevo/io/atomicsave.h).
Status writeMotionFile(const QString& path, const Clip& clip, const SaveFaults& faults);

} // namespace evo
