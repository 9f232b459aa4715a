#include "libevo/io/exportprofile.h"

#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/reframe.h"
#include "libevo/motion/rotation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace evo {

QString rootMotionName(RootMotion mode)
{
    switch (mode) {
    case RootMotion::InPlace: return QStringLiteral("in-place");
    case RootMotion::RootBone: return QStringLiteral("root-bone");
    case RootMotion::Keep: break;
    }
    return QStringLiteral("keep");
}

std::optional<RootMotion> parseRootMotion(QStringView name)
{
    for (RootMotion mode : {RootMotion::Keep, RootMotion::InPlace, RootMotion::RootBone}) {
        if (name.compare(rootMotionName(mode), Qt::CaseInsensitive) == 0)
            return mode;
    }
    return std::nullopt;
}

const std::vector<ExportProfile>& exportProfiles()
{
    // Each engine's own convention, as its importer documents it (all right-handed here: the
    // importers of the left-handed engines convert handedness themselves):
    // - Blender: metres, +Z up, characters face -Y; io_scene_fbx/fbx_utils.py RIGHT_HAND_AXES
    //   marks ('Z', 'Y') "Blender system!", written to FBX as up +Z, front -Y.
    // - Unity: metres, "Unity's (left handed, Z forward, Y-up)" axis system
    //   (docs.unity.com, ModelImporter.bakeAxisConversion).
    // - Unreal: centimetres ("Convert the scene from FBX unit to UE unit (centimeter)") and +Z up,
    //   +X forward ("Convert the scene from FBX coordinate system to UE coordinate system with
    //   front X axis instead of -Y", dev.epicgames.com, FbxAssetImportData convert_scene_unit,
    //   force_front_x_axis); root motion on a root bone.
    // - Maya: centimetres (FBX's own unit, the "implicit coordinate system is in centimeters",
    //   Autodesk FBX SDK help, Scene Axis and Unit Conversion) and Maya's default Y up with
    //   characters facing +Z (RIGHT_HAND_AXES ('Y', '-Z'): front +Z).
    static const std::vector<ExportProfile> profiles{
        {QStringLiteral("blender"), 1.0, ClipAxes{{2, 1}, {1, -1}}, RootMotion::Keep, 0.0},
        {QStringLiteral("unity"), 1.0, ClipAxes{{1, 1}, {2, 1}}, RootMotion::Keep, 0.0},
        {QStringLiteral("unreal"), 0.01, ClipAxes{{2, 1}, {0, 1}}, RootMotion::RootBone, 0.0},
        {QStringLiteral("maya"), 0.01, ClipAxes{{1, 1}, {2, 1}}, RootMotion::Keep, 0.0},
    };
    return profiles;
}

QStringList exportProfileNames()
{
    QStringList names;
    for (const ExportProfile& p : exportProfiles())
        names << p.name;
    return names;
}

std::optional<ExportProfile> findExportProfile(QStringView name)
{
    for (const ExportProfile& p : exportProfiles()) {
        if (name.compare(p.name, Qt::CaseInsensitive) == 0)
            return p;
    }
    return std::nullopt;
}

