// glTF 2.0 / GLB export: our own writer, not Assimp's glTF2 exporter.
//
// Why. In glTF a skeleton is a skin, and Blender's importer makes bones only of skin joints
// (other nodes become empties). Assimp 5.2.5's exporter writes a skin only from a mesh's
// aiBones and lists only the bones that carry vertex weights (at most four per vertex), so
// going through it means a made-up mesh with a vertex weighted to every joint and every End
// Site, and still building every node, key and inverse bind matrix ourselves in an aiScene.
// What skeleton + animation needs from glTF is small and fully specified (nodes, skins, one
// animation, a few accessors), so writing it directly is less code and keeps what matters
// under our control and under test: key times exactly k × frameTime, quaternion signs
// continuous, End Sites as real bones. Reading stays with Assimp (AssimpFormat).
//
// The one concession to readers: a one-point "<clip>_anchor" mesh (POINTS, at the root's
// rest position, weighted fully to the root) skinned to the joints. Without a mesh Assimp
// sees no bones, and our importer then folds constant single-child joints at the top into
// the root (what it does for FBX/Blender armature nulls), so a round trip would lose them.
// Blender shows it as a mesh object of one vertex under the armature.
//
// Layout: nodes 0..J-1 are the joints in skeleton order, then one "<joint>_end" node per End
// Site, then the anchor node; skin 0 lists the joints (the anchor uses it, so Assimp makes
// them bones), skin 1 the End Sites (used by nothing: Blender makes them bones, Assimp leaves
// them leaves, which our importer turns back into End Sites); one bufferView per accessor,
// tightly packed, in one buffer.

#include "libevo/io/gltfwriter.h"

#include "libevo/motion/reframe.h"

#include "libevo/io/contactsjson.h"
#include "libevo/io/floatrange.h"

#include "libevo/motion/forwardkinematics.h"

#include <Eigen/Geometry>
#include <QIODevice>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

constexpr int kFloat = 5126;         // glTF componentType FLOAT
constexpr int kUnsignedShort = 5123; // and UNSIGNED_SHORT

// The binary buffer and the bufferViews and accessors that describe it.
class BufferBuilder {
public:
    // Appends `values` (count elements of glTF type `type`, e.g. "VEC3") as one bufferView
    // and one accessor; returns the accessor's index. `min`/`max` are written when given
    // (animation inputs and vertex positions must have them). Every element is a multiple of
    // 4 bytes, so every view stays 4-byte aligned.
    int add(const std::vector<float>& values, const char* type, int count, const QJsonArray& min = {},
            const QJsonArray& max = {})
    {
        QByteArray bytes(qsizetype(values.size() * sizeof(float)), Qt::Uninitialized);
        for (size_t i = 0; i < values.size(); ++i)
            qToLittleEndian(values[i], bytes.data() + i * sizeof(float));
        return add(bytes, kFloat, type, count, min, max);
    }
    int add(const std::vector<quint16>& values, const char* type, int count)
    {
        QByteArray bytes(qsizetype(values.size() * sizeof(quint16)), Qt::Uninitialized);
        for (size_t i = 0; i < values.size(); ++i)
            qToLittleEndian(values[i], bytes.data() + i * sizeof(quint16));
        return add(bytes, kUnsignedShort, type, count, {}, {});
    }

    const QByteArray& bytes() const { return mBytes; }
    const QJsonArray& views() const { return mViews; }
    const QJsonArray& accessors() const { return mAccessors; }

private:
    int add(const QByteArray& bytes, int componentType, const char* type, int count, const QJsonArray& min,
            const QJsonArray& max)
    {
        mViews.append(QJsonObject{{QStringLiteral("buffer"), 0},
                                  {QStringLiteral("byteOffset"), double(mBytes.size())},
                                  {QStringLiteral("byteLength"), double(bytes.size())}});
        mBytes += bytes;
        QJsonObject accessor{{QStringLiteral("bufferView"), mViews.size() - 1},
                             {QStringLiteral("componentType"), componentType},
                             {QStringLiteral("count"), count},
                             {QStringLiteral("type"), QString::fromLatin1(type)}};
        if (!min.isEmpty())
            accessor.insert(QStringLiteral("min"), min);
        if (!max.isEmpty())
            accessor.insert(QStringLiteral("max"), max);
        mAccessors.append(accessor);
        return int(mAccessors.size()) - 1;
    }

