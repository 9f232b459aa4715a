#include "sketch/charactermesh.h"

#include "libevo/motion/bodyparts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace evo {

namespace {

constexpr int kTubeSides = 6;
constexpr int kTubeVertices = 2 * kTubeSides + 2; // tip, two rings, tip
constexpr double kTaper = 0.75;    // end radius / start radius
constexpr double kCap = 0.8;       // how far a capsule's tips reach past its joints, in radii
constexpr int kHeadSlices = 8;
constexpr int kHeadRings = 5;      // rings between the poles
constexpr int kHeadVertices = kHeadSlices * kHeadRings + 2;
constexpr int kRingSegments = 32;
// End Site bones are drawn at most this long (in body heights): some rigs (MASS) put a hand's
// End Site a metre and a half away, which would draw a spear.
constexpr double kMaxEndSite = 0.15;
constexpr int kMarkVertices = 24;  // an octahedron, flat shaded: 8 faces of 3
constexpr double kMarkLift = 0.12; // mark centre above the highest joint, in body heights
constexpr double kMarkHalfHeight = 0.045;
constexpr double kMarkHalfWidth = 0.03;
constexpr double kJointPickRadius = 0.08; // body heights, see hit()
// Sketchbook copies: the oldest is mixed this much with kWashColour (lit, 0..1), the last not at all.
constexpr float kWashAmount = 0.6f;
constexpr float kWashColour = 0.86f;

// Bone radius at its start joint, as a fraction of the body height, by the part the bone is.
double partRadius(BodyPart part)
{
    switch (part) {
    case BodyPart::Head: return 0.012;
    case BodyPart::Neck: return 0.024;
    case BodyPart::UpperTrunk:
    case BodyPart::MiddleTrunk: return 0.05;
    case BodyPart::LowerTrunk: return 0.045;
    case BodyPart::UpperArm: return 0.028;
    case BodyPart::ForeArm: return 0.023;
    case BodyPart::Hand: return 0.015;
    case BodyPart::Thigh: return 0.04;
    case BodyPart::Shank: return 0.032;
    case BodyPart::Foot: return 0.024;
    case BodyPart::Toe: return 0.017;
    case BodyPart::Other: break;
    }
    return 0.014;
}

// A unit vector perpendicular to the unit vector `a`.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& a)
{
    int least = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(a[i]) < std::abs(a[least]))
            least = i;
    return a.cross(Eigen::Vector3d::Unit(least)).normalized();
}

void put(float*& out, const Eigen::Vector3d& p, const Eigen::Vector3d& n)
{
    *out++ = float(p.x());
    *out++ = float(p.y());
    *out++ = float(p.z());
    *out++ = float(n.x());
    *out++ = float(n.y());
    *out++ = float(n.z());
}

Eigen::Vector3d lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w)
{
    return a + w * (b - a);
}

} // namespace

// One pose of the character in scene space: the frame blend of the mesh's poses, turned and moved.
struct CharacterMesh::Sampler {
    const Poses& poses;
    FrameBlend b;
    const Eigen::Matrix3d& axes;
    const Eigen::Vector3d& offset;
    bool haveEndSites;

    double maxEndSite; // the longest End Site bone drawn (see kMaxEndSite)

