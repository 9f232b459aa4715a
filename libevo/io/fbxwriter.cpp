#include "libevo/io/fbxwriter.h"

#include "libevo/io/contactsjson.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/rotation.h"

#include <QIODevice>
#include <QSet>
#include <QtEndian>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace evo {

long long fbxKeyTime(int frame, double frameTime)
{
    return std::llround(frame * frameTime * double(kFbxTicksPerSecond));
}

namespace {

// ---- FBX binary records ---------------------------------------------------------------
// A record (7.4): uint32 end offset (absolute, from the start of the file), uint32 property
// count, uint32 property bytes, uint8 name length, name, properties, then — when the record
// has a nested list — the child records and a 13-byte null record closing the list.

template <typename T>
void appendLE(QByteArray& out, T value)
{
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::is_floating_point_v<T>) {
        using Bits = std::conditional_t<sizeof(T) == 4, quint32, quint64>;
        Bits bits;
        std::memcpy(&bits, &value, sizeof bits);
        appendLE(out, bits);
    } else {
        const T le = qToLittleEndian(value);
        out.append(reinterpret_cast<const char*>(&le), sizeof le);
    }
}

constexpr int kNullRecordSize = 13; // three uint32 and a zero name length

class FbxNode {
public:
    explicit FbxNode(QByteArray name) : mName(std::move(name)) {}

    FbxNode& add(const char* name)
    {
        mChildren.push_back(std::make_unique<FbxNode>(QByteArray(name)));
        return *mChildren.back();
    }
    // A nested list even when there are no children (AnimationLayer: Assimp needs the scope).
    FbxNode& withList() { mForceList = true; return *this; }

    FbxNode& boolean(bool v) { return scalar('C', quint8(v ? 1 : 0)); }
    FbxNode& i32(qint32 v) { return scalar('I', v); }
    FbxNode& i64(qint64 v) { return scalar('L', v); }
    FbxNode& f64(double v) { return scalar('D', v); }
    FbxNode& str(const QByteArray& s) { return bytes('S', s); }
    FbxNode& raw(const QByteArray& s) { return bytes('R', s); }
    FbxNode& f32Array(const std::vector<float>& v) { return array('f', v); }
    FbxNode& i32Array(const std::vector<qint32>& v) { return array('i', v); }
    FbxNode& i64Array(const std::vector<qint64>& v) { return array('l', v); }

    // Appends the record to `out`, which holds the file from its first byte (offsets are absolute).
    void encode(QByteArray& out) const
    {
        const qsizetype start = out.size();
        appendLE<quint32>(out, 0); // end offset, patched below
        appendLE<quint32>(out, mPropertyCount);
        appendLE<quint32>(out, quint32(mProperties.size()));
        out.append(char(mName.size()));
        out.append(mName);
        out.append(mProperties);
        // Like the FBX SDK: a record with children, or with no properties at all, has a list.
        if (!mChildren.empty() || mPropertyCount == 0 || mForceList)
            encodeList(out);
        const quint32 end = qToLittleEndian(quint32(out.size()));
        std::memcpy(out.data() + start, &end, sizeof end);
    }

    // The children and the null record closing their list (the file's top level is such a list).
    void encodeList(QByteArray& out) const
    {
        for (const auto& child : mChildren)
            child->encode(out);
        out.append(QByteArray(kNullRecordSize, '\0'));
    }

private:
    template <typename T>
    FbxNode& scalar(char type, T v)
    {
        mProperties.append(type);
        appendLE(mProperties, v);
        ++mPropertyCount;
        return *this;
    }
    FbxNode& bytes(char type, const QByteArray& s)
    {
        mProperties.append(type);
        appendLE<quint32>(mProperties, quint32(s.size()));
        mProperties.append(s);
        ++mPropertyCount;
        return *this;
    }
    template <typename T>
    FbxNode& array(char type, const std::vector<T>& v)
    {
        mProperties.append(type);
        appendLE<quint32>(mProperties, quint32(v.size()));
        appendLE<quint32>(mProperties, 0); // encoding: plain
        appendLE<quint32>(mProperties, quint32(v.size() * sizeof(T)));
        mProperties.reserve(mProperties.size() + qsizetype(v.size() * sizeof(T)));
        for (const T& x : v)
            appendLE(mProperties, x);
        ++mPropertyCount;
        return *this;
    }

