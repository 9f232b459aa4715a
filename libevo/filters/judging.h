#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/skeleton.h"

#include <vector>

namespace evo {

// What the filters share to judge a child against its input (issue 12): the one conversion of
// file units to centimetres, the mapping of a child's frame to the input's, and the worst
// frames of a per-frame term.

// Files carry no units (BVH has none, and imports are read in the file's own units), so the
// body's standing height H (bodyHeight(), file units) is taken to be kAssumedBodyHeightCm.
// Every filter score and tolerance in cm, cm³ or cm/s goes through this one factor.
constexpr double kAssumedBodyHeightCm = 175.0;
// Centimetres per file unit for this skeleton: kAssumedBodyHeightCm / bodyHeight(). > 0.
double centimetresPerUnit(const Skeleton& skeleton);

// The input frame that frame `frame` of a `frames`-frame child is compared with: the same
// index when the lengths agree, otherwise the proportional one (rounded), so a child
// retimed by its genes is compared phase by phase. -1 when the input has no frames.
inline int referenceFrame(int frame, int frames, int inputFrames)
{
    if (inputFrames <= 0)
        return -1;
    if (frames == inputFrames || frames <= 1)
        return frame < inputFrames ? frame : inputFrames - 1;
    const long long scaled = (2LL * frame * (inputFrames - 1) + (frames - 1)) / (2LL * (frames - 1));
    return int(scaled);
}

// The share of frames, from the top, a filter's score looks at: its score is the
// kScoreQuantile quantile of the per-frame added terms (balance, collision), so "for a tenth of
// the clip it is at least this much worse than the input". A mean over all frames would dilute
// a fault the body shows in part of every cycle (single support, legs passing) to the level of
// a harmless variant's noise; the maximum would follow a single noisy frame.
constexpr double kScoreQuantile = 0.9;

// The p-quantile (0..1) of the values (the element at index floor(p · (n − 1)) in sorted
// order), reordering them. 0 for no values.
double quantile(std::vector<double>& values, double p);
// A filter's score from its per-frame terms: their kScoreQuantile quantile, interpolated
// linearly between the two nearest order statistics (so a 17-frame clip's score does not jump
// from one frame's term to the next). 0 for no frames.
double scoreOf(std::vector<double> perFrame);

// A frame and its term, for "why did it fail" reports.
struct FrameTerm {
    int frame = -1;
    double value = 0.0;
    bool operator==(const FrameTerm&) const = default;
};
// The `count` frames with the largest positive terms, largest first (ties: lower frame first).
std::vector<FrameTerm> worstFrames(const std::vector<double>& perFrame, int count);
// The frame with the largest positive term; -1 when none is positive.
int worstFrame(const std::vector<double>& perFrame);

} // namespace evo
