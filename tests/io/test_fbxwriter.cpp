// FBX export: what we write reads back through our own importer (Assimp) to the same
// skeleton, timing and world positions, and the file is well-formed FBX 7.4 binary (checked by
// the small record parser below: offsets, the 13-byte null record closing every nested list,
// the footer, exact key times). Blender's view of the same files: test_fbx_interop.

#include "libevo/io/fbxwriter.h"
#include "libevo/io/motionformat.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotation.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QHash>
#include <QTemporaryDir>
#include <QtEndian>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

using namespace evo;

namespace {

struct Input {
    const char* label;
    const char* path; // relative to the shared motions, or absolute
    const char* take;
    // Joints our importer folds into the root on reading the FBX back: a leading chain of
    // single-child joints that never move (its rule for "Armature"-style nulls; the glTF skin
    // that kept them joints in the Fox is not in our FBX). Zero for every BVH: its root stays.
    int folded = 0;
};

// The sample (ZXY), CMU (ZYX, 120 fps as .0083333 s, zero offsets), MASS (ZXY, CRLF, a root
// OFFSET the position channels replace, 21 End Sites), MakeHuman (XYZ, Z up, 24 fps), and files
// our importer made from FBX (Blender's CMU export; a Maya skin at FBX 7700) and GLB (the Fox:
// node scales baked into the offsets, translations animated below the root) re-exported.
const Input kInputs[] = {
    {"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""},
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"mass_walk", "mass_walk.bvh", ""},
    {"makehuman_walk1", "makehuman_walk1.bvh", ""},
    {"cmu_07_01_walk_blender_fbx", "cmu_07_01_walk_blender.fbx", ""},
    {"ufbx_maya_kenney_fbx", "ufbx_maya_kenney_character_7700_binary.fbx", ""},
    {"khronos_fox_Walk", "khronos_fox.glb", "Walk", 2}, // _rootJoint, b_Root_00
};

void PrintTo(const Input& input, std::ostream* os) { *os << input.label; }

Clip load(const Input& input)
{
    return test::loadInput({input.label, input.path, input.take});
}

// The sample walk with channel layouts BVH allows and the shared files do not have: a single
// position channel and XZY rotations on Spine, two rotation channels on LeftUpLeg, none on
// Neck, a full position + YZX layout on RightArm. Values keep the sample's angles where the axis
// is still there, positions swing around the OFFSET.
Clip mixedLayouts()
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    using C = Channel;
    const QHash<QString, std::vector<Channel>> layouts{
        {QStringLiteral("Spine"), {C::Yposition, C::Xrotation, C::Zrotation, C::Yrotation}},
        {QStringLiteral("LeftUpLeg"), {C::Xrotation, C::Yrotation}},
        {QStringLiteral("Neck"), {}},
        {QStringLiteral("RightArm"), {C::Xposition, C::Yposition, C::Zposition, C::Yrotation, C::Zrotation, C::Xrotation}},
    };
    Skeleton skeleton;
    for (Joint joint : walk.skeleton.joints()) {
        if (layouts.contains(joint.name))
            joint.channels = layouts.value(joint.name);
        skeleton.addJoint(joint);
    }
    const Motion& in = walk.motion;
    Motion out(skeleton.channelCount(), in.frameCount(), in.frameTime());
    for (int f = 0; f < in.frameCount(); ++f) {
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const Joint& before = walk.skeleton.joint(j);
            const Joint& after = skeleton.joint(j);
            for (size_t c = 0; c < after.channels.size(); ++c) {
                const Channel ch = after.channels[c];
                double v = after.offset[channelAxis(ch)] + 2.0 * std::sin(0.3 * f + double(c));
                if (isRotation(ch)) {
                    v = 0.0;
                    for (size_t k = 0; k < before.channels.size(); ++k)
                        if (before.channels[k] == ch)
                            v = in.value(f, walk.skeleton.firstChannel(j) + int(k));
                }
                out.setValue(f, skeleton.firstChannel(j) + int(c), v);
            }
        }
    }
    Clip clip{QStringLiteral("mixed layouts"), skeleton, out};
    EXPECT_TRUE(clip.validate().ok());
    return clip;
}

// ---- A small FBX binary parser, independent of the writer --------------------------------

