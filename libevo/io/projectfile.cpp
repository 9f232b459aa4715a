#include "libevo/io/projectfile.h"

#include "libevo/io/atomicsave.h"
#include "libevo/io/bvhformat.h"
#include "libevo/io/jsonreader.h"
#include "libevo/io/sessionfile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace evo {

namespace {

const QString kFormat = QStringLiteral("motionevo-project");

// Grid and harmonic limits checked before they size anything (the deformers themselves
// only need ≥ 2 and ≥ 0; the upper bounds keep a hostile file from asking for gigabytes).
constexpr int kMaxLatticeSize = 64;
constexpr int kMaxHarmonics = 16;

// ---------------------------------------------------------------------------------------
// Writing

// The input clip: its name, its BVH text and, when the file it came from said, its units.
QJsonObject clipJson(const Clip& clip)
{
    QJsonObject o{{QStringLiteral("name"), clip.name}, {QStringLiteral("bvh"), QString::fromUtf8(writeBvh(clip))}};
    if (clip.metresPerUnit > 0.0)
        o[QStringLiteral("metresPerUnit")] = clip.metresPerUnit;
    return o;
}

QJsonObject attributesJson(const QStringList& names, const std::vector<double>& values)
{
    QJsonObject o;
    for (qsizetype i = 0; i < names.size() && size_t(i) < values.size(); ++i)
        o[names[i]] = values[size_t(i)];
    return o;
}

QJsonObject deformerJson(const LatticeDeformer& d)
{
    QJsonArray channels;
    for (const LatticeChannel& c : d.channels)
        channels.append(QJsonObject{
            {QStringLiteral("channel"), c.ref.label()}, {QStringLiteral("min"), c.minValue}, {QStringLiteral("max"), c.maxValue}});
    return {{QStringLiteral("kind"), QStringLiteral("lattice")},
            {QStringLiteral("name"), d.name},
            {QStringLiteral("channels"), channels},
            {QStringLiteral("startFrame"), d.startFrame},
            {QStringLiteral("endFrame"), d.endFrame},
            {QStringLiteral("columns"), d.columns},
            {QStringLiteral("rows"), d.rows},
            {QStringLiteral("attributes"), attributesJson(d.attributeNames(), d.attributes)}};
}

QJsonObject deformerJson(const ScaleOffsetDeformer& d)
{
    QJsonArray channels;
    for (const ScaleOffsetChannel& c : d.channels)
        channels.append(QJsonObject{{QStringLiteral("channel"), c.ref.label()}, {QStringLiteral("pivot"), c.pivot}});
    return {{QStringLiteral("kind"), QStringLiteral("scaleOffset")},
            {QStringLiteral("name"), d.name},
            {QStringLiteral("channels"), channels},
            {QStringLiteral("attributes"), attributesJson(d.attributeNames(), d.attributes)}};
}

QJsonObject deformerJson(const DisplacementDeformer& d)
{
    QJsonArray channels;
    for (const ChannelRef& c : d.channels)
        channels.append(c.label());
    QJsonArray pins;
    for (const Pin& p : d.pins)
        pins.append(QJsonObject{
            {QStringLiteral("channel"), p.ref.label()}, {QStringLiteral("frame"), p.frame}, {QStringLiteral("value"), p.value}});
    return {{QStringLiteral("kind"), QStringLiteral("displacement")},
            {QStringLiteral("name"), d.name},
            {QStringLiteral("channels"), channels},
            {QStringLiteral("harmonics"), d.harmonics},
            {QStringLiteral("maskedJoints"), QJsonArray::fromStringList(d.maskedJoints)},
            {QStringLiteral("pins"), pins},
            {QStringLiteral("attributes"), attributesJson(d.attributeNames(), d.attributes)}};
}

QJsonObject deformerJson(const TempoDeformer& d)
{
    return {{QStringLiteral("kind"), QStringLiteral("tempo")},
            {QStringLiteral("name"), d.name},
            {QStringLiteral("attributes"), attributesJson(d.attributeNames(), d.attributes)}};
}

QJsonObject deformerJson(const MirrorDeformer& d)
{
    return {{QStringLiteral("kind"), QStringLiteral("mirror")},
            {QStringLiteral("name"), d.name},
            {QStringLiteral("attributes"), attributesJson(d.attributeNames(), d.attributes)}};
}

// "unit", "factor" and "links" are optional keys (absent: no unit, factor 1, no links), so
// files without them keep their meaning and files with them need no new version.
QJsonObject geneJson(const Gene& g)
{
    QJsonObject o{{QStringLiteral("name"), g.name},           {QStringLiteral("deformer"), g.deformer},
                  {QStringLiteral("attribute"), g.attribute}, {QStringLiteral("min"), g.minimum},
                  {QStringLiteral("max"), g.maximum},         {QStringLiteral("default"), g.defaultValue}};
    if (!g.unit.isEmpty())
        o[QStringLiteral("unit")] = g.unit;
    if (g.factor != 1.0)
        o[QStringLiteral("factor")] = g.factor;
    if (!g.links.empty()) {
        QJsonArray links;
        for (const GeneLink& l : g.links)
            links.append(QJsonObject{{QStringLiteral("deformer"), l.deformer},
                                     {QStringLiteral("attribute"), l.attribute},
                                     {QStringLiteral("factor"), l.factor}});
        o[QStringLiteral("links")] = links;
    }
    return o;
}

// ---------------------------------------------------------------------------------------
// Reading

// The project file's own values on top of the generic reader.
class ProjectReader : public JsonReader {
public:
    using JsonReader::JsonReader;

