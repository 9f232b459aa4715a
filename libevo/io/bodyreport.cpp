#include "libevo/io/bodyreport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace evo {

namespace {

QJsonValue jointName(const Skeleton& skeleton, int joint)
{
    return joint >= 0 ? QJsonValue(skeleton.joint(joint).name) : QJsonValue(QJsonValue::Null);
}

QJsonArray names(const Skeleton& skeleton, const std::vector<int>& joints)
{
    QJsonArray out;
    for (const int j : joints)
        out.append(skeleton.joint(j).name);
    return out;
}

// Role name → joint index, in the order the JSON lists them.
std::vector<std::pair<QString, int>> roleList(const BodyRoles& roles)
{
    std::vector<std::pair<QString, int>> out;
    if (roles.kind == BodyKind::Other)
        return out;
    out.emplace_back(QStringLiteral("pelvis"), roles.pelvis);
    out.emplace_back(QStringLiteral("neck"), roles.neck);
    out.emplace_back(QStringLiteral("head"), roles.head);
    const char* const sides[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
        const QString side = QLatin1String(sides[k]);
        if (roles.kind == BodyKind::Biped) {
            const BodyRoles::Arm& a = roles.arms[k];
            out.emplace_back(side + QLatin1String("Clavicle"), a.clavicle);
            out.emplace_back(side + QLatin1String("UpperArm"), a.upperArm);
            out.emplace_back(side + QLatin1String("Forearm"), a.forearm);
            out.emplace_back(side + QLatin1String("Hand"), a.hand);
        }
        auto leg = [&](const BodyRoles::Leg& l, const QString& prefix) {
            out.emplace_back(prefix + QLatin1String("Thigh"), l.thigh);
            out.emplace_back(prefix + QLatin1String("Shin"), l.shin);
            out.emplace_back(prefix + QLatin1String("Foot"), l.foot);
            out.emplace_back(prefix + QLatin1String("Toe"), l.toe);
        };
        if (roles.kind == BodyKind::Biped) {
            leg(roles.legs[k], side);
        } else {
            leg(roles.legs[k], side + QLatin1String("Hind"));
            leg(roles.foreLegs[k], side + QLatin1String("Fore"));
        }
    }
    return out;
}

} // namespace

QByteArray mirrorMapJson(const Skeleton& skeleton, const std::vector<int>& map)
{
    QJsonArray pairs, midline;
    for (int j = 0; j < skeleton.jointCount() && j < int(map.size()); ++j) {
        const int k = map[size_t(j)];
        if (k == j)
            midline.append(skeleton.joint(j).name);
        else if (k > j)
            pairs.append(QJsonArray{skeleton.joint(j).name, skeleton.joint(k).name});
    }
    return QJsonDocument(QJsonObject{{QStringLiteral("pairs"), pairs}, {QStringLiteral("midline"), midline}}).toJson(QJsonDocument::Compact);
}

QByteArray bodyRolesJson(const BodyRoles& roles, const Skeleton& skeleton)
{
    QJsonObject o;
    o[QStringLiteral("kind")] = bodyKindName(roles.kind);
    o[QStringLiteral("up")] = roles.up.name();
    o[QStringLiteral("forward")] = roles.forward.name();
    o[QStringLiteral("height")] = roles.height;
    if (roles.kind != BodyKind::Other) {
        QJsonObject r;
        for (const auto& [name, joint] : roleList(roles))
            r[name] = jointName(skeleton, joint);
        r[QStringLiteral("spine")] = names(skeleton, roles.spine);
        o[QStringLiteral("roles")] = r;
    }
    QJsonArray chains;
    for (const std::vector<int>& c : roles.chains)
        chains.append(names(skeleton, c));
    o[QStringLiteral("chains")] = chains;
    if (!roles.note.isEmpty())
        o[QStringLiteral("note")] = roles.note;
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QByteArray bodyRolesText(const BodyRoles& roles, const Skeleton& skeleton)
{
    QString text = QStringLiteral("%1, up %2, forward %3, height %4 file units\n")
                       .arg(bodyKindName(roles.kind), roles.up.name(), roles.forward.name())
                       .arg(roles.height, 0, 'g', 4);
    for (const auto& [name, joint] : roleList(roles))
        text += QStringLiteral("  %1: %2\n").arg(name, joint >= 0 ? skeleton.joint(joint).name : QStringLiteral("-"));
    if (!roles.spine.empty()) {
        QStringList spine;
        for (const int j : roles.spine)
            spine << skeleton.joint(j).name;
        text += QStringLiteral("  spine: %1\n").arg(spine.join(QStringLiteral(", ")));
    }
    if (!roles.note.isEmpty())
        text += QStringLiteral("  (%1)\n").arg(roles.note);
    return text.toUtf8();
}

} // namespace evo
