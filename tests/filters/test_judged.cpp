// Filters judged against the input (issue 12, items 3 and 7): every real clip passes its own
// filters with exactly 0; a 40° forward lean of the lower back, legs crossed by 35° at the
// hips and the root's travel halved each fail against their input; a filter that cannot apply
// says so.
#include "libevo/deform/starterspace.h"
#include "libevo/evolve/evaluation.h"
#include "libevo/io/pipeline.h"
#include "libevo/filters/judging.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/rotation.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <algorithm>
#include <functional>

using namespace evo;

namespace {

// Every shared clip and take, and the bundled sample.
std::vector<test::ClipInput> judgedClips()
{
    std::vector<test::ClipInput> clips = test::sharedClipInputs();
    clips.push_back({"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""});
    return clips;
}

IndividualEvaluator evaluatorFor(const Clip& input)
{
    auto phenotyper = Phenotyper::prepare(SearchSpace{}, input);
    EXPECT_TRUE(phenotyper) << qPrintable(phenotyper.error().toString());
    auto evaluator = IndividualEvaluator::prepare(phenotyper.value());
    EXPECT_TRUE(evaluator) << qPrintable(evaluator.error().toString());
    return evaluator.value();
}

FilterSettings everyFilter(const Clip& input)
{
    FilterSettings f = FilterSettings::defaults(input);
    f.balance.enabled = f.collision.enabled = f.skate.enabled = true;
    return f;
}

FilterScores scoresOf(const IndividualEvaluator& evaluator, const Clip& input, const Motion& motion)
{
    Clip clip = input;
    clip.motion = motion;
    return evaluator.score(motion, computePoses(clip, true), everyFilter(input));
}

Eigen::Vector3d upVector(const Skeleton& s)
{
    return Eigen::Vector3d::Unit(upAxis(s));
}

// The body's left at a frame: from the right hip joint to the left one, along the ground.
Eigen::Vector3d leftAt(const Poses& poses, const BodyLandmarks& m, int frame, const Eigen::Vector3d& up)
{
    Eigen::Vector3d left = poses.position(frame, m.legs[0].upper) - poses.position(frame, m.legs[1].upper);
    left -= up * up.dot(left);
    return left.normalized();
}

// Turns `joint` in every frame by `degrees` about a world axis (axisAt(frame)), writing its
// rotation channels back in their own order. False when the joint has not three rotation
// channels.
bool turnJoint(const Clip& input, Motion& motion, int joint, double degrees,
               const std::function<Eigen::Vector3d(int)>& axisAt)
{
    const Joint& j = input.skeleton.joint(joint);
    RotationOrder order{};
    std::vector<int> channels;
    for (size_t c = 0; c < j.channels.size(); ++c) {
        if (isRotation(j.channels[c]) && channels.size() < 3) {
            order[channels.size()] = channelAxis(j.channels[c]);
            channels.push_back(input.skeleton.firstChannel(joint) + int(c));
        }
    }
    if (channels.size() != 3)
        return false;
    const Poses poses = computePoses(input);
    for (int f = 0; f < motion.frameCount(); ++f) {
        const Eigen::Matrix3d parent = j.parent >= 0 ? poses.rotation(f, j.parent) : Eigen::Matrix3d::Identity();
        const Eigen::Vector3d angles(motion.value(f, channels[0]), motion.value(f, channels[1]), motion.value(f, channels[2]));
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(degrees * M_PI / 180.0, axisAt(f)).toRotationMatrix();
        const Eigen::Matrix3d local = parent.transpose() * turn * parent * eulerToMatrix(order, angles);
        const Eigen::Vector3d out = matrixToEuler(order, local, angles);
        for (int k = 0; k < 3; ++k)
            motion.setValue(f, channels[size_t(k)], out[k]);
    }
    return true;
}

struct Body {
    BodyLandmarks marks;
    int lowerBack = -1; // the pelvis's child on the way to the neck
};

Body bodyOf(const Skeleton& s)
{
    Body b;
    b.marks = bodyLandmarks(s, bodyParts(s));
    const int top = b.marks.neckBase >= 0 ? b.marks.neckBase : b.marks.head;
    if (b.marks.pelvis < 0 || top < 0)
        return b;
    for (int j = top; j >= 0 && s.joint(j).parent >= 0; j = s.joint(j).parent) {
        if (s.joint(j).parent == b.marks.pelvis) {
            b.lowerBack = j;
            break;
        }
    }
    return b;
}

bool hasLegs(const Body& b)
{
    return b.marks.legs[0].upper >= 0 && b.marks.legs[1].upper >= 0;
}

// Four legs on the ground (the Fox): in the clip's first frame its "arms" end within a quarter
// of the body height of its lowest foot. A forward lean of a quadruped's back is no fall.
bool fourLegged(const Clip& clip, const Body& b)
{
    if (b.marks.arms[0].end < 0 || b.marks.legs[0].end < 0 || b.marks.legs[1].end < 0)
        return false;
    const Poses poses = computePoses(clip);
    const int up = upAxis(clip.skeleton);
    const double foot = std::min(poses.position(0, b.marks.legs[0].end)[up], poses.position(0, b.marks.legs[1].end)[up]);
    return poses.position(0, b.marks.arms[0].end)[up] - foot < 0.25 * bodyHeight(clip.skeleton);
}

class Judged : public ::testing::TestWithParam<test::ClipInput> {};

TEST_P(Judged, InputPassesItsOwnFiltersWithZero)
{
    const Clip input = test::loadInput(GetParam());
    ASSERT_GT(input.motion.frameCount(), 0);
    const IndividualEvaluator evaluator = evaluatorFor(input);
    const FilterScores s = scoresOf(evaluator, input, input.motion);
    EXPECT_EQ(s.balance, 0.0);
    EXPECT_EQ(s.collision, 0.0);
    EXPECT_EQ(s.skate, 0.0);
    EXPECT_TRUE(s.pass());
    EXPECT_EQ(s.balanceFrame, -1);
    EXPECT_EQ(s.collisionFrame, -1);
    EXPECT_TRUE(s.collisionPair.isEmpty());
}

TEST_P(Judged, LowerBackLeanedForward40DegreesFailsBalance)
{
    const Clip input = test::loadInput(GetParam());
    const Body body = bodyOf(input.skeleton);
    const IndividualEvaluator evaluator = evaluatorFor(input);
    if (body.lowerBack < 0 || !hasLegs(body) || fourLegged(input, body) || !evaluator.applicability().balance)
        GTEST_SKIP() << "no lower back and two legs, or balance does not apply";
    const Poses poses = computePoses(input);
    const Eigen::Vector3d up = upVector(input.skeleton);
    Motion leaned = input.motion;
    // Forward = left × up; a turn about +left takes up towards forward.
    ASSERT_TRUE(turnJoint(input, leaned, body.lowerBack, 40.0, [&](int f) { return leftAt(poses, body.marks, f, up); }));
    const FilterScores s = scoresOf(evaluator, input, leaned);
    std::printf("[ %s ] lean: balance %.2f cm (tolerance %.2f)\n", GetParam().label, s.balance, kBalanceToleranceCm);
    EXPECT_FALSE(s.balancePass) << s.balance << " cm";
    EXPECT_GT(s.balance, kBalanceToleranceCm);
    EXPECT_GE(s.balanceFrame, 0);
}

TEST_P(Judged, LegsCrossed35DegreesAtTheHipsFailCollision)
{
    const Clip input = test::loadInput(GetParam());
    const Body body = bodyOf(input.skeleton);
    const IndividualEvaluator evaluator = evaluatorFor(input);
    if (!hasLegs(body) || !evaluator.applicability().collision)
        GTEST_SKIP() << "no legs, or collision does not apply";
    const Poses poses = computePoses(input);
    const Eigen::Vector3d up = upVector(input.skeleton);
    Motion crossed = input.motion;
    // Each thigh swings 35° towards the other side, about the forward axis.
    auto forward = [&](int f) { return Eigen::Vector3d(leftAt(poses, body.marks, f, up).cross(up)); };
    ASSERT_TRUE(turnJoint(input, crossed, body.marks.legs[0].upper, -35.0, forward));
    ASSERT_TRUE(turnJoint(input, crossed, body.marks.legs[1].upper, 35.0, forward));
    const FilterScores s = scoresOf(evaluator, input, crossed);
    std::printf("[ %s ] crossed: collision %.2f cm3 (tolerance %.2f), worst %s\n", GetParam().label, s.collision,
                kCollisionToleranceCm3, qPrintable(s.collisionPair));
    EXPECT_FALSE(s.collisionPass) << s.collision << " cm³";
    EXPECT_GT(s.collision, kCollisionToleranceCm3);
    EXPECT_FALSE(s.collisionPair.isEmpty());
}

TEST_P(Judged, RootTravelHalvedFailsSkate)
{
    const Clip input = test::loadInput(GetParam());
    const IndividualEvaluator evaluator = evaluatorFor(input);
    const Skeleton& s = input.skeleton;
    const int up = upAxis(s);
    const int frames = input.motion.frameCount();
    // The joint that carries the travel: the first along root → pelvis with ground position channels.
    const Body body = bodyOf(s);
    std::vector<int> path;
    for (int j = body.marks.pelvis >= 0 ? body.marks.pelvis : 0; j >= 0; j = s.joint(j).parent)
        path.insert(path.begin(), j);
    Motion halved = input.motion;
    double travel = 0.0;
    for (int j : path) {
        const Joint& joint = s.joint(j);
        double moved = 0.0;
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            if (!isPosition(joint.channels[c]) || channelAxis(joint.channels[c]) == up)
                continue;
            const int index = s.firstChannel(j) + int(c);
            const double start = input.motion.value(0, index);
            moved += std::pow(input.motion.value(frames - 1, index) - start, 2);
            for (int f = 0; f < frames; ++f)
                halved.setValue(f, index, start + 0.5 * (input.motion.value(f, index) - start));
        }
        travel = std::sqrt(moved);
        if (travel > 0.0)
            break;
    }
    // A clip that travels less than half a body height is (nearly) in place: halving changes little.
    if (travel < 0.5 * bodyHeight(s) || !evaluator.applicability().skate)
        GTEST_SKIP() << "in place (travel " << travel / bodyHeight(s) << " H), or skate does not apply";
    const FilterScores k = scoresOf(evaluator, input, halved);
    std::printf("[ %s ] halved travel: skate %.2f cm/s (tolerance %.2f)\n", GetParam().label, k.skate, kSkateToleranceCm);
    EXPECT_FALSE(k.skatePass) << k.skate << " cm/s";
    EXPECT_GT(k.skate, kSkateToleranceCm);
    EXPECT_GE(k.skateFrame, 0);
}

// --- Filters that cannot apply say so --------------------------------------------------------

// Four joints in a line, none named like a body part, the last with an End Site.
Clip fourJointChain()
{
    Skeleton s;
    for (int j = 0; j < 4; ++j) {
        Joint joint;
        joint.name = QStringLiteral("j%1").arg(j);
        joint.parent = j - 1;
        joint.offset = j == 0 ? Eigen::Vector3d(0, 50, 0) : Eigen::Vector3d(0, 30, 0);
        joint.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
        if (j == 3)
            joint.endSite = Eigen::Vector3d(0, 30, 0);
        s.addJoint(joint);
    }
    Motion m(s.channelCount(), 10, 1.0 / 30.0);
    for (int f = 0; f < 10; ++f)
        m.setValue(f, 0, 3.0 * f); // the chain sways
    return Clip{QStringLiteral("chain"), s, m};
}

TEST(Applicability, AFourJointChainHasNothingToJudge)
{
    const Clip chain = fourJointChain();
    const IndividualEvaluator evaluator = evaluatorFor(chain);
    const FilterApplicability& a = evaluator.applicability();
    EXPECT_FALSE(a.balance);
    EXPECT_FALSE(a.skate);
    EXPECT_EQ(a.balanceNote, QStringLiteral("no feet found: the skeleton has no foot or toe joints"));
    EXPECT_EQ(a.skateNote, a.balanceNote);
    // Bones j0→j1 and j3→End Site are the only pair more than one bone apart.
    EXPECT_FALSE(a.collision);
    EXPECT_TRUE(a.collisionNote.startsWith(QStringLiteral("fewer than two testable bone pairs (1)"))) << qPrintable(a.collisionNote);
    // Off: a bent chain scores 0 and passes, and the judgement says it was not applicable.
    Motion bent = chain.motion;
    for (int f = 0; f < bent.frameCount(); ++f)
        bent.setValue(f, 3, 170.0);
    const FilterScores s = scoresOf(evaluator, chain, bent);
    EXPECT_TRUE(s.pass());
    EXPECT_EQ(s.balance, 0.0);
    EXPECT_EQ(s.collision, 0.0);
    Clip c = chain;
    c.motion = bent;
    const FilterJudgement j = evaluator.judge(bent, computePoses(c, true), everyFilter(chain));
    EXPECT_FALSE(j.applicable.balance);
    EXPECT_TRUE(j.balance.frameError.empty()); // never computed
}

TEST(Applicability, ARealWalkHasEveryFilter)
{
    const Clip walk = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    const FilterApplicability a = evaluatorFor(walk).applicability();
    EXPECT_TRUE(a.balance && a.collision && a.skate);
    EXPECT_TRUE(a.balanceNote.isEmpty() && a.collisionNote.isEmpty() && a.skateNote.isEmpty());
}

TEST(Applicability, AGlideThatNeverTouchesTheGround)
{
    // The sample walk pushed sideways at 3 m/s: no foot point is ever still enough to stand.
    Clip glide = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    for (int f = 0; f < glide.motion.frameCount(); ++f)
        glide.motion.setValue(f, 0, glide.motion.value(f, 0) + 10.0 * f);
    const FilterApplicability a = evaluatorFor(glide).applicability();
    EXPECT_FALSE(a.balance);
    EXPECT_FALSE(a.skate);
    EXPECT_EQ(a.balanceNote, QStringLiteral("the input never touches the ground: no frame has a planted foot"));
    EXPECT_TRUE(a.collision);
}

// The input's reference follows the settings: at any support scale K (more than the evaluator
// keeps at once) the input still adds nothing over itself, and a lean still fails.
TEST(Judged, OtherSettingsGetTheirOwnReference)
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    const IndividualEvaluator evaluator = evaluatorFor(walk);
    const Poses poses = computePoses(walk, true);
    FilterSettings f = everyFilter(walk);
    for (int k = 0; k < 12; ++k) {
        f.balance.supportScale = 0.5 + 0.1 * k;
        f.skate.contactHeight = f.balance.contactHeight * (k % 2 ? 1.0 : 0.8); // skate and balance apart
        const FilterScores s = evaluator.score(walk.motion, poses, f);
        EXPECT_EQ(s.balance, 0.0) << k;
        EXPECT_EQ(s.skate, 0.0) << k;
    }
    // The same scores as an evaluator asked only about these settings.
    Motion tilted = walk.motion;
    for (int fr = 0; fr < tilted.frameCount(); ++fr)
        tilted.setValue(fr, 4, tilted.value(fr, 4) + 30.0); // root Xrotation: tipped forward
    Clip c = walk;
    c.motion = tilted;
    const Poses tiltedPoses = computePoses(c, true);
    f.balance.supportScale = 0.7;
    EXPECT_EQ(evaluator.score(tilted, tiltedPoses, f), evaluatorFor(walk).score(tilted, tiltedPoses, f));
    EXPECT_FALSE(evaluator.score(tilted, tiltedPoses, f).balancePass);
}

// --- Units ------------------------------------------------------------------------------------

TEST(Units, BodyHeightIs175Centimetres)
{
    const Clip cmu = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    // CMU's units are about 5.64 cm (SOURCES.md: × 0.0564 m), so subject 02 stands 142 cm in
    // the rest pose; taken as 175 cm tall a unit is 6.94 cm (a convention, not a measurement).
    EXPECT_NEAR(centimetresPerUnit(cmu.skeleton), 175.0 / bodyHeight(cmu.skeleton), 1e-12);
    EXPECT_NEAR(centimetresPerUnit(cmu.skeleton), 6.94, 0.01);
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    EXPECT_NEAR(centimetresPerUnit(walk.skeleton), 1.0, 0.02); // made in cm, 175 cm tall
}

TEST(Units, ReferenceFramesMapByIndexOrProportionally)
{
    EXPECT_EQ(referenceFrame(7, 32, 32), 7);
    EXPECT_EQ(referenceFrame(0, 64, 32), 0);
    EXPECT_EQ(referenceFrame(63, 64, 32), 31);
    EXPECT_EQ(referenceFrame(32, 65, 33), 16);
    EXPECT_EQ(referenceFrame(3, 10, 0), -1);
    EXPECT_EQ(worstFrames({0.0, 2.0, 1.0, 2.0, 0.0}, 2), (std::vector<FrameTerm>{{1, 2.0}, {3, 2.0}}));
    EXPECT_EQ(worstFrame({0.0, 0.0}), -1);
    // The score: the 90th percentile, interpolated (0, 1, …, 10: 9).
    EXPECT_DOUBLE_EQ(scoreOf({10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0}), 9.0);
    EXPECT_DOUBLE_EQ(scoreOf({0, 0, 0, 0, 10}), 6.0); // between the 4th (0) and 5th (10) value
    EXPECT_EQ(scoreOf({}), 0.0);
}

// The scripted run of issue 12 (`init`, then `evolve --generations 3 --population 25 --select
// 5 --filters balance,collision,skate,dispersion --seed 1`): at most 2 of 25 children per
// generation are best effort on any clip (measured: none).
TEST_P(Judged, ThreeScriptedGenerationsKeepAtMostTwoBestEffortChildren)
{
    const Clip input = test::loadInput(GetParam());
    auto space = starterSearchSpace(input);
    if (!space)
        GTEST_SKIP() << "no starter space: " << qPrintable(space.error().message);
    Project project;
    project.input = input;
    project.space = std::move(space.value());
    QTemporaryDir dir;
    ScriptedEvolution run;
    run.generations = 3;
    run.population = 25;
    run.select = 5;
    run.filters = {QStringLiteral("balance"), QStringLiteral("collision"), QStringLiteral("skate"), QStringLiteral("dispersion")};
    run.seed = 1;
    run.outDir = dir.path();
    int generations = 0;
    const Status s = runScriptedEvolution(project, QStringLiteral("p"), run, [&](const QByteArray& line) {
        const QJsonObject o = QJsonDocument::fromJson(line).object();
        EXPECT_LE(o[QStringLiteral("best_effort")].toInt(), 2) << "generation " << o[QStringLiteral("generation")].toInt();
        ++generations;
    });
    ASSERT_TRUE(s.ok()) << qPrintable(s.error().toString());
    EXPECT_EQ(generations, 3);
}

INSTANTIATE_TEST_SUITE_P(SharedMotions, Judged, ::testing::ValuesIn(judgedClips()), test::labelName<test::ClipInput>);

} // namespace
