#include "libevo/evolve/variety.h"

#include "libevo/motion/bodyparts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace evo {

std::vector<Eigen::Vector3d> rootRelativePositions(const Skeleton& skeleton, const Motion& motion)
{
    const Poses poses = computePoses(Clip{QString(), skeleton, motion, 0.0, std::nullopt, {}});
    std::vector<Eigen::Vector3d> out(poses.positions.size());
    for (int f = 0; f < poses.frameCount; ++f) {
        for (int j = 0; j < poses.jointCount; ++j)
            out[size_t(f) * size_t(poses.jointCount) + size_t(j)] = poses.position(f, j) - poses.position(f, 0);
    }
    return out;
}

double rmsDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, double bodyHeight)
{
    if (a.size() != b.size() || a.empty())
        return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
        sum += (a[i] - b[i]).squaredNorm();
    return std::sqrt(sum / double(a.size())) / bodyHeight;
}

VarietyFigures measureVariety(const Clip& input, const std::vector<Motion>& population, int group, double distinctDistance)
{
    VarietyFigures v;
    if (population.empty())
        return v;
    const double height = bodyHeight(input.skeleton);
    const std::vector<Eigen::Vector3d> reference = rootRelativePositions(input.skeleton, input.motion);
    std::vector<std::vector<Eigen::Vector3d>> points;
    for (const Motion& m : population) {
        points.push_back(rootRelativePositions(input.skeleton, m));
        v.fromInput.push_back(rmsDistance(points.back(), reference, height));
    }
    std::vector<double> sorted = v.fromInput;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    v.median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    v.most = sorted.back();
    // Farthest from the input first.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return v.fromInput[size_t(a)] > v.fromInput[size_t(b)]; });
    std::vector<std::vector<double>> apart(n, std::vector<double>(n, 0.0));
    for (size_t a = 0; a < n; ++a) {
        for (size_t b = a + 1; b < n; ++b)
            apart[a][b] = apart[b][a] = rmsDistance(points[a], points[b], height);
    }
    const size_t members = std::min(n, size_t(std::max(group, 1)));
    v.groupSpread = members > 1 ? std::numeric_limits<double>::infinity() : 0.0;
    for (size_t a = 0; a < members; ++a) {
        for (size_t b = a + 1; b < members; ++b)
            v.groupSpread = std::min(v.groupSpread, apart[size_t(order[a])][size_t(order[b])]);
    }
    std::vector<int> picked;
    for (int i : order) {
        if (std::all_of(picked.begin(), picked.end(), [&](int p) { return apart[size_t(i)][size_t(p)] >= distinctDistance; }))
            picked.push_back(i);
    }
    v.distinct = int(picked.size());
    return v;
}

} // namespace evo
