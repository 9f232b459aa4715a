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
class AssimpFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("Assimp"); }
    QStringList extensions() const override;
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
};

// The FBX version number in a file's first bytes (7400 for FBX 7.4), binary or ASCII;
// nullopt when the bytes do not look like FBX.
std::optional<int> fbxVersion(const QByteArray& head);

} // namespace evo
