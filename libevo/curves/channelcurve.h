#pragma once

#include <Eigen/Core>

#include <span>
#include <vector>

namespace evo {

// One key of a Bezier curve in the (time, value) plane: the key point and its two handles,
// all absolute. Time is in frames, value in the channel's units (degrees or file units).
struct BezierKey {
    Eigen::Vector2d point;
    Eigen::Vector2d left;  // handle towards the previous key
    Eigen::Vector2d right; // handle towards the next key

    bool operator==(const BezierKey&) const = default;
};

// A piecewise cubic Bezier curve that is a function of time: key times strictly increase,
// each handle lies within its segment's time span, and in every segment the two handles'
// time lengths add up to at most the segment's length (Blender's correction), which makes
// time along the segment monotonic. A plain value.
class ChannelCurve {
public:
    ChannelCurve() = default;

    // Keys in increasing time (strictly; equal times are an error for the caller to avoid);
    // handles are clamped as above.
    static ChannelCurve fromKeys(std::vector<BezierKey> keys);
    // Dense samples: value i at time firstTime + i · step becomes a key with smooth
    // (Catmull–Rom) tangents and handles at a third of each neighbouring segment, so the
    // curve passes through every sample exactly. `step` > 0.
    static ChannelCurve fromSamples(std::span<const double> values, double firstTime = 0.0, double step = 1.0);

    // A curve with fewer keys that stays within `tolerance` of this one at every key time
    // (value units). Keeps the first and last keys and the tangent directions.
    ChannelCurve fitted(double tolerance) const;

    // Value at `time`; before the first key the first value, after the last the last value.
    double evaluate(double time) const;
    // evaluate() at `count` times firstTime + i · step.
    std::vector<double> sample(int count, double firstTime = 0.0, double step = 1.0) const;

    const std::vector<BezierKey>& keys() const { return mKeys; }
    bool isEmpty() const { return mKeys.empty(); }
    double startTime() const { return mKeys.empty() ? 0.0 : mKeys.front().point.x(); }
    double endTime() const { return mKeys.empty() ? 0.0 : mKeys.back().point.x(); }

    // The invariants above, checked (true for any curve this class builds).
    bool isFunctionOfTime() const;

    bool operator==(const ChannelCurve&) const = default;

private:
    void clampHandles();

    std::vector<BezierKey> mKeys;
};

// One cubic Bezier segment (key a, a's right handle, b's left handle, key b): the parameter u
// in [0, 1] where its time is t (time monotonic in u, as in a ChannelCurve), and its value at u.
// What ChannelCurve::evaluate() does inside a segment, for code that shares one time layout
// between many curves.
double bezierSegmentParameter(double x0, double x1, double x2, double x3, double t);
double bezierSegmentValue(double p0, double p1, double p2, double p3, double u);

// Makes a sequence of angles continuous: each value is moved by a multiple of 360 to be
// within 180 of the one before (so a curve never jumps by a full turn).
void unwrapAngles(std::span<double> degrees);

} // namespace evo
