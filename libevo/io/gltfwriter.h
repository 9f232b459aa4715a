#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/motion.h"

#include <QString>

class QIODevice;

namespace evo {

// Writes a clip as glTF 2.0: binary GLB when `binary`, otherwise a .gltf JSON file with its
// buffer embedded as a base64 data URI (so the one device holds everything).
//
// What the file holds (glTF's metres, +Y up and front +Z when the clip says its units
// (Clip::metresPerUnit) or axes (Clip::axes): the clip is turned and scaled into them by
// reframeClip(); otherwise the clip's numbers and axes as they are, i.e. Y up for BVH, which
// glTF readers take as metres):
// - one node per joint (named after it, rest translation = OFFSET, rest rotation identity)
//   and one leaf node "<joint>_end" per End Site, all children of their parent joint; the
//   scene's top nodes are the root joint and the anchor below;
// - a skin of the joints and, when there are End Sites, a second skin of the End Sites, with
//   inverse bind matrices of that rest pose (readers such as Blender make bones only of skin
//   joints), and a one-point mesh "<clip>_anchor" that uses the joints' skin (so Assimp sees
//   the joints as bones);
// - one animation named after the clip: LINEAR samplers with one key per frame at
//   k × frameTime seconds, a rotation sampler for every joint (unit quaternions, sign-
//   continuous so consecutive keys have a non-negative dot product) and a translation
//   sampler for every joint that has position channels; when the clip has foot contacts
//   (Clip::contacts), the animation's "extras" are {"contacts": contactsJson(), "frameTime":
//   seconds}: spans of frames, frame k being the key at k × frameTime.
// Errors: an invalid clip (Clip::validate()), values too large for 32-bit floats, or a
// device that does not take every byte; they name `fileName`. On error the device may hold
// part of the file.
Status writeGltf(QIODevice& device, const Clip& clip, const QString& fileName, bool binary);

} // namespace evo
