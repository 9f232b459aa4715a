#pragma once

#include "libevo/filters/balance.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/motion.h"
#include "libevo/motion/skeleton.h"

#include <cmath>
#include <span>
#include <vector>

namespace evo {

// Foot skate: planted feet that slide over the ground, judged against the input (issue 12):
// per foot and frame, the slide beyond the input's own at that frame, in cm per second of clip.

struct FootSkateSettings {
    bool enabled = true;
    double tolerance = 0.0;     // cm/s: largest accepted FootSkateResult::skate
    double contactHeight = 0.0; // contact detection, as in BalanceSettings
    double contactSpeed = 0.0;
    int upAxis = 1;
    double groundLevel = NAN;
    double maxSoleOffset = INFINITY;

    ContactSettings contactSettings() const { return {upAxis, contactHeight, contactSpeed, groundLevel, maxSoleOffset}; }
};

// The default tolerance, cm/s of sliding beyond the input's (both feet together). Measured
// 2026-12-18: the root's travel halved scores 21 (CMU 01_01) to 81 cm/s on every travelling
// shared clip; three unfiltered generations of the starter spaces have medians of 0-6.8 cm/s.
constexpr double kSkateToleranceCm = 10.0;

// Contact detection as the balance defaults (relative to the body height H); the tolerance is
// kSkateToleranceCm (see footskate.cpp).
FootSkateSettings defaultFootSkateSettings(const Skeleton& skeleton, double frameTime, int frameCount);

// Feet are told apart by their Side; kFeet slots per frame: Left, Right and None.
constexpr int kFeet = 3;

// The input's own slides a child is judged against: its FootSkateResult::slide (file units,
// kFeet per frame). Empty: nothing to subtract (the absolute figures).
struct FootSkateReference {
    std::span<const double> slide;
    double cmPerUnit = 1.0; // centimetresPerUnit() of the skeleton
    // The input's GroundContacts::frames (same foot points): where the input stands. Null: none.
    const std::vector<std::vector<int>>* planted = nullptr;
};

struct FootSkateResult {
    double skate = 0.0; // cm/s: Σ of addedSlide over the frames / the clip's duration
    int steps = 0;      // (foot, frame) terms with a planted foot
    std::vector<double> slide;      // frame-major, kFeet per frame: that foot's slide into the
                                    // frame (file units, absolute; 0 where it is not planted)
    std::vector<double> addedSlide; // per frame, cm: Σ over feet of max(0, slide − the input's)
    bool pass = true;   // skate <= tolerance
};

// The distance planted feet slide: for every pair of consecutive frames and every foot (side)
// with points in contact (detectContacts()) in both frames, the smallest ground-plane
// displacement among those points' sole points, summed. The smallest, because a foot rolling over its heel
// or toes keeps that point still while the others move: only a foot whose every touching point
// moves is sliding. Displacements are taken over about 1/30 s (k frames: 1 at 30 fps, 4 at
// 120 fps) and divided by k, so that mocap jitter does not add up with the frame rate. A foot
// sliding d per frame adds d per term, however many of its points touch.
// Without a reference, slides faster than contactSpeed are not contact at all, so they escape.
// Judged against `reference`: a point the input has planted at referenceFrame(f) counts as
// planted in the motion too whenever its sole point is within contactHeight of the ground, at
// any speed (so halving a walk's travel, which drags the feet faster than contactSpeed, is
// caught); each foot's slide into frame f counts only beyond the input's for
// that foot at referenceFrame(f); skate = Σ of those (cm) / (frameCount · frameTime), so a foot
// sliding d cm per frame more than the input's for the whole clip scores d / frameTime cm/s.
// `poses` is the FK of `motion` with End Sites; `contacts` come from detectContacts() on those
// poses with settings.contactSettings() (the same as the balance filter's with the defaults).
// Disabled settings give an empty passing result. Pure.
FootSkateResult evaluateFootSkate(const GroundContacts& contacts, const Motion& motion, const Poses& poses,
                                  const FootSkateSettings& settings, const FootSkateReference& reference);
// Convenience: detectContacts() from the skeleton, then the above, judged against `reference`
// (empty: absolute) with the skeleton's centimetresPerUnit().
FootSkateResult evaluateFootSkate(const Skeleton& skeleton, const Motion& motion, const Poses& poses,
                                  const FootSkateSettings& settings, const std::vector<double>& reference = {});

} // namespace evo
