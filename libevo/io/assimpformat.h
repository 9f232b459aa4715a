#pragma once

#include "libevo/io/motionformat.h"

#include <QByteArray>
#include <optional>

namespace evo {

// FBX (binary and ASCII, FBX 2011 / 7.1 and newer), glTF 2.0 / GLB and Collada, read
// through Assimp into a Skeleton and Motion:
// - joints are the nodes the chosen animation moves, the skin's bones, and the nodes
//   between them; constant single-child nodes above the first real joint are folded into
//   the root, as are Assimp's "$AssimpFbx$" pivot helpers into the joint they belong to;
// - a leaf node below a joint that is not itself a joint (Blender's "_end" bones) becomes
//   that joint's End Site;
// - keys are resampled at the file's frame rate (FBX: its time mode; otherwise inferred from
//   the key spacing) and rotations turned into Zrotation Xrotation Yrotation channels with
//   continuity; the root, and any joint whose translation is animated, gets position
//   channels; uniform node scales are baked into the offsets;
// - the take is named after the animation (Collada: Assimp's doubled "X_X" read back as "X").
//
// It runs Assimp in the import helper process (libevo/io/importhelper.h): Debian's Assimp
// 5.2.5 crashes, or asks for gigabytes, on some malformed files, and that must not close the
// program with the user's work. Without the helper it imports in this process, with a warning.
// options.cancel ends the helper (importInHelper()).
Result<LoadedClip> readThroughAssimp(QIODevice& device, const ReadOptions& options);

// A format that is read through Assimp (readThroughAssimp(), whatever the extension: Assimp
// tells the file type from the bytes and options.fileName) and written by one of our own
// writers (Assimp 5.2.5's exporters write FBX and glTF that readers cannot use). One instance
// per row of motionFormats(); a format without a writer only reads.
class AssimpFormat final : public MotionFormat {
public:
    // Writes a valid clip to the device or returns an Error naming fileName (the contract of
    // MotionFormat::write()).
    using Writer = Status (*)(QIODevice& device, const Clip& clip, const QString& fileName);

    // `extensions` as MotionFormat::extensions() (lower case, no dot, the key first).
    AssimpFormat(QString name, QString description, QStringList extensions, Writer writer = nullptr);

    QString name() const override { return mName; }
    QString description() const override { return mDescription; }
    QStringList extensions() const override { return mExtensions; }
    bool canWrite() const override { return mWriter != nullptr; }
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
    Status write(QIODevice& device, const Clip& clip, const QString& fileName) const override;

private:
    QString mName;
    QString mDescription;
    QStringList mExtensions;
    Writer mWriter;
};

// The import above inside this process (what the import helper runs): a fault inside Assimp
// takes the calling process down.
Result<LoadedClip> readWithAssimp(QByteArray bytes, const ReadOptions& options);
// Only Assimp's part of it: whether Assimp parses the bytes into a scene, with the same
// settings and refusals (fuzz_assimp tells Assimp's own faults from ours with it).
Status parseWithAssimp(QByteArray bytes, const QString& fileName);

// The FBX version number in a file's first bytes (7400 for FBX 7.4), binary or ASCII;
// nullopt when the bytes do not look like FBX.
std::optional<int> fbxVersion(const QByteArray& head);

} // namespace evo