    QByteArray mName;
    QByteArray mProperties;
    quint32 mPropertyCount = 0;
    bool mForceList = false;
    std::vector<std::unique_ptr<FbxNode>> mChildren;
};

// One "P" entry of a Properties70 list: name, type, label, flags; the caller adds the values.
FbxNode& prop(FbxNode& properties70, const char* name, const char* type, const char* label = "",
              const char* flags = "")
{
    return properties70.add("P").str(name).str(type).str(label).str(flags);
}

// "name\x00\x01Class": how binary FBX names an object.
QByteArray objectName(const QString& name, const char* cls)
{
    return name.toUtf8() + QByteArray("\x00\x01", 2) + cls;
}

// ---- The scene --------------------------------------------------------------------------

// FBX RotationOrder enum value for each of our orders (R = R(o[0])·R(o[1])·R(o[2])). FBX names
// the axes in the order they apply to a vector, so eEulerXYZ (0) is Rz·Ry·Rx.
int fbxRotationOrder(const RotationOrder& o)
{
    static constexpr std::array<RotationOrder, 6> kByFbxValue{{
        {2, 1, 0}, // 0 eEulerXYZ
        {1, 2, 0}, // 1 eEulerXZY
        {0, 2, 1}, // 2 eEulerYZX
        {2, 0, 1}, // 3 eEulerYXZ (BVH "Zrotation Xrotation Yrotation")
        {1, 0, 2}, // 4 eEulerZXY
        {0, 1, 2}, // 5 eEulerZYX (BVH "Xrotation Yrotation Zrotation")
    }};
    for (int i = 0; i < 6; ++i)
        if (kByFbxValue[size_t(i)] == o)
            return i;
    return 0; // unreachable for a permutation
}

// The joint's rotation axes in listed order (first occurrence), then the missing ones X, Y, Z.
RotationOrder eulerOrder(const Joint& joint)
{
    RotationOrder order{};
    int n = 0;
    bool used[3] = {false, false, false};
    for (Channel c : joint.channels) {
        if (isRotation(c) && !used[channelAxis(c)]) {
            used[channelAxis(c)] = true;
            order[size_t(n++)] = channelAxis(c);
        }
    }
    for (int a = 0; a < 3; ++a)
        if (!used[a])
            order[size_t(n++)] = a;
    return order;
}

// The standard FBX time mode whose rate is exactly 1 / frameTime, or 14 (custom). Only the
// integer rates: Assimp approximates the NTSC ones (29.9700262 for 30/1.001).
int timeMode(double fps)
{
    static constexpr std::array<std::pair<double, int>, 8> kModes{
        {{120, 1}, {100, 2}, {60, 3}, {50, 4}, {48, 5}, {30, 6}, {25, 10}, {24, 11}}};
    for (const auto& [rate, mode] : kModes)
        if (std::abs(fps - rate) <= 1e-9 * rate)
            return mode;
    return 14;
}

// Baked local transforms of one joint, one value per frame and axis (X, Y, Z).
struct JointCurves {
    RotationOrder order{};
    bool translated = false;
    std::array<std::vector<float>, 3> rotation;
    std::array<std::vector<float>, 3> translation;
    Eigen::Vector3d firstRotation = Eigen::Vector3d::Zero();    // frame 0, X Y Z, degrees
    Eigen::Vector3d firstTranslation = Eigen::Vector3d::Zero(); // frame 0, file units
};

