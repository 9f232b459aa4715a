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

    // What a person calls it, in errors and file dialogs: "BVH", "glTF 2.0 binary".
    virtual QString name() const = 0;
    // One line for a list of formats to write to: what the file holds and who reads it,
    // "glTF 2.0 binary (.glb) — game engines, the web". Plain text, not translated.
    virtual QString description() const = 0;
    // Lower case, no dot, not empty, the key first: {"bvh"}.
    virtual QStringList extensions() const = 0;
    virtual bool canRead() const { return true; }
    virtual bool canWrite() const { return false; }

    // The format's name on the command line (--format), in amplify's manifest and in saved
    // settings, and the extension its files are written with: extensions().front(), "glb".
    // No two formats share a key.
    QString key() const;
    // A file dialog's filter for this format alone: name() and every extension,
    // "glTF 2.0 binary (*.glb)".
    QString nameFilter() const;

    virtual Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const = 0;
    // Default: an error saying the format cannot be written.
    virtual Status write(QIODevice& device, const Clip& clip, const QString& fileName) const;
};

// Every format, in claim order: a path's extension belongs to the first format that lists it
// (formatForPath()). Today no two formats list the same extension (tests/io/test_motionformat
// holds it), and the order is BVH (our own reader and writer: Assimp reads BVH too, but a .bvh
// never reaches it), then the formats read through Assimp with our own writers: FBX (.fbx),
// glTF 2.0 binary (.glb), glTF 2.0 (.gltf), Collada (.dae). The order is also the order in
// which the lists and filters below name them.
const std::vector<const MotionFormat*>& motionFormats();
// The format for a path's extension (case-insensitive), or nullptr.
const MotionFormat* formatForPath(const QString& path);

// Every extension a format reads, each once, in claim order: {"bvh", "fbx", "glb", "gltf", "dae"}.
QStringList readableExtensions();
// File dialog filters for reading. readableFormatsFilter() is every readable extension in one
// filter, "Motion files (*.bvh *.fbx *.glb *.gltf *.dae)"; readableFormatFilters() is that, then
// each readable format's nameFilter() in claim order ("BVH (*.bvh)", …, "Collada (*.dae)"), for
// joining with ";;". readablePatterns() is the combined filter's patterns alone, for a filter that
// also names other files: "*.bvh *.fbx *.glb *.gltf *.dae".
QString readablePatterns();
QString readableFormatsFilter();
QStringList readableFormatFilters();

// The formats that can write, in claim order (the Export dialog's list).
std::vector<const MotionFormat*> writableFormats();
// Their keys, in the same order: {"bvh", "fbx", "glb", "gltf", "dae"}.
QStringList writableFormatKeys();
// The writable format with this key (case-insensitive: "GLB" is "glb"), or nullptr for an
// unknown key or a format that only reads.
const MotionFormat* findWritableFormat(const QString& key);

// Opens and reads a file with the format its extension names.
Result<LoadedClip> readMotionFile(const QString& path, ReadOptions options = {});
// Writes atomically (QSaveFile): on any error the previous file is left untouched.
Status writeMotionFile(const QString& path, const Clip& clip);
// The same with faults injected (tests only; libevo/io/atomicsave.h).
Status writeMotionFile(const QString& path, const Clip& clip, const SaveFaults& faults);

} // namespace evo
