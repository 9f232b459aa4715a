#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QColor>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace evo {

// Where a fractional frame falls in a looping clip of `frameCount` frames (>= 1): the pose is
// `(1 - weight) * first + weight * second`. `frame` is wrapped into [0, frameCount); between
// the last frame and the loop point the last frame is held (no blend across the seam, so a
// root that travels does not slide back). Non-finite frames give frame 0.
struct FrameBlend {
    int first = 0;
    int second = 0;
    double weight = 0.0;
};
FrameBlend loopedFrame(int frameCount, double frame);

// The rotation that turns a skeleton's file axes into the scene's, where +Y is up: the
// identity when `upAxis` (0 = X, 1 = Y, 2 = Z, as evo::upAxis() returns) is 1, otherwise a
// right-handed quarter turn that takes that axis to +Y.
Eigen::Matrix3d sceneAxes(int upAxis);

// The frames a sketchbook drawing overlays for a clip of `frameCount` frames (>= 1): 0, 4, 8, ...
// (every kSketchStep-th frame), oldest first; clips longer than kMaxSketchPoses * kSketchStep
// frames are sampled more sparsely so that at most kMaxSketchPoses poses are drawn.
inline constexpr int kSketchStep = 4;
inline constexpr int kMaxSketchPoses = 40;
std::vector<double> sketchFrames(int frameCount);

// The root's travel over the ground at each frame (its position less frame 0's, the up axis
// kept), to take out so a clip that walks away stays in its cell of a grid; empty when it
// travels less than half `bodyHeight` (the clip stays as it is).
std::vector<Eigen::Vector3d> groundTravel(const Poses& poses, int up, double bodyHeight);
// The poses with groundTravel() taken out of every joint and End Site; the poses themselves
// when there is none.
std::shared_ptr<const Poses> inPlace(const std::shared_ptr<const Poses>& poses, int up, double bodyHeight);

// ---- picking geometry (scene units) ----------------------------------------------------------

// A half line from `origin` along the unit vector `direction`.
struct Ray {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();
};