std::vector<JointCurves> bakeCurves(const Clip& clip)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int frames = motion.frameCount();
    std::vector<JointCurves> curves(size_t(skeleton.jointCount()));
    std::vector<Eigen::Vector3d> previous(curves.size(), Eigen::Vector3d::Zero());
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& joint = skeleton.joint(j);
        JointCurves& c = curves[size_t(j)];
        c.order = eulerOrder(joint);
        c.translated = joint.parent < 0;
        for (Channel ch : joint.channels)
            c.translated = c.translated || isPosition(ch);
        for (int a = 0; a < 3; ++a) {
            c.rotation[size_t(a)].resize(size_t(frames));
            if (c.translated)
                c.translation[size_t(a)].resize(size_t(frames));
        }
        // Start the continuity from the file's own angles, so a joint already in its own order
        // keeps its numbers.
        for (int i = 0; i < 3; ++i) {
            for (size_t k = 0; k < joint.channels.size(); ++k) {
                const Channel ch = joint.channels[k];
                if (isRotation(ch) && channelAxis(ch) == c.order[size_t(i)]) {
                    previous[size_t(j)][i] = motion.value(0, skeleton.firstChannel(j) + int(k));
                    break;
                }
            }
        }
    }
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;
    for (int f = 0; f < frames; ++f) {
        const auto row = motion.frame(f);
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const Joint& joint = skeleton.joint(j);
            JointCurves& c = curves[size_t(j)];
            localTransform(joint, row.subspan(size_t(skeleton.firstChannel(j)), joint.channels.size()), rotation,
                           translation);
            const Eigen::Vector3d angles = matrixToEuler(c.order, rotation, previous[size_t(j)]);
            previous[size_t(j)] = angles;
            for (int i = 0; i < 3; ++i) {
                const int axis = c.order[size_t(i)];
                c.rotation[size_t(axis)][size_t(f)] = float(angles[i]);
                if (f == 0)
                    c.firstRotation[axis] = angles[i];
            }
            if (c.translated) {
                for (int a = 0; a < 3; ++a)
                    c.translation[size_t(a)][size_t(f)] = float(translation[a]);
                if (f == 0)
                    c.firstTranslation = translation;
            }
        }
    }
    return curves;
}

// Writes the document. Object ids are small fixed numbers (any unique non-zero int64 will do;
// 0 is the scene root), so the same clip always gives the same bytes.
class SceneWriter {
public:
    explicit SceneWriter(const Clip& clip) : mClip(clip) {}

    QByteArray bytes()
    {
        const Motion& motion = mClip.motion;
        const int frames = motion.frameCount();
        mFps = 1.0 / motion.frameTime();
        mStop = fbxKeyTime(frames - 1, motion.frameTime());
        mTake = mClip.name.isEmpty() ? QStringLiteral("Take 001") : mClip.name;
        mKeyTimes.resize(size_t(frames));
        for (int f = 0; f < frames; ++f)
            mKeyTimes[size_t(f)] = fbxKeyTime(f, motion.frameTime());
        mCurves = bakeCurves(mClip);

        FbxNode root("");
        header(root);
        globalSettings(root);
        documents(root);
        root.add("References");
        FbxNode& definitions = root.add("Definitions");
        FbxNode& objects = root.add("Objects");
        FbxNode& connections = root.add("Connections");
        skeleton(objects, connections);
        animation(objects, connections);
        takes(root);
        definitionsFor(definitions);

        static const QByteArray kMagic("Kaydara FBX Binary  \x00\x1a\x00", 23);
        QByteArray out = kMagic;
        appendLE<quint32>(out, 7400);
        root.encodeList(out);
        footer(out);
        return out;
    }

private:
    qint64 newId() { return mNextId++; }

    void header(FbxNode& root)
    {
        FbxNode& ext = root.add("FBXHeaderExtension");
        ext.add("FBXHeaderVersion").i32(1003);
        ext.add("FBXVersion").i32(7400);
        ext.add("EncryptionType").i32(0);
        // A fixed creation time keeps the output reproducible (crowd shards, golden files).
        FbxNode& stamp = ext.add("CreationTimeStamp");
        const std::array<std::pair<const char*, int>, 8> fields{
            {{"Version", 1000}, {"Year", 1970}, {"Month", 1}, {"Day", 1}, {"Hour", 0}, {"Minute", 0}, {"Second", 0}, {"Millisecond", 0}}};
        for (const auto& [name, value] : fields)
            stamp.add(name).i32(value);
        ext.add("Creator").str(kCreator);
        static const QByteArray kFileId("\x28\xb3\x2a\xeb\xb6\x24\xcc\xc2\xbf\xc8\xb0\x2a\xa9\x2b\xfc\xf1", 16);
        root.add("FileId").raw(kFileId);
        root.add("CreationTime").str("1970-01-01 00:00:00:000");
        root.add("Creator").str(kCreator);
    }

