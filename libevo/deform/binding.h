#pragma once

// What the editor proposes when the meta-designer binds an attribute or adds a deformer —
// genes in units a designer reads, a gene's mirrored binding, names after body parts — kept
// here so that the editor, the command line and the starter space agree. Pure.

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <QString>

#include <vector>

namespace evo {

// A gene for one attribute of a deformer, named "<deformer>.<attribute>", in the designer's units:
// - a curve's value ("offset", a lattice point "p<i>_<j>", a scale/offset "<channel>.o", a
//   blueprint coefficient): degrees on rotation channels ("°"), otherwise the file's length
//   ("units"), measured where the attribute moves the curve most — a gene of 10° moves one of
//   the deformer's curves by 10° at the frame it pulls hardest (on the input, the deformer
//   alone); default 0 (the space as it is); range ± half a box height in those units for a
//   lattice, else ± 10° (± 5 % of the channel's range of values for a position);
// - a column time "t<i>" or the window's "shift": frames, its value now as the default, ± 45 %
//   of the column spacing around it;
// - "scale", "<channel>.s", "tempo": %, the value now × 100 as the default, 50 … 150 %
//   (tempo 80 … 125 %).
// Errors: no such deformer or attribute, an attribute already bound to a gene, a value
// attribute that does not move the clip (a lattice point whose row the curve never nears).
Result<Gene> suggestGene(const SearchSpace& space, const Clip& clip, int deformer, const QString& attribute);

// Where a gene's mirror image acts: the deformer over the same channels of the joints in the
// same roles on the other side of the body (findBodyRoles, never names; same kind, same grid and
// window for a lattice), and the same attribute there. Found only when it exists and that
// attribute is not bound yet.
struct MirrorTarget {
    int deformer = -1;
    QString attribute;
    double factor = 1.0; // the link's factor: the mirrored side's own units, with its sign
};
// The sign makes the other side move as this side's mirror image across the body's plane of up
// and forward: a positive turn that swings the left arm forward swings the right arm forward.
// Time and scale attributes keep their sign. Errors: a midline deformer, no mirrored deformer,
// channels whose mirror images need different signs, the target already bound.
Result<MirrorTarget> mirrorTarget(const SearchSpace& space, const Clip& clip, const Gene& gene);

// `gene` with its mirror target as a link (one gene driving both sides, mirrored).
Result<Gene> withMirror(const SearchSpace& space, const Clip& clip, Gene gene);

// A name for a deformer over these joints (indices into the clip's skeleton) after the body
// part they make up, by role: one joint's role ("left thigh"); a whole limb or part of it
// ("left leg", "right arm", "spine", "neck"); both legs or both arms ("legs", "arms"); else
// the first joint's role and how many more ("left thigh + 3"). Joints without a role go by
// their names. Never empty (a clip without joints: "deformer").
QString bodyPartName(const Clip& clip, const std::vector<int>& joints);

// `base`, or "<base> 2", "<base> 3", … : the first that no deformer of the space has.
QString freeDeformerName(const SearchSpace& space, const QString& base);

} // namespace evo
