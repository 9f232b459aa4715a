#include "libevo/motion/forwardkinematics.h"

#include "libevo/motion/rotation.h"

#include <cmath>

namespace evo {

void localTransform(const Joint& joint, std::span<const double> values, Eigen::Matrix3d& rotation,
                    Eigen::Vector3d& translation)
{
    rotation.setIdentity();
    translation = joint.offset;
    for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel ch = joint.channels[c];
        if (isRotation(ch))
            rotateColumns(rotation, channelAxis(ch), values[c]);
        else
            translation[channelAxis(ch)] = values[c];
    }
}

void computeFramePose(const Skeleton& skeleton, std::span<const double> frame,
                      std::span<Eigen::Vector3d> positions, std::span<Eigen::Matrix3d> rotations,
                      std::span<Eigen::Vector3d> endSites)
{
    Eigen::Matrix3d localRotation;
    Eigen::Vector3d localTranslation;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& joint = skeleton.joint(j);
        const auto first = size_t(skeleton.firstChannel(j));
        localTransform(joint, frame.subspan(first, joint.channels.size()), localRotation, localTranslation);
        const auto i = size_t(j);
        if (joint.parent < 0) {
            positions[i] = localTranslation;
            rotations[i] = localRotation;
        } else {
            const auto p = size_t(joint.parent);
            positions[i] = positions[p] + rotations[p] * localTranslation;
            rotations[i] = rotations[p] * localRotation;
        }
        if (!endSites.empty()) {
            endSites[i] = joint.endSite ? Eigen::Vector3d(positions[i] + rotations[i] * *joint.endSite)
                                        : Eigen::Vector3d::Constant(NAN);
        }
    }
}

Status ForwardKinematicsJob::validate() const
{
    auto fail = [](const char* message) { return Error{QString(), 0, QString::fromLatin1(message)}; };
    if (!skeleton || !motion || !output)
        return fail("forward kinematics: skeleton, motion and output must be set");
    if (motion->channelCount() != skeleton->channelCount())
        return fail("forward kinematics: the motion's channels do not match the skeleton");
    if (firstFrame < 0 || firstFrame > motion->frameCount() || frameCount < -1
        || (frameCount >= 0 && frameCount > motion->frameCount() - firstFrame))
        return fail("forward kinematics: the frame range is outside the motion");
    return Ok{};
}

Status ForwardKinematicsJob::run() const
{
    if (Status s = validate(); !s)
        return s;
    const int frames = frameCount >= 0 ? frameCount : motion->frameCount() - firstFrame;
    const int joints = skeleton->jointCount();
    const size_t total = size_t(frames) * size_t(joints);
    output->frameCount = frames;
    output->jointCount = joints;
    output->positions.resize(total);
    output->rotations.resize(total);
    output->endSites.resize(withEndSites ? total : 0);
    for (int f = 0; f < frames; ++f) {
        const size_t at = size_t(f) * size_t(joints);
        computeFramePose(*skeleton, motion->frame(firstFrame + f),
                         std::span(output->positions).subspan(at, size_t(joints)),
                         std::span(output->rotations).subspan(at, size_t(joints)),
                         withEndSites ? std::span(output->endSites).subspan(at, size_t(joints))
                                      : std::span<Eigen::Vector3d>());
    }
    return Ok{};
}

Poses computePoses(const Clip& clip, bool withEndSites)
{
    return computePoses(clip.skeleton, clip.motion, withEndSites);
}

Poses computePoses(const Skeleton& skeleton, const Motion& motion, bool withEndSites)
{
    Poses poses;
    ForwardKinematicsJob job;
    job.skeleton = &skeleton;
    job.motion = &motion;
    job.withEndSites = withEndSites;
    job.output = &poses;
    (void)job.run(); // a valid clip cannot fail; an invalid one leaves poses empty
    return poses;
}

Poses computeChainPoses(const Skeleton& skeleton, const Motion& motion, const std::vector<int>& joints)
{
    Poses poses;
    const int n = skeleton.jointCount(), frames = motion.frameCount();
    if (motion.channelCount() != skeleton.channelCount())
        return poses;
    std::vector<bool> needed(size_t(n), false);
    for (int j : joints)
        for (int k = j; k >= 0 && !needed[size_t(k)]; k = skeleton.joint(k).parent)
            needed[size_t(k)] = true;
    std::vector<int> order; // pre-order: parents first
    for (int j = 0; j < n; ++j)
        if (needed[size_t(j)])
            order.push_back(j);
    poses.frameCount = frames;
    poses.jointCount = n;
    poses.positions.assign(size_t(frames) * size_t(n), Eigen::Vector3d::Zero());
    poses.rotations.assign(size_t(frames) * size_t(n), Eigen::Matrix3d::Zero());
    Eigen::Matrix3d localRotation;
    Eigen::Vector3d localTranslation;
    for (int f = 0; f < frames; ++f) {
        const std::span<const double> frame = motion.frame(f);
        const size_t at = size_t(f) * size_t(n);
        for (int j : order) {
            const Joint& joint = skeleton.joint(j);
            localTransform(joint, frame.subspan(size_t(skeleton.firstChannel(j)), joint.channels.size()), localRotation, localTranslation);
            const size_t i = at + size_t(j);
            if (joint.parent < 0) {
                poses.positions[i] = localTranslation;
                poses.rotations[i] = localRotation;
            } else {
                const size_t p = at + size_t(joint.parent);
                poses.positions[i] = poses.positions[p] + poses.rotations[p] * localTranslation;
                poses.rotations[i] = poses.rotations[p] * localRotation;
            }
        }
    }
    return poses;
}

} // namespace evo