struct Property {
    char type = 0;
    qint64 integer = 0;           // C Y I L
    double number = 0.0;          // F D
    QByteArray text;              // S R
    std::vector<qint64> integers; // b i l arrays
    std::vector<double> numbers;  // f d arrays
};

struct Record {
    QByteArray name;
    std::vector<Property> props;
    std::vector<Record> children;
    bool hasList = false;

    const Record* child(const char* n) const
    {
        for (const Record& c : children)
            if (c.name == n)
                return &c;
        return nullptr;
    }
    std::vector<const Record*> all(const char* n) const
    {
        std::vector<const Record*> out;
        for (const Record& c : children)
            if (c.name == n)
                out.push_back(&c);
        return out;
    }
    // The Properties70 entry `name`, or nullptr.
    const Record* p(const char* n) const
    {
        const Record* p70 = child("Properties70");
        if (!p70)
            return nullptr;
        for (const Record& c : p70->children)
            if (c.name == "P" && c.props.size() > 4 && c.props[0].text == n)
                return &c;
        return nullptr;
    }
};

// Parses records; the first inconsistency ends parsing with `error` set.
class FbxParser {
public:
    explicit FbxParser(const QByteArray& bytes) : mBytes(bytes) {}

    std::string error;
    int nestedLists = 0; // lists checked to end with the 13-byte null record

    // Records from `at` until the null record that closes the list; returns the offset after it.
    size_t list(size_t at, size_t end, std::vector<Record>& out)
    {
        while (error.empty()) {
            if (at + 13 > end)
                return fail(at, "list runs past its end without a null record");
            if (u32(at) == 0) { // the closing null record: 13 zero bytes
                for (size_t i = 0; i < 13; ++i)
                    if (mBytes[qsizetype(at + i)] != 0)
                        return fail(at, "null record has non-zero bytes");
                ++nestedLists;
                return at + 13;
            }
            Record r;
            at = record(at, r);
            out.push_back(std::move(r));
        }
        return at;
    }

private:
    size_t fail(size_t at, const char* what)
    {
        if (error.empty())
            error = std::string(what) + " at byte " + std::to_string(at);
        return mBytes.size();
    }
    quint32 u32(size_t at) const { return qFromLittleEndian<quint32>(mBytes.constData() + at); }
    template <typename T>
    T value(size_t at) const
    {
        T v;
        std::memcpy(&v, mBytes.constData() + at, sizeof v);
        return v; // little-endian host (checked in the test)
    }

    size_t record(size_t at, Record& r)
    {
        const size_t endOffset = u32(at), count = u32(at + 4), propBytes = u32(at + 8);
        const size_t nameLength = quint8(mBytes[qsizetype(at + 12)]);
        if (endOffset <= at || endOffset > size_t(mBytes.size()))
            return fail(at, "end offset outside the file");
        r.name = mBytes.mid(qsizetype(at + 13), qsizetype(nameLength));
        size_t p = at + 13 + nameLength;
        const size_t propsEnd = p + propBytes;
        for (size_t i = 0; i < count && error.empty(); ++i)
            p = property(p, r.props);
        if (p != propsEnd)
            return fail(at, "property byte count does not match the properties");
        if (p < endOffset) {
            r.hasList = true;
            if (list(p, endOffset, r.children) != endOffset)
                return fail(at, "nested list does not end (with its null record) at the record's end offset");
        } else if (p > endOffset) {
            return fail(at, "properties run past the end offset");
        }
        return endOffset;
    }

