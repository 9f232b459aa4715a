#include "libevo/curves/channelcurve.h"

#include "libevo/motion/rotation.h"

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

double bezier(double p0, double p1, double p2, double p3, double u)
{
    const double v = 1.0 - u;
    return v * v * v * p0 + 3.0 * v * v * u * p1 + 3.0 * v * u * u * p2 + u * u * u * p3;
}

double bezierDerivative(double p0, double p1, double p2, double p3, double u)
{
    const double v = 1.0 - u;
    return 3.0 * (v * v * (p1 - p0) + 2.0 * v * u * (p2 - p1) + u * u * (p3 - p2));
}

} // namespace

double bezierSegmentValue(double p0, double p1, double p2, double p3, double u)
{
    return bezier(p0, p1, p2, p3, u);
}

double bezierSegmentParameter(double x0, double x1, double x2, double x3, double t)
{
    const double span = x3 - x0;
    // Handles at thirds make time linear in u: the common case of sampled curves.
    if (std::abs(x1 - (x0 + span / 3.0)) <= 1e-12 * span && std::abs(x2 - (x3 - span / 3.0)) <= 1e-12 * span)
        return std::clamp((t - x0) / span, 0.0, 1.0);
    double lo = 0.0, hi = 1.0, u = std::clamp((t - x0) / span, 0.0, 1.0);
    for (int i = 0; i < 60; ++i) {
        const double x = bezier(x0, x1, x2, x3, u) - t;
        if (std::abs(x) <= 1e-12 * std::max(1.0, span))
            break;
        (x < 0 ? lo : hi) = u;
        const double d = bezierDerivative(x0, x1, x2, x3, u);
        double next = d > 0 ? u - x / d : -1.0;
        if (!(next > lo && next < hi)) // Newton left the bracket: bisect instead
            next = 0.5 * (lo + hi);
        u = next;
    }
    return u;
}

namespace {
double solveTime(double x0, double x1, double x2, double x3, double t) { return bezierSegmentParameter(x0, x1, x2, x3, t); }
} // namespace

ChannelCurve ChannelCurve::fromKeys(std::vector<BezierKey> keys)
{
    ChannelCurve curve;
    curve.mKeys = std::move(keys);
    curve.clampHandles();
    return curve;
}

ChannelCurve ChannelCurve::fromSamples(std::span<const double> values, double firstTime, double step)
{
    std::vector<BezierKey> keys(values.size());
    const size_t n = values.size();
    for (size_t i = 0; i < n; ++i) {
        const double t = firstTime + double(i) * step;
        double slope = 0.0; // value per frame
        if (n > 1) {
            const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
            slope = (values[b] - values[a]) / (double(b - a) * step);
        }
        const double h = step / 3.0;
        keys[i].point = {t, values[i]};
        keys[i].left = {t - h, values[i] - slope * h};
        keys[i].right = {t + h, values[i] + slope * h};
    }
    return fromKeys(std::move(keys));
}

void ChannelCurve::clampHandles()
{
    for (size_t i = 0; i < mKeys.size(); ++i) {
        BezierKey& k = mKeys[i];
        // Handles point away from their key in time (or sit on it).
        if (k.left.x() > k.point.x())
            k.left.x() = k.point.x();
        if (k.right.x() < k.point.x())
            k.right.x() = k.point.x();
    }
    for (size_t i = 0; i + 1 < mKeys.size(); ++i) {
        BezierKey& a = mKeys[i];
        BezierKey& b = mKeys[i + 1];
        const double span = b.point.x() - a.point.x();
        const double h1 = a.right.x() - a.point.x();
        const double h2 = b.point.x() - b.left.x();
        if (h1 + h2 > span && h1 + h2 > 0) {
            // Shrink both handles towards their keys, keeping their directions.
            const double f = span / (h1 + h2);
            a.right = a.point + (a.right - a.point) * f;
            b.left = b.point + (b.left - b.point) * f;
        }
    }
}