    QByteArray mBytes;
    QJsonArray mViews;
    QJsonArray mAccessors;
};

QJsonArray jsonVector(const Eigen::Vector3d& v)
{
    return {double(float(v.x())), double(float(v.y())), double(float(v.z()))};
}

void appendVector(std::vector<float>& out, const Eigen::Vector3d& v)
{
    out.insert(out.end(), {float(v.x()), float(v.y()), float(v.z())});
}

// The glTF JSON (without the buffer's uri) and the binary buffer for a valid clip.
struct GltfParts {
    QJsonObject json;
    QByteArray bin;
};

Result<GltfParts> buildGltf(const Clip& clip, const QString& fileName)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int jointCount = skeleton.jointCount();
    const int frames = motion.frameCount();
    BufferBuilder buffer;

    // Nodes: joints, then End Sites; rest pose = offsets, no rotation.
    QJsonArray nodes;
    std::vector<QJsonArray> children(static_cast<size_t>(jointCount));
    std::vector<Eigen::Vector3d> restWorld; // per node, for the inverse bind matrices
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        if (!fitsFloat(joint.offset) || (joint.endSite && !fitsFloat(*joint.endSite)))
            return Error{fileName, 0, QStringLiteral("joint \"%1\": its offset is too large for glTF's 32-bit floats").arg(joint.name)};
        nodes.append(QJsonObject{{QStringLiteral("name"), joint.name},
                                 {QStringLiteral("translation"), jsonVector(joint.offset)}});
        restWorld.push_back((joint.parent < 0 ? Eigen::Vector3d::Zero() : restWorld[size_t(joint.parent)]) + joint.offset);
        if (joint.parent >= 0)
            children[size_t(joint.parent)].append(j);
    }
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        if (!joint.endSite)
            continue;
        children[size_t(j)].append(nodes.size());
        nodes.append(QJsonObject{{QStringLiteral("name"), joint.name + QStringLiteral("_end")},
                                 {QStringLiteral("translation"), jsonVector(*joint.endSite)}});
        restWorld.push_back(restWorld[size_t(j)] + *joint.endSite);
    }
    for (int j = 0; j < jointCount; ++j) {
        if (!children[size_t(j)].isEmpty()) {
            QJsonObject node = nodes[j].toObject();
            node.insert(QStringLiteral("children"), children[size_t(j)]);
            nodes[j] = node;
        }
    }

    // Skins, bound in the rest pose (world = a translation, so its inverse is one too): the
    // joints, used by the anchor mesh, and the End Sites, used by nothing.
    const QString name = clip.name.isEmpty() ? QStringLiteral("Armature") : clip.name;
    auto skin = [&](const QString& skinName, int first, int end) {
        std::vector<float> inverseBind;
        QJsonArray joints;
        for (int n = first; n < end; ++n) {
            Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
            m.block<3, 1>(0, 3) = (-restWorld[size_t(n)]).cast<float>();
            inverseBind.insert(inverseBind.end(), m.data(), m.data() + 16); // column-major, as glTF wants
            joints.append(n);
        }
        return QJsonObject{{QStringLiteral("name"), skinName},
                           {QStringLiteral("joints"), joints},
                           {QStringLiteral("inverseBindMatrices"), buffer.add(inverseBind, "MAT4", end - first)}};
    };
    QJsonArray skins{skin(name, 0, jointCount)};
    const int nodeCount = int(nodes.size());
    if (nodeCount > jointCount)
        skins.append(skin(name + QStringLiteral("_ends"), jointCount, nodeCount));

    // The anchor: one point at the root, weighted fully to it.
    const Eigen::Vector3d& anchor = restWorld.front();
    const QJsonObject attributes{
        {QStringLiteral("POSITION"), buffer.add(std::vector<float>{float(anchor.x()), float(anchor.y()), float(anchor.z())},
                                                "VEC3", 1, jsonVector(anchor), jsonVector(anchor))},
        {QStringLiteral("JOINTS_0"), buffer.add(std::vector<quint16>{0, 0, 0, 0}, "VEC4", 1)},
        {QStringLiteral("WEIGHTS_0"), buffer.add(std::vector<float>{1, 0, 0, 0}, "VEC4", 1)},
    };
    const QJsonArray meshes{QJsonObject{
        {QStringLiteral("name"), name + QStringLiteral("_anchor")},
        {QStringLiteral("primitives"), QJsonArray{QJsonObject{{QStringLiteral("attributes"), attributes},
                                                              {QStringLiteral("mode"), 0}}}}}}; // POINTS
    nodes.append(QJsonObject{{QStringLiteral("name"), name + QStringLiteral("_anchor")},
                             {QStringLiteral("mesh"), 0},
                             {QStringLiteral("skin"), 0}});

    // Animation: one key per frame at k × frameTime seconds.
    std::vector<float> times(static_cast<size_t>(frames));
    for (int k = 0; k < frames; ++k)
        times[size_t(k)] = float(k * motion.frameTime());
    const int timeAccessor = buffer.add(times, "SCALAR", frames, {double(times.front())}, {double(times.back())});

    QJsonArray samplers, channels;
    auto addChannel = [&](int accessor, int node, const char* path) {
        samplers.append(QJsonObject{{QStringLiteral("input"), timeAccessor},
                                    {QStringLiteral("output"), accessor},
                                    {QStringLiteral("interpolation"), QStringLiteral("LINEAR")}});
        channels.append(QJsonObject{{QStringLiteral("sampler"), samplers.size() - 1},
                                    {QStringLiteral("target"), QJsonObject{{QStringLiteral("node"), node},
                                                                           {QStringLiteral("path"), QString::fromLatin1(path)}}}});
    };
    std::vector<float> rotations, translations;
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        const bool moves = std::any_of(joint.channels.begin(), joint.channels.end(), isPosition);
        rotations.clear();
        translations.clear();
        Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
        for (int k = 0; k < frames; ++k) {
            Eigen::Matrix3d rotation;
            Eigen::Vector3d translation;
            localTransform(joint, motion.frame(k).subspan(size_t(skeleton.firstChannel(j)), joint.channels.size()),
                           rotation, translation);
            Eigen::Quaterniond q(rotation);
            q.normalize();
            if (k > 0 && q.dot(previous) < 0) // q and -q are the same turn: take the one slerp reaches directly
                q.coeffs() = -q.coeffs();
            previous = q;
            rotations.insert(rotations.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
            if (moves) {
                if (!fitsFloat(translation))
                    return Error{fileName, 0, QStringLiteral("joint \"%1\", frame %2: its position is too large for glTF's "
                                                             "32-bit floats").arg(joint.name).arg(k)};
                appendVector(translations, translation);
            }
        }
        if (moves)
            addChannel(buffer.add(translations, "VEC3", frames), j, "translation");
        addChannel(buffer.add(rotations, "VEC4", frames), j, "rotation");
    }

    QJsonObject animation{{QStringLiteral("name"), name}, {QStringLiteral("samplers"), samplers}, {QStringLiteral("channels"), channels}};
    if (!clip.contacts.empty()) // frame k is the key at k × frameTime seconds
        animation[QStringLiteral("extras")] = QJsonObject{{QStringLiteral("contacts"), contactsJson(clip.contacts)},
                                                          {QStringLiteral("frameTime"), motion.frameTime()}};
    QJsonObject json{
        {QStringLiteral("asset"), QJsonObject{{QStringLiteral("version"), QStringLiteral("2.0")},
                                              {QStringLiteral("generator"), QStringLiteral("MotionEvo")}}},
        {QStringLiteral("scene"), 0},
        {QStringLiteral("scenes"), QJsonArray{QJsonObject{{QStringLiteral("name"), name},
                                                          {QStringLiteral("nodes"), QJsonArray{0, nodeCount}}}}},
        {QStringLiteral("nodes"), nodes},
        {QStringLiteral("skins"), skins},
        {QStringLiteral("meshes"), meshes},
        {QStringLiteral("animations"), QJsonArray{animation}},
        {QStringLiteral("bufferViews"), buffer.views()},
        {QStringLiteral("accessors"), buffer.accessors()},
    };
    return GltfParts{std::move(json), buffer.bytes()};
}

