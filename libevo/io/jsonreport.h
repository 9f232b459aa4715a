#pragma once

#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <QByteArray>

namespace evo {

// The JSON documents motionevo-cli prints (one line each, UTF-8). The shapes are a
// contract other tools rely on; change them only with a version note in the README.

// {"joints":[names], "joint_count":N, "frames":F, "frame_time":s, "channels":C, "end_sites":E}
QByteArray clipInfoJson(const Clip& clip);

// {"joints":[names], "positions":[[[x,y,z] per joint] per frame]}: world positions in file
// units, joints in file order, End Sites excluded. Numbers in shortest round-trip form.
QByteArray positionsJson(const Clip& clip);

// [{"name":…, "min":…, "max":…, "default":…, "unit":"°"|"frames"|"%"|"",
//   "target":"<deformer>.<attribute>", "also":["<deformer>.<attribute>", …] (links only)}, …]
// in gene order; min, max and default in the gene's unit.
QByteArray genesJson(const SearchSpace& space);

} // namespace evo
