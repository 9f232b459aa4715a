#pragma once

#include "libevo/motion/skeleton.h"

#include <QColor>
#include <QIcon>
#include <QString>

namespace evo {

// The graph editor's fixed colour of a frame channel (0 ≤ channel < skeleton.channelCount()), in
// the conventions of Blender and Maya: the axis sets the hue (X red, Y green, Z blue), a position
// channel is a lighter, less saturated variant of its joint's rotation on that axis, and the
// joint shifts hue and lightness a little by a stable hash of its name (the same in every run
// and every selection). Invalid indices give grey.
QColor channelColour(const Skeleton& skeleton, int channel);

// "LeftForeArm.Zrotation": how the graph editor names a channel's curve.
QString channelLabel(const Skeleton& skeleton, int channel);

// A small square of the channel's colour for item views.
QIcon channelSwatch(const QColor& colour, int size = 12);

} // namespace evo
