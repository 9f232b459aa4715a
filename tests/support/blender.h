#pragma once

// Blender as an independent reader of exported files (../shared/tools/blender_dump.py): the
// world joint positions Blender sees, to compare with what MotionEvo computes. Tests using it
// carry the ctest label `interop`; tests/run installs Blender.

#include "libevo/core/error.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <map>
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

// The custom properties Blender makes of what a file carries (FBX user properties, glTF
// extras), by object and by action name (tests/support/blender_properties.py).
struct BlenderProperties {
    std::map<QString, QJsonObject> objects, actions;
};
Result<BlenderProperties> blenderProperties(const QString& path);

// Whether Blender and the dump script are there (the tests skip with a message otherwise).
bool haveBlender();
// Imports `path` into a headless Blender whose scene runs at `fps` and dumps it. Errors carry
// Blender's own output (its importers report there).
Result<BlenderScene> blenderRead(const QString& path, double fps);

// What a Blender bone stands for in our skeleton: a joint, or the End Site of one (the bones
// our writers name "<joint>_end").
struct BoneTarget {
    int joint = -1;
    bool endSite = false;
};
// Each of the armature's bones as a joint or End Site of `skeleton`, in the armature's order;
// an error naming the first bone that is neither.
Result<std::vector<BoneTarget>> matchBones(const BlenderArmature& armature, const Skeleton& skeleton);
// Our world position of a bone's target at `frame` (poses computed with End Sites).
const Eigen::Vector3d& targetPosition(const Poses& poses, BoneTarget target, int frame);

} // namespace evo::test
