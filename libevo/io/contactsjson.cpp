#include "libevo/io/contactsjson.h"

#include <QJsonDocument>

namespace evo {

QJsonArray contactSpansJson(const std::vector<std::pair<int, int>>& spans)
{
    QJsonArray out;
    for (const auto& [first, last] : spans)
        out.append(QJsonArray{first, last});
    return out;
}

QJsonObject contactsJson(const std::vector<FootContacts>& contacts)
{
    QJsonObject out;
    for (const FootContacts& c : contacts)
        out[c.foot] = contactSpansJson(c.spans);
    return out;
}

QByteArray contactSpansText(const std::vector<std::pair<int, int>>& spans)
{
    return QJsonDocument(contactSpansJson(spans)).toJson(QJsonDocument::Compact);
}

} // namespace evo
