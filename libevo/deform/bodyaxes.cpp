#include "libevo/deform/bodyaxes.h"

#include "libevo/motion/rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace evo::detail {

std::vector<Eigen::Matrix3d> bodyFrames(const Poses& poses, const BodyRoles& roles)
{
    std::vector<Eigen::Matrix3d> out(size_t(poses.frameCount));
    const int hips[2] = {roles.legs[0].thigh, roles.legs[1].thigh};
    const int shoulders[2] = {roles.arms[0].upperArm, roles.arms[1].upperArm};
    const int chest = !roles.spine.empty() ? roles.spine.back() : roles.neck >= 0 ? roles.neck : roles.head;
    const bool posed = roles.kind != BodyKind::Other && hips[0] >= 0 && hips[1] >= 0 && roles.pelvis >= 0 && chest >= 0
                       && chest != roles.pelvis;
    const bool quadruped = roles.kind == BodyKind::Quadruped;
    for (int f = 0; f < poses.frameCount; ++f) {
        Eigen::Vector3d up = roles.up.vector(), left = up.cross(roles.forward.vector());
        if (posed) {
            left = poses.position(f, hips[0]) - poses.position(f, hips[1]);
            if (shoulders[0] >= 0 && shoulders[1] >= 0)
                left = left.normalized() + Eigen::Vector3d(poses.position(f, shoulders[0]) - poses.position(f, shoulders[1])).normalized();
            const Eigen::Vector3d spine = poses.position(f, chest) - poses.position(f, roles.pelvis);
            up = quadruped ? Eigen::Vector3d(spine.cross(left)) : spine; // forward × left is up
        }
        left.normalize();
        up = (up - up.dot(left) * left).normalized();
        out[size_t(f)].col(0) = left.cross(up);
        out[size_t(f)].col(1) = left;
        out[size_t(f)].col(2) = up;
    }
    return out;
}

JointAxes jointAxes(const Clip& clip, const Poses& poses, const std::vector<Eigen::Matrix3d>& body, int joint, int next)
{
    const Skeleton& s = clip.skeleton;
    const Joint& j = s.joint(joint);
    const size_t n = j.channels.size();
    JointAxes out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero())};
    const int first = s.firstChannel(joint);
    const int step = std::max(1, poses.frameCount / 120);
    for (int f = 0; f < poses.frameCount; f += step) {
        const Eigen::Matrix3d toBody = body[size_t(f)].transpose();
        Eigen::Matrix3d m = j.parent >= 0 ? poses.rotation(f, j.parent) : Eigen::Matrix3d::Identity();
        Eigen::Vector3d bone = next >= 0 ? Eigen::Vector3d(poses.position(f, next) - poses.position(f, joint))
                                         : Eigen::Vector3d(poses.rotation(f, joint) * j.endSite.value_or(Eigen::Vector3d::Zero()));
        bone = bone.norm() < 1e-9 ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(toBody * bone.normalized());
        for (size_t c = 0; c < n; ++c) {
            if (!isRotation(j.channels[c]))
                continue;
            const int axis = channelAxis(j.channels[c]);
            const Eigen::Vector3d a = toBody * m.col(axis);
            out.forward[c] += std::abs(a.x());
            out.left[c] += std::abs(a.y());
            out.tip[c] += a.cross(bone);
            m = m * axisRotation(axis, clip.motion.value(f, first + int(c)));
        }
    }
    return out;
}

} // namespace evo::detail
