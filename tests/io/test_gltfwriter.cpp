// glTF / GLB export: what we write reads back through our own importer (Assimp) to the same
// skeleton, timing and world positions, and the file is well-formed glTF 2.0 (GLB chunks,
// exact key times, unit and sign-continuous quaternions). Blender's view: test_gltf_interop.

#include "libevo/io/gltfwriter.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtEndian>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

using namespace evo;

namespace {

// The sample, a CMU BVH walk (ZYX, 120 fps, zero offsets) and the Khronos Fox (a glTF skin,
// 24 fps, not a biped) re-exported.
const test::ClipInput kInputs[] = {
    {"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""},
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"khronos_fox_Survey", "khronos_fox.glb", "Survey"},
};

// A joint that turns about Y by 25° a frame, two full turns: a quaternion taken from each
// frame's matrix alone flips sign every half turn, which slerp between keys would spin.
Clip spinningClip()
{
    Clip clip;
    clip.name = QStringLiteral("spin");
    clip.skeleton.addJoint({QStringLiteral("Root"), -1, Eigen::Vector3d(0, 1, 0),
                            {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Yrotation,
                             Channel::Xrotation, Channel::Zrotation},
                            std::nullopt});
    clip.skeleton.addJoint({QStringLiteral("Arm"), 0, Eigen::Vector3d(0.5, 0.5, 0),
                            {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}, Eigen::Vector3d(0.3, 0.3, 0)});
    const int frames = 30;
    clip.motion = Motion(clip.skeleton.channelCount(), frames, 1.0 / 30.0);
    for (int f = 0; f < frames; ++f) {
        clip.motion.setValue(f, 0, 0.01 * f);
        clip.motion.setValue(f, 1, 1.0);
        clip.motion.setValue(f, 3, 25.0 * f);
        clip.motion.setValue(f, 4, 10.0);
        clip.motion.setValue(f, 6, 20.0 * std::sin(0.3 * f));
    }
    return clip;
}

std::string inputName(const ::testing::TestParamInfo<std::tuple<test::ClipInput, bool>>& info)
{
    return std::string(std::get<0>(info.param).label) + (std::get<1>(info.param) ? "_glb" : "_gltf");
}

class GltfRoundTrip : public ::testing::TestWithParam<std::tuple<test::ClipInput, bool>> {};

// Reads a little-endian float array from an accessor (one bufferView per accessor, tightly packed).
std::vector<float> accessorFloats(const QJsonObject& json, const QByteArray& bin, int accessor, int components)
{
    const QJsonObject a = json[QStringLiteral("accessors")].toArray().at(accessor).toObject();
    const QJsonObject view = json[QStringLiteral("bufferViews")].toArray().at(a[QStringLiteral("bufferView")].toInt()).toObject();
    const qsizetype offset = qsizetype(view[QStringLiteral("byteOffset")].toDouble()) + a[QStringLiteral("byteOffset")].toInt();
    const int count = a[QStringLiteral("count")].toInt() * components;
    EXPECT_EQ(a[QStringLiteral("componentType")].toInt(), 5126);
    EXPECT_LE(offset + count * 4, bin.size());
    std::vector<float> out(static_cast<size_t>(count));
    for (int i = 0; i < count && offset + i * 4 + 4 <= bin.size(); ++i)
        out[size_t(i)] = qFromLittleEndian<float>(bin.constData() + offset + i * 4);
    return out;
}

// The checks on the JSON and buffer that hold for .gltf and .glb alike.
void expectWellFormed(const QJsonObject& json, const QByteArray& bin, const Clip& clip)
{
    EXPECT_EQ(json[QStringLiteral("asset")][QStringLiteral("version")].toString(), QStringLiteral("2.0"));
    const QJsonArray buffers = json[QStringLiteral("buffers")].toArray();
    ASSERT_EQ(buffers.size(), 1);
    EXPECT_EQ(qsizetype(buffers[0][QStringLiteral("byteLength")].toDouble()), bin.size());

    // Nodes: the joints, the End Sites, the anchor. Skin 0 (the anchor's) holds the joints,
    // skin 1 the End Sites: every joint and End Site is a bone in Blender, only the joints in Assimp.
    const int frames = clip.motion.frameCount();
    const int joints = clip.skeleton.jointCount(), endSites = clip.skeleton.endSiteCount();
    const QJsonArray nodes = json[QStringLiteral("nodes")].toArray();
    ASSERT_EQ(nodes.size(), joints + endSites + 1);
    EXPECT_EQ(json[QStringLiteral("scenes")][0][QStringLiteral("nodes")].toArray(), (QJsonArray{0, joints + endSites}));
    const QJsonObject anchor = nodes.last().toObject();
    EXPECT_EQ(anchor[QStringLiteral("skin")].toInt(-1), 0);
    EXPECT_EQ(anchor[QStringLiteral("mesh")].toInt(-1), 0);
    const QJsonArray skins = json[QStringLiteral("skins")].toArray();
    ASSERT_EQ(skins.size(), endSites > 0 ? 2 : 1);
    QJsonArray expected;
    for (int n = 0; n < joints; ++n)
        expected.append(n);
    EXPECT_EQ(skins[0][QStringLiteral("joints")].toArray(), expected);
    if (endSites > 0) {
        expected = {};
        for (int n = joints; n < joints + endSites; ++n)
            expected.append(n);
        EXPECT_EQ(skins[1][QStringLiteral("joints")].toArray(), expected);
    }
    for (int n = 0; n < joints + endSites; ++n)
        EXPECT_EQ(nodes[n][QStringLiteral("rotation")].toArray().size(), 0) << "the rest pose has no rotation";

    const QJsonArray animations = json[QStringLiteral("animations")].toArray();
    ASSERT_EQ(animations.size(), 1);
    const QJsonArray samplers = animations[0][QStringLiteral("samplers")].toArray();
    const QJsonArray channels = animations[0][QStringLiteral("channels")].toArray();
    ASSERT_EQ(samplers.size(), channels.size());
    int rotations = 0, translations = 0;
    for (const QJsonValue& c : channels) {
        const QJsonObject channel = c.toObject();
        const QJsonObject sampler = samplers.at(channel[QStringLiteral("sampler")].toInt()).toObject();
        EXPECT_EQ(sampler[QStringLiteral("interpolation")].toString(), QStringLiteral("LINEAR"));

        // Input: one key per frame at k × frameTime, max exactly the last (as the 32-bit float stored).
        const int input = sampler[QStringLiteral("input")].toInt();
        const QJsonObject inputAccessor = json[QStringLiteral("accessors")].toArray().at(input).toObject();
        ASSERT_EQ(inputAccessor[QStringLiteral("count")].toInt(), frames);
        const float last = float((frames - 1) * clip.motion.frameTime());
        EXPECT_EQ(float(inputAccessor[QStringLiteral("max")].toArray().at(0).toDouble()), last);
        EXPECT_EQ(inputAccessor[QStringLiteral("min")].toArray().at(0).toDouble(), 0.0);
        const std::vector<float> times = accessorFloats(json, bin, input, 1);
        for (int k = 0; k < frames; ++k)
            ASSERT_EQ(times[size_t(k)], float(k * clip.motion.frameTime())) << "key " << k;

        const QString path = channel[QStringLiteral("target")][QStringLiteral("path")].toString();
        const int node = channel[QStringLiteral("target")][QStringLiteral("node")].toInt();
        ASSERT_LT(node, clip.skeleton.jointCount()) << "End Sites are not animated";
        if (path == QLatin1String("translation")) {
            ++translations;
            const auto& layout = clip.skeleton.joint(node).channels;
            EXPECT_TRUE(std::any_of(layout.begin(), layout.end(), isPosition)) << "only joints with position channels move";
            continue;
        }
        ASSERT_EQ(path, QStringLiteral("rotation"));
        ++rotations;
        const std::vector<float> q = accessorFloats(json, bin, sampler[QStringLiteral("output")].toInt(), 4);
        ASSERT_EQ(q.size(), size_t(frames) * 4);
        for (int k = 0; k < frames; ++k) {
            const Eigen::Vector4d v(q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]);
            ASSERT_NEAR(v.norm(), 1.0, 1e-6) << "joint " << node << " key " << k;
            if (k > 0) {
                const Eigen::Vector4d u(q[4 * k - 4], q[4 * k - 3], q[4 * k - 2], q[4 * k - 1]);
                ASSERT_GE(u.dot(v), 0.0) << "joint " << node << " keys " << k - 1 << "–" << k << " take the long way round";
            }
        }
    }
    EXPECT_EQ(rotations, clip.skeleton.jointCount());
    int moving = 0;
    for (const Joint& joint : clip.skeleton.joints())
        moving += std::any_of(joint.channels.begin(), joint.channels.end(), isPosition) ? 1 : 0;
    EXPECT_EQ(translations, moving);
}

