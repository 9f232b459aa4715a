#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace evo {

// ---------------------------------------------------------------------------------------------
// Ground contacts of the feet, shared by the balance and foot-skate filters.
//
// Heights are along the positive `upAxis` in file units. "Ground-plane coordinates" are the two
// other axes in axis order: (x, z) for Y-up, (x, y) for Z-up, (y, z) for X-up.

struct ContactSettings {
    int upAxis = 1;
    double contactHeight = 0.0; // file units: how far above the ground a sole point still touches it
    double contactSpeed = 0.0;  // file units per second: how fast a touching sole point may move
    double groundLevel = NAN;   // height of the ground; NaN: estimated from the clip
    double maxSoleOffset = INFINITY; // file units: cap on a point's height above its sole
};

// The points a foot touches the ground with: every Foot and Toe joint and their End Sites
// (zero-length End Sites left out). A point id is a joint index j for the joint and
// jointCount + j for j's End Site.
struct FootPoints {
    int jointCount = 0;
    std::vector<int> ids;
    std::vector<Side> sides;
};
FootPoints footPoints(const Skeleton& skeleton);

// World position of a point id (see FootPoints) at a frame; `poses` must hold End Sites.
inline const Eigen::Vector3d& contactPointPosition(const Poses& poses, int frame, int id)
{
    return id < poses.jointCount ? poses.position(frame, id)
                                 : poses.endSites[size_t(frame) * size_t(poses.jointCount) + size_t(id - poses.jointCount)];
}

// The two ground-plane coordinates of a position.
inline Eigen::Vector2d groundPlane(const Eigen::Vector3d& p, int upAxis)
{
    return upAxis == 0 ? Eigen::Vector2d(p.y(), p.z())
                       : upAxis == 1 ? Eigen::Vector2d(p.x(), p.z()) : Eigen::Vector2d(p.x(), p.y());
}

struct GroundContacts {
    double groundLevel = 0.0;             // the one given, or the estimate
    FootPoints points;                    // the candidates
    std::vector<double> soleOffset;       // per candidate: its standing height above the sole
    std::vector<Eigen::Vector3d> soles;   // frame-major, one per candidate: its sole point
    std::vector<std::vector<int>> frames; // per frame: indices into `points` of those in contact

    const Eigen::Vector3d& sole(int frame, size_t point) const { return soles[size_t(frame) * points.ids.size() + point]; }
};

// Which foot points touch the ground in each frame.
//
// Joints sit inside the foot, above the sole: an ankle stands about 8 cm above the ground, a
// toe joint about 1 cm. So each point is taken down to its sole point, `soleOffset` along the
// foot's own down direction (the rest pose's down, turned with the joint), where soleOffset is
// the point's 10th-percentile height over the clip less the lowest such height of its foot (at
// most maxSoleOffset). The ankle's sole point lies a few cm in front of the heel and keeps
// still while the foot rolls over the heel, as the heel does.
//
// A point touches when its sole point is at most contactHeight above the ground and moves at
// most contactSpeed (central difference over about 1/60 s either side, one-sided at the clip's
// ends). Without a given ground level the ground is the 5th percentile of all sole points'
// heights over the clip. `poses` must hold End Sites; frameTime in seconds.
GroundContacts detectContacts(const FootPoints& points, const Poses& poses, double frameTime,
                              const ContactSettings& settings);
// Convenience: footPoints(skeleton), then the above.
GroundContacts detectContacts(const Skeleton& skeleton, const Poses& poses, double frameTime,
                              const ContactSettings& settings);

} // namespace evo
