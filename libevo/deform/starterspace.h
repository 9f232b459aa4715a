#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"

namespace evo {

struct StarterOptions {
    // One gene per left/right pair of joints driving both, mirrored (the same anatomical
    // direction on both sides), instead of a gene per side.
    bool symmetric = false;
    // Step timing (genes "timing.t1" … "timing.t3") and the tempo of the whole clip ("tempo").
    bool timing = true;
};

// A search space to start from, for any clip (motionevo-cli init), built on the body found by
// its shape (findBodyRoles):
// - one lattice per joint (so a joint mask freezes exactly that joint) for the arms from the
//   shoulder (upper arm, forearm), the legs from the hip (thigh, shin, foot), every spine
//   joint, the neck and the head — quadrupeds get their four legs, other bodies the first
//   joints of their longest chains;
// - on the same channel on both sides: the joint's rotation channel whose axis is most aligned
//   with the body's left (up × forward) at the clip's first frame, i.e. the one that carries the
//   swing in the sagittal plane; upper arms and thighs also get their channel most aligned with
//   forward (the side-to-side swing) through a scale–offset deformer;
// - genes in units a designer reads: "<role>.swing" the swing's amplitude in % of the input's
//   (the lattice's scale, about the channel's middle — about its straight end for the knees
//   and elbows, so a straight leg stays straight); "<role>.pitch" an offset in degrees,
//   positive where the bone's far end moves forward (or up), for knees and elbows positive
//   bending further; "<role>.bend" an offset in degrees at the middle of the clip, fading to 0
//   at its ends (a lattice's middle column, so a loop still loops); "<role>.spread" the side
//   swing in degrees, positive outward (or raising the arm);
// - timing: "timing.t1" … "timing.t3" move the inner column times, in frames, of one lattice
//   over every moving channel (±15 % of the column spacing: steps come early or late, the
//   feet stay planted because the root travels with them), and "tempo" the speed of the whole
//   clip in % (a TempoDeformer: 80–125 %, same frames, shorter or longer frame time).
// Ranges stay plausible: swing 50–180 % (legs 70–150 %), offsets within ±25°, bends ±20°.
// Role names are "leftUpperArm", "rightShin", "spine1", "neck", "head", … (symmetric:
// "upperArm", "shin"). Fails only for a clip with a single frame or without any moving
// rotation channel.
Result<SearchSpace> starterSearchSpace(const Clip& clip, const StarterOptions& options = {});

// A lattice box for one channel of the clip (by frame channel index): the range of its values
// over the clip — unwrapped for rotations, as the Phenotyper sees them — with a margin of a
// tenth of the range on each side and at least one unit of height.
LatticeChannel latticeChannelFor(const Clip& clip, int channel);

} // namespace evo
