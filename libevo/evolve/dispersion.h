#pragma once

#include "libevo/motion/forwardkinematics.h"

#include <Eigen/Core>

#include <vector>

namespace evo {

// A motion as a point cloud (seed 1 §4.5, after Kovar et al. 2002): chosen joints' world
// positions at up to `maxFrames` evenly spaced frames, ground plane = the two axes other than
// `upAxis`.
struct PointCloud {
    std::vector<Eigen::Vector3d> points;
    int upAxis = 1;
};

// `joints` empty: every joint.
PointCloud pointCloud(const Poses& poses, const std::vector<int>& joints, int upAxis, int maxFrames = 64);

// RMS distance between two clouds of the same size after the best rigid motion of `b` in the
// ground plane (a turn about the up axis and a shift along the ground; closed form). Units:
// those of the positions. Infinity when the clouds differ in size.
double alignedDistance(const PointCloud& a, const PointCloud& b);

// Dispersion settings: `level` in [0, 1] is how hard to spread — the share of extra candidates
// bred per population member — bounded by `maxReplacements` per population.
struct DispersionSettings {
    bool enabled = false;
    double level = 0.5;
    int maxReplacements = 25;
    std::vector<int> joints; // body parts compared; empty = every joint
    bool operator==(const DispersionSettings&) const = default;
};

// How many extra candidates to breed for a population of `size` at these settings.
int extraCandidates(const DispersionSettings& settings, int size);

// Marks et al. 1997's greedy max–min choice: picks `count` of the candidates, each time the
// one farthest (in alignedDistance) from everything already chosen, starting from the fixed
// clouds (the parents). Ties go to the lower index; the result is in ascending index order.
std::vector<int> maxMinSubset(const std::vector<PointCloud>& candidates, const std::vector<PointCloud>& fixed, int count);

// Dispersion among the children that pass their filters first (issue 12): with at least `count`
// passing candidates (passes[i]), maxMinSubset() among those only; otherwise every passing one
// is kept and the rest is the max–min choice among the failing ones, measured from the fixed
// clouds and the kept passing ones. So a failure (an outlier, far from everything) is kept only
// when too few pass. Ascending index order; `passes` has one entry per candidate.
std::vector<int> passingFirstSubset(const std::vector<PointCloud>& candidates, const std::vector<bool>& passes,
                                    const std::vector<PointCloud>& fixed, int count);

// The smallest distance between two different clouds of a set (infinity below two).
double smallestPairwiseDistance(const std::vector<PointCloud>& clouds);

} // namespace evo
