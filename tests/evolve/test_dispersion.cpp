#include "libevo/evolve/dispersion.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {
PointCloud cloud(std::vector<Eigen::Vector3d> points)
{
    return {std::move(points), 1};
}
} // namespace

TEST(Dispersion, DistanceIgnoresTurnsAndShiftsOnTheGround)
{
    const PointCloud a = cloud({{0, 0, 0}, {1, 2, 0}, {0, 1, 3}, {-2, 0.5, 1}});
    // b = a turned 30° about y and shifted by (5, 0, −2): same motion, distance 0.
    const double t = M_PI / 6;
    std::vector<Eigen::Vector3d> moved;
    for (const auto& p : a.points)
        moved.push_back({std::cos(t) * p.x() + std::sin(t) * p.z() + 5, p.y(), -std::sin(t) * p.x() + std::cos(t) * p.z() - 2});
    // The one-pass closed form loses about half the digits to cancellation near zero: 1e-6.
    EXPECT_NEAR(alignedDistance(a, cloud(moved)), 0.0, 1e-6);
    // Height is not aligned: lifting every point by 2 gives an RMS distance of 2.
    std::vector<Eigen::Vector3d> lifted;
    for (const auto& p : a.points)
        lifted.push_back(p + Eigen::Vector3d(0, 2, 0));
    EXPECT_NEAR(alignedDistance(a, cloud(lifted)), 2.0, 1e-12);
    EXPECT_TRUE(std::isinf(alignedDistance(a, cloud({{0, 0, 0}}))));
}

TEST(Dispersion, MaxMinSubsetPicksTheSpreadCandidates)
{
    // Candidates on a line (one point each, heights 0…9); a parent at height 0. The farthest
    // from it is 9; then 4 and 5 are both 4 from {0, 9} (ties go to the lower index: 4); then
    // 2, 6 and 7 are all 2 from {0, 4, 9}: 2.
    std::vector<PointCloud> candidates;
    for (int i = 0; i < 10; ++i)
        candidates.push_back(cloud({{0, double(i), 0}}));
    const std::vector<int> chosen = maxMinSubset(candidates, {cloud({{0, 0, 0}})}, 3);
    EXPECT_EQ(chosen, (std::vector<int>{2, 4, 9}));
    EXPECT_EQ(smallestPairwiseDistance({candidates[2], candidates[4], candidates[9]}), 2.0);
}

// Issue 12: dispersion picks among the children that pass their filters first. On the line
// of heights 0…9 with the parent at 0, the failing 7, 8 and 9 are the outliers max–min loves.
TEST(Dispersion, PassingChildrenFirst)
{
    std::vector<PointCloud> candidates;
    for (int i = 0; i < 10; ++i)
        candidates.push_back(cloud({{0, double(i), 0}}));
    std::vector<bool> passes(10, true);
    passes[7] = passes[8] = passes[9] = false;
    const std::vector<PointCloud> parent{cloud({{0, 0, 0}})};
    // Enough pass: max–min among 0…6 only — 6 first, then 3 (3 from {0, 6}), then 1, 2, 4
    // and 5 are all 1 from {0, 3, 6} (ties go to the lower index: 1).
    EXPECT_EQ(maxMinSubset(candidates, parent, 3), (std::vector<int>{2, 4, 9})); // distance only
    EXPECT_EQ(passingFirstSubset(candidates, passes, parent, 3), (std::vector<int>{1, 3, 6}));
    // Too few pass: all seven passing ones are kept, the rest is the max–min choice among the
    // failing ones measured from the parent and the kept ones: 9 (3 from 6) before 8 and 7.
    const std::vector<int> nine = passingFirstSubset(candidates, passes, parent, 8);
    EXPECT_EQ(nine, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 9}));
    // Nobody passes: plain max–min.
    EXPECT_EQ(passingFirstSubset(candidates, std::vector<bool>(10, false), parent, 3), maxMinSubset(candidates, parent, 3));
    // Everybody passes: plain max–min too.
    EXPECT_EQ(passingFirstSubset(candidates, std::vector<bool>(10, true), parent, 3), maxMinSubset(candidates, parent, 3));
}
