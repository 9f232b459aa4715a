// The lattice deformer against values worked out by hand from the Bernstein basis.

#include "libevo/curves/channelcurve.h"
#include "libevo/deform/apply.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace evo;

namespace {

Motion oneChannel(std::vector<double> values)
{
    return Motion(1, 1.0 / 30.0, std::move(values));
}

LatticeDeformer lattice(double start, double end, double lo, double hi)
{
    return LatticeDeformer::create(QStringLiteral("test"), {{{QStringLiteral("J"), Channel::Xrotation}, lo, hi}}, start,
                                   end, 5, 3);
}

const std::vector<int> kChannel{0};

} // namespace

TEST(Lattice, IdentityChangesNothing)
{
    Motion m = oneChannel({1, -4, 9.5, 3, 2.25, 7, 0, -1, 5});
    const Motion before = m;
    const LatticeDeformer d = lattice(0, 8, -5, 10);
    detail::applyLattice(d, d.attributes, kChannel, m);
    for (int f = 0; f < 9; ++f)
        EXPECT_NEAR(m.value(f, 0), before.value(f, 0), 1e-12);
}

TEST(Lattice, CentrePointOffsetFollowsTheBernsteinWeights)
{
    // Window 0–8, box 0–10, a constant 5 (w = 1/2). Moving point (2, 1) by 0.2 box heights adds
    // B₂⁴(s) · B₁²(½) · 0.2 · 10 = B₂⁴(s) · 1: 6/16 at s = ½, 6 · (¼)² (¾)² = 0.2109375 at s = ¼.
    Motion m = oneChannel(std::vector<double>(9, 5.0));
    LatticeDeformer d = lattice(0, 8, 0, 10);
    d.attributes[size_t(d.pointIndex(2, 1))] = 0.2;
    detail::applyLattice(d, d.attributes, kChannel, m);
    EXPECT_NEAR(m.value(4, 0), 5.375, 1e-12);
    EXPECT_NEAR(m.value(2, 0), 5.2109375, 1e-12);
    EXPECT_NEAR(m.value(6, 0), 5.2109375, 1e-12);
    EXPECT_EQ(m.value(0, 0), 5.0); // the window's ends do not move
    EXPECT_EQ(m.value(8, 0), 5.0);
}

TEST(Lattice, ScaleAndOffsetActAboutTheBoxCentre)
{
    Motion m = oneChannel({2, 2, 6, 6});
    LatticeDeformer d = lattice(0, 3, 0, 8); // centre 4, height 8
    d.attributes[LatticeDeformer::kScale] = 1.5;
    d.attributes[LatticeDeformer::kOffset] = 0.125; // one unit
    detail::applyLattice(d, d.attributes, kChannel, m);
    EXPECT_NEAR(m.value(0, 0), 4 + 1.5 * (2 - 4) + 1, 1e-12);
    EXPECT_NEAR(m.value(3, 0), 4 + 1.5 * (6 - 4) + 1, 1e-12);
}

TEST(Lattice, TimeShiftMovesTheContentLaterAndKeepsItAFunction)
{
    // v = f² on frames 0–16. Shifting the inner columns by +2 frames gives column times
    // 0, 6, 10, 14, 16, so the key at frame 8 lands at T(8) = (6·4 + 10·6 + 14·4 + 16)/16 = 9.75:
    // the deformed curve reaches 64 between frames 9 and 10.
    std::vector<double> values;
    for (int f = 0; f <= 16; ++f)
        values.push_back(double(f * f));
    Motion m = oneChannel(values);
    LatticeDeformer d = lattice(0, 16, 0, 256);
    d.attributes[LatticeDeformer::kShift] = 2.0;
    EXPECT_EQ(d.columnTimes(d.attributes), (std::vector<double>{0, 6, 10, 14, 16}));
    detail::applyLattice(d, d.attributes, kChannel, m);
    EXPECT_LT(m.value(9, 0), 64.0);
    EXPECT_GT(m.value(10, 0), 64.0);
    EXPECT_EQ(m.value(0, 0), 0.0);
    EXPECT_NEAR(m.value(16, 0), 256.0, 1e-9);
    for (int f = 1; f <= 16; ++f)
        EXPECT_GT(m.value(f, 0), m.value(f - 1, 0)) << f; // still increasing: time did not fold
}

