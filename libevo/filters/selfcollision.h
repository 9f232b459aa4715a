#pragma once

#include "libevo/filters/obb.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <QString>

#include <utility>
#include <vector>

namespace evo {

// The self-collision filter of seed 1 §4.3, eq. 2, judged against the input (issue 12): per
// tested bone pair and frame, the intersection volume of the bones' oriented boxes beyond the
// input's own for that pair at that frame, summed over the pairs; the score is the 90th
// percentile over frames of that added volume (kScoreQuantile, judging.h), in cm³.
struct CollisionSettings {
    bool enabled = true;
    // cm³: largest accepted CollisionResult::volume; see defaultCollisionSettings().
    double tolerance = 0.0;
};

// The default tolerance, cm³ of box overlap beyond the input's in the worst tenth of the frames:
// a cube of 3.7 cm, boxes brushing by a centimetre or two. Measured 2026-12-18: legs crossed
// 35° at the hips score 63 (kenney) to 1,400 cm³ on every shared clip; three unfiltered
// generations of the starter spaces have medians of 0-36 cm³.
constexpr double kCollisionToleranceCm3 = 50.0;

// The default settings: tolerance kCollisionToleranceCm3 whatever the clip (a percentile over
// frames of a volume in cm³ needs neither the frame rate nor the clip length; the arguments
// are kept for a uniform filter API).
CollisionSettings defaultCollisionSettings(const Skeleton& skeleton, double frameTime, int frameCount);

struct CollisionResult {
    // cm³: the kScoreQuantile quantile over frames of frameVolume.
    double volume = 0.0;
    int collidingFrames = 0; // frames where some pair adds volume (> 0) over the input
    bool pass = true;        // !enabled, or volume <= tolerance
    // Per frame, cm³: Σ over the tested pairs of max(0, v − v_input), v the boxes' intersection
    // volume at this frame and v_input the input's for the pair at referenceFrame().
    std::vector<double> frameVolume;
    // Every pair that added volume, as indices into SelfCollisionModel::bones(), the one with
    // the largest added volume first, and beside it that pair's added volume averaged over the
    // frames (cm³). Empty when nothing is added.
    std::vector<std::pair<int, int>> worstPair;
    std::vector<double> worstPairVolume;
};

// The bone boxes and the pairs worth testing for one skeleton and input clip: a plain value,
// built once per input clip and then used for every variant of it.
//
// Boxes. One per bone — joint → child joint, or joint → its End Site — with a length under
// 1e-6 of the body size (restSize()) skipped, and none for a bone with a rig helper at either
// end (isRigHelperName(): IK controls, roll pivots, mesh helpers are no limbs; such bones
// still count as links for the adjacency rules below). The box runs from joint to joint (half length
// = bone length / 2) and is square in section; its half thickness depends on the body part,
// told from the bone's start joint's name (case-insensitive keywords) or, failing that, from
// the hierarchy (a joint with 3 or more leaves under it is trunk, otherwise limb):
//   trunk (spine, chest, hips, pelvis, back, torso, root)   0.05 · S, whatever the length
//   head (head, jaw, eye, skull, …)                          max(0.45 · L, 0.04 · S)
//   neck                                                     max(0.3 · L, 0.025 · S)
//   collar (shoulder, clavicle, collar)                      0.25 · L
//   arm (arm, elbow, humerus, …) and unnamed limbs           0.12 · L
//   leg (leg, thigh, knee, shin, femur, hip but not hips, …) 0.10 · L
//   hand (hand, finger, thumb, index, …)                     0.15 · L
//   foot (foot, toe, ankle, heel)                            0.2 · L
// with L the rest bone length, S = restSize(), and every thickness clamped to
// [0.005 · S, 0.06 · S]. The boxes follow the start joint's world rotation. They are slimmer
// than flesh on purpose (a thigh box is 8.4 cm square for a 42 cm thigh): knees and hands
// pass close by in real walks.
//
// Pairs. Bones joined by zero-length bones count as meeting at one joint. A pair is tested
// unless (1) the bones share a joint (parent/child or siblings) or have one bone between
// them ("within 2 links": upper arm and hand, thigh and the other hip) — such boxes meet or
// nearly meet at a joint whatever the pose; (2) both are trunk bones (the spine bends as one
// body; its wide boxes would hit each other in a plain bow). A pair the input touches is
// tested too: overlap the input has (a design artefact of the model, seed 1) is subtracted
// per frame, so only what a variant adds counts, and only where it adds it.
class SelfCollisionModel {
public:
    enum class Part { Trunk, Head, Neck, Collar, Arm, Hand, Leg, Foot, Limb };

    struct Bone {
        int start = -1;   // joint index
        int end = -1;     // child joint index, or -1 for the start joint's End Site
        Part part = Part::Limb;
        double length = 0.0;        // rest length, file units
        double halfThickness = 0.0; // box half extent across the bone, file units
        Eigen::Vector3d localSide = Eigen::Vector3d::UnitX(); // ⊥ the rest bone, start joint's frame
    };

    SelfCollisionModel() = default; // no bones: every evaluation gives 0 and passes

    // `inputPoses` are the input clip's poses (computePoses(clip, true)); without End Sites
    // (`endSites` empty) the End Site bones are left out. The input's intersection volume per
    // pair and frame is kept as the reference variants are judged against. Poses of another
    // joint count give a model without pairs.
    static SelfCollisionModel prepare(const Skeleton& skeleton, const Poses& inputPoses);
    // The same boxes and pairs with a reference of zero: evaluate() gives absolute volumes.
    SelfCollisionModel withoutReference() const;

    // Eq. 2 over every frame of `poses` (same skeleton; End Sites as in prepare()), judged
    // against the input (see CollisionResult; frame f against referenceFrame(f)). The input
    // itself scores exactly 0. Pure: depends only on the model, the poses and the settings.
    // !settings.enabled gives an empty, passing result without testing. Poses of another
    // joint count give volume infinity and pass = false.
    CollisionResult evaluate(const Poses& poses, const CollisionSettings& settings) const;

    // The box of bone `bone` in frame `frame` of `poses`; halfExtents (length/2, t, t),
    // first axis along the bone. A bone of zero length in that frame gives a zero box.
    Obb boxAt(const Poses& poses, int frame, int bone) const;

    const std::vector<Bone>& bones() const { return mBones; }
    // The tested pairs, as indices into bones() (i < j).
    const std::vector<std::pair<int, int>>& pairs() const { return mPairs; }
    // The tested pairs that intersect somewhere in the input clip (their input volume per frame
    // is subtracted); a subset of pairs().
    const std::vector<std::pair<int, int>>& inputCollisions() const { return mInputCollisions; }
    // The input's intersection volume of pair `pair` (index into pairs()) at input frame
    // `frame`, file units³; 0 for pairs the input never touches.
    double inputVolume(size_t pair, int frame) const;
    // "LeftUpLeg→LeftLeg", "Head→End Site": for messages.
    QString boneName(int bone) const;

private:
    int mJointCount = 0;
    std::vector<Bone> mBones;
    std::vector<QString> mBoneNames;
    std::vector<std::pair<int, int>> mPairs;
    std::vector<std::pair<int, int>> mInputCollisions;
    std::vector<std::vector<double>> mInputVolume; // per pair: per input frame, or empty (none)
    int mInputFrames = 0;
    double mCm3PerUnit3 = 1.0; // (centimetresPerUnit())³
};

} // namespace evo