    Sampler(const Poses& p, double frame, const Eigen::Matrix3d& a, const Eigen::Vector3d& o, double bodyHeight)
        : poses(p), b(loopedFrame(p.frameCount, frame)), axes(a), offset(o),
          haveEndSites(p.endSites.size() == p.positions.size()), maxEndSite(kMaxEndSite * bodyHeight)
    {
    }
    Eigen::Vector3d scene(const Eigen::Vector3d& p) const { return axes * p + offset; }
    Eigen::Vector3d position(int joint) const
    {
        return scene(lerp(poses.position(b.first, joint), poses.position(b.second, joint), b.weight));
    }
    // Where the bone from `joint` to `end` (a child joint, or -1 for the End Site) ends.
    Eigen::Vector3d endOf(int joint, int end) const
    {
        if (end >= 0)
            return position(end);
        if (haveEndSites) {
            const size_t i0 = size_t(b.first) * size_t(poses.jointCount) + size_t(joint);
            const size_t i1 = size_t(b.second) * size_t(poses.jointCount) + size_t(joint);
            const Eigen::Vector3d p = lerp(poses.endSites[i0], poses.endSites[i1], b.weight);
            if (p.allFinite()) {
                const Eigen::Vector3d from = lerp(poses.position(b.first, joint), poses.position(b.second, joint), b.weight);
                const double length = (p - from).norm();
                return length > maxEndSite ? scene(from + (p - from) * (maxEndSite / length)) : scene(p);
            }
        }
        return position(joint);
    }
    Eigen::Matrix3d rotation(int joint) const
    {
        return axes * ((1.0 - b.weight) * poses.rotation(b.first, joint) + b.weight * poses.rotation(b.second, joint));
    }
    // The highest joint or End Site (scene y).
    double top() const
    {
        double y = -std::numeric_limits<double>::infinity();
        for (int j = 0; j < poses.jointCount; ++j) {
            y = std::max(y, position(j).y());
            if (haveEndSites)
                y = std::max(y, endOf(j, -1).y());
        }
        return y;
    }
};

std::vector<double> sketchFrames(int frameCount)
{
    if (frameCount <= 1)
        return {0.0};
    const int step = std::max(kSketchStep, (frameCount + kMaxSketchPoses - 1) / kMaxSketchPoses);
    std::vector<double> frames;
    for (int f = 0; f < frameCount; f += step)
        frames.push_back(f);
    return frames;
}

RaySegmentApproach closestApproach(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    // Ericson, Real-Time Collision Detection 5.1.9, with the ray's parameter unbounded above.
    const Eigen::Vector3d& d1 = ray.direction;
    const Eigen::Vector3d d2 = b - a;
    const Eigen::Vector3d r = ray.origin - a;
    const double aa = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
    RaySegmentApproach out;
    constexpr double eps = 1e-12;
    if (e <= eps) { // a point
        out.along = std::max(0.0, -d1.dot(r) / aa);
        out.segment = 0.0;
    } else {
        const double c = d1.dot(r), bb = d1.dot(d2), denom = aa * e - bb * bb;
        double t = denom > eps * aa * e ? std::max(0.0, (bb * f - c * e) / denom) : 0.0;
        double s = (bb * t + f) / e;
        if (s < 0.0) {
            s = 0.0;
            t = std::max(0.0, -c / aa);
        } else if (s > 1.0) {
            s = 1.0;
            t = std::max(0.0, (bb - c) / aa);
        }
        out.along = t;
        out.segment = s;
    }
    out.distance = ((ray.origin + out.along * d1) - (a + out.segment * d2)).norm();
    return out;
}

double rayPointDistance(const Ray& ray, const Eigen::Vector3d& p, double* along)
{
    const double t = std::max(0.0, (p - ray.origin).dot(ray.direction));
    if (along)
        *along = t;
    return (ray.origin + t * ray.direction - p).norm();
}

bool rayHitsBox(const Ray& ray, const Eigen::AlignedBox3d& box)
{
    if (box.isEmpty())
        return false;
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        const double o = ray.origin[i], d = ray.direction[i];
        if (std::abs(d) < 1e-300) {
            if (o < box.min()[i] || o > box.max()[i])
                return false;
            continue;
        }
        double a = (box.min()[i] - o) / d, b = (box.max()[i] - o) / d;
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        if (t0 > t1)
            return false;
    }
    return true;
}

Ray viewportRay(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection, const Eigen::Vector2d& size,
                const Eigen::Vector2d& pos)
{
    Ray ray;
    if (size.x() <= 0 || size.y() <= 0)
        return ray;
    const Eigen::Matrix4d m = projection * view;
    if (std::abs(m.determinant()) < 1e-300)
        return ray;
    const Eigen::Matrix4d inverse = m.inverse();
    const double x = 2.0 * pos.x() / size.x() - 1.0, y = 1.0 - 2.0 * pos.y() / size.y();
    auto unproject = [&](double z) -> Eigen::Vector3d {
        const Eigen::Vector4d p = inverse * Eigen::Vector4d(x, y, z, 1.0);
        return p.head<3>() / p.w();
    };
    const Eigen::Vector3d nearPoint = unproject(-1.0), farPoint = unproject(1.0);
    const Eigen::Vector3d d = farPoint - nearPoint;
    if (!nearPoint.allFinite() || !d.allFinite() || d.norm() < 1e-300)
        return ray;
    ray.origin = nearPoint;
    ray.direction = d.normalized();
    return ray;
}