TEST(Lattice, FramesOutsideTheWindowAreUntouched)
{
    Motion m = oneChannel({1, 2, 3, 4, 5, 6, 7, 8, 9, 10});
    const Motion before = m;
    LatticeDeformer d = lattice(3, 6, 0, 12);
    d.attributes[LatticeDeformer::kScale] = 2.0;
    d.attributes[size_t(d.pointIndex(2, 0))] = 0.3;
    d.attributes[size_t(d.columnTimeIndex(1))] = 0.4;
    detail::applyLattice(d, d.attributes, kChannel, m);
    for (int f : {0, 1, 2, 7, 8, 9})
        EXPECT_EQ(m.value(f, 0), before.value(f, 0)) << f;
    EXPECT_NE(m.value(4, 0), before.value(4, 0));
}

namespace {

double bernsteinWeight(int n, int i, double x)
{
    double c = 1;
    for (int k = 1; k <= i; ++k)
        c = c * (n - i + k) / k;
    return c * std::pow(x, i) * std::pow(1 - x, n - i);
}

// Seed 1's lattice as a ChannelCurve does it: the samples' keys and handles mapped through the
// FFD (time by the column times, value by the points), a new curve through them, sampled back.
std::vector<double> referenceWarp(const LatticeDeformer& d, const std::vector<double>& values, double lo, double hi)
{
    const std::vector<double> times = d.columnTimes(d.attributes);
    auto map = [&](Eigen::Vector2d p) {
        const double s = std::clamp((p.x() - d.startFrame) / (d.endFrame - d.startFrame), 0.0, 1.0), w = (p.y() - lo) / (hi - lo);
        double box = w, time = 0;
        for (int i = 0; i < d.columns; ++i) {
            time += bernsteinWeight(d.columns - 1, i, s) * times[size_t(i)];
            if (i == 0 || i + 1 == d.columns)
                continue;
            for (int j = 0; j < d.rows; ++j)
                box += bernsteinWeight(d.columns - 1, i, s) * bernsteinWeight(d.rows - 1, j, w) * d.attributes[size_t(d.pointIndex(i, j))];
        }
        const double centre = 0.5 * (lo + hi);
        const double value = centre + d.attributes[LatticeDeformer::kScale] * (lo + box * (hi - lo) - centre)
                             + d.attributes[LatticeDeformer::kOffset] * (hi - lo);
        return Eigen::Vector2d(time, value);
    };
    std::vector<BezierKey> keys = ChannelCurve::fromSamples(values).keys();
    for (BezierKey& k : keys) {
        k.point = map(k.point);
        k.left = map(k.left);
        k.right = map(k.right);
    }
    return ChannelCurve::fromKeys(std::move(keys)).sample(int(values.size()));
}

} // namespace

// Moving time works out the curve layout once for all channels of the lattice; it must give
// what deforming each channel's own curve gives (to rounding: the reference sums the basis
// another way).
TEST(Lattice, MovingTimeOnManyChannelsIsEachChannelsCurveDeformed)
{
    const int frames = 61;
    Motion m(3, frames, 1.0 / 30.0);
    for (int f = 0; f < frames; ++f) {
        m.setValue(f, 0, 30 * std::sin(f * 0.21));
        m.setValue(f, 1, 0.02 * f * f - 10);
        m.setValue(f, 2, 5 * std::cos(f * 0.4) + f);
    }
    const std::pair<double, double> boxes[] = {{-40, 40}, {-20, 70}, {-10, 75}};
    LatticeDeformer d = LatticeDeformer::create(QStringLiteral("t"),
                                                {{{QStringLiteral("A"), Channel::Xrotation}, boxes[0].first, boxes[0].second},
                                                 {{QStringLiteral("A"), Channel::Yrotation}, boxes[1].first, boxes[1].second},
                                                 {{QStringLiteral("A"), Channel::Zrotation}, boxes[2].first, boxes[2].second}},
                                                0, frames - 1, 5, 2);
    for (const auto& [name, value] : std::initializer_list<std::pair<const char*, double>>{
             {"t1", 7.5}, {"t2", -6.0}, {"t3", 14.0}, {"p2_0", 0.1}, {"p2_1", 0.1}, {"p1_0", -0.05}, {"scale", 1.3}, {"offset", 0.02}})
        d.attributes[size_t(d.attributeNames().indexOf(QLatin1String(name)))] = value;
    Motion warped = m;
    const std::vector<int> channels{0, 1, 2};
    detail::applyLattice(d, d.attributes, channels, warped);
    for (int c = 0; c < 3; ++c) {
        std::vector<double> values(static_cast<size_t>(frames));
        for (int f = 0; f < frames; ++f)
            values[size_t(f)] = m.value(f, c);
        const std::vector<double> reference = referenceWarp(d, values, boxes[c].first, boxes[c].second);
        for (int f = 0; f < frames; ++f)
            ASSERT_NEAR(warped.value(f, c), reference[size_t(f)], 1e-9) << "channel " << c << ", frame " << f;
    }
    EXPECT_NE(warped.value(30, 0), m.value(30, 0));
}
