#include "libevo/io/assimpformat.h"

#include "libevo/io/assimpiosystem.h"
#include "libevo/io/assimpscene.h"
#include "libevo/io/importhelper.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include <QFileInfo>
#include <QIODevice>
#include <QRegularExpression>

#include <stdexcept>
#include <string>
#include <utility>

// Debian 12's Assimp 5.2.5 is built with its internal checks (ai_assert) on, and their handler
// aborts the process: a malformed FBX can fail one deep in Assimp's converter (found by
// fuzz_assimp: FBXConverter.cpp "out_idx != nullptr") and take the app down with the user's
// work. Assimp calls this function through the PLT, so this definition in our program takes
// its place: the failed check becomes an exception, which Assimp's importers catch (as they
// catch their own DeadlyImportError, a std::runtime_error) and return as the error string,
// which readMotionFile reports with the file name.
namespace Assimp {
void aiAssertViolation(const char* expression, const char* file, int line)
{
    throw std::runtime_error(std::string("Assimp's internal check failed: ") + expression + " (" + file + ":"
                             + std::to_string(line) + ")");
}
} // namespace Assimp

namespace evo {

AssimpFormat::AssimpFormat(QString name, QString description, QStringList extensions, Writer writer)
    : mName(std::move(name)), mDescription(std::move(description)), mExtensions(std::move(extensions)), mWriter(writer)
{
}

std::optional<int> fbxVersion(const QByteArray& head)
{
    static const QByteArray binaryMagic("Kaydara FBX Binary  \0", 21);
    if (head.startsWith(binaryMagic)) {
        if (head.size() < 27)
            return std::nullopt;
        const auto* b = reinterpret_cast<const unsigned char*>(head.constData() + 23);
        return int(b[0] | (b[1] << 8) | (b[2] << 16) | (unsigned(b[3]) << 24));
    }
    // ASCII: "FBXVersion: 7400" in the header block, or the "; FBX 6.1.0 project file" banner.
    static const QRegularExpression versionField(QStringLiteral("FBXVersion:\\s*(\\d+)"));
    static const QRegularExpression banner(QStringLiteral("^; FBX (\\d+)\\.(\\d+)\\.(\\d+) project file"),
                                           QRegularExpression::MultilineOption);
    const QString text = QString::fromLatin1(head.left(4096));
    if (const auto m = versionField.match(text); m.hasMatch())
        return m.captured(1).toInt();
    if (const auto m = banner.match(text); m.hasMatch())
        return m.captured(1).toInt() * 1000 + m.captured(2).toInt() * 100 + m.captured(3).toInt() * 10;
    return std::nullopt;
}

namespace {

// Refuses what Assimp must not see (FBX older than 7.1), then parses the bytes with the
// import settings below. On success the scene belongs to `importer`.
Result<const aiScene*> parse(Assimp::Importer& importer, QByteArray bytes, const QString& file)
{
    if (bytes.isEmpty())
        return Error{file, 0, QStringLiteral("the file is empty")};
    const QString suffix = QFileInfo(file).suffix().toLower();

    if (suffix == QLatin1String("fbx")) {
        const auto version = fbxVersion(bytes);
        if (!version)
            return Error{file, 0, QStringLiteral("not an FBX file: expected the \"Kaydara FBX Binary\" "
                                                 "header or an ASCII FBX header")};
        if (*version < 7100) {
            return Error{file, 0, QStringLiteral("FBX version %1.%2 (FBX 2010 or older) is not supported: "
                                                 "the importer reads FBX 2011 (7.1) and newer. Re-export the "
                                                 "file as FBX 2011 or later, e.g. FBX 7.4 binary.")
                                      .arg(*version / 1000).arg((*version % 1000) / 100)};
        }
    }

    auto* io = new AssimpIoSystem(std::move(bytes), file.isEmpty() ? QStringLiteral("input.%1").arg(suffix) : file);
    const std::string mainName = io->mainName();
    importer.SetIOHandler(io); // the importer owns it from here
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
    importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, true);
    // Collada: no made-up mesh whose "bones" would turn every JOINT node into a joint.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    const aiScene* scene = importer.ReadFile(mainName, 0);
    if (!scene || !scene->mRootNode) {
        QString reason = QString::fromUtf8(importer.GetErrorString()).trimmed();
        if (reason.isEmpty())
            reason = QStringLiteral("the file is not a readable %1 file").arg(suffix.toUpper());
        return Error{file, 0, QStringLiteral("cannot import: %1").arg(reason)};
    }
    return scene;
}

} // namespace

Result<LoadedClip> readWithAssimp(QByteArray bytes, const ReadOptions& options)
{
    Assimp::Importer importer;
    auto scene = parse(importer, std::move(bytes), options.fileName);
    if (!scene)
        return scene.error();
    return clipFromScene(*scene.value(), options);
}

Status parseWithAssimp(QByteArray bytes, const QString& fileName)
{
    Assimp::Importer importer;
    auto scene = parse(importer, std::move(bytes), fileName);
    if (!scene)
        return scene.error();
    return Ok{};
}

Result<LoadedClip> readThroughAssimp(QIODevice& device, const ReadOptions& options)
{
    const QString& file = options.fileName;
    if (!device.isReadable())
        return Error{file, 0, QStringLiteral("cannot read: %1").arg(device.errorString())};
    QByteArray bytes = device.readAll();
    if (bytes.isEmpty())
        return Error{file, 0, QStringLiteral("the file is empty")};
    const QString helper = importHelperPath();
    if (helper.isEmpty()) {
        auto loaded = readWithAssimp(std::move(bytes), options);
        if (loaded)
            loaded->warnings << QStringLiteral("imported inside MotionEvo itself: the import helper (%1) was not found, "
                                               "so a fault in Assimp would have closed the program")
                                    .arg(QString::fromLatin1(kImportHelperName));
        return loaded;
    }
    return importInHelper(helper, bytes, options);
}

Result<LoadedClip> AssimpFormat::read(QIODevice& device, const ReadOptions& options) const
{
    return readThroughAssimp(device, options);
}

Status AssimpFormat::write(QIODevice& device, const Clip& clip, const QString& fileName) const
{
    if (!mWriter)
        return MotionFormat::write(device, clip, fileName);
    return mWriter(device, clip, fileName);
}

} // namespace evo