quint32 u32(const QByteArray& bytes, qsizetype at)
{
    return qFromLittleEndian<quint32>(bytes.constData() + at);
}

void expectWellFormedGlb(const QByteArray& bytes, const Clip& clip)
{
    ASSERT_GE(bytes.size(), 28);
    EXPECT_EQ(bytes.left(4), QByteArray("glTF"));
    EXPECT_EQ(u32(bytes, 4), 2u);
    EXPECT_EQ(qsizetype(u32(bytes, 8)), bytes.size()) << "the header's length is the bytes written";
    const quint32 jsonLength = u32(bytes, 12);
    EXPECT_EQ(bytes.mid(16, 4), QByteArray("JSON"));
    EXPECT_EQ(jsonLength % 4, 0u);
    const qsizetype binAt = 20 + qsizetype(jsonLength);
    ASSERT_LE(binAt + 8, bytes.size());
    const quint32 binLength = u32(bytes, binAt);
    EXPECT_EQ(bytes.mid(binAt + 4, 4), QByteArray("BIN\0", 4));
    EXPECT_EQ(binLength % 4, 0u);
    EXPECT_EQ(binAt + 8 + qsizetype(binLength), bytes.size()) << "nothing after the BIN chunk";

    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes.mid(20, jsonLength), &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    const QJsonObject json = doc.object();
    EXPECT_FALSE(json[QStringLiteral("buffers")][0].toObject().contains(QStringLiteral("uri")));
    // The buffer may be shorter than its padded chunk, never longer.
    const QByteArray bin = bytes.mid(binAt + 8, binLength);
    EXPECT_LE(json[QStringLiteral("buffers")][0][QStringLiteral("byteLength")].toDouble(), double(binLength));
    expectWellFormed(json, bin.left(qsizetype(json[QStringLiteral("buffers")][0][QStringLiteral("byteLength")].toDouble())), clip);
}

