#pragma once

// Seamless loops from clips that start and stop (mocap): find the best cycle, close what is left
// of the difference between its ends, keep the root's travel and heading going. Pure.

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <vector>

namespace evo {

// How far apart two frames' poses are, for loops: the largest distance between a joint's
// position relative to the root in the body's own heading frame (the heading — the turn about
// up — taken out, so a walk that turns still matches itself), plus the difference in the root's
// height; file units. `poseSteps` gives it between consecutive frames.
class LoopMetric {
public:
    explicit LoopMetric(const Clip& clip);
    double distance(int a, int b) const;
    int frameCount() const { return mFrames; }
    double bodyHeight() const { return mHeight; }
    // The step from each frame to the next (frameCount − 1 values).
    std::vector<double> steps() const;
    // The 95th percentile of steps(): how large a frame-to-frame change the clip itself makes.
    double typicalStep() const;

private:
    int mFrames = 0, mJoints = 0;
    double mHeight = 1.0;
    std::vector<float> mFeatures; // per frame: root-relative, heading-free joint positions, then the root height
};

struct LoopOptions {
    double minSeconds = 0.8; // the shortest cycle
    double maxSeconds = 4.0; // the longest (at least twice minSeconds)
};

struct LoopResult {
    int start = 0, end = 0;  // the cycle is frames [start, end); frame `end` is where the next cycle starts
    int frames = 0;          // end − start
    double wrapBefore = 0.0; // the step from the last frame back to the first, as a fraction of body height: the raw cycle's
    double wrapAfter = 0.0;  // … and the loop's
    double typicalStep = 0.0; // the input's 95th-percentile frame step, as a fraction of body height
    Clip clip;               // the loop: `frames` frames at the input's frame time
};

// The best cycle of at least minSeconds that is a real cycle — the root travels (at least a
// tenth of the body's height over the ground) and each foot has a stance (ground contact on
// both sides within it) — found by the smallest distance between the poses at its two ends.
// Its remaining difference is closed over the cycle: every channel moves linearly by the
// fraction of the cycle elapsed so that the frame after the last would equal the first, except
// the root's travel over the ground and its heading, which carry on across the wrap (the root's
// tilt and height are closed). Errors: a clip shorter than minSeconds, no cycle that travels
// with a stance on each foot (named: a walk in place, no contact found, …); each says when
// the clip already loops (clipLoops).
Result<LoopResult> makeLoop(const Clip& clip, const LoopOptions& options = {});

// A search space built on a clip of `frames` frames, moved onto its excerpt [start, end) (a
// loop's cycle): a lattice over the whole clip then spans the whole excerpt; any other window
// moves with its frames and is cut to the excerpt; a displacement's pins move with their frames
// (those outside are dropped). Errors: a lattice window that falls outside the excerpt (named).
Result<SearchSpace> spaceOnExcerpt(const SearchSpace& space, int frames, int start, int end);

// Whether a clip already loops: its wrap step (last frame to first) is at most 1.5 × its
// typical step. `wrap` (optional) receives that step as a fraction of body height.
bool clipLoops(const Clip& clip, double* wrap = nullptr);

} // namespace evo
