#include "libevo/io/motionformat.h"

#include "libevo/io/assimpformat.h"
#include "libevo/io/atomicsave.h"
#include "libevo/io/bvhformat.h"
#include "libevo/io/colladawriter.h"
#include "libevo/io/fbxwriter.h"
#include "libevo/io/gltfwriter.h"

#include <QFile>
#include <QFileInfo>

namespace evo {

QString MotionFormat::key() const
{
    return extensions().value(0);
}

QString MotionFormat::nameFilter() const
{
    QStringList patterns;
    for (const QString& extension : extensions())
        patterns << QStringLiteral("*.") + extension;
    return QStringLiteral("%1 (%2)").arg(name(), patterns.join(QLatin1Char(' ')));
}

Status MotionFormat::write(QIODevice&, const Clip&, const QString& fileName) const
{
    return Error{fileName, 0, QStringLiteral("%1 files cannot be written yet").arg(name())};
}

const std::vector<const MotionFormat*>& motionFormats()
{
    // Claim order (see the header): BVH first, so Assimp never reads a .bvh.
    static const BvhFormat bvh;
    static const AssimpFormat fbx(QStringLiteral("FBX"), QStringLiteral("FBX 7.4 binary — Maya, MotionBuilder, Blender, Unreal, Unity"),
                                  {QStringLiteral("fbx")}, &writeFbx);
    static const AssimpFormat glb(
        QStringLiteral("glTF 2.0 binary"), QStringLiteral("glTF 2.0 binary (.glb) — game engines, the web"), {QStringLiteral("glb")},
        [](QIODevice& device, const Clip& clip, const QString& fileName) { return writeGltf(device, clip, fileName, true); });
    // The buffer is embedded as a data URI, so the one .gltf file is the whole motion.
    static const AssimpFormat gltf(
        QStringLiteral("glTF 2.0"), QStringLiteral("glTF 2.0 (.gltf, one file)"), {QStringLiteral("gltf")},
        [](QIODevice& device, const Clip& clip, const QString& fileName) { return writeGltf(device, clip, fileName, false); });
    static const AssimpFormat collada(QStringLiteral("Collada"), QStringLiteral("Collada 1.4 (.dae) — Blender, older tools"),
                                      {QStringLiteral("dae")}, &writeCollada);
    static const std::vector<const MotionFormat*> all{&bvh, &fbx, &glb, &gltf, &collada};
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

QStringList readableExtensions()
{
    QStringList all;
    for (const MotionFormat* format : motionFormats())
        if (format->canRead())
            all += format->extensions();
    all.removeDuplicates(); // a later format's claim on an extension is no second pattern
    return all;
}

QString readablePatterns()
{
    QStringList patterns;
    for (const QString& extension : readableExtensions())
        patterns << QStringLiteral("*.") + extension;
    return patterns.join(QLatin1Char(' '));
}

QString readableFormatsFilter()
{
    return QStringLiteral("Motion files (%1)").arg(readablePatterns());
}

QStringList readableFormatFilters()
{
    QStringList filters{readableFormatsFilter()};
    for (const MotionFormat* format : motionFormats())
        if (format->canRead())
            filters << format->nameFilter();
    return filters;
}

std::vector<const MotionFormat*> writableFormats()
{
    std::vector<const MotionFormat*> writable;
    for (const MotionFormat* format : motionFormats())
        if (format->canWrite())
            writable.push_back(format);
    return writable;
}

QStringList writableFormatKeys()
{
    QStringList keys;
    for (const MotionFormat* format : writableFormats())
        keys << format->key();
    return keys;
}

const MotionFormat* findWritableFormat(const QString& key)
{
    const QString wanted = key.toLower();
    for (const MotionFormat* format : writableFormats())
        if (format->key() == wanted)
            return format;
    return nullptr;
}

Result<LoadedClip> readMotionFile(const QString& path, ReadOptions options)
{
    options.fileName = path;
    const MotionFormat* format = formatForPath(path);
    if (!format || !format->canRead()) {
        return Error{path, 0,
                     QStringLiteral("unknown motion file type \"%1\"; expected one of: %2")
                         .arg(QFileInfo(path).suffix(), readableExtensions().join(QStringLiteral(", ")))};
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
        return Error{path, 0,
                     QStringLiteral("cannot write \"%1\" files; writable: %2")
                         .arg(QFileInfo(path).suffix(), writableFormatKeys().join(QStringLiteral(", ")))};
    }
    return saveAtomically(path, [&](QIODevice& file) { return format->write(file, clip, path); }, faults);
}

} // namespace evo