CharacterSize characterSize(const Clip& clip, double heightMetres)
{
    const BodyRoles roles = findBodyRoles(clip);
    const double height = roles.height;
    CharacterSize size;
    auto take = [&](double metresPerUnit) {
        size.metresPerUnit = metresPerUnit;
        size.heightMetres = height * metresPerUnit;
    };
    if (heightMetres > 0.0) {
        take(heightMetres / height);
        return size;
    }
    const double known = clip.metresPerUnit;
    const QString why = known > 0.0 ? QStringLiteral("the file's units make it %1 m tall").arg(height * known, 0, 'g', 3)
                                    : QStringLiteral("the file has no units");
    auto plausible = [&](double metresPerUnit, double low, double high) {
        const double h = height * metresPerUnit;
        return h >= low && h <= high;
    };
    if (roles.kind == BodyKind::Biped) {
        if (known > 0.0 && plausible(known, 1.0, 2.5)) {
            take(known);
        } else {
            take(1.75 / height);
            size.note = QStringLiteral("%1: a person is taken to be 1.75 m tall (set the height to change it)").arg(why);
        }
        return size;
    }
    if (roles.kind == BodyKind::Quadruped) {
        if (known > 0.0 && plausible(known, 0.1, 3.0)) {
            take(known);
            return size;
        }
        const std::array<std::pair<double, const char*>, 4> ladder{
            {{1.0, "metres"}, {0.01, "centimetres"}, {0.001, "millimetres"}, {0.0254, "inches"}}};
        for (const auto& [metresPerUnit, unit] : ladder) {
            if (plausible(metresPerUnit, 0.1, 3.0)) {
                take(metresPerUnit);
                size.note = QStringLiteral("%1, not an animal's height: its numbers are read as %2, %3 m tall "
                                           "(set the height to change it)")
                                .arg(why, QLatin1String(unit))
                                .arg(size.heightMetres, 0, 'g', 3);
                return size;
            }
        }
    }
    if (known > 0.0) {
        take(known);
        if (roles.kind == BodyKind::Quadruped)
            size.note = QStringLiteral("%1, which no common unit makes an animal's height: kept (set the height to change it)").arg(why);
        return size;
    }
    take(0.01);
    size.note = QStringLiteral("the file has no units and the body is neither a person nor an animal: one unit is taken as "
                               "1 cm (set the height to change it)");
    return size;
}

Result<ProfilePlan> planProfile(const Clip& input, const ExportProfile& profile)
{
    if (!(profile.metresPerUnit > 0.0) || !std::isfinite(profile.metresPerUnit))
        return Error{QString(), 0, QStringLiteral("profile %1: units must be a positive length").arg(profile.name)};
    if (profile.axes.up.axis == profile.axes.forward.axis)
        return Error{QString(), 0, QStringLiteral("profile %1: up and forward must be different axes").arg(profile.name)};
    if (Status s = input.validate(); !s)
        return s.error();
    const BodyRoles roles = findBodyRoles(input);
    if (!(roles.height > 0.0))
        return Error{QString(), 0, QStringLiteral("the body has no height to size it by")};
    ProfilePlan plan;
    plan.profile = profile;
    plan.size = characterSize(input, profile.heightMetres);
    plan.from = ClipAxes{roles.up, roles.forward};
    plan.rotation = axesRotation(plan.from, profile.axes);
    plan.scale = plan.size.metresPerUnit / profile.metresPerUnit;
    plan.hips = roles.pelvis >= 0 ? roles.pelvis : 0;
    return plan;
}

QJsonObject profilePlanJson(const ProfilePlan& plan)
{
    QJsonObject o{{QStringLiteral("name"), plan.profile.name},
                  {QStringLiteral("units"),
                   plan.profile.metresPerUnit == 1.0        ? QStringLiteral("m")
                       : plan.profile.metresPerUnit == 0.01 ? QStringLiteral("cm")
                                                            : QString::number(plan.profile.metresPerUnit)},
                  {QStringLiteral("up"), plan.profile.axes.up.name()},
                  {QStringLiteral("forward"), plan.profile.axes.forward.name()},
                  {QStringLiteral("rootMotion"), rootMotionName(plan.profile.rootMotion)},
                  {QStringLiteral("heightMetres"), plan.size.heightMetres}};
    if (!plan.size.note.isEmpty())
        o[QStringLiteral("note")] = plan.size.note;
    return o;
}

