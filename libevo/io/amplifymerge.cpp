#include "libevo/io/amplifymerge.h"

#include "libevo/io/amplifyfolder.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSaveFile>

#include <set>

namespace evo {

namespace {

// The manifest without what differs from shard to shard.
QJsonObject common(QJsonObject manifest)
{
    manifest.remove(QLatin1String("shard"));
    manifest.remove(QLatin1String("variants"));
    return manifest;
}

// The first top-level key whose value differs, for the error message.
QString firstDifference(const QJsonObject& a, const QJsonObject& b)
{
    QStringList keys = a.keys() + b.keys();
    keys.sort();
    for (const QString& key : keys)
        if (a.value(key) != b.value(key))
            return key;
    return QString();
}

} // namespace

Result<MergeReport> mergeShards(const QString& path, bool write)
{
    const QDir dir(path);
    if (!dir.exists())
        return Error{path, 0, QStringLiteral("no such folder")};
    static const QRegularExpression pattern(QStringLiteral("^manifest\\.shard-(\\d+)-of-(\\d+)\\.json$"));
    std::set<int> splits;
    for (const QString& name : dir.entryList({QStringLiteral("manifest.shard-*-of-*.json")}, QDir::Files)) {
        const QRegularExpressionMatch m = pattern.match(name);
        if (m.hasMatch())
            splits.insert(m.captured(2).toInt());
    }
    if (splits.empty())
        return Error{path, 0, QStringLiteral("no shard manifest (manifest.shard-<i>-of-<n>.json) here: nothing to merge")};
    if (splits.size() > 1)
        return Error{path, 0, QStringLiteral("shard manifests of %1 different splits (of %2 and of %3): one run at a time")
                                  .arg(splits.size()).arg(*splits.begin()).arg(*splits.rbegin())};
    MergeReport report;
    report.shards = *splits.begin();
    std::optional<QJsonObject> reference;
    int referenceShard = 0;
    QJsonArray variants;
    std::set<int> rerun;
    auto problem = [&](int shard, const QString& file, const QString& what) {
        report.problems.push_back(MergeProblem{shard, file, what});
        rerun.insert(shard);
    };
    for (int i = 1; i <= report.shards; ++i) {
        const QString name = manifestFileName(i, report.shards);
        QFile file(dir.filePath(name));
        if (!file.open(QIODevice::ReadOnly)) {
            problem(i, name, QStringLiteral("no manifest: the task did not finish"));
            continue;
        }
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
        if (!doc.isObject()) {
            problem(i, name, QStringLiteral("damaged manifest (%1)").arg(parseError.errorString()));
            continue;
        }
        const QJsonObject manifest = doc.object();
        if (manifest.value(QLatin1String("shard")).toString() != QStringLiteral("%1/%2").arg(i).arg(report.shards)) {
            problem(i, name, QStringLiteral("damaged manifest (its \"shard\" is not %1/%2)").arg(i).arg(report.shards));
            continue;
        }
        if (!reference) {
            reference = common(manifest);
            referenceShard = i;
        } else if (const QJsonObject mine = common(manifest); mine != *reference) {
            return Error{dir.filePath(name), 0,
                         QStringLiteral("shard %1 is from another run than shard %2: their \"%3\" differ")
                             .arg(i)
                             .arg(referenceShard)
                             .arg(firstDifference(mine, *reference))};
        }
        for (const QJsonValue& value : manifest.value(QLatin1String("variants")).toArray()) {
            const QJsonObject variant = value.toObject();
            const QString fileName = variant.value(QLatin1String("file")).toString();
            const QString hash = variant.value(QLatin1String("sha256")).toString();
            ++report.variants;
            variants.append(variant);
            if (fileName.isEmpty() || fileName.contains(QLatin1Char('/')) || fileName.contains(QLatin1Char('\\'))) {
                problem(i, name, QStringLiteral("damaged manifest (a variant's file is \"%1\")").arg(fileName));
                continue;
            }
            QFile motion(dir.filePath(fileName));
            if (!motion.open(QIODevice::ReadOnly)) {
                problem(i, fileName, QStringLiteral("missing"));
                continue;
            }
            if (hash.isEmpty()) {
                problem(i, fileName, QStringLiteral("no sha256 in its manifest (written before merge existed)"));
                continue;
            }
            QCryptographicHash sha(QCryptographicHash::Sha256);
            if (!sha.addData(&motion) || QString::fromLatin1(sha.result().toHex()) != hash)
                problem(i, fileName, QStringLiteral("damaged (%1 bytes, not the bytes its manifest records)").arg(motion.size()));
        }
    }
    report.rerun.assign(rerun.begin(), rerun.end());
    if (!report.ok() || !write)
        return report;
    QJsonObject merged = *reference;
    merged[QStringLiteral("variants")] = variants;
    const QString target = dir.filePath(manifestFileName(1, 1));
    QSaveFile out(target);
    if (!out.open(QIODevice::WriteOnly))
        return Error{target, 0, QStringLiteral("cannot open for writing: %1").arg(out.errorString())};
    out.write(QJsonDocument(merged).toJson(QJsonDocument::Indented));
    if (!out.commit())
        return Error{target, 0, QStringLiteral("cannot save: %1").arg(out.errorString())};
    return report;
}

QByteArray mergeReportJson(const MergeReport& report)
{
    QJsonArray problems, rerun;
    for (const MergeProblem& p : report.problems)
        problems.append(QJsonObject{{QStringLiteral("shard"), p.shard}, {QStringLiteral("file"), p.file}, {QStringLiteral("problem"), p.problem}});
    for (int i : report.rerun)
        rerun.append(i);
    return QJsonDocument(QJsonObject{{QStringLiteral("ok"), report.ok()},
                                     {QStringLiteral("shards"), report.shards},
                                     {QStringLiteral("variants"), report.variants},
                                     {QStringLiteral("problems"), problems},
                                     {QStringLiteral("rerun"), rerun}})
        .toJson(QJsonDocument::Compact);
}

} // namespace evo
