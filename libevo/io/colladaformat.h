#pragma once

#include "libevo/io/motionformat.h"

namespace evo {

// Collada (.dae): written through Assimp's Collada exporter from a scene we build
// (writeCollada, libevo/io/colladawriter.h), read through Assimp exactly as AssimpFormat
// reads it. Listed before AssimpFormat so ".dae" picks this one.
class ColladaFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("Collada"); }
    QStringList extensions() const override { return {QStringLiteral("dae")}; }
    bool canWrite() const override { return true; }
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
    Status write(QIODevice& device, const Clip& clip, const QString& fileName) const override;
};

} // namespace evo
