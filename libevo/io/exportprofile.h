#pragma once

// Engine profiles: what a clip must look like to drop into Blender, Unity, Unreal or Maya as
// it is — units, up and forward axes, and root motion. A profile is applied to the clip once,
// before any writer (every format gets the same clip); the writers declare the clip's units and
// axes in the file (FBX GlobalSettings; glTF, which is always metres, +Y up and +Z front, turned
// into that), so a converting importer sees the character standing on its feet at its size.

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <Eigen/Core>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace evo {

// keep: the motion as it is. inPlace: the horizontal travel (the hips' path smoothed over a
// second) taken off the hips, so the body walks on the spot; the sway stays. rootBone: a new
// root joint "root" on the ground under the hips, parent of the old root, carrying the
// horizontal travel and the heading (turn about up, both smoothed over a second); the hips keep
// the rest, so every joint's world path is unchanged (Unreal's root-motion convention).
enum class RootMotion : unsigned char { Keep, InPlace, RootBone };

QString rootMotionName(RootMotion mode); // "keep", "in-place", "root-bone"
std::optional<RootMotion> parseRootMotion(QStringView name);

struct ExportProfile {
    QString name;                 // "blender", "unity", "unreal", "maya"
    double metresPerUnit = 1.0;   // 1 (metres) or 0.01 (centimetres)
    ClipAxes axes;                // up and forward (the way the character faces)
    RootMotion rootMotion = RootMotion::Keep;
    // The character's height in metres; 0: from the file's units, else the kind's usual size
    // (characterSize()).
    double heightMetres = 0.0;

    bool operator==(const ExportProfile&) const = default;
};

// The four profiles, in this order: blender, unity, unreal, maya.
const std::vector<ExportProfile>& exportProfiles();
QStringList exportProfileNames();
// The profile of that name (case-insensitive), or nullopt.
std::optional<ExportProfile> findExportProfile(QStringView name);

// How big a character is, in metres per file unit, and why.
struct CharacterSize {
    double metresPerUnit = 0.0;
    double heightMetres = 0.0; // the body's standing height (findBodyRoles().height) in metres
    QString note;              // empty when the file's units (or the height asked for) gave it
};
// `heightMetres` > 0: that height. Else the file's units (clip.metresPerUnit) when they give a
// plausible size for the body's kind (a biped 1 to 2.5 m, a quadruped 0.1 to 3 m, anything
// else any size); else a biped is taken to be 1.75 m tall, and a quadruped's numbers are read
// in the first of metres, centimetres, millimetres or inches that gives it 0.1 to 3 m; with a
// note saying so. A body with neither units nor a kind keeps 1 unit = 1 cm (FBX's default).
CharacterSize characterSize(const Clip& clip, double heightMetres = 0.0);

// A profile resolved against the clip it is for: the same transform for every variant of it.
struct ProfilePlan {
    ExportProfile profile;
    CharacterSize size;
    ClipAxes from;              // the input's up and forward (findBodyRoles)
    Eigen::Matrix3d rotation;   // axesRotation(from, profile.axes)
    double scale = 1.0;         // size.metresPerUnit / profile.metresPerUnit
    int hips = 0;               // the joint whose path is the travel: the pelvis, else the root
};
// Errors: a profile with no valid units or axes, a clip whose body has no height.
Result<ProfilePlan> planProfile(const Clip& input, const ExportProfile& profile);

// {"name", "units": "m" | "cm", "up": "+Z", "forward": "-Y", "rootMotion": "keep" | …,
//  "heightMetres": the body's height, "note": why that size (only when there is one)}.
QJsonObject profilePlanJson(const ProfilePlan& plan);

// The clip in the plan's units and axes (reframeClip), then its root motion as the profile says;
// metresPerUnit and axes set to the profile's. `clip` must have the plan's input's skeleton (a
// variant of it). Errors: root motion on a root joint without three position channels, or
// root-bone on one without three rotation channels. Pure.
Result<Clip> applyProfile(const Clip& clip, const ProfilePlan& plan);

} // namespace evo
