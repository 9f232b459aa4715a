// Collada export: the structure of what Assimp writes from our scene, i.e. what Blender's
// importer needs (JOINT nodes and a skin controller listing every joint and End Site, inverse
// bind matrices of the rest pose), key times in seconds, one matrix channel per joint, and the
// names we refuse. Read back by our importer and by Blender: test_collada_interop.

#include "libevo/io/colladawriter.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace evo;

namespace {

// A parsed XML element: enough of a DOM for the checks below (QtXml is not a dependency).
struct Element {
    QString name;
    QXmlStreamAttributes attributes;
    QString text;
    std::vector<std::unique_ptr<Element>> children;

    QString attr(const char* key) const { return attributes.value(QLatin1String(key)).toString(); }
    // Every descendant (depth first, document order) with this tag name.
    void findAll(const QString& tag, std::vector<const Element*>& out) const
    {
        for (const auto& c : children) {
            if (c->name == tag)
                out.push_back(c.get());
            c->findAll(tag, out);
        }
    }
    std::vector<const Element*> all(const char* tag) const
    {
        std::vector<const Element*> out;
        findAll(QString::fromLatin1(tag), out);
        return out;
    }
    const Element* child(const char* tag) const
    {
        for (const auto& c : children)
            if (c->name == QLatin1String(tag))
                return c.get();
        return nullptr;
    }
    std::vector<double> numbers() const
    {
        std::vector<double> out;
        for (const QString& s : text.split(QLatin1Char(' '), Qt::SkipEmptyParts))
            out.push_back(s.toDouble());
        return out;
    }
};

std::unique_ptr<Element> parse(const QByteArray& xml)
{
    QXmlStreamReader reader(xml);
    auto root = std::make_unique<Element>();
    std::vector<Element*> open{root.get()};
    while (!reader.atEnd()) {
        switch (reader.readNext()) {
        case QXmlStreamReader::StartElement: {
            auto e = std::make_unique<Element>();
            e->name = reader.name().toString();
            e->attributes = reader.attributes();
            Element* raw = e.get();
            open.back()->children.push_back(std::move(e));
            open.push_back(raw);
            break;
        }
        case QXmlStreamReader::EndElement: open.pop_back(); break;
        case QXmlStreamReader::Characters: open.back()->text += reader.text(); break;
        default: break;
        }
    }
    EXPECT_FALSE(reader.hasError()) << reader.errorString().toStdString();
    return root;
}

QByteArray written(const Clip& clip)
{
    QBuffer device;
    device.open(QIODevice::WriteOnly);
    const Status s = writeCollada(device, clip, QStringLiteral("out.dae"));
    EXPECT_TRUE(s.ok()) << s.error().toString().toStdString();
    return device.data();
}

// Hips (root, 1 up) moves and turns; Chest turns and has an End Site; Twist sits 1e-5 from
// the hips (under 1e-4 of the skeleton's size), with an End Site 0.5 down.
Clip smallClip()
{
    Clip clip;
    clip.name = QStringLiteral("small");
    clip.skeleton.addJoint({QStringLiteral("Hips"), -1, Eigen::Vector3d(0, 1, 0),
                            {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation,
                             Channel::Xrotation, Channel::Yrotation},
                            std::nullopt});
    clip.skeleton.addJoint({QStringLiteral("Chest"), 0, Eigen::Vector3d(0, 0.5, 0.1),
                            {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}, Eigen::Vector3d(0, 0.3, 0)});
    clip.skeleton.addJoint({QStringLiteral("Twist"), 0, Eigen::Vector3d(1e-5, 0, 0),
                            {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}, Eigen::Vector3d(0, -0.5, 0)});
    const int frames = 7;
    clip.motion = Motion(clip.skeleton.channelCount(), frames, 1.0 / 120.0);
    for (int f = 0; f < frames; ++f) {
        clip.motion.setValue(f, 0, 0.1 * f);
        clip.motion.setValue(f, 1, 1.0);
        clip.motion.setValue(f, 4, 15.0 * f);
        clip.motion.setValue(f, 7, -10.0 * f);
        clip.motion.setValue(f, 11, 5.0 * f);
    }
    return clip;
}

} // namespace

TEST(ColladaFormat, OwnsTheDaeExtensionAndWrites)
{
    const MotionFormat* format = formatForPath(QStringLiteral("a.DAE"));
    ASSERT_NE(format, nullptr);
    EXPECT_EQ(format->name(), QStringLiteral("Collada"));
    EXPECT_TRUE(format->canWrite());
}