    ChannelRef channel(const QJsonValue& v, const QString& path)
    {
        const QString label = string(v, path);
        if (failed())
            return {};
        const auto ref = parseChannelLabel(label);
        if (!ref) {
            fail(path, QStringLiteral("\"%1\" is not a channel label; expected \"Joint.Xrotation\" or similar")
                           .arg(label));
            return {};
        }
        return *ref;
    }

    // Fills `values` in `names` order from an object keyed by name; every name must be
    // there and nothing else.
    void attributes(const QJsonValue& v, const QString& path, const QString& deformer, const QStringList& names,
                    std::vector<double>& values)
    {
        const QJsonObject o = object(v, path);
        if (failed())
            return;
        const QSet<QString> known(names.begin(), names.end());
        for (auto it = o.begin(); it != o.end(); ++it) {
            if (!known.contains(it.key())) {
                fail(path, QStringLiteral("deformer \"%1\" has no attribute \"%2\"").arg(deformer, it.key()));
                return;
            }
        }
        values.assign(size_t(names.size()), 0.0);
        for (qsizetype i = 0; i < names.size(); ++i) {
            const QJsonValue value = o.value(names[i]);
            if (value.isUndefined()) {
                fail(path, QStringLiteral("attribute \"%1\" of deformer \"%2\" is missing").arg(names[i], deformer));
                return;
            }
            values[size_t(i)] = number(value, member(path, names[i]));
            if (failed())
                return;
        }
    }

};

LatticeDeformer readLattice(ProjectReader& in, const QJsonObject& o, const QString& path, QString name)
{
    LatticeDeformer d;
    d.name = std::move(name);
    const QJsonArray channels = in.array(o[QStringLiteral("channels")], member(path, "channels"));
    for (qsizetype i = 0; i < channels.size() && !in.failed(); ++i) {
        const QString at = element(member(path, "channels"), i);
        const QJsonObject c = in.object(channels[i], at);
        LatticeChannel channel;
        channel.ref = in.channel(c[QStringLiteral("channel")], member(at, "channel"));
        channel.minValue = in.number(c[QStringLiteral("min")], member(at, "min"));
        channel.maxValue = in.number(c[QStringLiteral("max")], member(at, "max"));
        d.channels.push_back(channel);
    }
    d.startFrame = in.number(o[QStringLiteral("startFrame")], member(path, "startFrame"));
    d.endFrame = in.number(o[QStringLiteral("endFrame")], member(path, "endFrame"));
    d.columns = in.integer(o[QStringLiteral("columns")], member(path, "columns"), 2, kMaxLatticeSize);
    d.rows = in.integer(o[QStringLiteral("rows")], member(path, "rows"), 2, kMaxLatticeSize);
    if (!in.failed())
        in.attributes(o[QStringLiteral("attributes")], member(path, "attributes"), d.name, d.attributeNames(), d.attributes);
    return d;
}

ScaleOffsetDeformer readScaleOffset(ProjectReader& in, const QJsonObject& o, const QString& path, QString name)
{
    ScaleOffsetDeformer d;
    d.name = std::move(name);
    const QJsonArray channels = in.array(o[QStringLiteral("channels")], member(path, "channels"));
    for (qsizetype i = 0; i < channels.size() && !in.failed(); ++i) {
        const QString at = element(member(path, "channels"), i);
        const QJsonObject c = in.object(channels[i], at);
        ScaleOffsetChannel channel;
        channel.ref = in.channel(c[QStringLiteral("channel")], member(at, "channel"));
        channel.pivot = in.number(c[QStringLiteral("pivot")], member(at, "pivot"));
        d.channels.push_back(channel);
    }
    if (!in.failed())
        in.attributes(o[QStringLiteral("attributes")], member(path, "attributes"), d.name, d.attributeNames(), d.attributes);
    return d;
}

DisplacementDeformer readDisplacement(ProjectReader& in, const QJsonObject& o, const QString& path, QString name)
{
    DisplacementDeformer d;
    d.name = std::move(name);
    const QJsonArray channels = in.array(o[QStringLiteral("channels")], member(path, "channels"));
    for (qsizetype i = 0; i < channels.size() && !in.failed(); ++i)
        d.channels.push_back(in.channel(channels[i], element(member(path, "channels"), i)));
    d.harmonics = in.integer(o[QStringLiteral("harmonics")], member(path, "harmonics"), 0, kMaxHarmonics);
    const QJsonArray masked = in.array(o[QStringLiteral("maskedJoints")], member(path, "maskedJoints"));
    for (qsizetype i = 0; i < masked.size() && !in.failed(); ++i)
        d.maskedJoints.append(in.string(masked[i], element(member(path, "maskedJoints"), i)));
    const QJsonArray pins = in.array(o[QStringLiteral("pins")], member(path, "pins"));
    for (qsizetype i = 0; i < pins.size() && !in.failed(); ++i) {
        const QString at = element(member(path, "pins"), i);
        const QJsonObject p = in.object(pins[i], at);
        Pin pin;
        pin.ref = in.channel(p[QStringLiteral("channel")], member(at, "channel"));
        pin.frame = in.integer(p[QStringLiteral("frame")], member(at, "frame"));
        pin.value = in.number(p[QStringLiteral("value")], member(at, "value"));
        d.pins.push_back(pin);
    }
    if (!in.failed())
        in.attributes(o[QStringLiteral("attributes")], member(path, "attributes"), d.name, d.attributeNames(), d.attributes);
    return d;
}

std::optional<Deformer> readDeformer(ProjectReader& in, const QJsonValue& v, const QString& path)
{
    const QJsonObject o = in.object(v, path);
    const QString kind = in.string(o[QStringLiteral("kind")], member(path, "kind"));
    const QString name = in.string(o[QStringLiteral("name")], member(path, "name"));
    if (in.failed())
        return std::nullopt;
    if (kind == QLatin1StringView("lattice"))
        return readLattice(in, o, path, name);
    if (kind == QLatin1StringView("scaleOffset"))
        return readScaleOffset(in, o, path, name);
    if (kind == QLatin1StringView("displacement"))
        return readDisplacement(in, o, path, name);
    if (kind == QLatin1StringView("tempo")) {
        TempoDeformer d = TempoDeformer::create(name);
        in.attributes(o[QStringLiteral("attributes")], member(path, "attributes"), d.name, d.attributeNames(), d.attributes);
        return d;
    }
    if (kind == QLatin1StringView("mirror")) {
        MirrorDeformer d = MirrorDeformer::create(name);
        in.attributes(o[QStringLiteral("attributes")], member(path, "attributes"), d.name, d.attributeNames(), d.attributes);
        return d;
    }
    in.fail(member(path, "kind"),
            QStringLiteral("unknown deformer kind \"%1\"; expected lattice, scaleOffset, displacement, tempo or mirror").arg(kind));
    return std::nullopt;
}

Gene readGene(ProjectReader& in, const QJsonValue& v, const QString& path, const std::vector<Deformer>& deformers)
{
    Gene g;
    const QJsonObject o = in.object(v, path);
    g.name = in.string(o[QStringLiteral("name")], member(path, "name"));
    if (deformers.empty() && !in.failed()) {
        in.fail(member(path, "deformer"), QStringLiteral("the search space has no deformers"));
        return g;
    }
    auto binding = [&](const QJsonObject& b, const QString& at, int& deformer, QString& attribute) {
        deformer = in.integer(b[QStringLiteral("deformer")], member(at, "deformer"), 0, int(deformers.size()) - 1);
        attribute = in.string(b[QStringLiteral("attribute")], member(at, "attribute"));
        if (!in.failed()) {
            const Deformer& d = deformers[size_t(deformer)];
            if (!attributeNames(d).contains(attribute)) {
                in.fail(member(at, "attribute"), QStringLiteral("deformer %1 (\"%2\") has no attribute \"%3\"")
                                                     .arg(deformer).arg(deformerName(d), attribute));
            }
        }
    };
    binding(o, path, g.deformer, g.attribute);
    g.minimum = in.number(o[QStringLiteral("min")], member(path, "min"));
    g.maximum = in.number(o[QStringLiteral("max")], member(path, "max"));
    g.defaultValue = in.number(o[QStringLiteral("default")], member(path, "default"));
    if (o.contains(QLatin1String("unit")))
        g.unit = in.string(o[QStringLiteral("unit")], member(path, "unit"));
    if (o.contains(QLatin1String("factor")))
        g.factor = in.number(o[QStringLiteral("factor")], member(path, "factor"));
    if (o.contains(QLatin1String("links"))) {
        const QJsonArray links = in.array(o[QStringLiteral("links")], member(path, "links"));
        for (qsizetype i = 0; i < links.size() && !in.failed(); ++i) {
            const QString at = element(member(path, "links"), i);
            const QJsonObject l = in.object(links[i], at);
            GeneLink link;
            binding(l, at, link.deformer, link.attribute);
            link.factor = in.number(l[QStringLiteral("factor")], member(at, "factor"));
            g.links.push_back(link);
        }
    }
    return g;
}

// 1-based line of a byte offset in UTF-8 text.
int lineAt(const QByteArray& text, qsizetype offset)
{
    offset = std::clamp<qsizetype>(offset, 0, text.size());
    return 1 + int(QByteArrayView(text.constData(), offset).count('\n'));
}

} // namespace