Eigen::Vector2d projectToViewport(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                                  const Eigen::Vector2d& size, const Eigen::Vector3d& point)
{
    const Eigen::Vector4d clip = projection * view * point.homogeneous();
    if (!(clip.w() > 0))
        return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    return {0.5 * (ndc.x() + 1.0) * size.x(), 0.5 * (1.0 - ndc.y()) * size.y()};
}

FrameBlend loopedFrame(int frameCount, double frame)
{
    if (frameCount <= 1 || !std::isfinite(frame))
        return {};
    double t = std::fmod(frame, double(frameCount));
    if (t < 0)
        t += frameCount;
    FrameBlend blend;
    blend.first = std::clamp(int(std::floor(t)), 0, frameCount - 1);
    if (blend.first == frameCount - 1) {
        blend.second = blend.first;
        return blend;
    }
    blend.second = blend.first + 1;
    blend.weight = std::clamp(t - blend.first, 0.0, 1.0);
    return blend;
}

Eigen::Matrix3d sceneAxes(int upAxis)
{
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    if (upAxis == 2) // (x, y, z) -> (x, z, -y): a quarter turn about X
        m << 1, 0, 0,
             0, 0, 1,
             0, -1, 0;
    else if (upAxis == 0) // (x, y, z) -> (-y, x, z): a quarter turn about Z
        m << 0, -1, 0,
             1, 0, 0,
             0, 0, 1;
    return m;
}

CharacterMesh::CharacterMesh(const Skeleton& skeleton, QColor colour, bool highlighted)
    : CharacterMesh(skeleton, [&] {
          MeshStyle style;
          style.colour = colour;
          style.highlighted = highlighted;
          return style;
      }())
{
}