    size_t property(size_t p, std::vector<Property>& props)
    {
        Property v;
        v.type = mBytes[qsizetype(p++)];
        switch (v.type) {
        case 'C': v.integer = value<quint8>(p); return push(props, v, p + 1);
        case 'Y': v.integer = value<qint16>(p); return push(props, v, p + 2);
        case 'I': v.integer = value<qint32>(p); return push(props, v, p + 4);
        case 'L': v.integer = value<qint64>(p); return push(props, v, p + 8);
        case 'F': v.number = value<float>(p); return push(props, v, p + 4);
        case 'D': v.number = value<double>(p); return push(props, v, p + 8);
        case 'S': case 'R': v.text = mBytes.mid(qsizetype(p + 4), qsizetype(u32(p))); return push(props, v, p + 4 + u32(p));
        case 'f': case 'd': case 'l': case 'i': case 'b': {
            const size_t n = u32(p), encoding = u32(p + 4), bytes = u32(p + 8);
            const size_t size = v.type == 'd' || v.type == 'l' ? 8 : v.type == 'b' ? 1 : 4;
            if (encoding != 0 || bytes != n * size)
                return fail(p, "array is compressed or its byte count is not count × element size");
            for (size_t i = 0, q = p + 12; i < n; ++i, q += size) {
                switch (v.type) {
                case 'f': v.numbers.push_back(value<float>(q)); break;
                case 'd': v.numbers.push_back(value<double>(q)); break;
                case 'l': v.integers.push_back(value<qint64>(q)); break;
                case 'i': v.integers.push_back(value<qint32>(q)); break;
                default: v.integers.push_back(value<quint8>(q)); break;
                }
            }
            return push(props, v, p + 12 + bytes);
        }
        default: return fail(p - 1, "unknown property type");
        }
    }
    size_t push(std::vector<Property>& props, Property& v, size_t next)
    {
        props.push_back(std::move(v));
        return next;
    }

    const QByteArray& mBytes;
};

QByteArray fbxBytes(const Clip& clip)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    EXPECT_TRUE(writeFbx(buffer, clip, QStringLiteral("<buffer>")).ok());
    return buffer.data();
}

// A joint's Lcl Rotation curves: the declared Euler order and the X, Y, Z key values.
struct RotationCurves {
    RotationOrder order{};
    std::array<std::vector<double>, 3> xyz;
};

// The rotation curves of every Model, by name, found through the connections.
QHash<QString, RotationCurves> rotationCurves(const QByteArray& bytes)
{
    FbxParser parser(bytes);
    Record root;
    parser.list(27, size_t(bytes.size()), root.children);
    EXPECT_TRUE(parser.error.empty()) << parser.error;
    QHash<QString, RotationCurves> out;
    const Record* objects = root.child("Objects");
    const Record* connections = root.child("Connections");
    if (!objects || !connections)
        return out;
    QHash<qint64, const Record*> byId;
    for (const Record& o : objects->children)
        byId.insert(o.props[0].integer, &o);
    QHash<qint64, qint64> rotationNode;                              // model → curve node
    QHash<qint64, std::array<const std::vector<double>*, 3>> curves; // curve node → X Y Z keys
    for (const Record& c : connections->children) {
        if (c.props[0].text != "OP")
            continue;
        if (c.props[3].text == "Lcl Rotation")
            rotationNode.insert(c.props[2].integer, c.props[1].integer);
        else if (c.props[3].text.startsWith("d|"))
            curves[c.props[2].integer][size_t(c.props[3].text[2] - 'X')] = &byId.value(c.props[1].integer)->child("KeyValueFloat")->props[0].numbers;
    }
    // FBX RotationOrder values as our orders (eEulerXYZ = Rz·Ry·Rx, ...).
    static const std::array<RotationOrder, 6> kOrders{{{2, 1, 0}, {1, 2, 0}, {0, 2, 1}, {2, 0, 1}, {1, 0, 2}, {0, 1, 2}}};
    for (const Record* model : objects->all("Model")) {
        const qint64 id = model->props[0].integer;
        if (!rotationNode.contains(id))
            continue; // an End Site
        RotationCurves r;
        r.order = kOrders[size_t(model->p("RotationOrder")->props[4].integer)];
        for (int a = 0; a < 3; ++a)
            r.xyz[size_t(a)] = *curves.value(rotationNode.value(id))[size_t(a)];
        out.insert(QString::fromUtf8(model->props[1].text.left(model->props[1].text.indexOf('\0'))), r);
    }
    return out;
}

class FbxExport : public ::testing::TestWithParam<Input> {};

} // namespace