    void globalSettings(FbxNode& root)
    {
        FbxNode& settings = root.add("GlobalSettings");
        settings.add("Version").i32(1000);
        FbxNode& p = settings.add("Properties70");
        // The clip's axes when a profile set them, else Y up, front +Z, X right (the file's own
        // coordinates). FrontAxis is the way the character faces and CoordAxis = up × front, as
        // the FBX SDK and Blender's importer (fbx_utils.py RIGHT_HAND_AXES) read them.
        const ClipAxes declared = mClip.axes.value_or(ClipAxes{});
        const Eigen::Vector3d coord = declared.up.vector().cross(declared.forward.vector());
        const int coordAxis = std::abs(coord.x()) > 0.5 ? 0 : std::abs(coord.y()) > 0.5 ? 1 : 2;
        const std::array<std::pair<const char*, int>, 8> axes{{{"UpAxis", declared.up.axis},
                                                               {"UpAxisSign", declared.up.sign},
                                                               {"FrontAxis", declared.forward.axis},
                                                               {"FrontAxisSign", declared.forward.sign},
                                                               {"CoordAxis", coordAxis},
                                                               {"CoordAxisSign", coord[coordAxis] > 0 ? 1 : -1},
                                                               {"OriginalUpAxis", declared.up.axis},
                                                               {"OriginalUpAxisSign", declared.up.sign}}};
        for (const auto& [name, value] : axes)
            prop(p, name, "int", "Integer").i32(value);
        // Centimetres per file unit: the clip's units when known, else 1 (one file unit read as
        // one centimetre). Readers that honour units (Blender: × 0.01 into metres) scale
        // uniformly, those that do not (Assimp) keep the file's numbers.
        const double unit = mClip.metresPerUnit > 0.0 ? mClip.metresPerUnit * 100.0 : 1.0;
        prop(p, "UnitScaleFactor", "double", "Number").f64(unit);
        prop(p, "OriginalUnitScaleFactor", "double", "Number").f64(unit);
        prop(p, "AmbientColor", "ColorRGB", "Color").f64(0).f64(0).f64(0);
        prop(p, "DefaultCamera", "KString").str("Producer Perspective");
        prop(p, "TimeMode", "enum").i32(timeMode(mFps));
        prop(p, "TimeProtocol", "enum").i32(2);
        prop(p, "SnapOnFrameMode", "enum").i32(0);
        prop(p, "TimeSpanStart", "KTime", "Time").i64(0);
        prop(p, "TimeSpanStop", "KTime", "Time").i64(mStop);
        prop(p, "CustomFrameRate", "double", "Number").f64(mFps);
    }

    void documents(FbxNode& root)
    {
        FbxNode& docs = root.add("Documents");
        docs.add("Count").i32(1);
        FbxNode& doc = docs.add("Document").i64(newId()).str("Scene").str("Scene");
        FbxNode& p = doc.add("Properties70");
        prop(p, "SourceObject", "object");
        prop(p, "ActiveAnimStackName", "KString").str(mTake.toUtf8());
        doc.add("RootNode").i64(0);
    }

    void model(FbxNode& objects, FbxNode& connections, qint64 id, qint64 parent, const QString& name,
               const Eigen::Vector3d& offset, int rotationOrder, bool animated)
    {
        const qint64 attribute = newId();
        FbxNode& a = objects.add("NodeAttribute").i64(attribute).str(objectName(name, "NodeAttribute")).str("LimbNode");
        prop(a.add("Properties70"), "Size", "double", "Number").f64(100.0);
        a.add("TypeFlags").str("Skeleton");

        FbxNode& m = objects.add("Model").i64(id).str(objectName(name, "Model")).str("LimbNode");
        m.add("Version").i32(232);
        FbxNode& p = m.add("Properties70");
        prop(p, "RotationOrder", "enum").i32(rotationOrder);
        prop(p, "RotationActive", "bool").i32(1);
        prop(p, "InheritType", "enum").i32(1);
        prop(p, "DefaultAttributeIndex", "int", "Integer").i32(0);
        const char* flags = animated ? "A+" : "A";
        prop(p, "Lcl Translation", "Lcl Translation", "", flags).f64(offset.x()).f64(offset.y()).f64(offset.z());
        prop(p, "Lcl Rotation", "Lcl Rotation", "", flags).f64(0).f64(0).f64(0);
        prop(p, "Lcl Scaling", "Lcl Scaling", "", "A").f64(1).f64(1).f64(1);
        m.add("Shading").boolean(true);
        m.add("Culling").str("CullingOff");

        connections.add("C").str("OO").i64(attribute).i64(id);
        connections.add("C").str("OO").i64(id).i64(parent);
        ++mModels;
    }