CharacterMesh::CharacterMesh(const Skeleton& skeleton, const MeshStyle& style)
    : mJointCount(skeleton.jointCount())
{
    if (mJointCount == 0)
        return;
    const BodyFrame body = style.body ? *style.body : bodyFrame(skeleton);
    mBodyHeight = body.height;
    mAxes = sceneAxes(body.upAxis);
    const std::vector<JointPart> parts = bodyParts(skeleton);
    const BodyLandmarks marks = bodyLandmarks(skeleton, parts);
    const RestPose rest = restPose(skeleton);
    const double h = mBodyHeight;
    // On a humanoid, leaf joints of no body part are rig helpers (MASS "*_RIGMESH" joints sit
    // off the body, a bone to them reads as a spear): not drawn.
    mHelper = rigHelperJoints(skeleton);
    const std::vector<bool>& helper = mHelper;

    // Facing: left minus right, crossed with up.
    for (const auto* pair : {&marks.legs, &marks.arms}) {
        const int l = (*pair)[0].upper, r = (*pair)[1].upper;
        if (l < 0 || r < 0)
            continue;
        Eigen::Vector3d left = mAxes * (rest.joints[size_t(l)] - rest.joints[size_t(r)]);
        left.y() = 0;
        if (left.norm() > 1e-6 * h) {
            mForward = left.normalized().cross(Eigen::Vector3d::UnitY());
            break;
        }
    }

    const QColor colour = style.colour;
    const float base[3] = {float(colour.redF()), float(colour.greenF()), float(colour.blueF())};
    const bool haveJointColours = style.jointColours.size() == size_t(mJointCount);
    // The colour a joint's bones get from MeshStyle::jointColours, if any.
    auto jointColour = [&](int joint, float rgb[3]) {
        if (!haveJointColours || joint < 0 || !style.jointColours[size_t(joint)].isValid())
            return false;
        const QColor c = style.jointColours[size_t(joint)];
        rgb[0] = 0.5f * float(c.redF());
        rgb[1] = 0.5f * float(c.greenF());
        rgb[2] = 0.5f * float(c.blueF());
        return true;
    };
    auto shade = [&](Side side, bool head, float rgb[3]) {
        const float factor = side == Side::Left ? 1.0f : side == Side::Right ? 0.78f : 0.9f;
        for (int i = 0; i < 3; ++i) {
            float c = base[i] * factor;
            if (head)
                c = c + 0.3f * (1.0f - c);
            rgb[i] = 0.5f * c; // half strength: see the class comment
        }
    };

    // The head: a sphere over the head joint's bone, which is then not drawn as a tube.
    mHead.joint = marks.head;
    if (mHead.joint >= 0) {
        const auto& joint = skeleton.joint(mHead.joint);
        Eigen::Vector3d along = Eigen::Vector3d::Zero();
        if (joint.endSite) {
            mHead.end = -1;
            along = *joint.endSite;
        } else if (const std::vector<int> kids = skeleton.children(mHead.joint); !kids.empty()) {
            mHead.end = kids.front();
            along = skeleton.joint(kids.front()).offset;
        }
        mHead.radius = std::clamp(0.6 * along.norm(), 0.05 * h, 0.075 * h);
        if (mHead.end == -2)
            mHead.radius = 0.06 * h;
    }

    for (int j = 0; j < mJointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        const JointPart part = parts[size_t(j)];
        float rgb[3];
        if (!jointColour(j, rgb))
            shade(part.side, part.part == BodyPart::Head, rgb);
        const double radius = partRadius(part.part) * h;
        auto maybeAdd = [&](int end, const Eigen::Vector3d& offset) {
            if (j == mHead.joint && end == mHead.end)
                return;
            const double length = offset.norm();
            if (length < 1e-4 * h)
                return;
            addTube(j, end, offset / length, std::min(radius, 0.45 * length), rgb);
        };
        for (int child : skeleton.children(j))
            if (!helper[size_t(child)])
                maybeAdd(child, skeleton.joint(child).offset);
        if (joint.endSite && !helper[size_t(j)])
            maybeAdd(-1, *joint.endSite);
    }
    if (mHead.joint >= 0) {
        float rgb[3];
        if (!jointColour(mHead.joint, rgb))
            shade(Side::None, true, rgb);
        addHead(rgb);
    }
    mPoseVertexCount = mVertexCount;
    copyFigure(std::max(1, style.poseCount));
    if (style.highlighted) {
        const float rgb[3] = {0.5f, 0.48f, 0.4f};
        addRing(rgb);
    }
    if (style.markColour.isValid()) {
        const QColor m = style.markColour;
        // Brighter than half strength, so the small mark stands out: it shows as 0.8 to 1.6 times the colour.
        const float rgb[3] = {0.8f * float(m.redF()), 0.8f * float(m.greenF()), 0.8f * float(m.blueF())};
        addMark(rgb);
    }
}

void CharacterMesh::copyFigure(int poseCount)
{
    mPoseCount = poseCount;
    if (poseCount == 1)
        return;
    const std::vector<std::uint32_t> indices = std::move(mIndices);
    const std::vector<float> colours = std::move(mColours);
    mIndices.clear();
    mColours.clear();
    mIndices.reserve(indices.size() * size_t(poseCount));
    mColours.reserve(colours.size() * size_t(poseCount));
    const float wash = 0.5f * kWashColour; // half strength, as every vertex colour
    for (int k = 0; k < poseCount; ++k) {
        const auto first = std::uint32_t(k * mPoseVertexCount);
        for (std::uint32_t i : indices)
            mIndices.push_back(first + i);
        const float w = kWashAmount * (1.0f - float(k) / float(poseCount - 1));
        for (float c : colours)
            mColours.push_back(c + w * (wash - c));
    }
    mVertexCount = poseCount * mPoseVertexCount;
}

void CharacterMesh::appendColour(const float rgb[3], int count)
{
    for (int i = 0; i < count; ++i)
        mColours.insert(mColours.end(), rgb, rgb + 3);
}

