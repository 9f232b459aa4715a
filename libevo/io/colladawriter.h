#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <QString>

class QIODevice;

namespace evo {

// Writes a clip as Collada 1.4.1 (.dae) through Assimp's Collada exporter (format id
// "collada"), from an aiScene we build:
// - one node per joint (named after it, rest transform = a translation by its OFFSET; the
//   root's: none) and one leaf node "<joint>_end" per End Site, children of their parent joint,
//   under the scene root; rest offsets shorter than 1e-4 of the skeleton's size
//   (Skeleton::restSize()) are written as zero (Blender would drop bones otherwise; joints are
//   keyed with their exact translation, so only such End Sites move, by less than that);
//   plus a node "<clip>_anchor" holding a one-triangle mesh at the root's rest position,
//   skinned to every joint and End Site (inverse bind matrices of that rest pose), weighted
//   fully to the root. The skin is what makes Assimp write the joints as type="JOINT" with a
//   skin controller, from which Blender builds an armature; Assimp's importer keeps only the
//   weighted bone (the root), so the End Sites read back as End Sites;
// - one animation named after the clip (or "Take 001"; characters outside printable ASCII
//   become '_' in it and in the anchor's name): for every joint one matrix key per
//   frame at k × frameTime seconds (Assimp writes aiNodeAnim key times as they are, not
//   divided by mTicksPerSecond), LINEAR, the joint's full local transform at that frame.
// Units are the clip's file units (declared as metres), axes as in the clip (declared Y up).
// Assimp stores floats: values are single precision.
//
// Errors name `fileName`: an invalid clip; an offset or position too large for a float; a
// joint name that is not printable ASCII or whose Collada id (Assimp derives ids from names)
// would collide with another node's, so its animation would target the wrong node; an Assimp
// export failure; a device that does not take every byte (the device may then hold part of
// the file). Nothing is written to the device before the whole file exists.
Status writeCollada(QIODevice& device, const Clip& clip, const QString& fileName);

} // namespace evo
