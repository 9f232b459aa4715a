// The .motionevo project file: an exact round trip, a committed v1 file that must keep
// loading, and one exact error for each way a file can be wrong.

#include "libevo/io/projectfile.h"

#include "libevo/io/bvhformat.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/sessionfile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <functional>
#include <optional>
#include <limits>

#ifdef Q_OS_UNIX
#include <csignal>
#include <sys/resource.h>
#endif

using namespace evo;

namespace {

const QString kBad = QStringLiteral("bad.motionevo");

QString fixturePath()
{
    return QStringLiteral(EVO_TEST_DATA "/projects/v1_walk.motionevo");
}

QByteArray readAll(const QString& path)
{
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << qPrintable(path);
    return file.readAll();
}

void setAttribute(Deformer& d, const QString& name, double value)
{
    const qsizetype i = attributeNames(d).indexOf(name);
    ASSERT_GE(i, 0) << qPrintable(name);
    attributeValues(d)[size_t(i)] = value;
}

double attribute(const Deformer& d, const QString& name)
{
    const qsizetype i = attributeNames(d).indexOf(name);
    EXPECT_GE(i, 0) << qPrintable(name);
    return i < 0 ? std::nan("") : attributeValues(d)[size_t(i)];
}

// A gene on an attribute, defaulting to the attribute's value (as validateSearchSpace wants).
Gene gene(const SearchSpace& space, const QString& name, int deformer, const QString& attributeName,
          double minimum, double maximum)
{
    return {name, deformer, attributeName, minimum, maximum, attribute(space.deformers[size_t(deformer)], attributeName)};
}

// The walk sample with one deformer of each kind, non-identity attributes and four genes.
// This is also what tests/data/projects/v1_walk.motionevo was written from.
Project walkProject()
{
    Project project;
    auto loaded = readMotionFile(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"));
    if (!loaded) {
        ADD_FAILURE() << qPrintable(loaded.error().toString());
        return project;
    }
    project.input = loaded.value().clip;
    const Clip& clip = project.input;

    // The lattice's value box per channel: the channel's range in the data, padded by 10°.
    std::vector<LatticeChannel> latticeChannels;
    for (const char* joint : {"LeftArm", "LeftForeArm"}) {
        const ChannelRef ref{QString::fromLatin1(joint), Channel::Yrotation}; // the arm swing
        const int ch = resolveChannel(clip.skeleton, ref).value();
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int f = 0; f < clip.motion.frameCount(); ++f) {
            lo = std::min(lo, clip.motion.value(f, ch));
            hi = std::max(hi, clip.motion.value(f, ch));
        }
        latticeChannels.push_back({ref, lo - 10.0, hi + 10.0});
    }
    Deformer lattice = LatticeDeformer::create(QStringLiteral("arms"), latticeChannels, 4.0, 27.0, 5, 3);
    setAttribute(lattice, QStringLiteral("offset"), 0.1234567890123);
    setAttribute(lattice, QStringLiteral("scale"), 1.0 / 3.0 + 1.0);
    setAttribute(lattice, QStringLiteral("t2"), -0.75);
    setAttribute(lattice, QStringLiteral("p1_2"), 0.1);
    setAttribute(lattice, QStringLiteral("p2_0"), -2.718281828459045e-7);
    setAttribute(lattice, QStringLiteral("p3_1"), 123456.78901234567);

    const int hipsY = resolveChannel(clip.skeleton, {QStringLiteral("Hips"), Channel::Yposition}).value();
    double mean = 0.0;
    for (int f = 0; f < clip.motion.frameCount(); ++f)
        mean += clip.motion.value(f, hipsY) / clip.motion.frameCount();
    Deformer scaleOffset = ScaleOffsetDeformer::create(
        QStringLiteral("bob"), {{{QStringLiteral("Hips"), Channel::Yposition}, mean},
                                {{QStringLiteral("Spine"), Channel::Xrotation}, 0.0}});
    setAttribute(scaleOffset, QStringLiteral("Hips.Yposition.s"), 0.8);

    DisplacementDeformer displacement = DisplacementDeformer::create(
        QStringLiteral("sway"),
        {{QStringLiteral("Spine"), Channel::Zrotation}, {QStringLiteral("Chest"), Channel::Zrotation},
         {QStringLiteral("Neck"), Channel::Zrotation}},
        2);
    displacement.maskedJoints = {QStringLiteral("Neck")};
    displacement.pins = {{{QStringLiteral("Spine"), Channel::Zrotation}, 16, 1.5}};
    Deformer displacementDeformer = displacement;
    setAttribute(displacementDeformer, QStringLiteral("Spine.Zrotation.a1"), 2.5);
    setAttribute(displacementDeformer, QStringLiteral("Chest.Zrotation.b2"), -0.0625);

    project.space.deformers = {lattice, scaleOffset, displacementDeformer};
    const SearchSpace& s = project.space;
    project.space.genes = {
        gene(s, QStringLiteral("arm offset"), 0, QStringLiteral("offset"), -0.5, 0.5),
        gene(s, QStringLiteral("arm scale"), 0, QStringLiteral("scale"), 0.5, 2.0),
        gene(s, QStringLiteral("bob"), 1, QStringLiteral("Hips.Yposition.o"), -5.0, 5.0),
        gene(s, QStringLiteral("sway"), 2, QStringLiteral("Spine.Zrotation.a1"), -10.0, 10.0),
    };
    // Settings of a shape no version reads as an evolution (kept as they are, see
    // Project::unreadEvolution), as the version 1 fixture was written with.
    project.unreadEvolution.settings = QJsonObject{
        {QStringLiteral("population"), 12},
        {QStringLiteral("filters"), QJsonArray{QStringLiteral("balance"), QStringLiteral("collision")}},
        {QStringLiteral("seed"), 42},
        {QStringLiteral("mutation"), QJsonObject{{QStringLiteral("rate"), 0.15}, {QStringLiteral("sigma"), 0.3333333333333333}}}};
    project.unreadEvolution.history = QJsonObject{{QStringLiteral("generations"), QJsonArray{}}};
    project.unreadEvolution.library = QJsonObject{{QStringLiteral("kept"), QJsonArray{QJsonValue(QJsonArray{0.25, -1.5, 3.0, 0.0})}}};
    return project;
}

// The fixture as a JSON object, for the error cases to break one thing each.
QJsonObject fixtureJson()
{
    return QJsonDocument::fromJson(readAll(fixturePath())).object();
}

QByteArray toText(const QJsonObject& o)
{
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

// `node` with the value at `path` (object keys and array indices) replaced by `value`, or
// removed when `value` is nullopt.
QJsonValue replaced(const QJsonValue& node, const QList<QVariant>& path, const std::optional<QJsonValue>& value,
                    qsizetype at = 0)
{
    const bool last = at + 1 == path.size();
    if (path[at].typeId() == QMetaType::Int) {
        QJsonArray a = node.toArray();
        const int i = path[at].toInt();
        if (last && !value)
            a.removeAt(i);
        else
            a[i] = last ? *value : replaced(a[i], path, value, at + 1);
        return a;
    }
    QJsonObject o = node.toObject();
    const QString key = path[at].toString();
    if (last && !value)
        o.remove(key);
    else
        o[key] = last ? *value : replaced(o[key], path, value, at + 1);
    return o;
}

// The fixture with the value at `path` set to `value`.
QByteArray with(const QList<QVariant>& path, const QJsonValue& value)
{
    return toText(replaced(fixtureJson(), path, value).toObject());
}

// The fixture without the value at `path`.
QByteArray without(const QList<QVariant>& path)
{
    return toText(replaced(fixtureJson(), path, std::nullopt).toObject());
}

QString errorOf(const Result<Project>& r)
{
    return r ? QStringLiteral("(no error)") : r.error().toString();
}

} // namespace

TEST(ProjectFile, RoundTripIsExact)
{
    const Project project = walkProject();
    ASSERT_TRUE(validateSearchSpace(project.space, project.input));
    const QByteArray text = writeProject(project);
    auto back = readProject(text, QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(back) << qPrintable(back.error().toString());
    EXPECT_TRUE(back.value() == project);
    // Spelled out, so a failure says which part differs.
    EXPECT_TRUE(back->input == project.input);
    EXPECT_EQ(back->input.name, QStringLiteral("walk"));
    EXPECT_TRUE(back->space.deformers == project.space.deformers);
    EXPECT_TRUE(back->space.genes == project.space.genes);
    EXPECT_TRUE(back->evolution == project.evolution);
    EXPECT_TRUE(back->unreadEvolution == project.unreadEvolution);
    EXPECT_EQ(back->evolutionProblem, QStringLiteral("settings.ga: missing; expected an object"));
    // Bit for bit, not just ==.
    EXPECT_EQ(std::bit_cast<quint64>(attribute(back->space.deformers[0], QStringLiteral("offset"))),
              std::bit_cast<quint64>(0.1234567890123));
    // Written again, the text is the same.
    EXPECT_EQ(writeProject(back.value()), text);
}

TEST(ProjectFile, LayoutIsReadable)
{
    const QJsonObject root = QJsonDocument::fromJson(writeProject(walkProject())).object();
    EXPECT_EQ(root[QStringLiteral("format")].toString(), QStringLiteral("motionevo-project"));
    EXPECT_EQ(root[QStringLiteral("version")].toInt(), 2);
    EXPECT_TRUE(root[QStringLiteral("clip")][QStringLiteral("bvh")].toString().startsWith(QStringLiteral("HIERARCHY\n")));
    const QJsonObject lattice = root[QStringLiteral("searchSpace")][QStringLiteral("deformers")][0].toObject();
    EXPECT_EQ(lattice[QStringLiteral("kind")].toString(), QStringLiteral("lattice"));
    EXPECT_EQ(lattice[QStringLiteral("channels")][1][QStringLiteral("channel")].toString(), QStringLiteral("LeftForeArm.Yrotation"));
    EXPECT_EQ(lattice[QStringLiteral("columns")].toInt(), 5);
    EXPECT_EQ(lattice[QStringLiteral("attributes")].toObject().size(), 15);
    EXPECT_EQ(lattice[QStringLiteral("attributes")][QStringLiteral("offset")].toDouble(), 0.1234567890123);
    EXPECT_EQ(lattice[QStringLiteral("attributes")][QStringLiteral("t1")].toDouble(), 0.0);
    const QJsonObject displacement = root[QStringLiteral("searchSpace")][QStringLiteral("deformers")][2].toObject();
    EXPECT_EQ(displacement[QStringLiteral("kind")].toString(), QStringLiteral("displacement"));
    EXPECT_EQ(displacement[QStringLiteral("channels")][2].toString(), QStringLiteral("Neck.Zrotation"));
    EXPECT_EQ(displacement[QStringLiteral("maskedJoints")], QJsonValue(QJsonArray{QStringLiteral("Neck")}));
    EXPECT_EQ(displacement[QStringLiteral("pins")][0].toObject(),
              (QJsonObject{{QStringLiteral("channel"), QStringLiteral("Spine.Zrotation")},
                           {QStringLiteral("frame"), 16},
                           {QStringLiteral("value"), 1.5}}));
    EXPECT_EQ(displacement[QStringLiteral("attributes")][QStringLiteral("Spine.Zrotation.a1")].toDouble(), 2.5);
    EXPECT_EQ(root[QStringLiteral("searchSpace")][QStringLiteral("genes")][3].toObject(),
              (QJsonObject{{QStringLiteral("name"), QStringLiteral("sway")},
                           {QStringLiteral("deformer"), 2},
                           {QStringLiteral("attribute"), QStringLiteral("Spine.Zrotation.a1")},
                           {QStringLiteral("min"), -10.0},
                           {QStringLiteral("max"), 10.0},
                           {QStringLiteral("default"), 2.5}}));
}

// Units, factors, links and the tempo deformer are optional keys: written only when they
// differ from the old meaning, read back exactly, and absent keys read as no unit, factor 1.
TEST(ProjectFile, GeneUnitsLinksAndTempoRoundTrip)
{
    Project project = walkProject();
    const int tempo = int(project.space.deformers.size());
    project.space.deformers.emplace_back(TempoDeformer::create(QStringLiteral("tempo")));
    Gene degrees{QStringLiteral("arm pitch"), 0, QStringLiteral("p2_0"), -20, 20, 0, QStringLiteral("°"), 0.0123};
    degrees.links = {{0, QStringLiteral("p2_1"), 0.0123}, {0, QStringLiteral("p2_2"), -0.0456}};
    project.space.genes.push_back(degrees);
    project.space.genes.push_back({QStringLiteral("tempo"), tempo, QStringLiteral("tempo"), 80, 125, 100, QStringLiteral("%"), 0.01});
    ASSERT_TRUE(validateSearchSpace(project.space, project.input).ok());
    const QByteArray text = writeProject(project);
    const QJsonObject root = QJsonDocument::fromJson(text).object();
    EXPECT_EQ(root[QStringLiteral("version")].toInt(), kProjectVersion); // optional keys: no version of their own
    EXPECT_EQ(root[QStringLiteral("searchSpace")][QStringLiteral("deformers")][tempo].toObject(),
              (QJsonObject{{QStringLiteral("kind"), QStringLiteral("tempo")},
                           {QStringLiteral("name"), QStringLiteral("tempo")},
                           {QStringLiteral("attributes"), QJsonObject{{QStringLiteral("tempo"), 1.0}}}}));
    const QJsonArray genes = root[QStringLiteral("searchSpace")][QStringLiteral("genes")].toArray();
    EXPECT_FALSE(genes[0].toObject().contains(QStringLiteral("unit"))); // old genes are written as before
    EXPECT_FALSE(genes[0].toObject().contains(QStringLiteral("factor")));
    EXPECT_EQ(genes[4][QStringLiteral("unit")].toString(), QStringLiteral("°"));
    EXPECT_EQ(genes[4][QStringLiteral("factor")].toDouble(), 0.0123);
    EXPECT_EQ(genes[4][QStringLiteral("links")][1].toObject(),
              (QJsonObject{{QStringLiteral("deformer"), 0},
                           {QStringLiteral("attribute"), QStringLiteral("p2_2")},
                           {QStringLiteral("factor"), -0.0456}}));
    auto back = readProject(text, QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(back) << qPrintable(back.error().toString());
    EXPECT_TRUE(back->space == project.space);
    EXPECT_EQ(writeProject(back.value()), text);
}

// Qt 6 writes JSON doubles in shortest round-trip form; the project relies on it.
TEST(ProjectFile, JsonNumbersRoundTripBitForBit)
{
    const double values[] = {0.1, 1.0 / 3.0, 0.1234567890123, -2.718281828459045e-7, 123456.78901234567,
                             1e-300, 5e-324, std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                             9007199254740993.0, 4503599627370497.5, 1e21, 1e22, 0.0, 1.0};
    QJsonArray array;
    for (double v : values)
        array.append(v);
    const QByteArray text = QJsonDocument(array).toJson(QJsonDocument::Indented);
    const QJsonArray back = QJsonDocument::fromJson(text).array();
    ASSERT_EQ(back.size(), qsizetype(std::size(values)));
    for (size_t i = 0; i < std::size(values); ++i) {
        EXPECT_EQ(std::bit_cast<quint64>(back[qsizetype(i)].toDouble()), std::bit_cast<quint64>(values[i]))
            << "value " << values[i] << " written as " << text.constData();
    }
}

TEST(ProjectFile, ExtremeAttributeValuesRoundTrip)
{
    Project project = walkProject();
    setAttribute(project.space.deformers[0], QStringLiteral("p1_0"), 5e-324);
    setAttribute(project.space.deformers[0], QStringLiteral("p1_1"), std::numeric_limits<double>::max());
    setAttribute(project.space.deformers[0], QStringLiteral("p2_2"), -1e-300);
    auto back = readProject(writeProject(project), QStringLiteral("x.motionevo"));
    ASSERT_TRUE(back) << qPrintable(back.error().toString());
    EXPECT_TRUE(back.value() == project);
}

TEST(ProjectFile, SettingsHistoryLibraryKeptAndOptional)
{
    const Project project = walkProject();
    auto back = readProject(writeProject(project), QStringLiteral("x.motionevo"));
    ASSERT_TRUE(back) << qPrintable(back.error().toString());
    // Objects no version reads as an evolution are kept as they are (Project::unreadEvolution).
    EXPECT_EQ(std::as_const(back->unreadEvolution.settings)[QStringLiteral("mutation")][QStringLiteral("sigma")].toDouble(),
              0.3333333333333333);
    EXPECT_EQ(std::as_const(back->unreadEvolution.settings)[QStringLiteral("filters")][1].toString(), QStringLiteral("collision"));
    EXPECT_EQ(std::as_const(back->unreadEvolution.library)[QStringLiteral("kept")][0][1].toDouble(), -1.5);

    QJsonObject root = QJsonDocument::fromJson(writeProject(project)).object();
    root.remove(QStringLiteral("settings"));
    root.remove(QStringLiteral("history"));
    root.remove(QStringLiteral("library"));
    root[QStringLiteral("someFutureKey")] = QJsonArray{1, 2, 3}; // ignored
    auto bare = readProject(toText(root), QStringLiteral("x.motionevo"));
    ASSERT_TRUE(bare) << qPrintable(bare.error().toString());
    EXPECT_TRUE(bare->evolution.empty());
    EXPECT_TRUE(bare->unreadEvolution.empty());
    EXPECT_EQ(bare->evolutionProblem, QString());
    EXPECT_TRUE(bare->space == project.space);
}

// A file written by version 1 must keep loading (tests/data/projects/v1_walk.motionevo was
// written once from walkProject() and is committed as data; never regenerate it).
TEST(ProjectFile, V1FixtureLoads)
{
    auto loaded = loadProject(fixturePath());
    ASSERT_TRUE(loaded) << qPrintable(loaded.error().toString());
    const Project& p = loaded.value();
    EXPECT_EQ(p.input.name, QStringLiteral("walk"));
    EXPECT_EQ(p.input.skeleton.jointCount(), 21);
    EXPECT_EQ(p.input.skeleton.channelCount(), 66);
    EXPECT_EQ(p.input.motion.frameCount(), 32);
    EXPECT_NEAR(p.input.motion.frameTime(), 0.0333333, 1e-12);
    ASSERT_EQ(p.space.deformers.size(), 3u);
    ASSERT_EQ(p.space.genes.size(), 4u);
    EXPECT_EQ(deformerKind(p.space.deformers[0]), QStringLiteral("lattice"));
    EXPECT_EQ(deformerKind(p.space.deformers[1]), QStringLiteral("scaleOffset"));
    EXPECT_EQ(deformerKind(p.space.deformers[2]), QStringLiteral("displacement"));
    EXPECT_EQ(attribute(p.space.deformers[0], QStringLiteral("offset")), 0.1234567890123);
    EXPECT_EQ(attribute(p.space.deformers[0], QStringLiteral("p3_1")), 123456.78901234567);
    const auto& lattice = std::get<LatticeDeformer>(p.space.deformers[0]);
    EXPECT_EQ(lattice.columns, 5);
    EXPECT_EQ(lattice.rows, 3);
    EXPECT_EQ(lattice.startFrame, 4.0);
    EXPECT_EQ(lattice.endFrame, 27.0);
    EXPECT_EQ(lattice.channels[1].ref, (ChannelRef{QStringLiteral("LeftForeArm"), Channel::Yrotation}));
    EXPECT_EQ(lattice.channels[0].minValue, -19.972804 - 10.0); // LeftArm.Yrotation's lowest, padded
    EXPECT_EQ(lattice.channels[1].maxValue, -10.037296 + 10.0);
    const auto& displacement = std::get<DisplacementDeformer>(p.space.deformers[2]);
    EXPECT_EQ(displacement.harmonics, 2);
    EXPECT_EQ(displacement.maskedJoints, QStringList{QStringLiteral("Neck")});
    ASSERT_EQ(displacement.pins.size(), 1u);
    EXPECT_EQ(displacement.pins[0].frame, 16);
    EXPECT_EQ(displacement.pins[0].value, 1.5);
    for (const Gene& g : p.space.genes) { // saved before units: the old meaning
        EXPECT_EQ(g.unit, QString());
        EXPECT_EQ(g.factor, 1.0);
        EXPECT_TRUE(g.links.empty());
    }
    EXPECT_EQ(p.space.genes[1].name, QStringLiteral("arm scale"));
    EXPECT_EQ(p.space.genes[1].defaultValue, 1.0 / 3.0 + 1.0);
    EXPECT_EQ(p.space.genes[3].deformer, 2);
    // Its early settings are no evolution state: kept as they are, with the reason.
    EXPECT_TRUE(p.evolution.empty());
    EXPECT_EQ(p.unreadEvolution.settings[QStringLiteral("population")].toInt(), 12);
    EXPECT_EQ(p.evolutionProblem, QStringLiteral("settings.ga: missing; expected an object"));
}

// A version 1 project with an evolution in it (tests/data/projects/v1_session.motionevo, written
// by the version 1 code: two generations of 6 and a library entry). Its tolerances were absolute
// sums in file units; they are replaced by the clip's defaults in cm, cm³ and cm/s with a
// warning, its history's scores are judged again, and history and library load as they were.
TEST(ProjectFile, V1SessionLoads)
{
    auto loaded = loadProject(QStringLiteral(EVO_TEST_DATA "/projects/v1_session.motionevo"));
    ASSERT_TRUE(loaded) << qPrintable(loaded.error().toString());
    const Project& p = loaded.value();
    EXPECT_EQ(p.version, 1);
    // As written by version 1: balance 168 (5.25 cm × 32 frames), collision 135.35.
    ASSERT_TRUE(p.evolution.settings.has_value()) << qPrintable(p.evolutionProblem);
    EXPECT_EQ(p.evolution.settings->filters.balance.tolerance, 168.0);
    QStringList warnings;
    auto opened = openSession(p, 1, &warnings);
    ASSERT_TRUE(opened) << qPrintable(opened.error().toString());
    const EvolutionSession& session = opened.value();
    ASSERT_EQ(warnings.size(), 1);
    EXPECT_TRUE(warnings[0].startsWith(QStringLiteral("a version 1 project: its filter tolerances"))) << qPrintable(warnings[0]);
    EXPECT_TRUE(warnings[0].contains(QStringLiteral("balance 3 cm, self-collision 50 cm³, foot skate 10 cm/s")))
        << qPrintable(warnings[0]);
    EXPECT_EQ(session.filters.balance.tolerance, 3.0);
    EXPECT_EQ(session.filters.collision.tolerance, 50.0);
    EXPECT_EQ(session.filters.skate.tolerance, 10.0);
    EXPECT_TRUE(session.filters.balance.enabled); // switches and the rest are kept
    EXPECT_TRUE(session.filters.collision.enabled);
    EXPECT_FALSE(session.filters.skate.enabled);
    EXPECT_EQ(session.filters.balance.contactHeight, 8.75);
    // Saved before the foot lock existed: bred without it, so it stays off (new sessions: on).
    EXPECT_FALSE(session.filters.footLock);

    ASSERT_EQ(session.generations().size(), 2u);
    EXPECT_EQ(session.current(), 1);
    const Generation& g = session.generations()[1];
    EXPECT_EQ(g.parentGeneration, 0);
    ASSERT_EQ(g.individuals.size(), 6u);
    EXPECT_EQ(g.filters.balance.tolerance, 3.0);
    EXPECT_EQ(g.filters.collision.tolerance, 50.0);
    EXPECT_FALSE(g.filters.footLock);
    const Individual& first = g.individuals[0];
    EXPECT_EQ(first.genome[0], 0.870138881617672); // genomes load bit for bit
    EXPECT_EQ(first.parents, (std::vector<int>{1, 0}));
    EXPECT_EQ(first.tries, 1);
    EXPECT_FALSE(first.bestEffort);
    // Version 1 recorded balance 114.99 (file units summed over frames); now what the child adds
    // over the input, in cm, as the evaluator judges it.
    const FilterScores again = session.evaluator().evaluate(first.genome, g.filters).scores;
    EXPECT_EQ(first.scores, again);
    EXPECT_LT(first.scores.balance, 20.0);
    EXPECT_GE(first.scores.balance, 0.0);

    ASSERT_EQ(session.library().size(), 1u);
    const LibraryEntry& entry = session.library()[0];
    EXPECT_EQ(entry.name, QStringLiteral("input walk"));
    EXPECT_EQ(entry.tags, (QStringList{QStringLiteral("neutral"), QStringLiteral("v1")}));
    EXPECT_EQ(entry.genome, session.evaluator().phenotyper().space().defaultGenome());
    EXPECT_EQ(entry.motion.values(), p.input.motion.values());

    // Saved again it is a version 2 project that opens without a warning.
    Project saved = p;
    storeSession(session, saved);
    auto reread = readProject(writeProject(saved), QStringLiteral("saved.motionevo"));
    ASSERT_TRUE(reread);
    EXPECT_EQ(reread->version, 2);
    QStringList none;
    auto reopened = openSession(reread.value(), 1, &none);
    ASSERT_TRUE(reopened);
    EXPECT_TRUE(none.isEmpty());
    EXPECT_EQ(reopened->filters.balance.tolerance, 3.0);
    EXPECT_EQ(reopened->generations()[1].individuals[0].scores, first.scores);
}

namespace {

struct BadCase {
    const char* label;
    QByteArray text;
    QString error;
};

std::vector<BadCase> badCases()
{
    const QByteArray fixture = readAll(fixturePath());
    const QString p = QStringLiteral("bad.motionevo: ");
    const QList<QVariant> lattice{QStringLiteral("searchSpace"), QStringLiteral("deformers"), 0};
    auto in = [](QList<QVariant> base, std::initializer_list<QVariant> more) {
        for (const QVariant& v : more)
            base.append(v);
        return base;
    };
    const QList<QVariant> gene0{QStringLiteral("searchSpace"), QStringLiteral("genes"), 0};
    const QByteArray brokenBvh = with({QStringLiteral("clip"), QStringLiteral("bvh")},
                                      fixtureJson().value(QStringLiteral("clip"))[QStringLiteral("bvh")].toString().replace(
                                          QStringLiteral("Zrotation Xrotation Yrotation\n"), QStringLiteral("Zrotation Xrot Yrotation\n")));
    return {
        {"first half of the fixture", fixture.left(fixture.size() / 2),
         QStringLiteral("bad.motionevo:3: invalid JSON: unterminated string")},
        {"a trailing comma", "{\n  \"format\": \"motionevo-project\",\n  \"version\": 1,\n}\n",
         QStringLiteral("bad.motionevo:4: invalid JSON: object is missing after a comma")},
        {"empty file", "", QStringLiteral("bad.motionevo:1: invalid JSON: illegal value")},
        {"an array", "[]", p + QStringLiteral("not a MotionEvo project (expected \"format\": \"motionevo-project\")")},
        {"another format", R"({"format": "other"})",
         p + QStringLiteral("not a MotionEvo project (expected \"format\": \"motionevo-project\")")},
        {"no format", without({QStringLiteral("format")}),
         p + QStringLiteral("not a MotionEvo project (expected \"format\": \"motionevo-project\")")},
        {"newer version", with({QStringLiteral("version")}, 3),
         p + QStringLiteral("made by a newer MotionEvo (project version 3); this build reads project versions 1 to 2")},
        {"version 0", with({QStringLiteral("version")}, 0),
         p + QStringLiteral("version: 0 is not a project version; this build reads project versions 1 to 2")},
        {"version -1", with({QStringLiteral("version")}, -1),
         p + QStringLiteral("version: -1 is not a project version; this build reads project versions 1 to 2")},
        {"version as text", with({QStringLiteral("version")}, QStringLiteral("1")),
         p + QStringLiteral("version: expected an integer, found a string")},
        {"fractional version", with({QStringLiteral("version")}, 1.5), p + QStringLiteral("version: expected an integer, found 1.5")},
        {"huge version", with({QStringLiteral("version")}, 1e300),
         p + QStringLiteral("version: expected an integer from -2147483648 to 2147483647, found 1e+300")},
        {"no version", without({QStringLiteral("version")}), p + QStringLiteral("version: missing; expected an integer")},
        {"no clip", without({QStringLiteral("clip")}), p + QStringLiteral("clip: missing; expected an object")},
        {"clip bvh a number", with({QStringLiteral("clip"), QStringLiteral("bvh")}, 7),
         p + QStringLiteral("clip.bvh: expected a string, found 7")},
        {"broken embedded BVH", brokenBvh,
         p
             + QStringLiteral("embedded clip: BVH line 5: expected a channel name (Xposition, Yposition, Zposition, Xrotation, "
                              "Yrotation or "
                              "Zrotation), found "
                              "\"Xrot\"")},
        {"no searchSpace", without({QStringLiteral("searchSpace")}), p + QStringLiteral("searchSpace: missing; expected an object")},
        {"deformers an object", with({QStringLiteral("searchSpace"), QStringLiteral("deformers")}, QJsonObject{}),
         p + QStringLiteral("searchSpace.deformers: expected an array, found an object")},
        {"columns as text", with(in(lattice, {QStringLiteral("columns")}), QStringLiteral("x")),
         p + QStringLiteral("searchSpace.deformers[0].columns: expected an integer, found a string")},
        {"1000 columns", with(in(lattice, {QStringLiteral("columns")}), 1000),
         p + QStringLiteral("searchSpace.deformers[0].columns: expected an integer from 2 to 64, found 1000")},
        {"negative columns", with(in(lattice, {QStringLiteral("columns")}), -3),
         p + QStringLiteral("searchSpace.deformers[0].columns: expected an integer from 2 to 64, found -3")},
        {"one row", with(in(lattice, {QStringLiteral("rows")}), 1),
         p + QStringLiteral("searchSpace.deformers[0].rows: expected an integer from 2 to 64, found 1")},
        {"17 harmonics", with({QStringLiteral("searchSpace"), QStringLiteral("deformers"), 2, QStringLiteral("harmonics")}, 17),
         p + QStringLiteral("searchSpace.deformers[2].harmonics: expected an integer from 0 to 16, found 17")},
        {"no endFrame", without(in(lattice, {QStringLiteral("endFrame")})),
         p + QStringLiteral("searchSpace.deformers[0].endFrame: missing; expected a number")},
        {"unknown kind",
         with({QStringLiteral("searchSpace"), QStringLiteral("deformers"), 1, QStringLiteral("kind")}, QStringLiteral("twist")),
         p
             + QStringLiteral("searchSpace.deformers[1].kind: unknown deformer kind \"twist\"; expected lattice, scaleOffset, "
                              "displacement, "
                              "tempo or mirror")},
        {"bad channel label",
         with(in(lattice, {QStringLiteral("channels"), 1, QStringLiteral("channel")}), QStringLiteral("LeftForeArm.Xrot")),
         p
             + QStringLiteral("searchSpace.deformers[0].channels[1].channel: \"LeftForeArm.Xrot\" is not a channel label; "
                              "expected "
                              "\"Joint.Xrotation\" or "
                              "similar")},
        {"channel label without a joint",
         with({QStringLiteral("searchSpace"), QStringLiteral("deformers"), 2, QStringLiteral("channels"), 0}, QStringLiteral("Zrotation")),
         p
             + QStringLiteral("searchSpace.deformers[2].channels[0]: \"Zrotation\" is not a channel label; "
                              "expected \"Joint.Xrotation\" or similar")},
        {"unknown attribute", with(in(lattice, {QStringLiteral("attributes"), QStringLiteral("squash")}), 1.0),
         p + QStringLiteral("searchSpace.deformers[0].attributes: deformer \"arms\" has no attribute \"squash\"")},
        {"missing attribute", without(in(lattice, {QStringLiteral("attributes"), QStringLiteral("t1")})),
         p + QStringLiteral("searchSpace.deformers[0].attributes: attribute \"t1\" of deformer \"arms\" is missing")},
        {"attribute as text", with(in(lattice, {QStringLiteral("attributes"), QStringLiteral("scale")}), QStringLiteral("big")),
         p + QStringLiteral("searchSpace.deformers[0].attributes.scale: expected a number, found a string")},
        {"a pin on a fractional frame",
         with({QStringLiteral("searchSpace"), QStringLiteral("deformers"), 2, QStringLiteral("pins"), 0, QStringLiteral("frame")}, 16.5),
         p + QStringLiteral("searchSpace.deformers[2].pins[0].frame: expected an integer, found 16.5")},
        {"gene on an unknown attribute", with(in(gene0, {QStringLiteral("attribute")}), QStringLiteral("squash")),
         p + QStringLiteral("searchSpace.genes[0].attribute: deformer 0 (\"arms\") has no attribute \"squash\"")},
        {"gene on deformer 7", with(in(gene0, {QStringLiteral("deformer")}), 7),
         p + QStringLiteral("searchSpace.genes[0].deformer: expected an integer from 0 to 2, found 7")},
        {"gene without default", without(in(gene0, {QStringLiteral("default")})),
         p + QStringLiteral("searchSpace.genes[0].default: missing; expected a number")},
        {"settings an array", with({QStringLiteral("settings")}, QJsonArray{}),
         p + QStringLiteral("settings: expected an object, found an array")},
        {"lattice on a missing joint",
         with(in(lattice, {QStringLiteral("channels"), 0, QStringLiteral("channel")}), QStringLiteral("Tail.Xrotation")),
         p + QStringLiteral("search space: deformer 0 (\"arms\"): the skeleton has no joint \"Tail\"")},
    };
}

} // namespace

TEST(ProjectFile, ErrorsAreExact)
{
    for (const BadCase& c : badCases()) {
        SCOPED_TRACE(c.label);
        EXPECT_EQ(errorOf(readProject(c.text, kBad)), c.error);
    }
}

TEST(ProjectFile, GeneDefaultOutsideRangeIsASearchSpaceError)
{
    const QByteArray text = with({QStringLiteral("searchSpace"), QStringLiteral("genes"), 0, QStringLiteral("default")}, 0.75);
    const QString error = errorOf(readProject(text, kBad));
    EXPECT_TRUE(error.startsWith(QStringLiteral("bad.motionevo: search space: gene 0 (\"arm offset\")")))
        << qPrintable(error);
}

// Every value in the file replaced by a value of another JSON type gives an error naming
// exactly that value's path (and never a crash or a silently accepted file).
TEST(ProjectFile, EveryWrongTypeNamesItsPath)
{
    const QJsonObject root = fixtureJson();
    const QJsonValue others[] = {
        QJsonValue(QJsonValue::Null),    QJsonValue(true),          QJsonValue(3.5),
        QJsonValue(QStringLiteral("x")), QJsonValue(QJsonArray{1}), QJsonValue(QJsonObject{{QStringLiteral("a"), 1}})};
    int checked = 0;
    std::function<void(const QJsonValue&, const QString&, const QList<QVariant>&)> visit =
        [&](const QJsonValue& value, const QString& path, const QList<QVariant>& keys) {
            // "format" has its own message; inside settings, history and library anything goes.
            const QString top = keys.isEmpty() ? QString() : keys[0].toString();
            if (top == QStringLiteral("format")
                || (keys.size() > 1
                    && QStringList{QStringLiteral("settings"), QStringLiteral("history"), QStringLiteral("library")}.contains(top)))
                return;
            if (!keys.isEmpty()) {
                for (const QJsonValue& other : others) {
                    if (other.type() == value.type() || (value.isDouble() && other.isDouble()))
                        continue;
                    const QString error = errorOf(readProject(with(keys, other), kBad));
                    EXPECT_TRUE(error.startsWith(QStringLiteral("bad.motionevo: %1: expected ").arg(path)))
                        << qPrintable(path) << " → " << qPrintable(error);
                    ++checked;
                }
            }
            if (value.isObject()) {
                const QJsonObject o = value.toObject();
                for (auto it = o.begin(); it != o.end(); ++it)
                    visit(it.value(), path.isEmpty() ? it.key() : path + QLatin1Char('.') + it.key(), keys + QList<QVariant>{it.key()});
            } else if (value.isArray()) {
                const QJsonArray a = value.toArray();
                for (qsizetype i = 0; i < a.size(); ++i)
                    visit(a[i], QStringLiteral("%1[%2]").arg(path).arg(i), keys + QList<QVariant>{int(i)});
            }
        };
    visit(root, QString(), {});
    EXPECT_GT(checked, 300);
}

TEST(ProjectFile, NoPrefixOfTheFixtureCrashes)
{
    const QByteArray fixture = readAll(fixturePath());
    // Every proper prefix short of the closing brace is invalid JSON.
    const qsizetype end = fixture.lastIndexOf('}');
    for (qsizetype n = 0; n < end; n += 61) {
        const QString error = errorOf(readProject(fixture.left(n), kBad));
        EXPECT_TRUE(error.startsWith(QStringLiteral("bad.motionevo:"))) << n;
        EXPECT_TRUE(error.contains(QStringLiteral(": invalid JSON: "))) << n << ": " << qPrintable(error);
    }
}

TEST(ProjectFile, SaveAndLoad)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    const Project project = walkProject();
    ASSERT_TRUE(saveProject(path, project));
    auto back = loadProject(path);
    ASSERT_TRUE(back) << qPrintable(back.error().toString());
    EXPECT_TRUE(back.value() == project);
    EXPECT_EQ(readAll(path), writeProject(project));
    // Saving again replaces the file.
    Project changed = project;
    changed.unreadEvolution.settings[QStringLiteral("seed")] = 7;
    ASSERT_TRUE(saveProject(path, changed));
    EXPECT_EQ(loadProject(path)->unreadEvolution.settings[QStringLiteral("seed")].toInt(), 7);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("walk.motionevo")});
}