// The closest approach of a ray and the segment a-b: `distance` between the two closest points,
// `along` the ray parameter of the ray's point (>= 0, scene units from the origin), `segment` the
// segment's (0 at a, 1 at b). Parallel or degenerate cases give the closest pair nearest the
// ray's origin.
struct RaySegmentApproach {
    double distance = 0.0;
    double along = 0.0;
    double segment = 0.0;
};
RaySegmentApproach closestApproach(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// Distance from `p` to the ray; `along` (optional) gets the ray parameter of the closest point.
double rayPointDistance(const Ray& ray, const Eigen::Vector3d& p, double* along = nullptr);

// Whether the ray meets the box (a point inside counts).
bool rayHitsBox(const Ray& ray, const Eigen::AlignedBox3d& box);

// The ray through the point `pos` of a viewport of `size` (logical pixels, y down, (0, 0) the top
// left corner of the top left pixel) for a camera with these view and projection matrices
// (OpenGL conventions, column vectors). It starts on the near plane. An empty viewport or a
// singular matrix gives the default Ray.
Ray viewportRay(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection, const Eigen::Vector2d& size,
                const Eigen::Vector2d& pos);
// The inverse: where a scene point appears in the viewport (NaN when it is behind the camera).
Eigen::Vector2d projectToViewport(const Eigen::Matrix4d& view, const Eigen::Matrix4d& projection,
                                  const Eigen::Vector2d& size, const Eigen::Vector3d& point);

// How far from a bone's surface a pick ray may pass and still hit it: `absolute` plus
// `perDistance` times the distance along the ray (so that it is a few pixels on screen whatever
// the zoom), scene units.
struct PickTolerance {
    double absolute = 0.0;
    double perDistance = 0.0;
    double at(double along) const { return absolute + perDistance * along; }
};

// Where a pick ray meets a character (CharacterMesh::hit()).
struct MeshHit {
    double along = std::numeric_limits<double>::infinity(); // ray parameter; infinity: missed
    int joint = -1; // the picked joint
    int pose = -1;  // which of the drawn poses was hit (index into `frames`)
    bool hit() const { return joint >= 0; }
};

// How one CharacterMesh looks. Only `colour` is needed; the rest is optional.
struct MeshStyle {
    // The lit colour of the trunk; left limbs are drawn a little lighter, right limbs a little
    // darker and the head paler.
    QColor colour = QColor(224, 138, 60);
    // When the size is the joint count, a valid entry is the colour (as is, not shaded by side) of
    // the bones starting at that joint, and of the head sphere for the head joint.
    std::vector<QColor> jointColours;
    bool highlighted = false; // a ring on the ground under the root
    QColor markColour;        // valid: a small diamond floating above the head, drawn brighter than the figure
    // Copies of the figure in the mesh, oldest first (sketchbook drawings): older copies are
    // washed out towards a pale grey, the last is in full colour. >= 1.
    int poseCount = 1;
    // The body's up axis and height as its poses show it (bodyFrame(skeleton, poses)); empty:
    // from the skeleton's rest pose, which imported files (the Fox) do not stand in.
    std::optional<BodyFrame> body;
};

// Joints that are not drawn: on a humanoid, leaf joints of no body part (rig helpers such as
// MASS "*_RIGMESH" joints, which sit off the body). One flag per joint.
std::vector<bool> rigHelperJoints(const Skeleton& skeleton);

// The geometry of one character as a single triangle mesh rebuilt on the CPU every frame: a
// tapered low-poly capsule per bone (joint to child joint, joint to End Site), a sphere for
// the head, when highlighted a ring on the ground (y = 0) under the root, and when marked a
// diamond above the head. A sketchbook mesh holds MeshStyle::poseCount such figures, drawn at
// different frames, and one ring and mark at the last. The topology (indices, colours) depends
// only on the skeleton and the style and is built once; writeVertices() and writePoses() fill
// positions and normals. Scene units are the file units turned Y up by
// sceneAxes(upAxis(skeleton)); no scaling.
//
// Colours are stored at half strength: Qt3D's per-vertex-colour material shades a vertex
// colour c as c * (ambient + diffuse), which with lights whose intensities sum to 1 ranges
// from c (in shadow) to 2c (facing the lights).
class CharacterMesh {
public:
    static constexpr int kFloatsPerVertex = 6; // position xyz, normal xyz
    static constexpr int kFloatsPerColour = 3; // rgb

    CharacterMesh() = default;
    // The skeleton is only read here.
    CharacterMesh(const Skeleton& skeleton, const MeshStyle& style);
    // One figure in `colour` (see MeshStyle::colour), no mark.
    CharacterMesh(const Skeleton& skeleton, QColor colour, bool highlighted);

    int vertexCount() const { return mVertexCount; }
    int poseCount() const { return mPoseCount; }
    int poseVertexCount() const { return mPoseVertexCount; } // vertices of one figure
    const std::vector<std::uint32_t>& indices() const { return mIndices; }
    const std::vector<float>& colours() const { return mColours; } // kFloatsPerColour a vertex
    int jointCount() const { return mJointCount; }
    double bodyHeight() const { return mBodyHeight; } // file units, as evo::bodyHeight()
    const Eigen::Matrix3d& axes() const { return mAxes; }

    // Writes vertexCount() * kFloatsPerVertex floats for the pose at `frame` (fractional,
    // looped as loopedFrame()), moved by `offset` (scene units, applied after the turn to Y
    // up). `poses` must have jointCount() joints and at least one frame; End Sites are used
    // when present (otherwise End Site bones collapse to their joint). Every copy of the figure
    // (poseCount()) is drawn at `frame`.
    void writeVertices(const Poses& poses, double frame, const Eigen::Vector3d& offset, float* out) const;
    // As writeVertices(), with copy k of the figure at frames[k]; frames.size() must be
    // poseCount(). The ring and the mark follow the last copy.
    void writePoses(const Poses& poses, std::span<const double> frames, const Eigen::Vector3d& offset, float* out) const;

    // The nearest place along `ray` where it passes within a bone's radius (the head sphere's for
    // the head) plus `tolerance` of the figure drawn at any of `frames` (as writePoses(), but any
    // number of frames). The joint is the one of the hit figure nearest the ray when that is
    // within 0.08 body heights of it, otherwise the joint the hit bone starts at. Ring and mark
    // are not hit.
    MeshHit hit(const Poses& poses, std::span<const double> frames, const Eigen::Vector3d& offset, const Ray& ray,
                const PickTolerance& tolerance) const;

    // The scene-space box holding every joint and End Site over all frames, moved by `offset`,
    // grown by the thickest bone radius, the head, the ring and the mark so the drawn surface is
    // inside it.
    Eigen::AlignedBox3d bounds(const Poses& poses, const Eigen::Vector3d& offset) const;
    // The largest horizontal (scene XZ) distance of the drawn surface from the vertical line
    // through `centre` (scene units, the poses unmoved) over all frames, grown as bounds() is:
    // the radius of the cylinder the figure stays inside however it is turned about that line.
    double horizontalRadius(const Poses& poses, const Eigen::Vector3d& centre) const;

    // The direction (scene axes, unit, horizontal) the character faces in its rest pose, from
    // its hips or shoulders; +Z when it cannot tell.
    const Eigen::Vector3d& forward() const { return mForward; }

private:
    struct Tube {
        int joint = -1;       // the bone starts here
        int end = -1;         // child joint, or -1 for the joint's End Site
        double radius = 0.0;  // at the start; the end is thinner by kTaper
        Eigen::Vector3d sideLocal; // a unit vector across the bone in the start joint's frame
        int firstVertex = 0;
    };
    struct Head {
        int joint = -1;
        int end = -2; // child joint, -1 for the End Site, -2 for none
        double radius = 0.0;
        int firstVertex = 0;
    };

    struct Sampler;

    void addTube(int joint, int end, const Eigen::Vector3d& restDirection, double radius, const float rgb[3]);
    void addHead(const float rgb[3]);
    void addRing(const float rgb[3]);
    void addMark(const float rgb[3]);
    void appendColour(const float rgb[3], int count);
    void copyFigure(int poseCount);
    void writeFigure(const Sampler& pose, float* out) const;
    void writeExtras(const Sampler& pose, float* out) const;
    void headSphere(const Sampler& pose, Eigen::Vector3d& centre, Eigen::Vector3d& axis) const;

    int mJointCount = 0;
    std::vector<bool> mHelper; // rigHelperJoints(): not drawn
    double mBodyHeight = 1.0;
    double mMaxRadius = 0.0;
    Eigen::Matrix3d mAxes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d mForward = Eigen::Vector3d::UnitZ();
    std::vector<Tube> mTubes;
    Head mHead;
    int mRingFirstVertex = -1;
    int mMarkFirstVertex = -1;
    int mPoseCount = 1;
    int mPoseVertexCount = 0;
    int mVertexCount = 0;
    std::vector<std::uint32_t> mIndices;
    std::vector<float> mColours;
};

} // namespace evo
