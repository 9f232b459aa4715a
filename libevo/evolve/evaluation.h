#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/evolve/dispersion.h"
#include "libevo/evolve/footlock.h"
#include "libevo/filters/balance.h"
#include "libevo/filters/footskate.h"
#include "libevo/filters/selfcollision.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/massmodel.h"

#include <QString>

#include <memory>

namespace evo {

// Every filter's settings, and how many times an individual that fails may be bred again
// (seed 1 §4.4) before the best one seen is kept.
struct FilterSettings {
    BalanceSettings balance;
    CollisionSettings collision;
    FootSkateSettings skate;
    DispersionSettings dispersion;
    int maxTries = 8;
    // Before the filters judge a child, its feet (ankle and toe) are held over the input's
    // ground contacts (FootLock: two-bone IK on the legs); the child's motion is the locked one,
    // which the designer sees and exports. On for new sessions, `evolve` and `amplify`; a
    // project saved before the setting existed loads with it off, as it was bred
    // (sessionfile.cpp).
    bool footLock = true;

    // Defaults for a clip (each filter's own: contact thresholds relative to its body height,
    // tolerances in cm, cm³ and cm/s of what a child adds over the input), with balance and
    // self-collision on, foot skate and dispersion off — seed 1's advice: filters early,
    // dispersion late.
    static FilterSettings defaults(const Clip& input);
    // The same for the clip's body measured already (bodyFrame(clip)).
    static FilterSettings defaults(const Clip& input, const BodyFrame& body);
    // These settings with every filter off (thresholds kept).
    FilterSettings none() const;
    // Field by field; NaN equals NaN (an estimated ground level is the same setting).
    bool operator==(const FilterSettings& o) const;
};

// What the filters said of one phenotype, judged against the input (issue 12): balance in cm
// (90th percentile over frames of the ZMP distance outside support beyond the input's),
// collision in cm³ (90th percentile over frames of the box overlap beyond the input's, per pair
// and frame), skate in cm/s (sliding beyond the input's per second of clip). The input itself
// scores 0. A disabled or not applicable filter (IndividualEvaluator::applicability()) scores
// 0 and passes. The filter table (filtertable.h) reads these fields by filter. The "why", cheap
// to keep: each filter's frame with the largest added term (-1: none) and the
// bone pair that added the most volume ("LeftUpLeg→LeftLeg × RightUpLeg→RightLeg"; empty: none).
struct FilterScores {
    double balance = 0.0;
    double collision = 0.0;
    double skate = 0.0;
    bool balancePass = true;
    bool collisionPass = true;
    bool skatePass = true;
    int balanceFrame = -1;
    int collisionFrame = -1;
    int skateFrame = -1;
    QString collisionPair;

    bool pass() const { return balancePass && collisionPass && skatePass; }
    // How far over its thresholds the phenotype is: Σ over enabled filters of
    // max(0, score / tolerance − 1). 0 when it passes; used to keep the best of several tries.
    double excess(const FilterSettings& settings) const;
    bool operator==(const FilterScores&) const = default;
};

// Whether each filter can judge this input at all, and if not why (a sentence for the
// designer): no feet found, or the input never touches the ground (balance and skate); fewer
// than two testable bone pairs (collision). A filter that cannot apply is off: it passes and
// is reported as not applicable, never as a silent 0.
struct FilterApplicability {
    bool balance = true;
    bool collision = true;
    bool skate = true;
    QString balanceNote;
    QString collisionNote;
    QString skateNote;
};

// Every filter's full result for one motion (for reports: per-frame terms, worst pairs).
struct FilterJudgement {
    BalanceResult balance;
    CollisionResult collision;
    FootSkateResult skate;
    FilterApplicability applicable;
};

// The filters judge a child at up to 60 frames per second: a clip captured faster (120 fps
// CMU and MASS takes) is judged on every 2nd (or n-th) frame, against its input at the same
// frames, so a child costs half as much and the input still scores exactly 0. Balance, collision
// and skate are physical rates and distances: 60 samples a second resolve a step (2 Hz) and a
// foot's contact as well as 120 do.
constexpr double kFilterFrameTime = 1.0 / 60.0;

// A phenotype with its world poses and scores. `poses` are those the filters judged: every
// frame, or every stride-th at the filters' rate (kFilterFrameTime) — for dispersion's clouds,
// not for display; `motion` always has every frame.
struct Evaluated {
    Motion motion;
    Poses poses;
    FilterScores scores;
};

// The phenotyper plus everything the filters prepare once per input clip: mass model, foot
// points, self-collision boxes with the input's own overlap per pair and frame, the input's
// per-frame balance distances and foot slides at the default settings (the reference every
// child is judged against), and which filters apply. Immutable after prepare(); evaluate() is
// const and safe from many threads. Settings whose contact or balance parameters differ from
// the defaults get their own input reference, computed once on first use (under a lock shared
// by copies of the evaluator) and then reused (up to limits::kInputReferences). A motion whose
// frame count differs from the input's is compared frame by proportional frame
// (referenceFrame()). Cost: a child's evaluation with every filter is 2 % more work than the
// absolute filters were (README, Speed).
class IndividualEvaluator {
public:
    // AgainstInput: scores are what a motion adds over the input (the filters' contract).
    // Absolute: the reference is zero, so scores are the motion's own figures.
    enum class Judged { AgainstInput, Absolute };

