#pragma once

#include "libevo/filters/contacts.h"
#include "libevo/filters/judging.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/massmodel.h"
#include "libevo/motion/motion.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <cmath>
#include <optional>
#include <span>
#include <vector>

namespace evo {

// ---------------------------------------------------------------------------------------------
// Balance (seed 1, section 4.2, eq. 1), judged against the input (issue 12): per frame, the
// distance from the zero moment point to the support polygon scaled by K about its centroid,
// beyond the input's own distance at that frame; the score is the 90th percentile of that added
// distance over the frames, in cm.

struct BalanceSettings {
    bool enabled = true;
    double tolerance = 0.0;     // cm: largest accepted BalanceResult::error (a 90th percentile over frames)
    double supportScale = 1.0;  // K
    double contactHeight = 0.0; // see ContactSettings
    double contactSpeed = 0.0;
    int upAxis = 1;
    double gravity = 981.0;     // file units per second squared
    double groundLevel = NAN;   // NaN: estimated from each clip
    double footWidth = 0.0;     // file units: the sole's breadth (see evaluateBalance())
    double smoothingTime = 0.1; // seconds either side of a frame the accelerations are fitted over
    double maxSoleOffset = INFINITY; // see ContactSettings

    ContactSettings contactSettings() const { return {upAxis, contactHeight, contactSpeed, groundLevel, maxSoleOffset}; }
};

// The score is the kScoreQuantile (90th percentile) of the per-frame added distance, not its
// mean: leaning the upper body forward pushes the ZMP out of the support in single support
// only (a third to a half of a walk's frames; in double support the polygon spans both feet).
// Measured: 40° of lower-back lean adds only 1.4-2.4 cm on average over the frames of kenney,
// CMU 01_01, CMU 02_01 and MASS walk, about what three unfiltered generations of their starter
// spaces add (medians 0.1-1.8 cm), but 3.5-7.2 cm at the 90th percentile.
// The default tolerance, cm (see kScoreQuantile). Measured 2026-12-18 against their inputs: a 40°
// forward lean of the lower back scores 3.7 (kenney) to 43 cm (MakeHuman walk1) on every shared
// biped; three unfiltered scripted generations of the starter spaces have medians of 0.1-4.3 cm;
// with the filters on no generation of any shared clip keeps a best-effort child.
constexpr double kBalanceToleranceCm = 3.0;

// Defaults that fit any clip, from the skeleton's standing height H (bodyHeight()); the
// tolerance is kBalanceToleranceCm. See balance.cpp for the numbers and why. frameTime in
// seconds.
BalanceSettings defaultBalanceSettings(const Skeleton& skeleton, double frameTime, int frameCount);

// The input's own distances that a child is judged against: per frame, the input's
// BalanceResult::frameError (file units). Empty: nothing to subtract (the absolute figures).
struct BalanceReference {
    std::span<const double> frameError;
    double cmPerUnit = 1.0; // centimetresPerUnit() of the skeleton
};

struct BalanceResult {
    double error = 0.0;       // cm: the kScoreQuantile quantile of addedError over all frames
    int flightFrames = 0;     // frames without contact in which the body is airborne (skipped)
    int unsupportedFrames = 0; // frames without contact in which the body is not airborne
    double groundLevel = 0.0;
    std::vector<std::optional<Eigen::Vector2d>> zmp;    // per frame, ground plane; none when the
                                                        // body carries < 1 % of its weight
    std::vector<std::vector<Eigen::Vector2d>> support;  // per frame: K * support polygon (empty in flight)
    std::vector<std::vector<int>> contacts;             // per frame: foot point ids in contact
                                                        // (see FootPoints)
    std::vector<double> frameError;                     // per frame: the distance from the ZMP to the
                                                        // support (file units, absolute; 0 in flight)
    std::vector<double> addedError;                     // per frame, cm: max(0, frameError(f) −
                                                        // reference(f')) with f' = referenceFrame()
    bool pass = true;                                   // error <= tolerance
};

// The balance error of a motion. The ZMP is that of point masses (the mass model's segments):
// for up axis y, x_zmp = sum m_i ((y_i'' + g) x_i - x_i'' y_i) / sum m_i (y_i'' + g), with
// heights y_i from the ground level. Accelerations are second derivatives of local quadratic
// least-squares fits (Savitzky-Golay) over +-smoothingTime, so mocap noise does not dominate and
// constant accelerations come out exact; the first and last frames use the nearest full window.
// The support polygon is the convex hull of the touching sole points' ground projections (see
// detectContacts()). Foot joints lie on the sole's centre line, so each touching point also
// stands for the two points footWidth / 2 to either side of its foot's axis (the ground
// projection of its first sole point to its last, ankle to toe tip): a single foot's support
// is a strip, not a line.
//
// A frame without contacts counts as flight (skipped, counted in flightFrames) when the body
// carries less than half its weight, as in the airborne phase of a run; otherwise nothing holds
// it up (a body tipped over with its feet in the air, say) and its term is the distance from
// the ZMP to the hull of all its foot points (scaled by K), counted in unsupportedFrames. A
// frame with contacts in which the body carries under 1 % of its weight has no ZMP and counts
// as flight too.
//
// Judged against `reference` (the input's per-frame distances, see BalanceReference): frame f
// adds max(0, frameError(f) − reference(referenceFrame(f))), in cm, and `error` is the
// kScoreQuantile quantile of that over every frame (flight frames add 0). With an empty reference every distance counts:
// the absolute figures. A motion judged against its own reference scores exactly 0.
//
// `poses` is the FK of `motion` with End Sites; `contacts` come from detectContacts() on those
// poses with settings.contactSettings() (the foot-skate filter can share them). Disabled
// settings give an empty passing result. Pure; for the 32-frame sample walk it takes 10-20
// microseconds given its contacts, 30-50 with the convenience overload (which also reads the
// joint names).
BalanceResult evaluateBalance(const GroundContacts& contacts, const Motion& motion, const Poses& poses,
                              const MassModel& model, const BalanceSettings& settings,
                              const BalanceReference& reference);
// Convenience: detectContacts() from the skeleton, then the above, judged against `reference`
// (empty: absolute) with the skeleton's centimetresPerUnit().
BalanceResult evaluateBalance(const Skeleton& skeleton, const Motion& motion, const Poses& poses,
                              const MassModel& model, const BalanceSettings& settings,
                              const std::vector<double>& reference = {});

} // namespace evo