void CharacterMesh::addTube(int joint, int end, const Eigen::Vector3d& restDirection, double radius,
                            const float rgb[3])
{
    Tube tube;
    tube.joint = joint;
    tube.end = end;
    tube.radius = radius;
    tube.sideLocal = perpendicular(restDirection);
    tube.firstVertex = mVertexCount;
    mMaxRadius = std::max(mMaxRadius, radius);

    const auto v0 = std::uint32_t(mVertexCount);
    const std::uint32_t tip0 = v0, ring0 = v0 + 1, ring1 = v0 + 1 + kTubeSides,
                        tip1 = v0 + 1 + 2 * kTubeSides;
    for (std::uint32_t k = 0; k < kTubeSides; ++k) {
        const std::uint32_t n = (k + 1) % kTubeSides;
        mIndices.insert(mIndices.end(), {tip0, ring0 + n, ring0 + k});
        mIndices.insert(mIndices.end(), {ring0 + k, ring0 + n, ring1 + n});
        mIndices.insert(mIndices.end(), {ring0 + k, ring1 + n, ring1 + k});
        mIndices.insert(mIndices.end(), {tip1, ring1 + k, ring1 + n});
    }
    mVertexCount += kTubeVertices;
    appendColour(rgb, kTubeVertices);
    mTubes.push_back(tube);
}

void CharacterMesh::addHead(const float rgb[3])
{
    mHead.firstVertex = mVertexCount;
    const auto v0 = std::uint32_t(mVertexCount);
    const std::uint32_t north = v0, south = v0 + 1, first = v0 + 2;
    auto at = [&](int ring, int slice) { return first + std::uint32_t(ring * kHeadSlices + slice % kHeadSlices); };
    for (int s = 0; s < kHeadSlices; ++s) {
        mIndices.insert(mIndices.end(), {north, at(0, s), at(0, s + 1)});
        for (int r = 0; r + 1 < kHeadRings; ++r) {
            mIndices.insert(mIndices.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1)});
            mIndices.insert(mIndices.end(), {at(r, s), at(r + 1, s + 1), at(r, s + 1)});
        }
        mIndices.insert(mIndices.end(), {at(kHeadRings - 1, s), south, at(kHeadRings - 1, s + 1)});
    }
    mVertexCount += kHeadVertices;
    appendColour(rgb, kHeadVertices);
}

void CharacterMesh::addRing(const float rgb[3])
{
    mRingFirstVertex = mVertexCount;
    const auto v0 = std::uint32_t(mVertexCount);
    auto inner = [&](int k) { return v0 + std::uint32_t(2 * (k % kRingSegments)); };
    auto outer = [&](int k) { return inner(k) + 1; };
    for (int k = 0; k < kRingSegments; ++k) {
        mIndices.insert(mIndices.end(), {inner(k), outer(k + 1), outer(k)});
        mIndices.insert(mIndices.end(), {inner(k), inner(k + 1), outer(k + 1)});
    }
    mVertexCount += 2 * kRingSegments;
    appendColour(rgb, 2 * kRingSegments);
}

void CharacterMesh::writeVertices(const Poses& poses, double frame, const Eigen::Vector3d& offset, float* out) const
{
    if (mVertexCount == 0)
        return;
    const Sampler pose(poses, frame, mAxes, offset, mBodyHeight);
    for (int k = 0; k < mPoseCount; ++k)
        writeFigure(pose, out + size_t(k) * size_t(mPoseVertexCount) * kFloatsPerVertex);
    writeExtras(pose, out);
}

void CharacterMesh::writePoses(const Poses& poses, std::span<const double> frames, const Eigen::Vector3d& offset,
                               float* out) const
{
    if (mVertexCount == 0 || frames.empty())
        return;
    const size_t n = std::min(frames.size(), size_t(mPoseCount));
    for (size_t k = 0; k < n; ++k)
        writeFigure(Sampler(poses, frames[k], mAxes, offset, mBodyHeight), out + k * size_t(mPoseVertexCount) * kFloatsPerVertex);
    writeExtras(Sampler(poses, frames[n - 1], mAxes, offset, mBodyHeight), out);
}

