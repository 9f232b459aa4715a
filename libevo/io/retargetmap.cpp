#include "libevo/io/retargetmap.h"

#include "libevo/io/jsonreader.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace evo {

namespace {

QJsonArray joints(const Skeleton& source, const Skeleton& target, const RetargetMap& map)
{
    QJsonArray out;
    for (int k = 0; k < target.jointCount() && size_t(k) < map.sourceOf.size(); ++k) {
        const int s = map.sourceOf[size_t(k)];
        QJsonObject entry{{QStringLiteral("target"), target.joint(k).name},
                          {QStringLiteral("source"), s >= 0 ? QJsonValue(source.joint(s).name) : QJsonValue(QJsonValue::Null)}};
        if (size_t(k) < map.role.size() && !map.role[size_t(k)].isEmpty())
            entry[QStringLiteral("role")] = map.role[size_t(k)];
        out.append(entry);
    }
    return out;
}

} // namespace

QByteArray retargetMapJson(const Skeleton& source, const Skeleton& target, const RetargetMap& map)
{
    return QJsonDocument(QJsonObject{{QStringLiteral("version"), 1}, {QStringLiteral("joints"), joints(source, target, map)}}).toJson();
}

Status applyRetargetMap(const QString& path, const Skeleton& source, const Skeleton& target, RetargetMap& map)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, 0, QStringLiteral("cannot read the joint map: %1").arg(file.errorString())};
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (doc.isNull())
        return Error{path, 0, QStringLiteral("not JSON: %1 at byte %2").arg(parseError.errorString()).arg(parseError.offset)};
    JsonReader r(path);
    const QJsonObject top = r.object(doc.object(), QString());
    const QJsonArray entries = r.array(top.value(QLatin1String("joints")), QStringLiteral("joints"));
    RetargetMap out = map;
    for (qsizetype i = 0; i < entries.size() && !r.failed(); ++i) {
        const QString at = element(QStringLiteral("joints"), i);
        const QJsonObject entry = r.object(entries[i], at);
        const QString targetName = r.string(entry.value(QLatin1String("target")), member(at, "target"));
        if (r.failed())
            break;
        const int k = target.findJoint(targetName);
        if (k < 0) {
            r.fail(member(at, "target"), QStringLiteral("the target skeleton has no joint \"%1\"").arg(targetName));
            break;
        }
        const QJsonValue sourceValue = entry.value(QLatin1String("source"));
        int s = -1;
        if (!sourceValue.isNull() && !sourceValue.isUndefined()) {
            const QString sourceName = r.string(sourceValue, member(at, "source"));
            s = r.failed() ? -1 : source.findJoint(sourceName);
            if (!r.failed() && s < 0) {
                r.fail(member(at, "source"), QStringLiteral("the source skeleton has no joint \"%1\"").arg(sourceName));
                break;
            }
        }
        if (out.sourceOf[size_t(k)] != s)
            out.role[size_t(k)].clear(); // no longer what the role matched
        out.sourceOf[size_t(k)] = s;
    }
    if (r.failed())
        return r.error();
    for (size_t a = 0; a < out.sourceOf.size(); ++a)
        for (size_t b = a + 1; b < out.sourceOf.size(); ++b)
            if (out.sourceOf[a] >= 0 && out.sourceOf[a] == out.sourceOf[b])
                return Error{path, 0,
                             QStringLiteral("source joint \"%1\" drives both \"%2\" and \"%3\": each source joint drives one target joint")
                                 .arg(source.joint(out.sourceOf[a]).name, target.joint(int(a)).name, target.joint(int(b)).name)};
    map = std::move(out);
    return Ok{};
}

QByteArray retargetReportJson(const Skeleton& source, const Skeleton& target, const RetargetMap& map, double legRatio,
                              const std::vector<LimbAngle>& limbs, const QString& note)
{
    QJsonArray limbList;
    for (const LimbAngle& l : limbs)
        limbList.append(QJsonObject{{QStringLiteral("limb"), l.limb},
                                    {QStringLiteral("mean_degrees"), l.meanDegrees},
                                    {QStringLiteral("max_degrees"), l.maxDegrees}});
    return QJsonDocument(QJsonObject{{QStringLiteral("leg_ratio"), legRatio},
                                     {QStringLiteral("limbs"), limbList},
                                     {QStringLiteral("note"), note},
                                     {QStringLiteral("map"), joints(source, target, map)}})
        .toJson(QJsonDocument::Compact);
}

} // namespace evo