// (1) Our importer reads the file back to the same skeleton, timing and world positions.
TEST_P(FbxExport, ReadsBackToTheSamePoses)
{
    const Clip clip = load(GetParam());
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("export.fbx"));
    ASSERT_TRUE(writeMotionFile(path, clip).ok());
    auto back = readMotionFile(path);
    ASSERT_TRUE(back.ok()) << back.error().toString().toStdString();
    const Clip& read = back.value().clip;

    // Joint j of the file is joint j - k of the read-back clip.
    const int k = GetParam().folded;
    const Skeleton& s = clip.skeleton;
    ASSERT_EQ(read.skeleton.jointCount(), s.jointCount() - k);
    const Poses a = computePoses(clip, true), b = computePoses(read, true);
    for (int j = 0; j < k; ++j) {
        EXPECT_EQ(s.children(j).size(), 1u) << s.joint(j).name.toStdString();
        for (int f = 1; f < a.frameCount; ++f) // constant: its local transform is that of frame 0
            EXPECT_LT((a.position(f, j) - a.position(0, j)).norm() + (a.rotation(f, j) - a.rotation(0, j)).norm(), 1e-9);
    }
    for (int j = k; j < s.jointCount(); ++j) {
        const Joint& r = read.skeleton.joint(j - k);
        EXPECT_EQ(r.name, s.joint(j).name);
        EXPECT_EQ(r.parent, j == k ? -1 : s.joint(j).parent - k) << s.joint(j).name.toStdString();
        EXPECT_EQ(r.endSite.has_value(), s.joint(j).endSite.has_value()) << s.joint(j).name.toStdString();
    }
    ASSERT_EQ(read.motion.frameCount(), clip.motion.frameCount());
    EXPECT_NEAR(read.motion.frameTime(), clip.motion.frameTime(), 1e-6 * clip.motion.frameTime());
    EXPECT_EQ(read.name, clip.name.isEmpty() ? QStringLiteral("Take 001") : clip.name);

    double worst = 0.0;
    for (int f = 0; f < a.frameCount; ++f) {
        for (int j = k; j < s.jointCount(); ++j) {
            worst = std::max(worst, (a.position(f, j) - b.position(f, j - k)).norm());
            const size_t ia = size_t(f) * size_t(a.jointCount) + size_t(j), ib = size_t(f) * size_t(b.jointCount) + size_t(j - k);
            if (s.joint(j).endSite)
                worst = std::max(worst, (a.endSites[ia] - b.endSites[ib]).norm());
        }
    }
    std::printf("%s: worst %.3g file units = %.2g of the body height\n", GetParam().label, worst, worst / bodyHeight(s));
    EXPECT_LE(worst, 1e-3 * bodyHeight(s)) << "largest joint / End Site difference, file units";
}

