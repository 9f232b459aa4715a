#include "libevo/io/amplifymerge.h"

#include "libevo/core/limits.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/atomicsave.h"
#include "libevo/io/jsonstream.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <optional>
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
    const QString target = dir.filePath(manifestFileName(1, 1));
    const QByteArray variantsKey("variants");

    // Checks every shard, a variant at a time (each manifest is read twice: its settings first,
    // then its variants), streaming the merged manifest into `out` while nothing is wrong. Returns
    // the errors; the problems go to the report.
    auto check = [&](QIODevice* out) -> Status {
        std::optional<QJsonObject> reference;
        int referenceShard = 0;
        std::optional<JsonArrayWriter> merged;
        std::set<int> rerun;
        for (int i = 1; i <= report.shards; ++i) {
            const QString name = manifestFileName(i, report.shards);
            std::vector<MergeProblem> problems; // this shard's
            int unlisted = 0;
            auto problem = [&](const QString& file, const QString& what) {
                if (problems.size() < size_t(limits::kMergeProblemsPerShard))
                    problems.push_back(MergeProblem{i, file, what});
                else
                    ++unlisted;
            };
            auto damaged = [&](const QString& what) {
                problems = {MergeProblem{i, name, QStringLiteral("damaged manifest (%1)").arg(what)}};
                unlisted = 0;
            };
            int variants = 0;
            QFile file(dir.filePath(name));
            if (!file.open(QIODevice::ReadOnly)) {
                problem(name, QStringLiteral("no manifest: the task did not finish"));
            } else if (auto head = readJsonArray(file, variantsKey, name, {}); !head) {
                damaged(head.error().message);
            } else if (QJsonParseError parseError; !QJsonDocument::fromJson(head.value(), &parseError).isObject()) {
                damaged(parseError.errorString());
            } else if (const QJsonObject manifest = QJsonDocument::fromJson(head.value()).object();
                       manifest.value(QLatin1String("shard")).toString() != QStringLiteral("%1/%2").arg(i).arg(report.shards)) {
                damaged(QStringLiteral("its \"shard\" is not %1/%2").arg(i).arg(report.shards));
            } else {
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
                if (out && !merged && report.ok()) {
                    merged.emplace(*out, *reference, QString::fromLatin1(variantsKey), target);
                    if (Status s = merged->begin(); !s)
                        return s;
                }
                std::optional<Error> writeError;
                auto variant = [&](const QByteArray& text) -> Status {
                    QJsonParseError parseError;
                    const QJsonDocument doc = QJsonDocument::fromJson(text, &parseError);
                    if (!doc.isObject())
                        return Error{name, 0, parseError.errorString()};
                    const QJsonObject v = doc.object();
                    ++variants;
                    const QString fileName = v.value(QLatin1String("file")).toString();
                    const QString hash = v.value(QLatin1String("sha256")).toString();
                    if (fileName.isEmpty() || fileName.contains(QLatin1Char('/')) || fileName.contains(QLatin1Char('\\'))) {
                        problem(name, QStringLiteral("damaged manifest (a variant's file is \"%1\")").arg(fileName));
                    } else if (QFile motion(dir.filePath(fileName)); !motion.open(QIODevice::ReadOnly)) {
                        problem(fileName, QStringLiteral("missing"));
                    } else if (hash.isEmpty()) {
                        problem(fileName, QStringLiteral("no sha256 in its manifest (written before merge existed)"));
                    } else if (QCryptographicHash sha(QCryptographicHash::Sha256);
                               !sha.addData(&motion) || QString::fromLatin1(sha.result().toHex()) != hash) {
                        problem(fileName, QStringLiteral("damaged (%1 bytes, not the bytes its manifest records)").arg(motion.size()));
                    }
                    if (!problems.empty())
                        merged.reset(); // not merged: stop writing
                    if (merged) {
                        if (Status s = merged->append(v); !s) {
                            writeError = s.error();
                            return s;
                        }
                    }
                    return Ok{};
                };
                file.seek(0);
                if (auto read = readJsonArray(file, variantsKey, name, variant); !read) {
                    if (writeError)
                        return *writeError;
                    damaged(read.error().message);
                    variants = 0;
                }
            }
            report.variants += variants;
            if (unlisted > 0)
                problems.push_back(
                    MergeProblem{i, QStringLiteral("(%1 more files)").arg(unlisted), QStringLiteral("missing or damaged, not listed")});
            if (!problems.empty()) {
                merged.reset();
                rerun.insert(i);
                report.problems.insert(report.problems.end(), problems.begin(), problems.end());
            }
        }
        report.rerun.assign(rerun.begin(), rerun.end());
        return merged ? merged->finish() : Status(Ok{});
    };
    if (!write) {
        if (Status s = check(nullptr); !s)
            return s.error();
        return report;
    }
    std::optional<Error> failed;
    const Status saved = saveAtomically(target, [&](QIODevice& out) -> Status {
        if (Status s = check(&out); !s) {
            failed = s.error();
            return s;
        }
        if (!report.ok()) // problems: keep whatever manifest.json there was
            return Error{target, 0, QStringLiteral("not merged")};
        return Ok{};
    });
    if (failed)
        return *failed;
    if (!saved && report.ok())
        return saved.error();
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