void expectWellFormedGltf(const QByteArray& bytes, const Clip& clip)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    const QJsonObject json = doc.object();
    const QString uri = json[QStringLiteral("buffers")][0][QStringLiteral("uri")].toString();
    const QString prefix = QStringLiteral("data:application/octet-stream;base64,");
    ASSERT_TRUE(uri.startsWith(prefix));
    auto decoded = QByteArray::fromBase64Encoding(uri.mid(prefix.size()).toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    ASSERT_TRUE(decoded) << "the data URI is valid base64";
    expectWellFormed(json, *decoded, clip);
}

// Our importer reads the file back to the same skeleton, timing and world positions.
void expectReadsBack(const Clip& clip, const QString& path)
{
    const LoadedClip back = test::loadOrFail(path);
    ASSERT_EQ(back.clip.skeleton.jointCount(), clip.skeleton.jointCount());
    for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
        EXPECT_EQ(back.clip.skeleton.joint(j).name, clip.skeleton.joint(j).name);
        EXPECT_EQ(back.clip.skeleton.joint(j).parent, clip.skeleton.joint(j).parent);
        EXPECT_EQ(back.clip.skeleton.joint(j).endSite.has_value(), clip.skeleton.joint(j).endSite.has_value())
            << clip.skeleton.joint(j).name.toStdString();
    }
    ASSERT_EQ(back.clip.motion.frameCount(), clip.motion.frameCount());
    EXPECT_NEAR(back.clip.motion.frameTime(), clip.motion.frameTime(), 1e-6);
    EXPECT_EQ(back.clip.name, clip.name);

    const Poses a = computePoses(clip, true), b = computePoses(back.clip, true);
    const double tolerance = 1e-3 * bodyHeight(clip.skeleton);
    double worst = 0.0;
    for (int f = 0; f < a.frameCount; ++f) {
        for (int j = 0; j < a.jointCount; ++j) {
            const size_t i = size_t(f) * size_t(a.jointCount) + size_t(j);
            worst = std::max(worst, (a.positions[i] - b.positions[i]).norm());
            if (!std::isnan(a.endSites[i].x()))
                worst = std::max(worst, (a.endSites[i] - b.endSites[i]).norm());
        }
    }
    EXPECT_LE(worst, tolerance) << "largest world position difference over all frames, joints and End Sites";
}

} // namespace