void CharacterMesh::headSphere(const Sampler& pose, Eigen::Vector3d& centre, Eigen::Vector3d& axis) const
{
    const Eigen::Vector3d base = pose.position(mHead.joint);
    centre = base;
    axis = pose.rotation(mHead.joint) * Eigen::Vector3d::UnitY();
    if (mHead.end != -2) {
        const Eigen::Vector3d top = pose.endOf(mHead.joint, mHead.end);
        centre = 0.5 * (base + top);
        if ((top - base).norm() > 1e-9)
            axis = (top - base).normalized();
    }
    if (axis.norm() < 1e-9)
        axis = Eigen::Vector3d::UnitY();
    axis.normalize();
}

// Writes the bones and head of one figure; `out` is where the figure's first vertex goes.
void CharacterMesh::writeFigure(const Sampler& pose, float* out) const
{
    // A right-handed frame (u, v, a) with `a` along the bone, `u` following the joint's twist.
    auto frameAround = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& side, Eigen::Vector3d& u, Eigen::Vector3d& v) {
        u = side - a * a.dot(side);
        u = u.norm() > 1e-6 ? Eigen::Vector3d(u.normalized()) : perpendicular(a);
        v = a.cross(u);
    };

    for (const Tube& tube : mTubes) {
        float* p = out + size_t(tube.firstVertex) * kFloatsPerVertex;
        const Eigen::Vector3d start = pose.position(tube.joint);
        const Eigen::Vector3d end = pose.endOf(tube.joint, tube.end);
        const Eigen::Vector3d along = end - start;
        const double length = along.norm();
        const Eigen::Vector3d a = length > 1e-9 ? Eigen::Vector3d(along / length) : Eigen::Vector3d::UnitY();
        Eigen::Vector3d u, v;
        frameAround(a, pose.rotation(tube.joint) * tube.sideLocal, u, v);
        const double r0 = tube.radius, r1 = tube.radius * kTaper;
        // Side normals lean towards the thin end, as the surface does.
        const double lean = length > 1e-9 ? (r0 - r1) / length : 0.0;
        put(p, start - a * (kCap * r0), -a);
        for (int ring = 0; ring < 2; ++ring) {
            const Eigen::Vector3d& centre = ring == 0 ? start : end;
            const double r = ring == 0 ? r0 : r1;
            for (int k = 0; k < kTubeSides; ++k) {
                const double angle = 2.0 * std::numbers::pi * k / kTubeSides;
                const Eigen::Vector3d d = std::cos(angle) * u + std::sin(angle) * v;
                put(p, centre + r * d, (d + lean * a).normalized());
            }
        }
        put(p, end + a * (kCap * r1), a);
    }

    if (mHead.joint >= 0) {
        float* p = out + size_t(mHead.firstVertex) * kFloatsPerVertex;
        Eigen::Vector3d centre, a;
        headSphere(pose, centre, a);
        Eigen::Vector3d u, v;
        frameAround(a, pose.rotation(mHead.joint) * Eigen::Vector3d::UnitX(), u, v);
        put(p, centre + mHead.radius * a, a);
        put(p, centre - mHead.radius * a, -a);
        for (int ring = 0; ring < kHeadRings; ++ring) {
            const double phi = std::numbers::pi * (ring + 1) / (kHeadRings + 1);
            for (int s = 0; s < kHeadSlices; ++s) {
                const double theta = 2.0 * std::numbers::pi * s / kHeadSlices;
                const Eigen::Vector3d n = std::sin(phi) * (std::cos(theta) * u + std::sin(theta) * v) + std::cos(phi) * a;
                put(p, centre + mHead.radius * n, n);
            }
        }
    }

}