// (2) Well-formed FBX 7.4 binary with the sections, objects and keys the contract promises.
TEST_P(FbxExport, IsWellFormedFbx74)
{
    ASSERT_EQ(QSysInfo::ByteOrder, QSysInfo::LittleEndian);
    const Clip clip = load(GetParam());
    const QByteArray bytes = fbxBytes(clip);
    ASSERT_TRUE(bytes.startsWith(QByteArray("Kaydara FBX Binary  \x00\x1a\x00", 23)));
    ASSERT_EQ(qFromLittleEndian<quint32>(bytes.constData() + 23), 7400u);

    FbxParser parser(bytes);
    Record root;
    const size_t afterTop = parser.list(27, size_t(bytes.size()), root.children);
    ASSERT_TRUE(parser.error.empty()) << parser.error;
    // Footer: id, 4 zeros, padding to 16, version, 120 zeros, magic; the file ends there.
    EXPECT_EQ(bytes.mid(qsizetype(afterTop), 16), QByteArray("\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e", 16));
    EXPECT_EQ((bytes.size() - 140) % 16, 0);
    EXPECT_EQ(qFromLittleEndian<quint32>(bytes.constData() + bytes.size() - 140), 7400u);
    EXPECT_EQ(bytes.right(16), QByteArray("\xf8\x5a\x8c\x6a\xde\xf5\xd9\x7e\xec\xe9\x0c\xe3\x75\x8f\x29\x0b", 16));
    EXPECT_GT(parser.nestedLists, 100);

    const Record* header = root.child("FBXHeaderExtension");
    ASSERT_TRUE(header && header->child("FBXVersion") && header->child("Creator"));
    EXPECT_EQ(header->child("FBXVersion")->props[0].integer, 7400);
    ASSERT_TRUE(root.child("FileId") && root.child("CreationTime") && root.child("References"));

    const double frameTime = clip.motion.frameTime();
    const int frames = clip.motion.frameCount();
    const Record* settings = root.child("GlobalSettings");
    ASSERT_TRUE(settings);
    for (const char* name : {"UpAxis", "FrontAxis", "UnitScaleFactor", "CustomFrameRate", "TimeSpanStop"})
        ASSERT_TRUE(settings->p(name)) << name;
    EXPECT_EQ(settings->p("UpAxis")->props[4].integer, 1);
    EXPECT_EQ(settings->p("FrontAxis")->props[4].integer, 2);
    // The clip's centimetres per unit when its file said (glTF: metres, 100), else 1.
    EXPECT_EQ(settings->p("UnitScaleFactor")->props[4].number, clip.metresPerUnit > 0.0 ? clip.metresPerUnit * 100.0 : 1.0);
    EXPECT_EQ(settings->p("CustomFrameRate")->props[4].number, 1.0 / frameTime);
    EXPECT_EQ(settings->p("TimeSpanStop")->props[4].integer, std::llround((frames - 1) * frameTime * 46186158000.0));

    // Objects by type; ids to records.
    const Record* objects = root.child("Objects");
    ASSERT_TRUE(objects);
    std::map<QByteArray, int> counts;
    QHash<qint64, const Record*> byId;
    for (const Record& o : objects->children) {
        ++counts[o.name];
        byId.insert(o.props[0].integer, &o);
    }
    const Record* definitions = root.child("Definitions");
    ASSERT_TRUE(definitions);
    for (const Record* type : definitions->all("ObjectType")) {
        if (type->props[0].text != "GlobalSettings")
            EXPECT_EQ(type->child("Count")->props[0].integer, counts[type->props[0].text]) << type->props[0].text.toStdString();
    }
    const Skeleton& s = clip.skeleton;
    ASSERT_EQ(counts["Model"], s.jointCount() + s.endSiteCount());
    EXPECT_EQ(counts["NodeAttribute"], counts["Model"]);
    EXPECT_EQ(counts["AnimationStack"], 1);
    EXPECT_EQ(counts["AnimationLayer"], 1);

    // Every key time is exactly k × frameTime in FBX ticks; one key per frame.
    for (const Record& o : objects->children) {
        if (o.name != "AnimationCurve")
            continue;
        const std::vector<qint64>& times = o.child("KeyTime")->props[0].integers;
        ASSERT_EQ(int(times.size()), frames);
        ASSERT_EQ(int(o.child("KeyValueFloat")->props[0].numbers.size()), frames);
        for (int k = 0; k < frames; ++k)
            ASSERT_EQ(times[size_t(k)], std::llround(k * frameTime * 46186158000.0)) << "key " << k;
    }

    // Connections: the hierarchy, attributes, and per joint R (and T on the root) with 3 curves.
    QHash<QByteArray, qint64> modelByName;
    for (const Record& o : objects->children)
        if (o.name == "Model") {
            EXPECT_EQ(o.props[2].text, "LimbNode");
            modelByName.insert(o.props[1].text.left(o.props[1].text.indexOf('\0')), o.props[0].integer);
        }
    QHash<qint64, qint64> parentOf;
    QHash<qint64, QHash<QByteArray, qint64>> curveNodeOf; // model → property → curve node
    QHash<qint64, int> curvesOf;                          // curve node → d|X, d|Y, d|Z curves
    int attributes = 0;
    for (const Record& c : root.child("Connections")->children) {
        const qint64 from = c.props[1].integer, to = c.props[2].integer;
        const Record* source = byId.value(from);
        ASSERT_TRUE(source) << "connection from an unknown object " << from;
        if (c.props[0].text == "OO" && source->name == "Model") {
            EXPECT_FALSE(parentOf.contains(from)) << "a model with two parents";
            parentOf.insert(from, to);
        } else if (c.props[0].text == "OO" && source->name == "NodeAttribute") {
            EXPECT_EQ(byId.value(to)->name, "Model");
            ++attributes;
        } else if (c.props[0].text == "OP" && source->name == "AnimationCurveNode") {
            curveNodeOf[to].insert(c.props[3].text, from);
        } else if (c.props[0].text == "OP" && source->name == "AnimationCurve") {
            EXPECT_TRUE(c.props[3].text == "d|X" || c.props[3].text == "d|Y" || c.props[3].text == "d|Z");
            ++curvesOf[to];
        }
    }
    EXPECT_EQ(attributes, counts["Model"]);
    for (int j = 0; j < s.jointCount(); ++j) {
        const Joint& joint = s.joint(j);
        const qint64 id = modelByName.value(joint.name.toUtf8());
        ASSERT_NE(id, 0) << joint.name.toStdString();
        EXPECT_EQ(parentOf.value(id, -1), joint.parent < 0 ? 0 : modelByName.value(s.joint(joint.parent).name.toUtf8()));
        ASSERT_TRUE(curveNodeOf[id].contains("Lcl Rotation")) << joint.name.toStdString();
        EXPECT_EQ(curvesOf.value(curveNodeOf[id].value("Lcl Rotation")), 3);
        if (joint.parent < 0)
            EXPECT_EQ(curvesOf.value(curveNodeOf[id].value("Lcl Translation")), 3);
        if (joint.endSite)
            EXPECT_EQ(parentOf.value(modelByName.value((joint.name + QStringLiteral("_end")).toUtf8())), id);
    }
}

