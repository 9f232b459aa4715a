#include "libevo/io/motionformat.h"

#include "libevo/io/assimpformat.h"
#include "libevo/io/atomicsave.h"
#include "libevo/io/bvhformat.h"
#include "libevo/io/colladaformat.h"
#include "libevo/io/fbxformat.h"
#include "libevo/io/gltfformat.h"

#include <QFile>
#include <QFileInfo>

namespace evo {

Status MotionFormat::write(QIODevice&, const Clip&, const QString& fileName) const
{
    return Error{fileName, 0, QStringLiteral("%1 files cannot be written yet").arg(name())};
}

const std::vector<const MotionFormat*>& motionFormats()
{
    static const BvhFormat bvh;
    static const GltfFormat gltf; // before Assimp: it claims .gltf/.glb first, so they can be written
    static const FbxFormat fbx; // before Assimp: it claims .fbx first, so FBX can be written
    static const ColladaFormat collada; // before Assimp: it claims .dae first, so Collada can be written
    static const AssimpFormat assimp;
    static const std::vector<const MotionFormat*> all{&bvh, &gltf, &fbx, &collada, &assimp};
    return all;
}

const MotionFormat* formatForPath(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    for (const MotionFormat* format : motionFormats()) {
        if (format->extensions().contains(suffix))
            return format;
    }
    return nullptr;
}

namespace {
QString knownExtensions(bool writable = false)
{
    QStringList all;
    for (const MotionFormat* format : motionFormats())
        if (!writable || format->canWrite())
            all += format->extensions();
    all.removeDuplicates(); // glTF, FBX and Collada are read by the Assimp format too
    return all.join(QStringLiteral(", "));
}
} // namespace

Result<LoadedClip> readMotionFile(const QString& path, ReadOptions options)
{
    options.fileName = path;
    const MotionFormat* format = formatForPath(path);
    if (!format || !format->canRead()) {
        return Error{path, 0, QStringLiteral("unknown motion file type \"%1\"; expected one of: %2")
                                  .arg(QFileInfo(path).suffix(), knownExtensions())};
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, 0, QStringLiteral("cannot open: %1").arg(file.errorString())};
    return format->read(file, options);
}

Status writeMotionFile(const QString& path, const Clip& clip)
{
    return writeMotionFile(path, clip, SaveFaults{});
}

Status writeMotionFile(const QString& path, const Clip& clip, const SaveFaults& faults)
{
    const MotionFormat* format = formatForPath(path);
    if (!format || !format->canWrite()) {
        return Error{path, 0, QStringLiteral("cannot write \"%1\" files; writable: %2")
                                  .arg(QFileInfo(path).suffix(), knownExtensions(true))};
    }
    return saveAtomically(path, [&](QIODevice& file) { return format->write(file, clip, path); }, faults);
}

} // namespace evo
