#pragma once

#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/motion.h"

#include <vector>

namespace evo {

// How far motions are from each other, as a designer sees it: the RMS over frames and joints
// of the distance between root-relative joint positions (each joint's world position minus the
// root's at that frame, so travel does not count but the body's lean and turn do), divided by
// the body's standing height (bodyHeight()). Frame by frame: a pure change of frame time
// (tempo) is 0. A real actor's strutting walk is about 0.13 from their neutral walk.

// Root-relative joint positions of a clip's motion, frame-major (frame * joints + joint).
std::vector<Eigen::Vector3d> rootRelativePositions(const Skeleton& skeleton, const Motion& motion);

// rmsDistance of two outputs of rootRelativePositions() for the same skeleton, in body
// heights; both must have the same size (frames × joints), else NaN.
double rmsDistance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b, double bodyHeight);

// The figures of a population of motions of the input's skeleton and frame count.
struct VarietyFigures {
    std::vector<double> fromInput; // per motion, in body heights, in the population's order
    double median = 0.0;           // of fromInput
    double most = 0.0;             // the largest of fromInput
    // The smallest distance between any two of the `group` motions farthest from the input
    // (all of them when there are fewer): "the 16 most different are at least this apart".
    double groupSpread = 0.0;
    // How many motions are pairwise at least `distinctDistance` apart, picked greedily from the
    // farthest from the input down.
    int distinct = 0;
};
VarietyFigures measureVariety(const Clip& input, const std::vector<Motion>& population, int group = 16,
                              double distinctDistance = 0.03);

} // namespace evo
