#include "libevo/curves/channelcurve.h"
#include "libevo/deform/apply.h"

#include <algorithm>
#include <cmath>

namespace evo {

std::vector<double> LatticeDeformer::columnTimes(std::span<const double> attrs) const
{
    const int n = columns;
    const double span = endFrame - startFrame;
    const double nominal = span / (n - 1);
    const double gap = 0.1 * nominal;
    std::vector<double> t(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        t[size_t(i)] = startFrame + nominal * i;
        if (i > 0 && i + 1 < n)
            t[size_t(i)] += attrs[size_t(columnTimeIndex(i))] + attrs[kShift];
    }
    t.front() = startFrame;
    t.back() = endFrame;
    // Forward then backward: each inner column at least `gap` after the one before it and
    // before the one after it. Both passes together always succeed since (n − 1) · gap < span.
    for (int i = 1; i + 1 < n; ++i)
        t[size_t(i)] = std::max(t[size_t(i)], t[size_t(i - 1)] + gap);
    for (int i = n - 2; i > 0; --i)
        t[size_t(i)] = std::min(t[size_t(i)], t[size_t(i + 1)] - gap);
    return t;
}

namespace detail {

namespace {

// Bernstein basis B_{i,n}(x), i = 0..n, into `out` (size n + 1).
void bernstein(int n, double x, std::vector<double>& out)
{
    out.assign(size_t(n + 1), 0.0);
    out[0] = 1.0;
    const double y = 1.0 - x;
    for (int k = 1; k <= n; ++k) { // de Casteljau-like build-up, stable for x in [0, 1]
        double saved = 0.0;
        for (int i = 0; i < k; ++i) {
            const double b = out[size_t(i)];
            out[size_t(i)] = saved + y * b;
            saved = x * b;
        }
        out[size_t(k)] = saved;
    }
}

struct LatticeMap {
    const LatticeDeformer& d;
    std::span<const double> attrs;
    std::vector<double> columnTime;
    bool timeMoves = false;
    mutable std::vector<double> bs, bw;

    bool valueMoves = true; // false: scale 1, offset 0 and every point offset 0 (a time-only lattice)

    LatticeMap(const LatticeDeformer& deformer, std::span<const double> a)
        : d(deformer), attrs(a), columnTime(deformer.columnTimes(a))
    {
        valueMoves = attrs[LatticeDeformer::kScale] != 1.0 || attrs[LatticeDeformer::kOffset] != 0.0;
        for (int i = 1; i + 1 < d.columns && !valueMoves; ++i)
            for (int j = 0; j < d.rows; ++j)
                valueMoves = valueMoves || attrs[size_t(d.pointIndex(i, j))] != 0.0;
        const double nominal = (d.endFrame - d.startFrame) / (d.columns - 1);
        for (int i = 1; i + 1 < d.columns; ++i)
            timeMoves |= columnTime[size_t(i)] != d.startFrame + nominal * i;
    }

    // (time, value) → deformed (time, value) for a channel with box [lo, hi].
    Eigen::Vector2d map(const Eigen::Vector2d& p, double lo, double hi) const
    {
        const double span = d.endFrame - d.startFrame;
        const double s = (p.x() - d.startFrame) / span;
        const bool inside = s >= 0.0 && s <= 1.0;
        const double sc = std::clamp(s, 0.0, 1.0);
        bernstein(d.columns - 1, sc, bs);
        const double v = value(bs.data(), p.y(), lo, hi);
        double time = p.x();
        if (inside && timeMoves) {
            time = 0.0;
            for (int i = 0; i < d.columns; ++i)
                time += bs[size_t(i)] * columnTime[size_t(i)];
        }
        return {time, v};
    }

