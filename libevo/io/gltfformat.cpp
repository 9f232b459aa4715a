#include "libevo/io/gltfformat.h"

#include "libevo/io/assimpformat.h"
#include "libevo/io/gltfwriter.h"

namespace evo {

Result<LoadedClip> GltfFormat::read(QIODevice& device, const ReadOptions& options) const
{
    return AssimpFormat().read(device, options);
}

Status GltfFormat::write(QIODevice& device, const Clip& clip, const QString& fileName) const
{
    return writeGltf(device, clip, fileName, fileName.endsWith(QLatin1String(".glb"), Qt::CaseInsensitive));
}

} // namespace evo
