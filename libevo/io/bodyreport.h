#pragma once

#include "libevo/motion/bodyroles.h"

#include <QByteArray>

#include <vector>

namespace evo {

// `motionevo-cli body FILE --json`: the body roles of a skeleton, joints by name (null where
// a role has no joint):
//   {"kind": "biped", "up": "+Y", "forward": "+Z", "height": H (file units),
//    "roles": {"pelvis", "spine": [...], "neck", "head", "leftClavicle", "leftUpperArm",
//              "leftForearm", "leftHand", "leftThigh", "leftShin", "leftFoot", "leftToe", and
//              the same with "right"},
//    "chains": [[names], ...], "note": "..."}
// A quadruped's roles are "pelvis", "spine", "neck", "head" and, per side, "leftHindThigh" …
// "leftHindToe" and "leftForeThigh" … "leftForeToe"; kind "other" has no roles, only chains.
QByteArray bodyRolesJson(const BodyRoles& roles, const Skeleton& skeleton);
// `motionevo-cli mirror`: the joints that trade places, each pair once (in skeleton order),
// and those on the midline:
//   {"pairs": [["LeftUpLeg", "RightUpLeg"], ...], "midline": ["Hips", "Spine", ...]}
QByteArray mirrorMapJson(const Skeleton& skeleton, const std::vector<int>& map);
// A few readable lines for a terminal.
QByteArray bodyRolesText(const BodyRoles& roles, const Skeleton& skeleton);

} // namespace evo
