#include "libevo/io/colladaformat.h"

#include "libevo/io/assimpformat.h"
#include "libevo/io/colladawriter.h"

namespace evo {

Result<LoadedClip> ColladaFormat::read(QIODevice& device, const ReadOptions& options) const
{
    return AssimpFormat().read(device, options);
}

Status ColladaFormat::write(QIODevice& device, const Clip& clip, const QString& fileName) const
{
    return writeCollada(device, clip, fileName);
}

} // namespace evo
