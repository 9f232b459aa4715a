#pragma once

#include "libevo/io/motionformat.h"

namespace evo {

// FBX: written by our own FBX 7.4 binary writer (writeFbx, libevo/io/fbxwriter.h; Debian 12's
// Assimp 5.2.5 FBX exporter writes files neither Assimp nor Blender can read back), read through
// Assimp exactly as AssimpFormat reads it. Listed before AssimpFormat so ".fbx" picks this one.
class FbxFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("FBX"); }
    QStringList extensions() const override { return {QStringLiteral("fbx")}; }
    bool canWrite() const override { return true; }
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
    Status write(QIODevice& device, const Clip& clip, const QString& fileName) const override;
};

} // namespace evo
