#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <QStringList>

#include <vector>

namespace evo {

// Genotypes built in one step, every coefficient bound to a gene at once (where a lattice
// point is bound one at a time in the editor).

// Seed 2's blueprint on joints: one displacement deformer over every rotation channel of
// `joints` (in skeleton order) with `harmonics` harmonics, and one gene per Fourier
// coefficient in degrees: "<name>.<channel label>.a0" within ±amplitudeDegrees and a_k, b_k
// within ±amplitudeDegrees / k (higher harmonics move less), all defaulting to 0 (the input).
// The coefficients of one channel mutate and cross over as one curve (crossoverUnits()).
// Appended at the end of the space. Errors: no joint, a joint the clip does not have, joints
// without rotation channels, an empty or taken name, harmonics outside 1…8.
Result<SearchSpace> addBlueprintGenotype(const SearchSpace& space, const Clip& clip, const QStringList& joints,
                                         const QString& name, int harmonics = 3, double amplitudeDegrees = 10.0);

// Seed 3's scale and offset per channel: one scale/offset deformer pivoting about each
// channel's mean, an "s" gene in % (80 … 125, default 100) and an "o" gene (rotation: ±10°;
// position: ±5 % of the clip's value range, in file units, unit "units") per channel. Appended at the end
// of the space. Errors: no channel, a channel the clip does not have, an empty or taken name.
Result<SearchSpace> addScaleOffsetGenotype(const SearchSpace& space, const Clip& clip, const std::vector<ChannelRef>& channels,
                                           const QString& name);

// Issue 15's mirror gene: a MirrorDeformer `name` and a boolean gene of the same name (0 … 1,
// default 0: below 0.5 the motion as it is, from 0.5 left and right swapped). Appended at the
// end of the space. Errors: a body without sides (mirrorJointMap's reason), a space with a
// mirror deformer already (two would cancel), an empty or taken name.
Result<SearchSpace> addMirrorGene(const SearchSpace& space, const Clip& clip, const QString& name = QStringLiteral("mirror"));

} // namespace evo