// Writes the ring and the mark for `pose`; `out` is the start of the whole vertex array.
void CharacterMesh::writeExtras(const Sampler& pose, float* out) const
{
    if (mRingFirstVertex >= 0) {
        float* p = out + size_t(mRingFirstVertex) * kFloatsPerVertex;
        Eigen::Vector3d centre = pose.position(0);
        centre.y() = pose.offset.y() + 0.002 * mBodyHeight;
        const Eigen::Vector3d up = Eigen::Vector3d::UnitY();
        for (int k = 0; k < kRingSegments; ++k) {
            const double angle = 2.0 * std::numbers::pi * k / kRingSegments;
            const Eigen::Vector3d d(std::cos(angle), 0.0, std::sin(angle));
            put(p, centre + 0.30 * mBodyHeight * d, up);
            put(p, centre + 0.36 * mBodyHeight * d, up);
        }
    }

    if (mMarkFirstVertex >= 0) {
        float* p = out + size_t(mMarkFirstVertex) * kFloatsPerVertex;
        Eigen::Vector3d centre = pose.position(mHead.joint >= 0 ? mHead.joint : 0);
        centre.y() = pose.top() + kMarkLift * mBodyHeight;
        const Eigen::Vector3d top = centre + kMarkHalfHeight * mBodyHeight * Eigen::Vector3d::UnitY();
        const Eigen::Vector3d bottom = centre - kMarkHalfHeight * mBodyHeight * Eigen::Vector3d::UnitY();
        auto equator = [&](int q) {
            const double angle = 0.5 * std::numbers::pi * (q % 4);
            return Eigen::Vector3d(centre + kMarkHalfWidth * mBodyHeight * Eigen::Vector3d(std::cos(angle), 0.0, std::sin(angle)));
        };
        // Counter-clockwise seen from outside; flat normals.
        auto face = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
            const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
            put(p, a, n);
            put(p, b, n);
            put(p, c, n);
        };
        for (int q = 0; q < 4; ++q) {
            face(top, equator(q + 1), equator(q));
            face(bottom, equator(q), equator(q + 1));
        }
    }
}

void CharacterMesh::addMark(const float rgb[3])
{
    mMarkFirstVertex = mVertexCount;
    for (int i = 0; i < kMarkVertices; ++i)
        mIndices.push_back(std::uint32_t(mVertexCount + i));
    mVertexCount += kMarkVertices;
    appendColour(rgb, kMarkVertices);
}

MeshHit CharacterMesh::hit(const Poses& poses, std::span<const double> frames, const Eigen::Vector3d& offset,
                           const Ray& ray, const PickTolerance& tolerance) const
{
    MeshHit best;
    if (mJointCount == 0 || poses.jointCount != mJointCount || poses.frameCount < 1)
        return best;
    int bone = -1; // the start joint of the hit bone
    for (size_t k = 0; k < frames.size(); ++k) {
        const Sampler pose(poses, frames[k], mAxes, offset, mBodyHeight);
        for (const Tube& tube : mTubes) {
            const RaySegmentApproach a = closestApproach(ray, pose.position(tube.joint), pose.endOf(tube.joint, tube.end));
            const double radius = tube.radius * (1.0 - a.segment * (1.0 - kTaper));
            if (a.along < best.along && a.distance <= radius + tolerance.at(a.along)) {
                best.along = a.along;
                best.pose = int(k);
                bone = tube.joint;
            }
        }
        if (mHead.joint >= 0) {
            Eigen::Vector3d centre, axis;
            headSphere(pose, centre, axis);
            double along = 0.0;
            const double d = rayPointDistance(ray, centre, &along);
            if (along < best.along && d <= mHead.radius + tolerance.at(along)) {
                best.along = along;
                best.pose = int(k);
                bone = mHead.joint;
            }
        }
    }
    if (best.pose < 0)
        return best;

    const Sampler pose(poses, frames[size_t(best.pose)], mAxes, offset, mBodyHeight);
    double nearest = kJointPickRadius * mBodyHeight;
    best.joint = bone;
    for (int j = 0; j < mJointCount; ++j)
        if (const double d = rayPointDistance(ray, pose.position(j)); d < nearest) {
            nearest = d;
            best.joint = j;
        }
    return best;
}

std::vector<bool> rigHelperJoints(const Skeleton& skeleton)
{
    const std::vector<JointPart> parts = bodyParts(skeleton);
    const BodyLandmarks marks = bodyLandmarks(skeleton, parts);
    const bool humanoid = marks.pelvis >= 0 && (marks.legs[0].upper >= 0 || marks.legs[1].upper >= 0);
    std::vector<bool> helper(size_t(skeleton.jointCount()), false);
    for (int j = 0; j < skeleton.jointCount(); ++j)
        helper[size_t(j)] = humanoid && parts[size_t(j)].part == BodyPart::Other && skeleton.children(j).empty();
    return helper;
}