// Rotation keys: each frame's Euler angles in the declared order give the joint's local
// rotation, and joints with three rotation channels (every joint here) keep the file's numbers
// (the largest step between keys is printed: it is the file's own, e.g. CMU's T-pose frame 0).
TEST_P(FbxExport, RotationKeysAreExactAndTheFilesOwnAngles)
{
    const Clip clip = load(GetParam());
    const QHash<QString, RotationCurves> curves = rotationCurves(fbxBytes(clip));
    const Skeleton& s = clip.skeleton;
    double worstMatrix = 0.0, worstStep = 0.0, worstOwn = 0.0;
    int own = 0;
    for (int j = 0; j < s.jointCount(); ++j) {
        ASSERT_TRUE(curves.contains(s.joint(j).name)) << s.joint(j).name.toStdString();
        const RotationCurves& c = curves[s.joint(j).name];
        for (int f = 0; f < clip.motion.frameCount(); ++f) {
            Eigen::Matrix3d local;
            Eigen::Vector3d t;
            localTransform(s.joint(j), clip.motion.frame(f).subspan(size_t(s.firstChannel(j)), s.joint(j).channels.size()), local, t);
            const Eigen::Vector3d angles(c.xyz[size_t(c.order[0])][size_t(f)], c.xyz[size_t(c.order[1])][size_t(f)],
                                         c.xyz[size_t(c.order[2])][size_t(f)]);
            worstMatrix = std::max(worstMatrix, (eulerToMatrix(c.order, angles) - local).cwiseAbs().maxCoeff());
            for (int a = 0; f > 0 && a < 3; ++a)
                worstStep = std::max(worstStep, std::abs(c.xyz[size_t(a)][size_t(f)] - c.xyz[size_t(a)][size_t(f - 1)]));
            for (size_t k = 0; k < s.joint(j).channels.size(); ++k) {
                const Channel ch = s.joint(j).channels[k];
                if (!isRotation(ch))
                    continue;
                const double file = clip.motion.value(f, s.firstChannel(j) + int(k));
                worstOwn = std::max(worstOwn, std::abs(c.xyz[size_t(channelAxis(ch))][size_t(f)] - file));
                ++own;
            }
        }
    }
    std::printf("largest step between keys %.3g°, largest difference to the file's own angles %.3g° (%d keys)\n",
                worstStep, worstOwn, own);
    EXPECT_LE(worstMatrix, 1e-5) << "largest matrix entry difference (float keys)";
    EXPECT_EQ(own, 3 * s.jointCount() * clip.motion.frameCount()) << "every joint here has three rotation channels";
    EXPECT_LE(worstOwn, 1e-4) << "largest difference to the file's own angles, degrees";
}

INSTANTIATE_TEST_SUITE_P(Shared, FbxExport, ::testing::ValuesIn(kInputs), test::labelName<Input>);