TEST(ProjectFile, LoadMissingFileNamesThePath)
{
    const QString path = QStringLiteral(EVO_TEST_DATA "/projects/no_such.motionevo");
    EXPECT_EQ(errorOf(loadProject(path)), path + QStringLiteral(": cannot open: No such file or directory"));
}

TEST(ProjectFile, SaveIntoMissingDirectoryNamesThePath)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("missing/walk.motionevo"));
    const Status s = saveProject(path, walkProject());
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.error().toString().startsWith(path + QStringLiteral(": cannot open for writing: ")))
        << qPrintable(s.error().toString());
    EXPECT_FALSE(QFileInfo::exists(path));
}

// The target is a directory (which fails even as root): the directory and its contents
// stay, and no temporary file is left beside it.
TEST(ProjectFile, SaveOverADirectoryLeavesNoTrace)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(QDir().mkpath(path + QStringLiteral("/inside")));
    const Status s = saveProject(path, walkProject());
    ASSERT_FALSE(s);
    EXPECT_TRUE(s.error().toString().startsWith(path + QStringLiteral(": cannot open for writing: ")))
        << qPrintable(s.error().toString());
    EXPECT_TRUE(QFileInfo(path).isDir());
    EXPECT_TRUE(QFileInfo(path + QStringLiteral("/inside")).isDir());
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
              QStringList{QStringLiteral("walk.motionevo")});
}

#ifdef Q_OS_UNIX
// A write that fails part-way (the file size limit, which binds root too): the previous
// project is untouched and no temporary file is left.
TEST(ProjectFile, FailedWriteKeepsThePreviousFile)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    Project small = walkProject();
    small.space.genes.clear();
    small.space.deformers.resize(1);
    ASSERT_TRUE(saveProject(path, small));
    const QByteArray before = readAll(path);

    Project big = walkProject();
    big.unreadEvolution.library[QStringLiteral("padding")] = QString(200000, QLatin1Char('x'));
    ASSERT_GT(writeProject(big).size(), before.size() + 100000);

    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit limited = old;
    limited.rlim_cur = rlim_t(before.size() + 1000);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
    const Status s = saveProject(path, big);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);

    ASSERT_FALSE(s);
    EXPECT_TRUE(s.error().toString().startsWith(path + QStringLiteral(": cannot write: ")))
        << qPrintable(s.error().toString());
    EXPECT_EQ(readAll(path), before);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
              QStringList{QStringLiteral("walk.motionevo")});
}
#endif
