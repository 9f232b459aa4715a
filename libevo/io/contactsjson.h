#pragma once

#include "libevo/motion/motion.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>

#include <utility>
#include <vector>

namespace evo {

// Foot contacts as exported files carry them (amplify's manifest, glTF extras, FBX user
// properties). The shapes are a contract other tools rely on.

// [[first, last], …]: one foot's spans, whole frames of the exported clip, 0-based, inclusive.
QJsonArray contactSpansJson(const std::vector<std::pair<int, int>>& spans);
// {"leftFoot": [[first, last], …], "rightFoot": …}: every foot by its role name, in order.
QJsonObject contactsJson(const std::vector<FootContacts>& contacts);
// contactSpansJson() as compact text ("[[12,40],[70,98]]"), for formats whose properties are
// strings (FBX).
QByteArray contactSpansText(const std::vector<std::pair<int, int>>& spans);

} // namespace evo
