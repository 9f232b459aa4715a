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
// read() runs Assimp in the import helper process (libevo/io/importhelper.h): Debian's Assimp
// 5.2.5 crashes, or asks for gigabytes, on some malformed files, and that must not close the
// program with the user's work. Without the helper it imports in this process, with a warning.
class AssimpFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("Assimp"); }
    QStringList extensions() const override;
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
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
