#include "libevo/evolve/evaluation.h"

#include "libevo/core/limits.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/filters/judging.h"
#include "libevo/motion/bodyparts.h"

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

// The input's own per-frame terms at one set of settings (tolerances and switches ignored).
struct IndividualEvaluator::Reference {
    BalanceSettings balance;
    FootSkateSettings skate;
    std::vector<double> balanceFrames; // BalanceResult::frameError of the input
    std::vector<double> skateSlides;   // FootSkateResult::slide of the input
    std::vector<std::vector<int>> planted; // the input's contacts at the skate's settings
};

struct IndividualEvaluator::References {
    bool absolute = false;
    Poses inputPoses;
    std::mutex lock;
    std::vector<std::shared_ptr<const Reference>> list;
};

FilterSettings FilterSettings::defaults(const Clip& input)
{
    const Skeleton& s = input.skeleton;
    const double frameTime = input.motion.frameTime();
    const int frames = input.motion.frameCount();
    FilterSettings f;
    f.balance = defaultBalanceSettings(s, frameTime, frames);
    f.collision = defaultCollisionSettings(s, frameTime, frames);
    f.skate = defaultFootSkateSettings(s, frameTime, frames);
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
    e.mMass = massModel(input.skeleton);
    e.mFeet = footPoints(input.skeleton);
    e.mUpAxis = evo::upAxis(input.skeleton);
    e.mCmPerUnit = centimetresPerUnit(input.skeleton);
    e.mReferences = std::make_shared<References>();
    e.mReferences->absolute = judged == Judged::Absolute;
    e.mReferences->inputPoses = computePoses(input, true);
    const Poses& poses = e.mReferences->inputPoses;
    e.mCollision = SelfCollisionModel::prepare(input.skeleton, poses);
    if (judged == Judged::Absolute)
        e.mCollision = e.mCollision.withoutReference();

    // What can apply to this input at all.
    FilterApplicability& a = e.mApplicable;
    const FilterSettings defaults = FilterSettings::defaults(input);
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
    if (e.mCollision.pairs().size() < 2) {
        a.collision = false;
        a.collisionNote = QStringLiteral("fewer than two testable bone pairs (%1): bones within two links of each other "
                                         "or both in the trunk are never tested")
                              .arg(e.mCollision.pairs().size());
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
        const Motion& motion = mPhenotyper.input().motion;
        const Poses& poses = refs.inputPoses;
        BalanceSettings b = settings.balance;
        b.enabled = true;
        const GroundContacts contacts = detectContacts(mFeet, poses, motion.frameTime(), b.contactSettings());
        r->balanceFrames = evaluateBalance(contacts, motion, poses, mMass, b, BalanceReference{{}, mCmPerUnit}).frameError;
        FootSkateSettings k = settings.skate;
        k.enabled = true;
        const GroundContacts skating = sameContacts(k.contactSettings(), b.contactSettings())
            ? contacts : detectContacts(mFeet, poses, motion.frameTime(), k.contactSettings());
        r->skateSlides = evaluateFootSkate(skating, motion, poses, k, FootSkateReference{{}, mCmPerUnit}).slide;
        r->planted = skating.frames;
    }
    if (int(refs.list.size()) >= limits::kInputReferences)
        refs.list.erase(refs.list.begin() + 1); // the defaults (first) stay
    refs.list.push_back(r);
    return r;
}

FilterJudgement IndividualEvaluator::judge(const Motion& motion, const Poses& poses, const FilterSettings& settings) const
{
    FilterJudgement j;
    j.applicable = mApplicable;
    const bool balance = settings.balance.enabled && mApplicable.balance;
    const bool skate = settings.skate.enabled && mApplicable.skate;
    const bool collision = settings.collision.enabled && mApplicable.collision;
    std::shared_ptr<const Reference> ref = balance || skate ? referenceFor(settings) : nullptr;
    // One contact pass serves balance and skate when they agree on what a contact is.
    std::optional<GroundContacts> contacts;
    if (balance) {
        contacts = detectContacts(mFeet, poses, motion.frameTime(), settings.balance.contactSettings());
        j.balance = evaluateBalance(*contacts, motion, poses, mMass, settings.balance, BalanceReference{ref->balanceFrames, mCmPerUnit});
    }
    if (collision)
        j.collision = mCollision.evaluate(poses, settings.collision);
    if (skate) {
        const FootSkateReference r{ref->skateSlides, mCmPerUnit, &ref->planted};
        const ContactSettings sc = settings.skate.contactSettings();
        j.skate = contacts && sameContacts(sc, settings.balance.contactSettings())
            ? evaluateFootSkate(*contacts, motion, poses, settings.skate, r)
            : evaluateFootSkate(detectContacts(mFeet, poses, motion.frameTime(), sc), motion, poses, settings.skate, r);
    }
    return j;
}

FilterScores IndividualEvaluator::score(const Motion& motion, const Poses& poses, const FilterSettings& settings) const
{
    const FilterJudgement j = judge(motion, poses, settings);
    FilterScores s;
    for (const FilterDescriptor& d : filterTable()) {
        d.scoreRef(s) = d.judgedScore(j);
        d.passRef(s) = d.judgedPass(j);
        d.worstFrameRef(s) = worstFrame(d.perFrame(j));
    }
    if (!j.collision.worstPair.empty())
        s.collisionPair = pairName(j.collision.worstPair.front());
    return s;
}

QString IndividualEvaluator::pairName(const std::pair<int, int>& pair) const
{
    return mCollision.boneName(pair.first) + QStringLiteral(" \u00d7 ") + mCollision.boneName(pair.second);
}

Evaluated IndividualEvaluator::evaluate(const Genome& genome, const FilterSettings& settings) const
{
    Evaluated out;
    mPhenotyper.applyInto(genome, out.motion);
    ForwardKinematicsJob fk{&mPhenotyper.input().skeleton, &out.motion, 0, -1, true, &out.poses};
    (void)fk.run(); // the phenotype has the input's layout: cannot fail
    out.scores = score(out.motion, out.poses, settings);
    return out;
}

} // namespace evo