    // The deformed value of `y` at a time whose column weights are `columnWeights`.
    double value(const double* columnWeights, double y, double lo, double hi) const
    {
        const double height = hi - lo;
        const double w = (y - lo) / height;
        bernstein(d.rows - 1, w, bw);
        // Value: Σ B_i(s) B_j(w) (j / (rows − 1) + Δ_ij) = w + Σ_inner B_i(s) Σ_j B_j(w) Δ_ij.
        double box = w;
        for (int i = 1; i + 1 < d.columns; ++i) {
            double column = 0.0;
            for (int j = 0; j < d.rows; ++j)
                column += bw[size_t(j)] * attrs[size_t(d.pointIndex(i, j))];
            box += columnWeights[i] * column;
        }
        const double centre = 0.5 * (lo + hi);
        double value = lo + box * height;
        return centre + attrs[LatticeDeformer::kScale] * (value - centre) + attrs[LatticeDeformer::kOffset] * height;
    }
};

} // namespace

namespace {

// What moving time does to a channel's sampled curve (fromSamples: a key per frame, handles a
// third of a frame away) is the same for every channel of the lattice, since the lattice's
// time map depends on time alone: where each key and handle lands in time, which handles
// ChannelCurve::fromKeys clamps or shrinks, and at which segment and parameter each frame is
// sampled back. Worked out once per apply; each channel then only maps its values. The result
// is bit for bit what deforming each channel's ChannelCurve and evaluating it gives.
struct TimeWarp {
    static constexpr int kLeft = 0, kPoint = 1, kRight = 2;
    int first = 0, count = 0;
    std::vector<double> time[3];         // per key, mapped time of its left handle, point, right handle
    std::vector<double> leftShrink, rightShrink; // per key: the handle's shrink factor (1: none)
    std::vector<double> bs[3];           // per part, key-major: the column weights at the key's input time
    std::vector<int> segment;            // per frame: the key starting its segment; -1 first value, -2 last value
    std::vector<double> u;               // per frame: the segment parameter