    // The constant Null above the skeleton that carries the foot contacts as user properties.
    void armature(FbxNode& objects, FbxNode& connections, qint64 id, QSet<QString>& names)
    {
        QString name = QStringLiteral("Armature");
        while (names.contains(name))
            name += QLatin1Char('_');
        names.insert(name);
        const qint64 attribute = newId();
        objects.add("NodeAttribute").i64(attribute).str(objectName(name, "NodeAttribute")).str("Null").add("TypeFlags").str("Null");
        FbxNode& m = objects.add("Model").i64(id).str(objectName(name, "Model")).str("Null");
        m.add("Version").i32(232);
        FbxNode& p = m.add("Properties70");
        for (const FootContacts& c : mClip.contacts)
            prop(p, (QByteArrayLiteral("contacts_") + c.foot.toUtf8()).constData(), "KString", "", "U").str(contactSpansText(c.spans));
        m.add("Shading").boolean(true);
        m.add("Culling").str("CullingOff");
        connections.add("C").str("OO").i64(attribute).i64(id);
        connections.add("C").str("OO").i64(id).i64(0);
        ++mModels;
    }

    void skeleton(FbxNode& objects, FbxNode& connections)
    {
        const Skeleton& s = mClip.skeleton;
        QSet<QString> names;
        for (const Joint& j : s.joints())
            names.insert(j.name);
        qint64 top = 0; // the scene root
        if (!mClip.contacts.empty()) {
            top = newId();
            armature(objects, connections, top, names);
        }
        mModelIds.resize(size_t(s.jointCount()));
        for (int j = 0; j < s.jointCount(); ++j) {
            const Joint& joint = s.joint(j);
            const qint64 id = newId();
            mModelIds[size_t(j)] = id;
            const qint64 parent = joint.parent < 0 ? top : mModelIds[size_t(joint.parent)];
            // The rest pose stands at the origin (the root's T curve places it): Blender builds
            // its bones in single precision, and a rest pose thousands of units from the origin
            // turns its near-zero-length bones (joints at their parent's place) by up to a
            // degree — 1e-3 of the body height on Blender's own CMU export read back.
            const Eigen::Vector3d rest = joint.parent < 0 ? Eigen::Vector3d::Zero() : joint.offset;
            model(objects, connections, id, parent, joint.name, rest, fbxRotationOrder(mCurves[size_t(j)].order), true);
            if (joint.endSite) {
                QString end = joint.name + QStringLiteral("_end");
                while (names.contains(end))
                    end += QLatin1Char('_');
                names.insert(end);
                model(objects, connections, newId(), id, end, *joint.endSite, 0, false);
            }
        }
    }

    void curveNode(FbxNode& objects, FbxNode& connections, qint64 layer, qint64 model, const char* name,
                   const char* property, const std::array<std::vector<float>, 3>& values,
                   const Eigen::Vector3d& first)
    {
        static const char* const kAxes[3] = {"d|X", "d|Y", "d|Z"};
        const qint64 node = newId();
        FbxNode& n = objects.add("AnimationCurveNode").i64(node).str(objectName(QString::fromLatin1(name), "AnimCurveNode")).str("");
        FbxNode& p = n.add("Properties70");
        for (int a = 0; a < 3; ++a)
            prop(p, kAxes[a], "Number", "", "A").f64(first[a]);
        connections.add("C").str("OO").i64(node).i64(layer);
        connections.add("C").str("OP").i64(node).i64(model).str(property);
        ++mCurveNodes;
        for (int a = 0; a < 3; ++a) {
            const qint64 curve = newId();
            FbxNode& c = objects.add("AnimationCurve").i64(curve).str(objectName(QString(), "AnimCurve")).str("");
            c.add("Default").f64(first[a]);
            c.add("KeyVer").i32(4008);
            c.add("KeyTime").i64Array(mKeyTimes);
            c.add("KeyValueFloat").f32Array(values[size_t(a)]);
            // Linear interpolation with the tangent bits the FBX SDK and Blender write alongside
            // (0x4 linear | 0x100 auto | 0x2000 time-independent | 0x4000 clamp progressive), and
            // the matching attribute data; one attribute shared by every key.
            c.add("KeyAttrFlags").i32Array({0x6104});
            c.add("KeyAttrDataFloat").f32Array({0.0f, 0.0f, 9.419963346924634e-30f, 0.0f});
            c.add("KeyAttrRefCount").i32Array({qint32(mKeyTimes.size())});
            connections.add("C").str("OP").i64(curve).i64(node).str(kAxes[a]);
            ++mCurveCount;
        }
    }