QByteArray writeProject(const Project& project)
{
    QJsonArray deformers;
    for (const Deformer& d : project.space.deformers)
        deformers.append(std::visit([](const auto& x) { return deformerJson(x); }, d));
    QJsonArray genes;
    for (const Gene& g : project.space.genes)
        genes.append(geneJson(g));

    const EvolutionJson evolution = project.evolution.empty() && !project.unreadEvolution.empty()
                                        ? project.unreadEvolution
                                        : writeEvolution(project.evolution, project.input);
    const QJsonObject root{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), kProjectVersion},
        {QStringLiteral("clip"), clipJson(project.input)},
        {QStringLiteral("searchSpace"), QJsonObject{{QStringLiteral("deformers"), deformers}, {QStringLiteral("genes"), genes}}},
        {QStringLiteral("settings"), evolution.settings},
        {QStringLiteral("history"), evolution.history},
        {QStringLiteral("library"), evolution.library},
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<Project> readProject(const QByteArray& text, const QString& fileName)
{
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(text, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        return Error{fileName, lineAt(text, parseError.offset),
                     QStringLiteral("invalid JSON: %1").arg(parseError.errorString())};
    }
    const QJsonObject root = document.object();
    if (!document.isObject() || root.value(QStringLiteral("format")) != QJsonValue(kFormat)) {
        return Error{fileName, 0,
                     QStringLiteral("not a MotionEvo project (expected \"format\": \"%1\")").arg(kFormat)};
    }

    ProjectReader in(fileName);
    const int version = in.integer(root[QStringLiteral("version")], QStringLiteral("version"));
    if (in.failed())
        return in.error();
    if (version > kProjectVersion) {
        return Error{fileName, 0,
                     QStringLiteral("made by a newer MotionEvo (project version %1); this build reads project "
                                    "versions 1 to %2")
                         .arg(version)
                         .arg(kProjectVersion)};
    }
    if (version < 1) {
        return Error{fileName, 0,
                     QStringLiteral("version: %1 is not a project version; this build reads project versions 1 to %2")
                         .arg(version)
                         .arg(kProjectVersion)};
    }

    Project project;
    project.version = version;
    const QJsonObject clip = in.object(root[QStringLiteral("clip")], QStringLiteral("clip"));
    const QString clipName = in.string(clip[QStringLiteral("name")], QStringLiteral("clip.name"));
    const QString bvh = in.string(clip[QStringLiteral("bvh")], QStringLiteral("clip.bvh"));
    if (in.failed())
        return in.error();
    Result<LoadedClip> loaded = readBvh(bvh.toUtf8(), fileName);
    if (!loaded) {
        const Error& e = loaded.error();
        const QString where = e.line > 0 ? QStringLiteral("BVH line %1: ").arg(e.line) : QString();
        return Error{fileName, 0, QStringLiteral("embedded clip: %1%2").arg(where, e.message)};
    }
    project.input = std::move(loaded).value().clip;
    project.input.name = clipName;
    if (clip.contains(QLatin1String("metresPerUnit"))) {
        const double metres = in.number(clip[QStringLiteral("metresPerUnit")], QStringLiteral("clip.metresPerUnit"));
        if (!in.failed() && !(metres > 0.0 && std::isfinite(metres)))
            return Error{fileName, 0, QStringLiteral("clip.metresPerUnit: %1 is not a positive length").arg(metres)};
        project.input.metresPerUnit = metres;
    }

    const QJsonObject space = in.object(root[QStringLiteral("searchSpace")], QStringLiteral("searchSpace"));
    const QString deformersPath = QStringLiteral("searchSpace.deformers");
    const QJsonArray deformers = in.array(space[QStringLiteral("deformers")], deformersPath);
    for (qsizetype i = 0; i < deformers.size() && !in.failed(); ++i) {
        if (std::optional<Deformer> d = readDeformer(in, deformers[i], element(deformersPath, i)))
            project.space.deformers.push_back(std::move(*d));
    }
    const QString genesPath = QStringLiteral("searchSpace.genes");
    const QJsonArray genes = in.array(space[QStringLiteral("genes")], genesPath);
    for (qsizetype i = 0; i < genes.size() && !in.failed(); ++i)
        project.space.genes.push_back(readGene(in, genes[i], element(genesPath, i), project.space.deformers));

    EvolutionJson evolution;
    evolution.settings = in.optionalObject(root[QStringLiteral("settings")], QStringLiteral("settings"));
    evolution.history = in.optionalObject(root[QStringLiteral("history")], QStringLiteral("history"));
    evolution.library = in.optionalObject(root[QStringLiteral("library")], QStringLiteral("library"));
    if (in.failed())
        return in.error();

    if (Status s = validateSearchSpace(project.space, project.input); !s)
        return Error{fileName, 0, QStringLiteral("search space: %1").arg(s.error().message)};
    if (auto state = readEvolution(evolution, project.input)) {
        project.evolution = std::move(state.value());
    } else {
        project.unreadEvolution = evolution;
        project.evolutionProblem = state.error().message;
    }
    return project;
}

Result<Project> loadProject(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, 0, QStringLiteral("cannot open: %1").arg(file.errorString())};
    return readProject(file.readAll(), path);
}

Status saveProject(const QString& path, const Project& project)
{
    return saveProject(path, project, SaveFaults{});
}

Status saveProject(const QString& path, const Project& project, const SaveFaults& faults)
{
    const QByteArray text = writeProject(project);
    return saveAtomically(path, [&](QIODevice& file) -> Status {
        // A short write without an error set (the disk or the file size limit stopped it part-way)
        // would otherwise commit a truncated file.
        if (const qint64 written = file.write(text); written != text.size()) {
            const auto* onDisk = qobject_cast<const QFileDevice*>(&file);
            const bool failed = onDisk ? onDisk->error() != QFileDevice::NoError : written < 0;
            const QString reason = failed
                ? file.errorString()
                : QStringLiteral("only %1 of %2 bytes were written").arg(std::max<qint64>(written, 0)).arg(text.size());
            return Error{path, 0, QStringLiteral("cannot write: %1").arg(reason)};
        }
        return Ok{};
    }, faults);
}

} // namespace evo
