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