namespace {

constexpr double kSmoothingSeconds = 1.0; // about one gait cycle: travel without the sway

// Centred moving average over `half` frames each side, the window shrinking at the ends so
// the first and last values stay as they are.
template <typename T>
std::vector<T> smoothed(const std::vector<T>& values, int half)
{
    const int n = int(values.size());
    std::vector<T> out(values.size());
    for (int i = 0; i < n; ++i) {
        const int k = std::min({half, i, n - 1 - i});
        T sum = values[size_t(i - k)];
        for (int j = i - k + 1; j <= i + k; ++j)
            sum += values[size_t(j)];
        out[size_t(i)] = sum / double(2 * k + 1);
    }
    return out;
}

// The clip with its root joint holding three position channels and three rotation channels
// (its own when it has them, else X, Y, Z positions first and a Z, X, Y rotation); the same
// world poses.
Clip withFullRoot(const Clip& clip)
{
    const Joint& root = clip.skeleton.joint(0);
    std::vector<Channel> positions, rotations;
    for (Channel c : root.channels)
        (isRotation(c) ? rotations : positions).push_back(c);
    if (positions.size() == 3 && rotations.size() == 3)
        return clip;
    std::vector<Channel> channels{Channel::Xposition, Channel::Yposition, Channel::Zposition};
    if (rotations.size() != 3)
        rotations = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    channels.insert(channels.end(), rotations.begin(), rotations.end());
    const RotationOrder order{channelAxis(rotations[0]), channelAxis(rotations[1]), channelAxis(rotations[2])};

    Clip out = clip;
    out.skeleton = Skeleton();
    for (const Joint& joint : clip.skeleton.joints()) {
        Joint copy = joint;
        if (out.skeleton.jointCount() == 0)
            copy.channels = channels;
        out.skeleton.addJoint(std::move(copy));
    }
    const int oldCount = int(root.channels.size());
    const int added = int(channels.size()) - oldCount;
    const int frames = clip.motion.frameCount();
    Motion motion(out.skeleton.channelCount(), frames, clip.motion.frameTime());
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int f = 0; f < frames; ++f) {
        const auto in = clip.motion.frame(f);
        auto row = motion.frame(f);
        Eigen::Matrix3d r;
        Eigen::Vector3d t;
        localTransform(root, in.subspan(0, size_t(oldCount)), r, t);
        previous = matrixToEuler(order, r, previous);
        for (int a = 0; a < 3; ++a) {
            row[size_t(a)] = t[a];
            row[size_t(3 + a)] = previous[a];
        }
        std::copy(in.begin() + oldCount, in.end(), row.begin() + oldCount + added);
    }
    out.motion = std::move(motion);
    return out;
}

} // namespace

