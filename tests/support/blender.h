#pragma once

// Blender as an independent reader of exported files (../shared/tools/blender_dump.py): the
// world joint positions Blender sees, to compare with what MotionEvo computes. Tests using it
// carry the ctest label `interop`; tests/run installs Blender.

#include "libevo/core/error.h"

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <vector>

namespace evo::test {

struct BlenderArmature {
    QString name;
    QStringList bones;                                   // Blender's pose bones, in its order
    std::vector<std::vector<Eigen::Vector3d>> positions; // [frame][bone]: bone heads, world, Y up
};

struct BlenderScene {
    double fps = 0.0;
    std::vector<BlenderArmature> armatures;
};

// Whether Blender and the dump script are there (the tests skip with a message otherwise).
bool haveBlender();
// Imports `path` into a headless Blender whose scene runs at `fps` and dumps it. Errors carry
// Blender's own output (its importers report there).
Result<BlenderScene> blenderRead(const QString& path, double fps);

} // namespace evo::test