    void animation(FbxNode& objects, FbxNode& connections)
    {
        const qint64 stack = newId(), layer = newId();
        FbxNode& s = objects.add("AnimationStack").i64(stack).str(objectName(mTake, "AnimStack")).str("");
        FbxNode& p = s.add("Properties70");
        for (const char* name : {"LocalStart", "ReferenceStart"})
            prop(p, name, "KTime", "Time").i64(0);
        for (const char* name : {"LocalStop", "ReferenceStop"})
            prop(p, name, "KTime", "Time").i64(mStop);
        // Layer named like the stack: Blender then names the action "<armature>|<take>".
        objects.add("AnimationLayer").i64(layer).str(objectName(mTake, "AnimLayer")).str("").withList();
        connections.add("C").str("OO").i64(layer).i64(stack);
        for (size_t j = 0; j < mCurves.size(); ++j) {
            const JointCurves& c = mCurves[j];
            if (c.translated)
                curveNode(objects, connections, layer, mModelIds[j], "T", "Lcl Translation", c.translation, c.firstTranslation);
            curveNode(objects, connections, layer, mModelIds[j], "R", "Lcl Rotation", c.rotation, c.firstRotation);
        }
    }

    void takes(FbxNode& root)
    {
        FbxNode& t = root.add("Takes");
        t.add("Current").str(mTake.toUtf8());
        FbxNode& take = t.add("Take").str(mTake.toUtf8());
        take.add("FileName").str(mTake.toUtf8() + ".tak");
        take.add("LocalTime").i64(0).i64(mStop);
        take.add("ReferenceTime").i64(0).i64(mStop);
    }

    void definitionsFor(FbxNode& d)
    {
        const std::array<std::pair<const char*, int>, 7> types{{{"GlobalSettings", 1},
                                                                {"Model", mModels},
                                                                {"NodeAttribute", mModels},
                                                                {"AnimationStack", 1},
                                                                {"AnimationLayer", 1},
                                                                {"AnimationCurveNode", mCurveNodes},
                                                                {"AnimationCurve", mCurveCount}}};
        int total = 0;
        for (const auto& [name, count] : types)
            total += count;
        d.add("Version").i32(100);
        d.add("Count").i32(total);
        for (const auto& [name, count] : types)
            d.add("ObjectType").str(name).add("Count").i32(count);
    }

    // The footer Blender and the FBX SDK write: an id, padding to 16 bytes, the version,
    // 120 zero bytes and a fixed 16-byte magic.
    static void footer(QByteArray& out)
    {
        out.append(QByteArray("\xfa\xbc\xab\x09\xd0\xc8\xd4\x66\xb1\x76\xfb\x83\x1c\xf7\x26\x7e", 16));
        out.append(QByteArray(4, '\0'));
        const qsizetype pad = 16 - out.size() % 16;
        out.append(QByteArray(pad, '\0'));
        appendLE<quint32>(out, 7400);
        out.append(QByteArray(120, '\0'));
        out.append(QByteArray("\xf8\x5a\x8c\x6a\xde\xf5\xd9\x7e\xec\xe9\x0c\xe3\x75\x8f\x29\x0b", 16));
    }

    static constexpr const char* kCreator = "MotionEvo FBX writer";

    const Clip& mClip;
    double mFps = 30.0;
    qint64 mStop = 0;
    QString mTake;
    std::vector<qint64> mKeyTimes;
    std::vector<JointCurves> mCurves;
    std::vector<qint64> mModelIds;
    qint64 mNextId = 1000;
    int mModels = 0, mCurveNodes = 0, mCurveCount = 0;
};

} // namespace

Status writeFbx(QIODevice& device, const Clip& clip, const QString& fileName)
{
    if (Status s = clip.validate(); !s)
        return Error{fileName, 0, QStringLiteral("cannot write FBX: %1").arg(s.error().message)};
    const QByteArray bytes = SceneWriter(clip).bytes();
    if (bytes.size() > qsizetype(std::numeric_limits<quint32>::max()))
        return Error{fileName, 0, QStringLiteral("the clip needs %1 bytes of FBX, more than FBX 7.4's 4 GiB limit")
                                      .arg(bytes.size())};
    if (device.write(bytes) != bytes.size())
        return Error{fileName, 0, QStringLiteral("cannot write: %1").arg(device.errorString())};
    return Ok{};
}

} // namespace evo
