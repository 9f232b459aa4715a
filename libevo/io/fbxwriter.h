#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <QString>

class QIODevice;

namespace evo {

// FBX time: ticks per second ("KTime").
inline constexpr long long kFbxTicksPerSecond = 46186158000LL;

// The KTime of frame `frame` of a motion with `frameTime` seconds between frames:
// llround(frame × frameTime × 46186158000), evaluated left to right in double.
long long fbxKeyTime(int frame, double frameTime);

// Writes a valid clip as FBX 7.4 binary (32-bit record offsets, uncompressed arrays, laid out
// like the FBX SDK's and Blender's own files; read back by Blender 3.4 and Assimp 5.2.5 in the
// tests):
// - one "LimbNode" Model (with a LimbNode NodeAttribute) per joint, in the skeleton's order,
//   the root directly under the scene root — or, when the clip has foot contacts
//   (Clip::contacts), under one constant "Null" Model "Armature" (Blender makes it the armature
//   object; our importer folds it away) whose user properties "contacts_<foot>" (KString,
//   contactSpansText(): "[[first,last],…]" in frames) carry them, one per foot; one extra un-animated LimbNode "<joint>_end" per
//   End Site, so Blender gives the last bones a length and our importer gets the End Site back;
// - rest (bind) pose: Lcl Translation = the joint's OFFSET (the root's: 0, at the origin),
//   Lcl Rotation = 0, Lcl Scaling = 1;
// - one AnimationStack and one AnimationLayer named after the clip (or "Take 001"), every frame
//   baked as one linear key at fbxKeyTime(k, frameTime): per joint a "R" curve node (Lcl
//   Rotation, degrees) and, for the root and every joint with position channels, a "T" curve node
//   (Lcl Translation, the joint's full local translation in file units);
// - rotations use each joint's own Euler order (its rotation channels in listed order, missing
//   axes appended in X, Y, Z order), converted frame by frame with continuity (no ±180°/360°
//   jumps between keys), declared as the Model's RotationOrder (RotationActive on);
// - axes as in the file, declared as the clip's axes (Clip::axes: up, front = the way the body
//   faces, coord = up × front), by default Y up, front +Z, X right; UnitScaleFactor the clip's
//   centimetres per unit (Clip::metresPerUnit × 100), by default 1, so one file unit is read as
//   one centimetre (Assimp keeps the numbers; Blender scales by UnitScaleFactor / 100 into metres);
// - TimeMode is the standard FBX rate equal to 1 / frameTime when there is one, else custom
//   (14) with CustomFrameRate = 1 / frameTime; the time span runs from 0 to the last key;
// - byte-for-byte reproducible: fixed ids, file id and creation time.
// Key values are single precision (KeyValueFloat), as in every FBX file. Returns an Error naming
// `fileName` for an invalid clip, a file past 4 GiB (7.4 offsets are 32-bit) or a failed write;
// the device may then hold part of the file.
Status writeFbx(QIODevice& device, const Clip& clip, const QString& fileName);

} // namespace evo