void appendUint32(QByteArray& out, quint32 value)
{
    char bytes[4];
    qToLittleEndian(value, bytes);
    out.append(bytes, 4);
}

// GLB: 12-byte header, then a JSON chunk padded with spaces and a BIN chunk padded with
// zeros, both to a multiple of 4 bytes.
QByteArray glb(QByteArray json, QByteArray bin)
{
    json.append(qsizetype((4 - json.size() % 4) % 4), ' ');
    bin.append(qsizetype((4 - bin.size() % 4) % 4), '\0');
    QByteArray out;
    out.reserve(12 + 8 + json.size() + 8 + bin.size());
    appendUint32(out, 0x46546C67); // "glTF"
    appendUint32(out, 2);
    appendUint32(out, quint32(12 + 8 + json.size() + 8 + bin.size()));
    appendUint32(out, quint32(json.size()));
    appendUint32(out, 0x4E4F534A); // "JSON"
    out += json;
    appendUint32(out, quint32(bin.size()));
    appendUint32(out, 0x004E4942); // "BIN\0"
    out += bin;
    return out;
}

} // namespace

Status writeGltf(QIODevice& device, const Clip& clip, const QString& fileName, bool binary)
{
    if (Status s = clip.validate(); !s)
        return Error{fileName, 0, QStringLiteral("cannot write an invalid clip: %1").arg(s.error().message)};
    if (!device.isWritable())
        return Error{fileName, 0, QStringLiteral("cannot write: the device is not open for writing")};
    // glTF is metres, +Y up, front +Z: a clip that says its units or axes is turned into them.
    std::optional<Clip> turned;
    if (clip.axes || (clip.metresPerUnit > 0.0 && clip.metresPerUnit != 1.0)) {
        const Eigen::Matrix3d rotation = axesRotation(clip.axes.value_or(ClipAxes{}), ClipAxes{});
        turned = reframeClip(clip, rotation, clip.metresPerUnit > 0.0 ? clip.metresPerUnit : 1.0);
    }
    auto parts = buildGltf(turned ? *turned : clip, fileName);
    if (!parts)
        return parts.error();
    QJsonObject& json = parts->json;
    const QByteArray& bin = parts->bin;
    QJsonObject buffer{{QStringLiteral("byteLength"), double(bin.size())}};
    if (!binary)
        buffer.insert(QStringLiteral("uri"), QString::fromLatin1("data:application/octet-stream;base64," + bin.toBase64()));
    json.insert(QStringLiteral("buffers"), QJsonArray{buffer});

    const QByteArray text = QJsonDocument(json).toJson(binary ? QJsonDocument::Compact : QJsonDocument::Indented);
    const QByteArray bytes = binary ? glb(text, bin) : text;
    if (device.write(bytes) != bytes.size())
        return Error{fileName, 0, QStringLiteral("cannot write: %1").arg(device.errorString())};
    return Ok{};
}

} // namespace evo
