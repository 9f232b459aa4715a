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
    // A boolean gene "mirror" (a MirrorDeformer: below 0.5 as it is, from 0.5 left and right
    // swapped), so half the children walk on the other foot. Refused for a body without sides.
    bool mirror = false;
};

// A search space to start from, for any clip (motionevo-cli init), built on the body found by
// its shape (findBodyRoles(clip)), never on joint names:
// - one lattice per joint (so a joint mask freezes exactly that joint) for the clavicles, the
//   arms from the shoulder (upper arm, forearm), the legs from the hip (thigh, shin, foot),
//   every spine joint, the neck and the head — quadrupeds get their four legs, other bodies the
//   first three joints of their (at most six) longest chains, a body without roles the six
//   joints that move most; each lattice spans the whole clip, 5 columns × 2 rows;
// - on the same channel on both sides: the joint's rotation channel whose axis is most aligned
//   with the body's left over the clip's frames — the one that carries the swing in the
//   sagittal plane — with the body's frame (forward, left, up) read off the posed joints (hip
//   to hip and shoulder to shoulder, pelvis to chest), so it holds for rigs whose rest pose is
//   not a standing pose and for walks that turn; upper arms, thighs, spine joints and the neck
//   also get the channel most aligned with forward (the side swing) through a scale–offset
//   deformer;
// - genes in units a designer reads: "<role>.swing" the swing's amplitude in % of the input's
//   (the lattice's scale about the channel's middle — about its straight end for knees and
//   elbows, so a straight leg stays straight); "<role>.pitch" an offset in degrees, positive
//   where the bone's far end moves forward (or up), for knees and elbows positive bending
//   further; "<role>.bend" degrees at the middle of the clip fading to 0 at its ends (the
//   middle column's points, so a loop still loops); "<role>.spread" / ".tilt" the side swing
//   in degrees, positive outward (or raising the arm; for the midline, to the left). The spine's
//   joints share "spine.*" genes in total degrees, each joint taking an even share.
// - timing: "timing.t1" … "timing.t3" move the inner column times, in frames, of one lattice
//   over every moving channel (±20 % of the column spacing, 5 % of the clip: parts of the clip
//   come early or late; the root travels with the limbs, so the feet stay planted), and
//   "tempo" the speed of the whole clip in % (a TempoDeformer, 80–125 %: same frames, the frame
//   time divided by the tempo).
// Ranges stay plausible, and the legs and timing narrow enough that children judged against the
// input pass balance and foot skate (at most 2 best-effort children in 25 over three scripted
// generations on every shared clip): arms swing 40–220 %, pitch ±30° (elbows −10…+45°), spread
// −5…+40°, bends ±25°; legs swing 85–125 %, pitch and bend within ±8°, spread −2…+4°; the spine
// ±25° lean, ±20° bend, ±12° tilt in all; neck ±20°. Role names are "leftUpperArm",
// "rightShin", "spine1", "neck", … (symmetric: "upperArm", "shin"). Deterministic. Fails only
// for a clip with a single frame or without any rotation channel on a varied joint, and with
// `mirror` for a body without sides (mirrorJointMap's reason).
Result<SearchSpace> starterSearchSpace(const Clip& clip, const StarterOptions& options = {});

// A lattice box for one channel of the clip (by frame channel index): the range of its values
// over the clip — unwrapped for rotations, as the Phenotyper sees them — with a margin of a
// tenth of the range on each side and at least one unit of height.
LatticeChannel latticeChannelFor(const Clip& clip, int channel);

} // namespace evo