Eigen::AlignedBox3d CharacterMesh::bounds(const Poses& poses, const Eigen::Vector3d& offset) const
{
    // What is drawn: every joint but rig helpers, End Sites as far as their bones are drawn.
    Eigen::AlignedBox3d box;
    const bool endSites = poses.endSites.size() == poses.positions.size();
    for (size_t k = 0; k < poses.positions.size(); ++k) {
        const size_t joint = k % size_t(std::max(1, poses.jointCount));
        if (joint < mHelper.size() && mHelper[joint])
            continue;
        box.extend(mAxes * poses.positions[k] + offset);
        if (endSites && poses.endSites[k].allFinite()) {
            const Eigen::Vector3d d = poses.endSites[k] - poses.positions[k];
            const double length = d.norm(), most = kMaxEndSite * mBodyHeight;
            box.extend(mAxes * (poses.positions[k] + (length > most ? Eigen::Vector3d(d * (most / length)) : d)) + offset);
        }
    }
    if (box.isEmpty())
        return box;
    const double grow = std::max({mMaxRadius * (1.0 + kCap), mHead.radius, mRingFirstVertex >= 0 ? 0.36 * mBodyHeight : 0.0});
    const double markTop = box.max().y() + (kMarkLift + kMarkHalfHeight) * mBodyHeight;
    box.min().array() -= grow;
    box.max().array() += grow;
    if (mMarkFirstVertex >= 0)
        box.max().y() = std::max(box.max().y(), markTop);
    return box;
}

double CharacterMesh::horizontalRadius(const Poses& poses, const Eigen::Vector3d& centre) const
{
    double most2 = 0.0;
    bool any = false;
    const bool endSites = poses.endSites.size() == poses.positions.size();
    auto reach = [&](const Eigen::Vector3d& p) {
        const Eigen::Vector3d q = mAxes * p - centre;
        most2 = std::max(most2, q.x() * q.x() + q.z() * q.z());
        any = true;
    };
    for (size_t k = 0; k < poses.positions.size(); ++k) {
        const size_t joint = k % size_t(std::max(1, poses.jointCount));
        if (joint < mHelper.size() && mHelper[joint])
            continue;
        reach(poses.positions[k]);
        if (endSites && poses.endSites[k].allFinite()) {
            const Eigen::Vector3d d = poses.endSites[k] - poses.positions[k];
            const double length = d.norm(), most = kMaxEndSite * mBodyHeight;
            reach(poses.positions[k] + (length > most ? Eigen::Vector3d(d * (most / length)) : d));
        }
    }
    if (!any)
        return 0.0;
    const double grow = std::max({mMaxRadius * (1.0 + kCap), mHead.radius, mRingFirstVertex >= 0 ? 0.36 * mBodyHeight : 0.0});
    return std::sqrt(most2) + grow;
}

std::vector<Eigen::Vector3d> groundTravel(const Poses& poses, int up, double bodyHeight)
{
    if (poses.frameCount == 0 || poses.jointCount == 0)
        return {};
    std::vector<Eigen::Vector3d> travel(size_t(poses.frameCount));
    double farthest = 0.0;
    for (int f = 0; f < poses.frameCount; ++f) {
        Eigen::Vector3d d = poses.position(f, 0) - poses.position(0, 0);
        d[up] = 0.0;
        travel[size_t(f)] = d;
        farthest = std::max(farthest, d.norm());
    }
    if (farthest < 0.5 * bodyHeight)
        return {};
    return travel;
}

std::shared_ptr<const Poses> inPlace(const std::shared_ptr<const Poses>& poses, int up, double bodyHeight)
{
    const std::vector<Eigen::Vector3d> travel = groundTravel(*poses, up, bodyHeight);
    if (travel.empty())
        return poses;
    auto out = std::make_shared<Poses>(*poses);
    for (int f = 0; f < out->frameCount; ++f) {
        for (int j = 0; j < out->jointCount; ++j) {
            const size_t k = size_t(f) * size_t(out->jointCount) + size_t(j);
            out->positions[k] -= travel[size_t(f)];
            if (k < out->endSites.size())
                out->endSites[k] -= travel[size_t(f)]; // NaN (no End Site) stays NaN
        }
    }
    return out;
}

} // namespace evo
