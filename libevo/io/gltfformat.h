#pragma once

#include "libevo/io/motionformat.h"

namespace evo {

// glTF 2.0 (.gltf) and GLB (.glb). Reading goes through Assimp (AssimpFormat: a .gltf's
// external buffers are found next to ReadOptions::fileName); writing is our own writer
// (writeGltf(), in gltfwriter.h): a .glb path gives GLB, anything else a .gltf with the
// buffer embedded.
class GltfFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("glTF"); }
    QStringList extensions() const override { return {QStringLiteral("gltf"), QStringLiteral("glb")}; }
    bool canWrite() const override { return true; }
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
    Status write(QIODevice& device, const Clip& clip, const QString& fileName) const override;
};

} // namespace evo
