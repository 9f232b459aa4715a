// libFuzzer entry for the Assimp import (FBX, glTF 2.0 / GLB, Collada): any bytes must give a
// valid clip or an error, never a crash, a sanitizer report or a hang. The format comes from
// the input's magic (so the shared clips keep theirs), else from its first byte. A clip that
// imports must also survive what the app does next: it is embedded in a project as BVH, so
// it must write as BVH and read back equal.
//
// The file name points into a folder that does not exist, so a glTF's relative buffer URIs
// resolve to nothing instead of to whatever lies in the fuzzer's working directory.

#include "libevo/io/assimpformat.h"
#include "libevo/io/bvhformat.h"

#include <QBuffer>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {

// Aborts, naming the property that failed (libFuzzer saves the input).
void require(bool condition, const char* what)
{
    if (condition)
        return;
    std::fprintf(stderr, "property failed: %s\n", what);
    std::abort();
}
#define REQUIRE(condition) require((condition), #condition)

// Motion::operator== also compares the frame count the (channels, frames, frame time)
// constructor stores, which the BVH reader's (channels, frame time, values) one leaves 0:
// two equal motions built the two ways compare unequal, so compare what they hold.
bool sameMotion(const evo::Motion& a, const evo::Motion& b)
{
    return a.channelCount() == b.channelCount() && a.frameTime() == b.frameTime() && a.values() == b.values();
}

QString extensionFor(const QByteArray& bytes)
{
    if (bytes.startsWith("glTF"))
        return QStringLiteral("glb");
    if (bytes.startsWith("Kaydara FBX Binary") || bytes.startsWith("; FBX") || bytes.contains("FBXHeaderExtension"))
        return QStringLiteral("fbx");
    if (bytes.contains("<COLLADA"))
        return QStringLiteral("dae");
    if (bytes.contains("\"asset\""))
        return QStringLiteral("gltf");
    static const char* const byFirstByte[] = {"fbx", "glb", "gltf", "dae"};
    return QString::fromLatin1(byFirstByte[bytes.isEmpty() ? 0 : uchar(bytes[0]) % 4]);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    QByteArray bytes(reinterpret_cast<const char*>(data), qsizetype(size));
    QBuffer device(&bytes);
    device.open(QIODevice::ReadOnly);
    evo::ReadOptions options;
    options.fileName = QStringLiteral("/nonexistent-fuzz-folder/input.") + extensionFor(bytes);
    auto result = evo::AssimpFormat().read(device, options);
    if (!result) {
        REQUIRE(!result.error().message.isEmpty()); // every error must say what was expected
        return 0;
    }
    REQUIRE(result->clip.validate().ok());
    REQUIRE(!result->takes.isEmpty());
    auto bvh = evo::readBvh(evo::writeBvh(result->clip), QStringLiteral("import.bvh"));
    REQUIRE(bvh.ok());
    REQUIRE(bvh->clip.skeleton == result->clip.skeleton);
    REQUIRE(sameMotion(bvh->clip.motion, result->clip.motion));
    return 0;
}
