#include "libevo/io/fbxformat.h"

#include "libevo/io/assimpformat.h"
#include "libevo/io/fbxwriter.h"

namespace evo {

Result<LoadedClip> FbxFormat::read(QIODevice& device, const ReadOptions& options) const
{
    return AssimpFormat().read(device, options);
}

Status FbxFormat::write(QIODevice& device, const Clip& clip, const QString& fileName) const
{
    return writeFbx(device, clip, fileName);
}

} // namespace evo