// Curves stay continuous, so interpolating between keys never spins a joint the long way: a
// root turning on the spot past ±180° (the sample walk with 25° more yaw every frame) keeps its
// growing angle, and the same turn written by a tool that wraps angles into ±180° between
// frames comes out with exactly the same curves.
TEST(FbxExportLayouts, TurnsPastHalfACircleStayContinuous)
{
    Clip turning = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    const Joint& hips = turning.skeleton.joint(0);
    int yaw = -1;
    for (size_t c = 0; c < hips.channels.size(); ++c)
        if (hips.channels[c] == Channel::Yrotation)
            yaw = turning.skeleton.firstChannel(0) + int(c);
    ASSERT_GE(yaw, 0);
    for (int f = 0; f < turning.motion.frameCount(); ++f)
        turning.motion.setValue(f, yaw, turning.motion.value(f, yaw) + 25.0 * f);
    Clip wrapped = turning;
    for (int f = 0; f < wrapped.motion.frameCount(); ++f)
        for (int j = 0; j < wrapped.skeleton.jointCount(); ++j)
            for (size_t c = 0; c < wrapped.skeleton.joint(j).channels.size(); ++c)
                if (isRotation(wrapped.skeleton.joint(j).channels[c])) {
                    const int i = wrapped.skeleton.firstChannel(j) + int(c);
                    wrapped.motion.setValue(f, i, std::remainder(wrapped.motion.value(f, i), 360.0));
                }
    ASSERT_GT(turning.motion.value(turning.motion.frameCount() - 1, yaw), 540.0);

    const auto a = rotationCurves(fbxBytes(turning)), b = rotationCurves(fbxBytes(wrapped));
    double worstTurn = 0.0, worstWrapped = 0.0;
    for (int f = 0; f < turning.motion.frameCount(); ++f)
        worstTurn = std::max(worstTurn, std::abs(a[hips.name].xyz[1][size_t(f)] - turning.motion.value(f, yaw)));
    for (const QString& joint : a.keys())
        for (int axis = 0; axis < 3; ++axis)
            for (int f = 0; f < turning.motion.frameCount(); ++f)
                worstWrapped = std::max(worstWrapped, std::abs(a[joint].xyz[size_t(axis)][size_t(f)] - b[joint].xyz[size_t(axis)][size_t(f)]));
    EXPECT_LE(worstTurn, 1e-3) << "the root's yaw curve against the growing angle, degrees";
    EXPECT_LE(worstWrapped, 1e-3) << "curves of the wrapped file against the continuous one, degrees";
}

TEST(FbxExportLayouts, AnyChannelLayoutReadsBackToTheSamePoses)
{
    const Clip clip = mixedLayouts();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("layouts.fbx"));
    ASSERT_TRUE(writeMotionFile(path, clip).ok());
    auto back = readMotionFile(path);
    ASSERT_TRUE(back.ok()) << back.error().toString().toStdString();
    ASSERT_EQ(back.value().clip.skeleton.jointCount(), clip.skeleton.jointCount());
    EXPECT_LE(test::maxPositionDifference(clip, back.value().clip), 1e-3 * bodyHeight(clip.skeleton));
}

TEST(FbxExportFormat, FbxPathsUseTheFbxWriter)
{
    const MotionFormat* format = formatForPath(QStringLiteral("crowd/Walk.FBX"));
    ASSERT_TRUE(format);
    EXPECT_EQ(format->name(), QStringLiteral("FBX"));
    EXPECT_TRUE(format->canWrite());
}

TEST(FbxExportFormat, SameClipGivesTheSameBytes)
{
    const Clip clip = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    EXPECT_EQ(fbxBytes(clip), fbxBytes(clip));
}

TEST(FbxExportFormat, InvalidClipIsAnErrorNamingTheFile)
{
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    const Status s = writeFbx(buffer, Clip{}, QStringLiteral("out.fbx"));
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().file, QStringLiteral("out.fbx"));
    EXPECT_TRUE(buffer.data().isEmpty());
}

// Not a limit, a number for the README: the long CMU clip (2,752 frames, 31 joints).
TEST(FbxExportFormat, WritesTheLongCmuClipQuickly)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_01_01_long.bvh"))).clip;
    QTemporaryDir dir;
    QElapsedTimer timer;
    timer.start();
    ASSERT_TRUE(writeMotionFile(dir.filePath(QStringLiteral("long.fbx")), clip).ok());
    const qint64 ms = timer.elapsed();
    std::printf("cmu_01_01_long.bvh → FBX: %lld ms, %lld bytes\n", static_cast<long long>(ms),
                static_cast<long long>(QFileInfo(dir.filePath(QStringLiteral("long.fbx"))).size()));
    EXPECT_LT(ms, 5000);
}