TEST(ColladaWriter, JointsSkinAndKeysAreWhatReadersNeed)
{
    const Clip clip = smallClip();
    const auto doc = parse(written(clip));
    const Element* collada = doc->child("COLLADA");
    ASSERT_NE(collada, nullptr);
    EXPECT_EQ(collada->attr("version"), QStringLiteral("1.4.1"));
    EXPECT_EQ(collada->child("asset")->child("up_axis")->text, QStringLiteral("Y_UP"));
    EXPECT_EQ(collada->child("asset")->child("unit")->attr("meter"), QStringLiteral("1"));

    // Nodes, in document order: the joints and End Sites (JOINT), then the anchor (a NODE
    // instancing the skin controller). Rest = the offsets, except the root's (at the origin) and
    // Twist's (shorter than 1e-4 of the skeleton's size: zero, its keys carry it).
    const auto nodes = collada->child("library_visual_scenes")->all("node");
    ASSERT_EQ(nodes.size(), 6u);
    const char* names[] = {"Hips", "Chest", "Chest_end", "Twist", "Twist_end", "small_anchor"};
    const Eigen::Vector3d rest[] = {{0, 0, 0}, {0, 0.5, 0.1}, {0, 0.3, 0}, {0, 0, 0}, {0, -0.5, 0}, {0, 0, 0}};
    for (size_t n = 0; n < 6; ++n) {
        EXPECT_EQ(nodes[n]->attr("name"), QString::fromLatin1(names[n]));
        EXPECT_EQ(nodes[n]->attr("type"), QLatin1String(n < 5 ? "JOINT" : "NODE")) << names[n];
        const std::vector<double> m = nodes[n]->child("matrix")->numbers(); // row-major
        ASSERT_EQ(m.size(), 16u);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(m[size_t(4 * i + 3)], rest[n][i], 1e-7) << names[n];
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(m[size_t(4 * i + k)], i == k ? 1.0 : 0.0) << "rest rotation is identity";
        }
    }
    ASSERT_NE(nodes[5]->child("instance_controller"), nullptr);

    // The skin: every joint and End Site, bound at that rest pose (inverse = -world rest position).
    const auto controllers = collada->all("controller");
    ASSERT_EQ(controllers.size(), 1u);
    const auto sources = controllers[0]->all("source");
    ASSERT_GE(sources.size(), 2u);
    EXPECT_EQ(sources[0]->child("Name_array")->text.split(QLatin1Char(' '), Qt::SkipEmptyParts),
              (QStringList{QStringLiteral("Hips"), QStringLiteral("Chest"), QStringLiteral("Twist"),
                           QStringLiteral("Chest_end"), QStringLiteral("Twist_end")}));
    const std::vector<double> bind = sources[1]->child("float_array")->numbers();
    ASSERT_EQ(bind.size(), 5u * 16u);
    const Eigen::Vector3d world[] = {{0, 0, 0}, {0, 0.5, 0.1}, {0, 0, 0}, {0, 0.8, 0.1}, {0, -0.5, 0}};
    for (size_t b = 0; b < 5; ++b)
        for (int i = 0; i < 3; ++i)
            EXPECT_NEAR(bind[16 * b + size_t(4 * i + 3)], -world[b][i], 1e-6) << "bone " << b << " row " << i;

    // The animation: one matrix channel per joint, one key per frame at k / 120 s, LINEAR, the
    // exact local transform of that frame (Twist's 1e-5 too).
    const auto& animations = collada->child("library_animations")->children;
    ASSERT_EQ(animations.size(), 1u);
    EXPECT_EQ(animations[0]->attr("name"), QStringLiteral("small"));
    const auto channels = animations[0]->all("channel");
    ASSERT_EQ(channels.size(), 3u);
    const auto arrays = animations[0]->all("source");
    ASSERT_EQ(arrays.size(), 9u); // input, output, interpolation per joint
    const int frames = clip.motion.frameCount();
    for (int j = 0; j < 3; ++j) {
        const Joint& joint = clip.skeleton.joint(j);
        EXPECT_EQ(channels[size_t(j)]->attr("target"), joint.name + QStringLiteral("/matrix"));
        const std::vector<double> times = arrays[size_t(3 * j)]->child("float_array")->numbers();
        ASSERT_EQ(int(times.size()), frames);
        for (int k = 0; k < frames; ++k)
            EXPECT_EQ(float(times[size_t(k)]), float(k / 120.0)) << "key " << k << ": seconds, as a float";
        const std::vector<double> matrices = arrays[size_t(3 * j + 1)]->child("float_array")->numbers();
        ASSERT_EQ(int(matrices.size()), 16 * frames);
        for (int k = 0; k < frames; ++k) {
            Eigen::Matrix3d r;
            Eigen::Vector3d t;
            localTransform(joint, clip.motion.frame(k).subspan(size_t(clip.skeleton.firstChannel(j)), joint.channels.size()), r, t);
            for (int i = 0; i < 3; ++i) {
                EXPECT_NEAR(matrices[size_t(16 * k + 4 * i + 3)], t[i], 1e-6 * std::max(1.0, std::abs(t[i])))
                    << joint.name.toStdString() << " key " << k;
                for (int c = 0; c < 3; ++c)
                    EXPECT_NEAR(matrices[size_t(16 * k + 4 * i + c)], r(i, c), 1e-6) << joint.name.toStdString() << " key " << k;
            }
        }
        EXPECT_EQ(arrays[size_t(3 * j + 2)]->child("Name_array")->text.split(QLatin1Char(' '), Qt::SkipEmptyParts),
                  QStringList(frames, QStringLiteral("LINEAR")));
    }
    const std::vector<double> twist = arrays[7]->child("float_array")->numbers();
    EXPECT_NEAR(twist[3], 1e-5, 1e-11) << "Twist's first key keeps its offset";
}

