#include "libevo/io/amplifyfolder.h"

#include "libevo/evolve/footlock.h"

#include "libevo/evolve/filtertable.h"

#include "libevo/io/atomicsave.h"
#include "libevo/io/contactsjson.h"
#include "libevo/io/jsonreader.h"
#include "libevo/io/jsonstream.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/sessionfile.h"

#include <QBuffer>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMutex>

#include <filesystem>
#include <system_error>

namespace evo {

namespace {

QJsonArray sources(const std::vector<Parent>& parents, const std::vector<int>& indices)
{
    QJsonArray out;
    for (int i : indices)
        out.append(parents[size_t(i)].source);
    return out;
}

QStringList enabledNames(const FilterSettings& f)
{
    QStringList names;
    for (const FilterDescriptor& d : filterTable())
        if (d.enabled(f))
            names << QLatin1String(d.key);
    if (f.dispersion.enabled)
        names << QLatin1String(kDispersionName);
    return names;
}

// Writes one variant: its bytes are made in memory and hashed (SHA-256, hex, into `hash`); a
// file of the same name that already holds exactly those bytes is left as it is (a re-run
// rewrites only what is missing or damaged); otherwise they go to a temporary name in the same
// folder, renamed over `path`: atomic per file like writeMotionFile(), but without its flush to
// disk (QSaveFile syncs every file; ten thousand syncs cost far more than the breeding, and a
// crowd folder is rebuilt from its seed rather than recovered).
Status writeVariant(const MotionFormat& format, const QString& path, const Clip& clip, QByteArray& hash)
{
    QByteArray bytes;
    {
        QBuffer buffer(&bytes);
        buffer.open(QIODevice::WriteOnly);
        if (Status s = format.write(buffer, clip, path); !s)
            return s;
    }
    hash = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
    if (QFile existing(path); existing.size() == bytes.size() && existing.open(QIODevice::ReadOnly) && existing.readAll() == bytes)
        return Ok{};
    const QString temporary = QFileInfo(path).dir().filePath(QLatin1Char('.') + QFileInfo(path).fileName() + QStringLiteral(".part"));
    QFile file(temporary);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return Error{path, 0, QStringLiteral("cannot open for writing: %1").arg(file.errorString())};
    const bool written = file.write(bytes) == bytes.size();
    file.close();
    if (!written || file.error() != QFileDevice::NoError) {
        file.remove();
        return Error{path, 0, QStringLiteral("cannot save: %1").arg(file.errorString())};
    }
    std::error_code error;
    std::filesystem::rename(std::filesystem::path(temporary.toStdU16String()), std::filesystem::path(path.toStdU16String()), error);
    if (error) {
        file.remove();
        return Error{path, 0, QStringLiteral("cannot save: %1").arg(QString::fromStdString(error.message()))};
    }
    return Ok{};
}

} // namespace

QString variantFileName(int index, int count, const QString& format)
{
    const int width = int(QString::number(count).size());
    return QStringLiteral("variant_%1.%2").arg(index + 1, width, 10, QLatin1Char('0')).arg(format.toLower());
}

QString manifestFileName(int shardIndex, int shardCount)
{
    if (shardCount <= 1)
        return QStringLiteral("manifest.json");
    return QStringLiteral("manifest.shard-%1-of-%2.json").arg(shardIndex).arg(shardCount);
}

namespace {

// {"offset", "speed", "frames"}, with "wrap" and "loops" when the loop was checked.
QJsonObject timingJson(const AmplifiedVariant& v)
{
    QJsonObject o{{QStringLiteral("offset"), v.offset}, {QStringLiteral("speed"), v.speed}, {QStringLiteral("frames"), v.frames}};
    if (v.wrap >= 0.0) {
        o[QStringLiteral("wrap")] = v.wrap;
        o[QStringLiteral("loops")] = v.loops;
    }
    return o;
}

} // namespace

namespace {

// One entry of the manifest's "variants"; `hash` is left out when empty.
QJsonObject variantJson(const AmplifyReport& report, const AmplifiedVariant& v, const QString& format, const QByteArray& hash)
{
    QJsonObject scores{
        {QStringLiteral("pass"), v.scores.pass()}, {QStringLiteral("tries"), v.tries}, {QStringLiteral("bestEffort"), v.bestEffort}};
    for (const FilterDescriptor& d : filterTable())
        scores[QLatin1String(d.key)] = d.score(v.scores);
    QJsonObject variant{{QStringLiteral("file"), variantFileName(v.index, report.count, format)},
                        {QStringLiteral("genome"), numbersJson(v.genome)},
                        {QStringLiteral("parents"), sources(report.parents, v.parents)},
                        {QStringLiteral("seed"), QString::number(v.seed)},
                        {QStringLiteral("scores"), scores},
                        {QStringLiteral("timing"), timingJson(v)}};
    if (!v.contacts.empty())
        variant[QStringLiteral("contacts")] = contactsJson(v.contacts);
    if (!hash.isEmpty())
        variant[QStringLiteral("sha256")] = QString::fromLatin1(hash);
    return variant;
}

// The manifest but its "variants".
QJsonObject manifestHead(const AmplifyReport& report, const AmplifyOptions& options, const AmplifyOutput& output,
                         const ProfilePlan* plan, const Retargeter* retargeter)
{
    QJsonArray parents;
    for (const Parent& p : report.parents)
        parents.append(p.source);
    QJsonObject applicable, notes, units; // a filter that cannot apply says so, never a silent 0
    for (const FilterDescriptor& d : filterTable()) {
        applicable[QLatin1String(d.key)] = d.applicable(report.applicable);
        if (!d.applicable(report.applicable))
            notes[QLatin1String(d.key)] = d.note(report.applicable);
        units[QLatin1String(d.key)] = QLatin1String(d.asciiUnit);
    }
    QJsonObject o{{QStringLiteral("project"), output.projectName},
                  {QStringLiteral("applicable"), applicable},
                  {QStringLiteral("notes"), notes},
                  {QStringLiteral("units"), units},
                  {QStringLiteral("count"), report.count},
                  {QStringLiteral("seed"), QString::number(options.seed)},
                  {QStringLiteral("format"), output.format.toLower()},
                  {QStringLiteral("block"), kAmplifyBlock},
                  {QStringLiteral("filters"), QJsonArray::fromStringList(enabledNames(report.filters))},
                  {QStringLiteral("footLock"), report.filters.footLock},
                  {QStringLiteral("timing"),
                   QJsonObject{{QStringLiteral("maxOffset"), options.timing.maxOffset},
                               {QStringLiteral("minSpeed"), options.timing.minSpeed},
                               {QStringLiteral("maxSpeed"), options.timing.maxSpeed}}},
                  {QStringLiteral("parents"), parents}};
    if (plan)
        o[QStringLiteral("profile")] = profilePlanJson(*plan);
    if (retargeter && output.target)
        o[QStringLiteral("target")] = QJsonObject{{QStringLiteral("skeleton"), output.targetName},
                                                  {QStringLiteral("joints"), output.target->skeleton.jointCount()},
                                                  {QStringLiteral("legRatio"), retargeter->legRatio()}};
    if (options.shardCount > 1)
        o[QStringLiteral("shard")] = QStringLiteral("%1/%2").arg(options.shardIndex).arg(options.shardCount);
    return o;
}

} // namespace

QByteArray amplifyManifest(const AmplifyReport& report, const AmplifyOptions& options, const AmplifyOutput& output,
                           const ProfilePlan* plan, const Retargeter* retargeter, const std::vector<QByteArray>* hashes)
{
    const QString format = output.format.toLower();
    QJsonArray variants;
    for (const AmplifiedVariant& v : report.variants) {
        const size_t at = size_t(v.index - report.firstVariant);
        variants.append(variantJson(report, v, format, hashes && at < hashes->size() ? (*hashes)[at] : QByteArray()));
    }
    QJsonObject o = manifestHead(report, options, output, plan, retargeter);
    o[QStringLiteral("variants")] = variants;
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

Result<AmplifyReport> amplifyToFolder(const EvolutionSession& session, const AmplifyOptions& options,
                                      const AmplifyOutput& output, const BreedControl& control)
{
    const QString format = output.format.toLower();
    const MotionFormat* writer = findWritableFormat(format);
    if (!writer)
        return Error{QString(), 0,
                     QStringLiteral("unknown format \"%1\"; expected one of: %2")
                         .arg(output.format, writableFormatKeys().join(QStringLiteral(", ")))};
    const QDir dir(output.outDir);
    if (!dir.mkpath(QStringLiteral(".")))
        return Error{output.outDir, 0, QStringLiteral("cannot create the output folder")};

    const Clip& input = session.evaluator().phenotyper().input();
    std::optional<Retargeter> retargeter;
    if (output.target) {
        auto prepared = Retargeter::prepare(input, *output.target, output.targetMap);
        if (!prepared)
            return Error{output.targetName, 0, prepared.error().message};
        retargeter = std::move(prepared.value());
    }
    std::optional<ProfilePlan> plan;
    if (output.profile) {
        // Planned on what is written: the input on the target's skeleton when retargeted.
        auto planned = planProfile(retargeter ? retargeter->apply(input.motion, input.name) : input, *output.profile);
        if (!planned)
            return planned.error();
        plan = std::move(planned.value());
    }
    const int count = options.count;
    // The hashes of files written whose variants the manifest has not recorded yet (the sink runs
    // on worker threads, the record after it): bounded like the variants waiting for the record.
    QMutex hashLock;
    QHash<int, QByteArray> hashes;
    const VariantSink sink = [&](const AmplifiedVariant& v, const Motion& motion) -> Status {
        const QString name = variantFileName(v.index, count, format);
        Clip clip{QFileInfo(name).completeBaseName(), input.skeleton, motion, input.metresPerUnit, input.axes, v.contacts};
        if (retargeter) // on the target's skeleton, its feet held where the variant's are down
            clip = retargetWithFeet(*retargeter, clip);
        if (plan) {
            auto profiled = applyProfile(clip, *plan);
            if (!profiled)
                return Error{dir.filePath(name), 0, profiled.error().message};
            clip = std::move(profiled.value());
        }
        QByteArray hash;
        if (Status s = writeVariant(*writer, dir.filePath(name), clip, hash); !s)
            return s;
        QMutexLocker lock(&hashLock);
        hashes.insert(v.index, hash);
        return Ok{};
    };
    // The manifest streams into a temporary file as blocks finish, renamed over its name only
    // when the run succeeded: a killed or failed run leaves the previous manifest (or none).
    const QString manifest = dir.filePath(manifestFileName(options.shardIndex, options.shardCount));
    std::optional<Result<AmplifyReport>> result;
    std::vector<AmplifiedVariant> kept;
    const Status saved = saveAtomically(manifest, [&](QIODevice& device) -> Status {
        std::optional<JsonArrayWriter> json;
        auto open = [&](const AmplifyReport& run) -> Status {
            if (json)
                return Ok{};
            json.emplace(device, manifestHead(run, options, output, plan ? &*plan : nullptr, retargeter ? &*retargeter : nullptr),
                         QStringLiteral("variants"), manifest);
            return json->begin();
        };
        const VariantRecord record = [&](const AmplifyReport& run, const AmplifiedVariant& v) -> Status {
            if (Status s = open(run); !s)
                return s;
            QByteArray hash;
            {
                QMutexLocker lock(&hashLock);
                hash = hashes.take(v.index);
            }
            if (output.keepVariants)
                kept.push_back(v);
            return json->append(variantJson(run, v, format, hash));
        };
        result = amplify(session, options, sink, control, record);
        if (!result->ok())
            return result->error();
        if (Status s = open(result->value()); !s) // an empty shard: nothing recorded
            return s;
        return json->finish();
    });
    if (!saved)
        return saved.error();
    result->value().variants = std::move(kept);
    return std::move(*result);
}

Result<AmplifyReport> amplifyToFolder(const Project& project, const AmplifyOptions& options, const AmplifyOutput& output,
                                      const BreedControl& control)
{
    auto session = openSession(project);
    if (!session)
        return session.error();
    return amplifyToFolder(session.value(), options, output, control);
}

} // namespace evo