Result<Clip> applyProfile(const Clip& clip, const ProfilePlan& plan)
{
    if (Status s = clip.validate(); !s)
        return s.error();
    Clip out = reframeClip(clip, plan.rotation, plan.scale);
    out.metresPerUnit = plan.profile.metresPerUnit;
    out.axes = plan.profile.axes;
    if (plan.profile.rootMotion == RootMotion::Keep)
        return out;
    if (plan.hips >= out.skeleton.jointCount())
        return Error{QString(), 0, QStringLiteral("the clip is not on the skeleton the profile was planned for")};

    out = withFullRoot(out);
    const Poses poses = computePoses(out, true);
    const int frames = poses.frameCount;
    const SignedAxis up = plan.profile.axes.up;
    const Eigen::Vector3d upVector = up.vector();
    auto horizontal = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return p - upVector * upVector.dot(p); };
    std::vector<Eigen::Vector3d> hips(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f)
        hips[size_t(f)] = horizontal(poses.position(f, plan.hips));
    const int half = std::max(1, int(std::lround(kSmoothingSeconds / clip.motion.frameTime() / 2.0)));
    const std::vector<Eigen::Vector3d> path = smoothed(hips, half);
    const int rootFirst = out.skeleton.firstChannel(0);
    const std::vector<Channel>& rootChannels = out.skeleton.joint(0).channels;

    if (plan.profile.rootMotion == RootMotion::InPlace) {
        for (int f = 0; f < frames; ++f) {
            const Eigen::Vector3d travel = path[size_t(f)] - path[0];
            auto row = out.motion.frame(f);
            for (size_t c = 0; c < rootChannels.size(); ++c) {
                if (isPosition(rootChannels[c]))
                    row[size_t(rootFirst) + c] -= travel[channelAxis(rootChannels[c])];
            }
        }
        return out;
    }

    // Root bone: on the ground (the lowest any joint or End Site comes), turned by the hips'
    // heading about up relative to the first frame.
    double ground = std::numeric_limits<double>::infinity();
    for (int f = 0; f < frames; ++f) {
        for (int j = 0; j < poses.jointCount; ++j) {
            ground = std::min(ground, upVector.dot(poses.position(f, j)));
            const Eigen::Vector3d& end = poses.endSites[size_t(f) * size_t(poses.jointCount) + size_t(j)];
            if (end.allFinite())
                ground = std::min(ground, upVector.dot(end));
        }
    }
    const Eigen::Vector3d forward = plan.profile.axes.forward.vector();
    const Eigen::Matrix3d firstHips = poses.rotation(0, plan.hips);
    std::vector<double> heading(size_t(frames), 0.0);
    for (int f = 0; f < frames; ++f) {
        const Eigen::Vector3d facing = horizontal(poses.rotation(f, plan.hips) * firstHips.transpose() * forward);
        const double degrees = std::atan2(forward.cross(facing).dot(upVector), forward.dot(facing)) * 180.0 / std::numbers::pi;
        heading[size_t(f)] = f == 0 ? degrees : unwrapDegrees(degrees, heading[size_t(f - 1)]);
    }
    heading = smoothed(heading, half);

    QString rootName = QStringLiteral("root");
    for (int i = 2; out.skeleton.findJoint(rootName) >= 0; ++i)
        rootName = QStringLiteral("root%1").arg(i);
    const Channel turn = Channel(int(Channel::Xrotation) + up.axis);
    Skeleton skeleton;
    skeleton.addJoint(Joint{rootName, -1, Eigen::Vector3d::Zero(),
                            {Channel::Xposition, Channel::Yposition, Channel::Zposition, turn}, std::nullopt});
    for (const Joint& joint : out.skeleton.joints()) {
        Joint moved = joint;
        moved.parent = joint.parent + 1;
        skeleton.addJoint(std::move(moved));
    }
    const Joint& oldRoot = out.skeleton.joint(0);
    std::array<int, 3> position{}, rotation{};
    RotationOrder order{};
    for (size_t c = 0, r = 0; c < oldRoot.channels.size(); ++c) {
        if (isPosition(oldRoot.channels[c])) {
            position[size_t(channelAxis(oldRoot.channels[c]))] = int(c);
        } else {
            rotation[r] = int(c);
            order[r++] = channelAxis(oldRoot.channels[c]);
        }
    }
    Motion motion(skeleton.channelCount(), frames, out.motion.frameTime());
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (int f = 0; f < frames; ++f) {
        const Eigen::Vector3d at = path[size_t(f)] + upVector * ground;
        const Eigen::Matrix3d yaw = axisRotation(up.axis, up.sign * heading[size_t(f)]);
        const Eigen::Vector3d local = yaw.transpose() * (poses.position(f, 0) - at);
        previous = matrixToEuler(order, yaw.transpose() * poses.rotation(f, 0), previous);
        const auto in = out.motion.frame(f);
        auto row = motion.frame(f);
        row[0] = at.x();
        row[1] = at.y();
        row[2] = at.z();
        row[3] = up.sign * heading[size_t(f)];
        std::copy(in.begin(), in.end(), row.begin() + 4);
        for (int a = 0; a < 3; ++a) {
            row[size_t(4 + position[size_t(a)])] = local[a];
            row[size_t(4 + rotation[size_t(a)])] = previous[a];
        }
    }
    out.skeleton = std::move(skeleton);
    out.motion = std::move(motion);
    return out;
}

} // namespace evo
