#include "libevo/io/assimpiosystem.h"

#include <assimp/IOStream.hpp>

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cstring>

namespace evo {

namespace {

class BufferStream final : public Assimp::IOStream {
public:
    explicit BufferStream(QByteArray bytes) : mBytes(std::move(bytes)) {}

    size_t Read(void* buffer, size_t size, size_t count) override
    {
        if (size == 0 || count == 0)
            return 0;
        const size_t available = (size_t(mBytes.size()) - mPos) / size;
        const size_t n = std::min(count, available);
        std::memcpy(buffer, mBytes.constData() + mPos, n * size);
        mPos += n * size;
        return n;
    }
    size_t Write(const void*, size_t, size_t) override { return 0; }
    aiReturn Seek(size_t offset, aiOrigin origin) override
    {
        const size_t size = size_t(mBytes.size());
        size_t target = 0;
        switch (origin) {
        case aiOrigin_SET: target = offset; break;
        case aiOrigin_CUR: target = mPos + offset; break;
        case aiOrigin_END: target = size - offset; break;
        default: return aiReturn_FAILURE;
        }
        if (target > size || (origin == aiOrigin_END && offset > size))
            return aiReturn_FAILURE;
        mPos = target;
        return aiReturn_SUCCESS;
    }
    size_t Tell() const override { return mPos; }
    size_t FileSize() const override { return size_t(mBytes.size()); }
    void Flush() override {}

private:
    QByteArray mBytes;
    size_t mPos = 0;
};

} // namespace

AssimpIoSystem::AssimpIoSystem(QByteArray mainBytes, const QString& mainPath)
    : mMain(std::move(mainBytes)), mMainName(QFileInfo(mainPath).fileName().toStdString()),
      mFolder(QFileInfo(mainPath).absoluteDir())
{
}

QString AssimpIoSystem::resolve(const char* file) const
{
    QString name = QString::fromUtf8(file);
    if (name.startsWith(QLatin1String("./")))
        name = name.mid(2);
    return QFileInfo(name).isAbsolute() ? name : mFolder.filePath(name);
}

// Referenced files must be regular files: a glTF buffer URI naming a device or a pipe
// ("/dev/zero", a FIFO) would otherwise be read until memory runs out, or forever.
bool AssimpIoSystem::Exists(const char* file) const
{
    return mMainName == file || QFileInfo(resolve(file)).isFile();
}

Assimp::IOStream* AssimpIoSystem::Open(const char* file, const char* mode)
{
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a'))
        return nullptr;
    if (mMainName == file)
        return new BufferStream(mMain);
    const QString path = resolve(file);
    if (!QFileInfo(path).isFile())
        return nullptr;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return nullptr;
    return new BufferStream(f.readAll());
}

void AssimpIoSystem::Close(Assimp::IOStream* stream)
{
    delete stream;
}

} // namespace evo