    IndividualEvaluator() = default; // empty; prepare() makes usable ones
    static Result<IndividualEvaluator> prepare(const Phenotyper& phenotyper, Judged judged = Judged::AgainstInput);

    // Phenotype, FK (with End Sites) and the enabled filters, for a genome valid for the space,
    // at the filters' rate (kFilterFrameTime; worst frames given in the motion's own frames).
    Evaluated evaluate(const Genome& genome, const FilterSettings& settings) const;
    // The motion evaluate() judges for this genome: the phenotype, its feet locked when
    // settings.footLock is on (what the designer sees and exports).
    Motion phenotype(const Genome& genome, const FilterSettings& settings) const;
    // The filters only, on a motion with the input's layout (e.g. a library motion).
    FilterScores score(const Motion& motion, const Poses& poses, const FilterSettings& settings) const;
    // The enabled, applicable filters with every detail, on a motion with the input's layout.
    FilterJudgement judge(const Motion& motion, const Poses& poses, const FilterSettings& settings) const;

    const Phenotyper& phenotyper() const { return mPhenotyper; }
    // The input's legs and contact spans that settings.footLock holds (empty before prepare()).
    const FootLock& footLock() const;
    // The lock a genome's phenotype gets: the input's, or for a mirrored phenotype (the mirror
    // gene on) the mirrored input's, whose left foot stands where the input's right foot did.
    const FootLock& footLockFor(std::span<const double> genome) const;
    // The mirrored input's lock (footLock() when the space cannot mirror).
    const FootLock& mirroredFootLock() const;
    int upAxis() const { return mUpAxis; }
    const FilterApplicability& applicability() const { return mApplicable; }
    // Bone pair names for messages: "A→B × C→D".
    QString pairName(const std::pair<int, int>& pair) const;

private:
    struct Reference; // the input's per-frame terms at one set of contact/balance settings
    struct References;
    std::shared_ptr<const Reference> referenceFor(const FilterSettings& settings) const;
    static constexpr int kFullRate = 0, kFilterRate = 1;
    FilterJudgement judgeAt(int rate, const Motion& motion, const Poses& poses, const FilterSettings& settings) const;
    FilterScores scoresOf(const FilterJudgement& judgement, int stride) const;
    // Every mStride-th frame of a motion (from the first), frame time × mStride.
    Motion thinned(const Motion& motion) const;

    Phenotyper mPhenotyper;
    MassModel mMass;
    FootPoints mFeet; // the contact candidates, found once
    std::shared_ptr<const FootLock> mFootLock; // the input's legs and contact spans
    std::shared_ptr<const FootLock> mMirroredFootLock; // the mirrored input's, when the space can mirror
    SelfCollisionModel mCollision[2]; // at kFullRate and kFilterRate
    int mStride = 1;                  // input frames per filter frame
    FilterApplicability mApplicable;
    std::shared_ptr<References> mReferences;
    double mCmPerUnit = 1.0;
    int mUpAxis = 1;
};

} // namespace evo