bool ChannelCurve::isFunctionOfTime() const
{
    for (size_t i = 0; i < mKeys.size(); ++i) {
        const BezierKey& k = mKeys[i];
        if (!k.point.allFinite() || !k.left.allFinite() || !k.right.allFinite())
            return false;
        if (k.left.x() > k.point.x() || k.right.x() < k.point.x())
            return false;
        if (i + 1 < mKeys.size()) {
            const BezierKey& b = mKeys[i + 1];
            const double span = b.point.x() - k.point.x();
            if (!(span > 0))
                return false;
            if ((k.right.x() - k.point.x()) + (b.point.x() - b.left.x()) > span * (1 + 1e-12))
                return false;
        }
    }
    return true;
}

double ChannelCurve::evaluate(double time) const
{
    if (mKeys.empty())
        return 0.0;
    if (time <= mKeys.front().point.x())
        return mKeys.front().point.y();
    if (time >= mKeys.back().point.x())
        return mKeys.back().point.y();
    const auto next = std::upper_bound(mKeys.begin(), mKeys.end(), time,
                                       [](double t, const BezierKey& k) { return t < k.point.x(); });
    const BezierKey& b = *next;
    const BezierKey& a = *(next - 1);
    if (time == a.point.x())
        return a.point.y();
    const double u = solveTime(a.point.x(), a.right.x(), b.left.x(), b.point.x(), time);
    return bezier(a.point.y(), a.right.y(), b.left.y(), b.point.y(), u);
}

std::vector<double> ChannelCurve::sample(int count, double firstTime, double step) const
{
    std::vector<double> out(size_t(std::max(0, count)));
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = evaluate(firstTime + double(i) * step);
    return out;
}

ChannelCurve ChannelCurve::fitted(double tolerance) const
{
    const size_t n = mKeys.size();
    if (n <= 2)
        return *this;
    // Slope of each key, from its handles (value per frame).
    std::vector<double> slope(n);
    for (size_t i = 0; i < n; ++i) {
        const BezierKey& k = mKeys[i];
        const Eigen::Vector2d d = k.right - k.left;
        slope[i] = d.x() > 0 ? d.y() / d.x() : 0.0;
    }
    auto segment = [&](size_t i, size_t j) {
        const double h = (mKeys[j].point.x() - mKeys[i].point.x()) / 3.0;
        BezierKey a = mKeys[i], b = mKeys[j];
        a.right = a.point + Eigen::Vector2d(h, slope[i] * h);
        b.left = b.point - Eigen::Vector2d(h, slope[j] * h);
        return std::pair{a, b};
    };
    std::vector<bool> keep(n, false);
    keep.front() = keep.back() = true;
    std::vector<std::pair<size_t, size_t>> pending{{0, n - 1}};
    while (!pending.empty()) {
        const auto [i, j] = pending.back();
        pending.pop_back();
        if (j <= i + 1)
            continue;
        const auto [a, b] = segment(i, j);
        const ChannelCurve piece = fromKeys({a, b});
        size_t worst = i;
        double worstError = tolerance;
        for (size_t k = i + 1; k < j; ++k) {
            const double e = std::abs(piece.evaluate(mKeys[k].point.x()) - mKeys[k].point.y());
            if (e > worstError) {
                worstError = e;
                worst = k;
            }
        }
        if (worst != i) {
            keep[worst] = true;
            pending.push_back({i, worst});
            pending.push_back({worst, j});
        }
    }
    std::vector<size_t> kept;
    for (size_t i = 0; i < n; ++i)
        if (keep[i]) kept.push_back(i);
    std::vector<BezierKey> keys;
    for (size_t s = 0; s < kept.size(); ++s) {
        BezierKey k = mKeys[kept[s]];
        if (s > 0)
            k.left = segment(kept[s - 1], kept[s]).second.left;
        if (s + 1 < kept.size())
            k.right = segment(kept[s], kept[s + 1]).first.right;
        keys.push_back(k);
    }
    return fromKeys(std::move(keys));
}

void unwrapAngles(std::span<double> degrees)
{
    for (size_t i = 1; i < degrees.size(); ++i)
        degrees[i] = unwrapDegrees(degrees[i], degrees[i - 1]);
}

} // namespace evo