TEST(GltfFormat, OwnsTheGltfExtensionsAndWrites)
{
    const std::pair<const char*, const char*> claims[] = {{"a.gltf", "glTF 2.0"}, {"b.GLB", "glTF 2.0 binary"}};
    for (const auto& [path, name] : claims) {
        const MotionFormat* format = formatForPath(QString::fromLatin1(path));
        ASSERT_NE(format, nullptr);
        EXPECT_EQ(format->name(), QString::fromLatin1(name));
        EXPECT_TRUE(format->canWrite());
    }
}

TEST_P(GltfRoundTrip, ReadsBackToTheSamePoses)
{
    const auto& [input, binary] = GetParam();
    const Clip clip = test::loadInput(input);
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QString::fromLatin1(input.label) + QLatin1String(binary ? ".glb" : ".gltf"));
    const Status written = writeMotionFile(path, clip);
    ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();
    expectReadsBack(clip, path);
}

TEST_P(GltfRoundTrip, IsWellFormed)
{
    const auto& [input, binary] = GetParam();
    const Clip clip = test::loadInput(input);
    QBuffer device;
    device.open(QIODevice::WriteOnly);
    const Status written = writeGltf(device, clip, QStringLiteral("out"), binary);
    ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();
    if (binary)
        expectWellFormedGlb(device.data(), clip);
    else
        expectWellFormedGltf(device.data(), clip);
}

INSTANTIATE_TEST_SUITE_P(Inputs, GltfRoundTrip, ::testing::Combine(::testing::ValuesIn(kInputs), ::testing::Bool()),
                         inputName);

TEST(GltfWriter, SpinningJointKeepsQuaternionSignsAndReadsBack)
{
    const Clip clip = spinningClip();
    ASSERT_TRUE(clip.validate().ok());
    QBuffer device;
    device.open(QIODevice::WriteOnly);
    ASSERT_TRUE(writeGltf(device, clip, QStringLiteral("spin.glb"), true).ok());
    expectWellFormedGlb(device.data(), clip);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("spin.glb"));
    ASSERT_TRUE(writeMotionFile(path, clip).ok());
    expectReadsBack(clip, path);
}

TEST(GltfWriter, RefusesAnInvalidClipAndAFailingDevice)
{
    QBuffer device;
    device.open(QIODevice::WriteOnly);
    const Status invalid = writeGltf(device, Clip{}, QStringLiteral("empty.glb"), true);
    ASSERT_FALSE(invalid.ok());
    EXPECT_EQ(invalid.error().file, QStringLiteral("empty.glb"));
    EXPECT_TRUE(device.data().isEmpty());

    QBuffer closed; // not open: every write fails
    const Status failed = writeGltf(closed, spinningClip(), QStringLiteral("closed.gltf"), false);
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().file, QStringLiteral("closed.gltf"));
}