    TimeWarp(const LatticeMap& lattice, int firstFrame, int lastFrame)
        : first(firstFrame), count(lastFrame - firstFrame + 1)
    {
        const LatticeDeformer& d = lattice.d;
        const double span = d.endFrame - d.startFrame, h = 1.0 / 3.0;
        for (int part = 0; part < 3; ++part) {
            time[part].resize(size_t(count));
            bs[part].resize(size_t(count) * size_t(d.columns));
        }
        std::vector<double> w;
        for (int k = 0; k < count; ++k) {
            const double t = first + k;
            const double at[3] = {t - h, t, t + h};
            for (int part = 0; part < 3; ++part) {
                const double s = (at[part] - d.startFrame) / span;
                bernstein(d.columns - 1, std::clamp(s, 0.0, 1.0), w);
                std::copy(w.begin(), w.end(), bs[part].begin() + std::ptrdiff_t(k) * d.columns);
                double mapped = at[part];
                if (s >= 0.0 && s <= 1.0) {
                    mapped = 0.0;
                    for (int i = 0; i < d.columns; ++i)
                        mapped += w[size_t(i)] * lattice.columnTime[size_t(i)];
                }
                time[part][size_t(k)] = mapped;
            }
        }
        // fromKeys: handles never point backwards in time, then shrink where two overlap.
        for (int k = 0; k < count; ++k) {
            time[kLeft][size_t(k)] = std::min(time[kLeft][size_t(k)], time[kPoint][size_t(k)]);
            time[kRight][size_t(k)] = std::max(time[kRight][size_t(k)], time[kPoint][size_t(k)]);
        }
        leftShrink.assign(size_t(count), 1.0);
        rightShrink.assign(size_t(count), 1.0);
        for (int k = 0; k + 1 < count; ++k) {
            const double segmentSpan = time[kPoint][size_t(k + 1)] - time[kPoint][size_t(k)];
            const double h1 = time[kRight][size_t(k)] - time[kPoint][size_t(k)];
            const double h2 = time[kPoint][size_t(k + 1)] - time[kLeft][size_t(k + 1)];
            if (h1 + h2 > segmentSpan && h1 + h2 > 0) {
                const double f = segmentSpan / (h1 + h2);
                rightShrink[size_t(k)] = f;
                leftShrink[size_t(k + 1)] = f;
                time[kRight][size_t(k)] = time[kPoint][size_t(k)] + (time[kRight][size_t(k)] - time[kPoint][size_t(k)]) * f;
                time[kLeft][size_t(k + 1)] = time[kPoint][size_t(k + 1)] + (time[kLeft][size_t(k + 1)] - time[kPoint][size_t(k + 1)]) * f;
            }
        }
        // ChannelCurve::evaluate at each frame.
        segment.resize(size_t(count));
        u.assign(size_t(count), 0.0);
        const std::vector<double>& points = time[kPoint];
        for (int f = 0; f < count; ++f) {
            const double t = first + f;
            if (t <= points.front()) {
                segment[size_t(f)] = -1;
            } else if (t >= points.back()) {
                segment[size_t(f)] = -2;
            } else {
                const int b = int(std::upper_bound(points.begin(), points.end(), t) - points.begin());
                const int a = b - 1;
                segment[size_t(f)] = a;
                if (t != points[size_t(a)])
                    u[size_t(f)] = bezierSegmentParameter(points[size_t(a)], time[kRight][size_t(a)], time[kLeft][size_t(b)], points[size_t(b)], t);
            }
        }
    }
};

} // namespace

void applyLattice(const LatticeDeformer& d, std::span<const double> attrs, std::span<const int> channels, Motion& motion)
{
    const int frames = motion.frameCount();
    const int first = std::max(0, int(std::ceil(d.startFrame)));
    const int last = std::min(frames - 1, int(std::floor(d.endFrame)));
    if (last <= first)
        return;
    const LatticeMap lattice(d, attrs);
    std::vector<double> values(size_t(last - first + 1));
    if (!lattice.timeMoves) {
        for (size_t c = 0; c < channels.size(); ++c) {
            const int ch = channels[c];
            const double lo = d.channels[c].minValue, hi = d.channels[c].maxValue;
            // Time is the identity: each frame's key maps straight to its new value.
            for (int f = first; f <= last; ++f)
                motion.setValue(f, ch, lattice.map({double(f), motion.value(f, ch)}, lo, hi).y());
        }
        return;
    }
    // Deform each curve's geometry (keys and handles), then sample it back at the frames.
    const TimeWarp warp(lattice, first, last);
    const int n = warp.count;
    std::vector<double> y[3];
    for (auto& part : y)
        part.resize(size_t(n));
    for (size_t c = 0; c < channels.size(); ++c) {
        const int ch = channels[c];
        const double lo = d.channels[c].minValue, hi = d.channels[c].maxValue;
        for (int f = first; f <= last; ++f)
            values[size_t(f - first)] = motion.value(f, ch);
        // fromSamples' keys and handles, mapped in value (their time is the warp's), then
        // fromKeys's shrinking, which scales a handle's value offset like its time offset.
        for (int k = 0; k < n; ++k) {
            const size_t a = k == 0 ? 0 : size_t(k - 1), b = k + 1 == n ? size_t(n - 1) : size_t(k + 1);
            const double slope = n > 1 ? (values[b] - values[a]) / (double(b - a) * 1.0) : 0.0;
            const double h = 1.0 / 3.0, v = values[size_t(k)];
            const double in[3] = {v - slope * h, v, v + slope * h};
            for (int part = 0; part < 3; ++part) // a time-only lattice keeps values (the map is the identity, to rounding)
                y[part][size_t(k)] = lattice.valueMoves ? lattice.value(warp.bs[part].data() + std::ptrdiff_t(k) * d.columns, in[part], lo, hi)
                                                        : in[part];
        }
        for (int k = 0; k < n; ++k) {
            const double p = y[TimeWarp::kPoint][size_t(k)];
            if (warp.rightShrink[size_t(k)] != 1.0)
                y[TimeWarp::kRight][size_t(k)] = p + (y[TimeWarp::kRight][size_t(k)] - p) * warp.rightShrink[size_t(k)];
            if (warp.leftShrink[size_t(k)] != 1.0)
                y[TimeWarp::kLeft][size_t(k)] = p + (y[TimeWarp::kLeft][size_t(k)] - p) * warp.leftShrink[size_t(k)];
        }
        for (int f = 0; f < n; ++f) {
            const int a = warp.segment[size_t(f)];
            double out;
            if (a == -1)
                out = y[TimeWarp::kPoint].front();
            else if (a == -2)
                out = y[TimeWarp::kPoint].back();
            else if (double(first + f) == warp.time[TimeWarp::kPoint][size_t(a)])
                out = y[TimeWarp::kPoint][size_t(a)];
            else
                out = bezierSegmentValue(y[TimeWarp::kPoint][size_t(a)], y[TimeWarp::kRight][size_t(a)], y[TimeWarp::kLeft][size_t(a + 1)],
                                   y[TimeWarp::kPoint][size_t(a + 1)], warp.u[size_t(f)]);
            motion.setValue(first + f, ch, out);
        }
    }
}

} // namespace detail
} // namespace evo
