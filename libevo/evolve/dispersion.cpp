#include "libevo/evolve/dispersion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evo {

PointCloud pointCloud(const Poses& poses, const std::vector<int>& joints, int upAxis, int maxFrames)
{
    PointCloud cloud;
    cloud.upAxis = upAxis;
    const int frames = poses.frameCount;
    const int step = std::max(1, (frames + maxFrames - 1) / std::max(1, maxFrames));
    std::vector<int> chosen = joints;
    if (chosen.empty()) {
        for (int j = 0; j < poses.jointCount; ++j)
            chosen.push_back(j);
    }
    for (int f = 0; f < frames; f += step)
        for (int j : chosen)
            cloud.points.push_back(poses.position(f, j));
    return cloud;
}

double alignedDistance(const PointCloud& a, const PointCloud& b)
{
    if (a.points.size() != b.points.size() || a.points.empty())
        return std::numeric_limits<double>::infinity();
    const int up = a.upAxis, u = (up + 1) % 3, v = (up + 2) % 3;
    const double n = double(a.points.size());
    // One pass of sums; the best turn about the up axis and shift along the ground then have
    // a closed form (2D Procrustes): after centring, the residual on the ground is
    // Σ|p|² + Σ|q|² − 2·√(dot² + cross²), and heights are compared as they are.
    double au = 0, av = 0, bu = 0, bv = 0, dot = 0, cross = 0, aa = 0, bb = 0, height = 0;
    for (size_t i = 0; i < a.points.size(); ++i) {
        const Eigen::Vector3d& p = a.points[i];
        const Eigen::Vector3d& q = b.points[i];
        au += p[u], av += p[v], bu += q[u], bv += q[v];
        dot += p[u] * q[u] + p[v] * q[v];
        cross += q[u] * p[v] - q[v] * p[u];
        aa += p[u] * p[u] + p[v] * p[v];
        bb += q[u] * q[u] + q[v] * q[v];
        const double dh = q[up] - p[up];
        height += dh * dh;
    }
    dot -= (au * bu + av * bv) / n;
    cross -= (bu * av - bv * au) / n;
    aa -= (au * au + av * av) / n;
    bb -= (bu * bu + bv * bv) / n;
    const double ground = std::max(0.0, aa + bb - 2.0 * std::hypot(dot, cross));
    return std::sqrt((ground + height) / n);
}

int extraCandidates(const DispersionSettings& settings, int size)
{
    if (!settings.enabled)
        return 0;
    const double level = std::clamp(settings.level, 0.0, 1.0);
    return std::min(std::max(0, settings.maxReplacements), int(std::lround(level * size)));
}

std::vector<int> maxMinSubset(const std::vector<PointCloud>& candidates, const std::vector<PointCloud>& fixed, int count)
{
    const int n = int(candidates.size());
    count = std::clamp(count, 0, n);
    // nearest[i]: distance from candidate i to the nearest chosen or fixed cloud.
    std::vector<double> nearest(size_t(n), std::numeric_limits<double>::infinity());
    for (int i = 0; i < n; ++i)
        for (const PointCloud& f : fixed)
            nearest[size_t(i)] = std::min(nearest[size_t(i)], alignedDistance(candidates[size_t(i)], f));
    std::vector<bool> taken(size_t(n), false);
    std::vector<int> chosen;
    for (int k = 0; k < count; ++k) {
        int best = -1;
        for (int i = 0; i < n; ++i) {
            if (!taken[size_t(i)] && (best < 0 || nearest[size_t(i)] > nearest[size_t(best)]))
                best = i;
        }
        taken[size_t(best)] = true;
        chosen.push_back(best);
        for (int i = 0; i < n; ++i) {
            if (!taken[size_t(i)])
                nearest[size_t(i)] = std::min(nearest[size_t(i)], alignedDistance(candidates[size_t(i)], candidates[size_t(best)]));
        }
    }
    std::sort(chosen.begin(), chosen.end());
    return chosen;
}

std::vector<int> passingFirstSubset(const std::vector<PointCloud>& candidates, const std::vector<bool>& passes,
                                    const std::vector<PointCloud>& fixed, int count)
{
    std::vector<int> passing, failing;
    for (int i = 0; i < int(candidates.size()); ++i)
        (i < int(passes.size()) && passes[size_t(i)] ? passing : failing).push_back(i);
    auto pick = [&](const std::vector<int>& from, const std::vector<PointCloud>& measuredFrom, int n) {
        std::vector<PointCloud> clouds;
        for (int i : from)
            clouds.push_back(candidates[size_t(i)]);
        std::vector<int> chosen;
        for (int k : maxMinSubset(clouds, measuredFrom, n))
            chosen.push_back(from[size_t(k)]);
        return chosen;
    };
    if (int(passing.size()) >= count)
        return pick(passing, fixed, count);
    std::vector<PointCloud> kept = fixed;
    for (int i : passing)
        kept.push_back(candidates[size_t(i)]);
    std::vector<int> chosen = pick(failing, kept, count - int(passing.size()));
    chosen.insert(chosen.end(), passing.begin(), passing.end());
    std::sort(chosen.begin(), chosen.end());
    return chosen;
}

double smallestPairwiseDistance(const std::vector<PointCloud>& clouds)
{
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < clouds.size(); ++i)
        for (size_t j = i + 1; j < clouds.size(); ++j)
            best = std::min(best, alignedDistance(clouds[i], clouds[j]));
    return best;
}

} // namespace evo
