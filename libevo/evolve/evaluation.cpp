#include "libevo/evolve/evaluation.h"

#include "libevo/core/limits.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/filters/judging.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/mirror.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

namespace evo {

namespace {

bool same(double a, double b)
{
    return a == b || (std::isnan(a) && std::isnan(b));
}

bool sameContacts(const ContactSettings& a, const ContactSettings& b)
{
    return a.upAxis == b.upAxis && same(a.contactHeight, b.contactHeight) && same(a.contactSpeed, b.contactSpeed)
           && same(a.groundLevel, b.groundLevel) && same(a.maxSoleOffset, b.maxSoleOffset);
}

// Everything but `enabled` and `tolerance`: what the per-frame distances depend on.
bool sameBalanceTerms(const BalanceSettings& a, const BalanceSettings& b)
{
    return sameContacts(a.contactSettings(), b.contactSettings()) && same(a.supportScale, b.supportScale)
           && same(a.gravity, b.gravity) && same(a.footWidth, b.footWidth) && same(a.smoothingTime, b.smoothingTime);
}

} // namespace

// The input's own per-frame terms at one set of settings (tolerances and switches ignored),
// at each rate (kFullRate: every frame; kFilterRate: every stride-th, see evaluate()).
struct IndividualEvaluator::Reference {
    struct Terms {
        std::vector<double> balanceFrames; // BalanceResult::frameError of the input
        std::vector<double> skateSlides;   // FootSkateResult::slide of the input
        std::vector<std::vector<int>> planted; // the input's contacts at the skate's settings
    };
    BalanceSettings balance;
    FootSkateSettings skate;
    Terms terms[2];
};

struct IndividualEvaluator::References {
    bool absolute = false;
    Poses inputPoses;  // every frame of the input
    Motion thinInput;  // the input at the filters' rate, and its poses
    Poses thinPoses;
    std::mutex lock;
    std::vector<std::shared_ptr<const Reference>> list;
};

FilterSettings FilterSettings::defaults(const Clip& input)
{
    return defaults(input, bodyFrame(input));
}

FilterSettings FilterSettings::defaults(const Clip& input, const BodyFrame& body)
{
    const double frameTime = input.motion.frameTime();
    const int frames = input.motion.frameCount();
    FilterSettings f;
    f.balance = defaultBalanceSettings(body, frameTime, frames);
    f.collision = defaultCollisionSettings(input.skeleton, frameTime, frames);
    f.skate = defaultFootSkateSettings(body, frameTime, frames);
    f.skate.enabled = false;
    f.dispersion.enabled = false;
    return f;
}

FilterSettings FilterSettings::none() const
{
    FilterSettings f = *this;
    f.balance.enabled = f.collision.enabled = f.skate.enabled = f.dispersion.enabled = false;
    return f;
}

bool FilterSettings::operator==(const FilterSettings& o) const
{
    const BalanceSettings &b = balance, &ob = o.balance;
    const FootSkateSettings &s = skate, &os = o.skate;
    return b.enabled == ob.enabled && same(b.tolerance, ob.tolerance) && same(b.supportScale, ob.supportScale)
           && same(b.contactHeight, ob.contactHeight) && same(b.contactSpeed, ob.contactSpeed) && b.upAxis == ob.upAxis
           && same(b.gravity, ob.gravity) && same(b.groundLevel, ob.groundLevel) && same(b.footWidth, ob.footWidth)
           && same(b.smoothingTime, ob.smoothingTime) && same(b.maxSoleOffset, ob.maxSoleOffset)
           && collision.enabled == o.collision.enabled && same(collision.tolerance, o.collision.tolerance)
           && s.enabled == os.enabled && same(s.tolerance, os.tolerance) && same(s.contactHeight, os.contactHeight)
           && same(s.contactSpeed, os.contactSpeed) && s.upAxis == os.upAxis && same(s.groundLevel, os.groundLevel)
           && same(s.maxSoleOffset, os.maxSoleOffset) && dispersion == o.dispersion && maxTries == o.maxTries && footLock == o.footLock;
}

double FilterScores::excess(const FilterSettings& settings) const
{
    double sum = 0.0;
    for (const FilterDescriptor& d : filterTable()) {
        if (!d.enabled(settings))
            continue;
        const double score = d.score(*this), tolerance = d.tolerance(settings);
        sum += tolerance > 0 ? std::max(0.0, score / tolerance - 1.0) : (score > 0 ? 1.0 + score : 0.0);
    }
    return sum;
}

Result<IndividualEvaluator> IndividualEvaluator::prepare(const Phenotyper& phenotyper, Judged judged)
{
    IndividualEvaluator e;
    e.mPhenotyper = phenotyper;
    const Clip& input = phenotyper.input();
    // The body as its frames show it (findBodyRoles(clip)): feet, masses, up and size by shape.
    const BodyRoles roles = findBodyRoles(input);
    const BodyFrame body = bodyFrame(roles, input.skeleton);
    e.mMass = massModel(input.skeleton, roles);
    e.mFeet = footPoints(input.skeleton, bodyParts(input.skeleton, roles));
    e.mFootLock = std::make_shared<const FootLock>(FootLock::prepare(input));
    if (phenotyper.canMirror())
        e.mMirroredFootLock = std::make_shared<const FootLock>(FootLock::prepare(mirrorClip(input).value()));
    e.mUpAxis = body.upAxis;
    e.mCmPerUnit = centimetresPerUnit(body);
    e.mReferences = std::make_shared<References>();
    e.mReferences->absolute = judged == Judged::Absolute;
    e.mReferences->inputPoses = computePoses(input, true);
    const Poses& poses = e.mReferences->inputPoses;
    e.mStride = std::max(1, int(std::floor(kFilterFrameTime / input.motion.frameTime() + 1e-6)));
    e.mReferences->thinInput = e.thinned(input.motion);
    ForwardKinematicsJob thinFk{&input.skeleton, &e.mReferences->thinInput, 0, -1, true, &e.mReferences->thinPoses};
    (void)thinFk.run(); // the input's own layout: cannot fail
    e.mCollision[kFullRate] = SelfCollisionModel::prepare(input.skeleton, poses, e.mCmPerUnit);
    e.mCollision[kFilterRate] = SelfCollisionModel::prepare(input.skeleton, e.mReferences->thinPoses, e.mCmPerUnit);
    if (judged == Judged::Absolute) {
        for (SelfCollisionModel& c : e.mCollision)
            c = c.withoutReference();
    }

    // What can apply to this input at all.
    FilterApplicability& a = e.mApplicable;
    const FilterSettings defaults = FilterSettings::defaults(input, body);
    if (e.mFeet.ids.empty()) {
        a.balance = a.skate = false;
        a.balanceNote = a.skateNote = QStringLiteral("no feet found: the skeleton has no foot or toe joints");
    } else {
        const GroundContacts contacts = detectContacts(e.mFeet, poses, input.motion.frameTime(), defaults.balance.contactSettings());
        const bool touches = std::any_of(contacts.frames.begin(), contacts.frames.end(),
                                         [](const std::vector<int>& f) { return !f.empty(); });
        if (!touches) {
            a.balance = a.skate = false;
            a.balanceNote = a.skateNote = QStringLiteral("the input never touches the ground: no frame has a planted foot");
        }
    }
    if (e.mCollision[kFullRate].pairs().size() < 2) {
        a.collision = false;
        a.collisionNote = QStringLiteral("fewer than two testable bone pairs (%1): bones within two links of each other "
                                         "or both in the trunk are never tested")
                              .arg(e.mCollision[kFullRate].pairs().size());
    }
    (void)e.referenceFor(defaults); // the default reference, computed once here
    return e;
}

std::shared_ptr<const IndividualEvaluator::Reference> IndividualEvaluator::referenceFor(const FilterSettings& settings) const
{
    if (!mReferences)
        return std::make_shared<const Reference>(); // an empty evaluator: nothing to subtract
    References& refs = *mReferences;
    std::lock_guard guard(refs.lock);
    for (const auto& r : refs.list) {
        if (sameBalanceTerms(r->balance, settings.balance) && sameContacts(r->skate.contactSettings(), settings.skate.contactSettings()))
            return r;
    }
    auto r = std::make_shared<Reference>();
    r->balance = settings.balance;
    r->skate = settings.skate;
    if (!refs.absolute && !mFeet.ids.empty()) {
        for (const int rate : {kFullRate, kFilterRate}) {
            const Motion& motion = rate == kFullRate ? mPhenotyper.input().motion : refs.thinInput;
            const Poses& poses = rate == kFullRate ? refs.inputPoses : refs.thinPoses;
            Reference::Terms& t = r->terms[rate];
            BalanceSettings b = settings.balance;
            b.enabled = true;
            const GroundContacts contacts = detectContacts(mFeet, poses, motion.frameTime(), b.contactSettings());
            t.balanceFrames = evaluateBalance(contacts, motion, poses, mMass, b, BalanceReference{{}, mCmPerUnit}).frameError;
            FootSkateSettings k = settings.skate;
            k.enabled = true;
            const GroundContacts skating = sameContacts(k.contactSettings(), b.contactSettings())
                ? contacts : detectContacts(mFeet, poses, motion.frameTime(), k.contactSettings());
            t.skateSlides = evaluateFootSkate(skating, motion, poses, k, FootSkateReference{{}, mCmPerUnit}).slide;
            t.planted = skating.frames;
        }
    }
    if (int(refs.list.size()) >= limits::kInputReferences)
        refs.list.erase(refs.list.begin() + 1); // the defaults (first) stay
    refs.list.push_back(r);
    return r;
}

FilterJudgement IndividualEvaluator::judge(const Motion& motion, const Poses& poses, const FilterSettings& settings) const
{
    return judgeAt(kFullRate, motion, poses, settings);
}

FilterJudgement IndividualEvaluator::judgeAt(int rate, const Motion& motion, const Poses& poses, const FilterSettings& settings) const
{
    FilterJudgement j;
    j.applicable = mApplicable;
    const bool balance = settings.balance.enabled && mApplicable.balance;
    const bool skate = settings.skate.enabled && mApplicable.skate;
    const bool collision = settings.collision.enabled && mApplicable.collision;
    std::shared_ptr<const Reference> ref = balance || skate ? referenceFor(settings) : nullptr;
    const Reference::Terms* terms = ref ? &ref->terms[rate] : nullptr;
    // One contact pass serves balance and skate when they agree on what a contact is.
    std::optional<GroundContacts> contacts;
    if (balance) {
        contacts = detectContacts(mFeet, poses, motion.frameTime(), settings.balance.contactSettings());
        j.balance = evaluateBalance(*contacts, motion, poses, mMass, settings.balance, BalanceReference{terms->balanceFrames, mCmPerUnit});
    }
    if (collision)
        j.collision = mCollision[rate].evaluate(poses, settings.collision);
    if (skate) {
        const FootSkateReference r{terms->skateSlides, mCmPerUnit, &terms->planted};
        const ContactSettings sc = settings.skate.contactSettings();
        j.skate = contacts && sameContacts(sc, settings.balance.contactSettings())
            ? evaluateFootSkate(*contacts, motion, poses, settings.skate, r)
            : evaluateFootSkate(detectContacts(mFeet, poses, motion.frameTime(), sc), motion, poses, settings.skate, r);
    }
    return j;
}

FilterScores IndividualEvaluator::score(const Motion& motion, const Poses& poses, const FilterSettings& settings) const
{
    return scoresOf(judgeAt(kFullRate, motion, poses, settings), 1);
}

FilterScores IndividualEvaluator::scoresOf(const FilterJudgement& j, int stride) const
{
    FilterScores s;
    for (const FilterDescriptor& d : filterTable()) {
        d.scoreRef(s) = d.judgedScore(j);
        d.passRef(s) = d.judgedPass(j);
        const int worst = worstFrame(d.perFrame(j));
        d.worstFrameRef(s) = worst < 0 ? worst : worst * stride; // in the motion's own frames
    }
    if (!j.collision.worstPair.empty())
        s.collisionPair = pairName(j.collision.worstPair.front());
    return s;
}

Motion IndividualEvaluator::thinned(const Motion& motion) const
{
    if (mStride <= 1)
        return motion;
    const int frames = motion.frameCount();
    const int kept = frames <= 0 ? 0 : (frames - 1) / mStride + 1;
    Motion out(motion.channelCount(), kept, motion.frameTime() * mStride);
    for (int f = 0; f < kept; ++f) {
        const std::span<const double> from = motion.frame(f * mStride);
        std::copy(from.begin(), from.end(), out.frame(f).begin());
    }
    return out;
}

QString IndividualEvaluator::pairName(const std::pair<int, int>& pair) const
{
    return mCollision[kFullRate].boneName(pair.first) + QStringLiteral(" \u00d7 ") + mCollision[kFullRate].boneName(pair.second);
}

const FootLock& IndividualEvaluator::footLock() const
{
    static const FootLock kNone;
    return mFootLock ? *mFootLock : kNone;
}

const FootLock& IndividualEvaluator::mirroredFootLock() const
{
    return mMirroredFootLock ? *mMirroredFootLock : footLock();
}

const FootLock& IndividualEvaluator::footLockFor(std::span<const double> genome) const
{
    return mPhenotyper.mirrored(genome) ? mirroredFootLock() : footLock();
}

Motion IndividualEvaluator::phenotype(const Genome& genome, const FilterSettings& settings) const
{
    Motion motion = mPhenotyper.applyValid(genome);
    if (settings.footLock)
        footLockFor(genome).apply(motion);
    return motion;
}

Evaluated IndividualEvaluator::evaluate(const Genome& genome, const FilterSettings& settings) const
{
    Evaluated out;
    mPhenotyper.applyInto(genome, out.motion);
    if (settings.footLock)
        footLockFor(genome).apply(out.motion);
    const Skeleton& skeleton = mPhenotyper.input().skeleton;
    if (mStride <= 1) {
        ForwardKinematicsJob fk{&skeleton, &out.motion, 0, -1, true, &out.poses};
        (void)fk.run(); // the phenotype has the input's layout: cannot fail
        out.scores = scoresOf(judgeAt(kFullRate, out.motion, out.poses, settings), 1);
        return out;
    }
    const Motion thin = thinned(out.motion);
    ForwardKinematicsJob fk{&skeleton, &thin, 0, -1, true, &out.poses};
    (void)fk.run();
    out.scores = scoresOf(judgeAt(kFilterRate, thin, out.poses, settings), mStride);
    return out;
}

} // namespace evo