TEST(ColladaWriter, ReadsBackExactlyThroughOurImporter)
{
    // Twist's 1e-5 offset is not in the rest pose but in its keys: it reads back as a joint 1e-5
    // from the hips; the take name comes back as written (Assimp's "small_small" undone).
    const Clip clip = smallClip();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("small.dae"));
    ASSERT_TRUE(writeMotionFile(path, clip).ok());
    const LoadedClip back = test::loadOrFail(path);
    EXPECT_EQ(back.clip.name, QStringLiteral("small"));
    EXPECT_EQ(back.takes, QStringList{QStringLiteral("small")});
    ASSERT_EQ(back.clip.skeleton.jointCount(), 3);
    ASSERT_EQ(back.clip.motion.frameCount(), clip.motion.frameCount());
    EXPECT_NEAR(back.clip.motion.frameTime(), 1.0 / 120.0, 1e-9);
    const Poses a = computePoses(clip, true), b = computePoses(back.clip, true);
    for (int f = 0; f < a.frameCount; ++f) {
        for (int j = 0; j < 3; ++j) {
            EXPECT_LT((a.position(f, j) - b.position(f, j)).norm(), 1e-6) << "frame " << f << " joint " << j;
            const size_t i = size_t(f) * 3 + size_t(j);
            if (j > 0)
                EXPECT_LT((a.endSites[i] - b.endSites[i]).norm(), 1e-6) << "frame " << f << " End Site of joint " << j;
        }
        EXPECT_NEAR((b.position(f, 2) - b.position(f, 0)).norm(), 1e-5, 1e-9) << "frame " << f;
    }
}

TEST(ColladaWriter, RefusesWhatItCannotWriteFaithfully)
{
    QBuffer device;
    device.open(QIODevice::WriteOnly);
    const Status invalid = writeCollada(device, Clip{}, QStringLiteral("empty.dae"));
    ASSERT_FALSE(invalid.ok());
    EXPECT_EQ(invalid.error().file, QStringLiteral("empty.dae"));

    // Assimp derives ids from names byte by byte through an ASCII table.
    Clip accented = smallClip();
    accented.skeleton = {};
    Clip base = smallClip();
    for (Joint joint : base.skeleton.joints()) {
        if (joint.name == QLatin1String("Chest"))
            joint.name = QStringLiteral("Brustkörper");
        accented.skeleton.addJoint(joint);
    }
    const Status ascii = writeCollada(device, accented, QStringLiteral("a.dae"));
    ASSERT_FALSE(ascii.ok());
    EXPECT_TRUE(ascii.error().message.contains(QStringLiteral("Brustkörper"))) << ascii.error().message.toStdString();

    // "1Hip" becomes the id "_1Hip" (an XML id starts with a letter or '_'), which "_1Hip" has:
    // the second joint's animation would target the first.
    Clip colliding = smallClip();
    colliding.skeleton = {};
    for (Joint joint : base.skeleton.joints()) {
        joint.name = joint.parent < 0 ? QStringLiteral("_1Hip") : QStringLiteral("1Hip");
        colliding.skeleton.addJoint(joint);
    }
    const Status collision = writeCollada(device, colliding, QStringLiteral("c.dae"));
    ASSERT_FALSE(collision.ok());
    EXPECT_TRUE(collision.error().message.contains(QStringLiteral("collides"))) << collision.error().message.toStdString();
    EXPECT_TRUE(device.data().isEmpty()) << "nothing written on error";

    Clip far = smallClip();
    far.motion.setValue(3, 1, 1e39); // Hips' Yposition at frame 3: no float holds it
    const Status large = writeCollada(device, far, QStringLiteral("f.dae"));
    ASSERT_FALSE(large.ok());
    EXPECT_EQ(large.error().message,
              QStringLiteral("joint \"Hips\", frame 3: its position is too large for Collada's 32-bit floats"));
    EXPECT_TRUE(device.data().isEmpty()) << "nothing written on error";

    QBuffer closed; // not open: every write fails
    const Status failed = writeCollada(closed, smallClip(), QStringLiteral("closed.dae"));
    ASSERT_FALSE(failed.ok());
    EXPECT_EQ(failed.error().file, QStringLiteral("closed.dae"));
}
