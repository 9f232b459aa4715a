// The starter space (motionevo-cli init) on the humanoid clips: a lattice per joint found by
// the body's shape, the same sagittal channel on both sides, genes in degrees, % and frames
// that mean what they say, symmetric genes, step timing and tempo.

#include "libevo/deform/starterspace.h"
#include "libevo/curves/channelcurve.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

using namespace evo;

namespace {

const test::ClipInput kWalks[] = {
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
    {"mass_walk", "mass_walk.bvh", ""},
    {"makehuman_walk1", "makehuman_walk1.bvh", ""},
    {"cmu_07_01_walk_blender", "cmu_07_01_walk_blender.fbx", ""},
    {"sample_walk", EVO_SAMPLE_DIR "/walk.bvh", ""},
};

class StarterSpace : public ::testing::TestWithParam<test::ClipInput> {};

int geneNamed(const SearchSpace& space, const QString& name)
{
    for (size_t g = 0; g < space.genes.size(); ++g) {
        if (space.genes[g].name == name)
            return int(g);
    }
    ADD_FAILURE() << "no gene " << name.toStdString();
    return 0;
}

int deformerNamed(const SearchSpace& space, const QString& name)
{
    for (size_t d = 0; d < space.deformers.size(); ++d) {
        if (deformerName(space.deformers[d]) == name)
            return int(d);
    }
    return -1;
}

const LatticeChannel& latticeOf(const SearchSpace& space, const QString& role)
{
    const int d = deformerNamed(space, role);
    EXPECT_GE(d, 0) << role.toStdString();
    return std::get<LatticeDeformer>(space.deformers[size_t(std::max(d, 0))]).channels.front();
}

Motion withGene(const SearchSpace& space, const Clip& clip, const QString& gene, double value)
{
    Genome genome = space.defaultGenome();
    genome[size_t(geneNamed(space, gene))] = value;
    return applySearchSpace(space, genome, clip).value();
}

// The channel's value at a frame as the Phenotyper sees it: unwrapped from frame 0 on.
double unwrapChannelValue(const Clip& clip, int channel, int frame)
{
    std::vector<double> values(size_t(frame + 1));
    for (int f = 0; f <= frame; ++f)
        values[size_t(f)] = clip.motion.value(f, channel);
    unwrapAngles(values);
    return values.back();
}

// The body's directions at each frame of the input, read off its posed joints independently
// of the starter space: left from the right hip to the left one, forward the way the toes
// point (ankle to toe, both feet) square to the pelvis-to-head line.
struct BodyDirections {
    std::vector<Eigen::Vector3d> forward, left;
};

BodyDirections bodyDirections(const Clip& clip, const BodyRoles& roles)
{
    const Poses p = computePoses(clip, true);
    BodyDirections out;
    for (int f = 0; f < p.frameCount; ++f) {
        const Eigen::Vector3d up = (p.position(f, roles.head) - p.position(f, roles.pelvis)).normalized();
        Eigen::Vector3d toes = Eigen::Vector3d::Zero();
        for (const BodyRoles::Leg& leg : roles.legs) {
            const Eigen::Vector3d tip = leg.toe >= 0 ? p.position(f, leg.toe) : p.endSites[size_t(f) * size_t(p.jointCount) + size_t(leg.foot)];
            toes += tip - p.position(f, leg.foot);
        }
        out.forward.push_back((toes - toes.dot(up) * up).normalized());
        const Eigen::Vector3d left = p.position(f, roles.legs[0].thigh) - p.position(f, roles.legs[1].thigh);
        out.left.push_back((left - left.dot(up) * up).normalized());
    }
    return out;
}

// Mean over frames of a joint's displacement from the input along a body direction, in file units.
double meanShift(const Clip& clip, const Motion& varied, int joint, const std::vector<Eigen::Vector3d>& direction)
{
    const Poses a = computePoses(clip);
    const Poses b = computePoses(Clip{clip.name, clip.skeleton, varied});
    double sum = 0;
    for (int f = 0; f < a.frameCount; ++f)
        sum += (b.position(f, joint) - a.position(f, joint)).dot(direction[size_t(f)]);
    return sum / a.frameCount;
}

} // namespace

TEST_P(StarterSpace, OneLatticePerJointOnTheSameSagittalChannelBothSides)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    ASSERT_EQ(roles.kind, BodyKind::Biped);
    const SearchSpace space = starterSearchSpace(clip).value();
    ASSERT_TRUE(validateSearchSpace(space, clip).ok());
    // Arms from the shoulder, legs from the hip: each role's lattice is on that role's joint.
    const std::pair<const char*, int> roleJoints[] = {
        {"UpperArm", roles.arms[0].upperArm}, {"Forearm", roles.arms[0].forearm}, {"Thigh", roles.legs[0].thigh},
        {"Shin", roles.legs[0].shin},         {"Foot", roles.legs[0].foot},
    };
    const std::pair<const char*, int> rightJoints[] = {
        {"UpperArm", roles.arms[1].upperArm}, {"Forearm", roles.arms[1].forearm}, {"Thigh", roles.legs[1].thigh},
        {"Shin", roles.legs[1].shin},         {"Foot", roles.legs[1].foot},
    };
    for (int k = 0; k < 5; ++k) {
        const LatticeChannel& left = latticeOf(space, QStringLiteral("left") + QLatin1String(roleJoints[k].first));
        const LatticeChannel& right = latticeOf(space, QStringLiteral("right") + QLatin1String(rightJoints[k].first));
        EXPECT_EQ(left.ref.joint, clip.skeleton.joint(roleJoints[k].second).name);
        EXPECT_EQ(right.ref.joint, clip.skeleton.joint(rightJoints[k].second).name);
        EXPECT_EQ(left.ref.channel, right.ref.channel) << roleJoints[k].first << ": the same channel on both sides";
    }
    // Every lattice but the timing one holds one channel, and no joint has two lattices.
    QStringList joints;
    for (const Deformer& d : space.deformers) {
        if (const auto* l = std::get_if<LatticeDeformer>(&d); l && l->name != QStringLiteral("timing")) {
            ASSERT_EQ(l->channels.size(), 1u) << l->name.toStdString();
            EXPECT_FALSE(joints.contains(l->channels[0].ref.joint)) << l->channels[0].ref.joint.toStdString();
            joints << l->channels[0].ref.joint;
        }
    }
    EXPECT_GE(joints.size(), 12); // clavicles, arms, legs, spine, neck and head
}

TEST_P(StarterSpace, GenesAreInDegreesPercentAndFramesWithinPlausibleRanges)
{
    const Clip clip = test::loadInput(GetParam());
    const SearchSpace space = starterSearchSpace(clip).value();
    const double spacing = (clip.motion.frameCount() - 1) / 4.0;
    for (const Gene& g : space.genes) {
        SCOPED_TRACE(g.name.toStdString());
        if (g.name.endsWith(QLatin1String(".swing"))) {
            EXPECT_EQ(g.unit, QStringLiteral("%"));
            EXPECT_EQ(g.defaultValue, 100.0);
            EXPECT_GE(g.minimum, 40.0);
            EXPECT_LE(g.maximum, 220.0);
        } else if (g.name.startsWith(QLatin1String("timing."))) {
            EXPECT_EQ(g.unit, QStringLiteral("frames"));
            EXPECT_NEAR(g.maximum, 0.2 * spacing, 1e-9);
            EXPECT_NEAR(g.minimum, -0.2 * spacing, 1e-9);
        } else if (g.name == QStringLiteral("tempo")) {
            EXPECT_EQ(g.unit, QStringLiteral("%"));
            EXPECT_EQ(g.minimum, 80.0);
            EXPECT_EQ(g.maximum, 125.0);
        } else {
            EXPECT_EQ(g.unit, QStringLiteral("°"));
            EXPECT_EQ(g.defaultValue, 0.0);
            EXPECT_GE(g.minimum, -30.0);
            EXPECT_LE(g.maximum, 45.0);
            if (g.name.contains(QLatin1String("Thigh")) || g.name.contains(QLatin1String("Shin")) || g.name.contains(QLatin1String("Foot")))
                EXPECT_LE(std::max(-g.minimum, g.maximum), 8.0); // the legs carry the balance and the contacts
        }
    }
}

TEST_P(StarterSpace, TenDegreesMoveTheChannelTenDegrees)
{
    const Clip clip = test::loadInput(GetParam());
    const SearchSpace space = starterSearchSpace(clip).value();
    const int last = clip.motion.frameCount() - 1;
    const double spineJoints = double(findBodyRoles(clip).spine.size());
    // Lattice, genes, and the degrees a 6° gene gives that joint: the spine's genes lean it as
    // a whole, each of its joints taking an even share.
    const std::tuple<const char*, const char*, double> cases[] = {
        {"leftThigh", "leftThigh", 6.0}, {"rightUpperArm", "rightUpperArm", 6.0}, {"spine1", "spine", 6.0 / spineJoints},
        {"leftShin", "leftShin", 6.0}};
    for (const auto& [role, genes, degrees] : cases) {
        SCOPED_TRACE(role);
        const LatticeChannel& box = latticeOf(space, QLatin1String(role));
        const int ch = resolveChannel(clip.skeleton, box.ref).value();
        // Pitch: the whole channel by ±10°, the same at every frame.
        const Motion pitched = withGene(space, clip, QLatin1String(genes) + QStringLiteral(".pitch"), 6.0);
        const double shift = pitched.value(0, ch) - clip.motion.value(0, ch);
        EXPECT_NEAR(std::abs(shift), degrees, 1e-9);
        for (int f = 0; f <= last; ++f)
            ASSERT_NEAR(pitched.value(f, ch) - clip.motion.value(f, ch), shift, 1e-9) << "frame " << f;
        // Bend: 6° in the same direction at the clip's middle, nothing at its ends.
        const Motion bent = withGene(space, clip, QLatin1String(genes) + QStringLiteral(".bend"), 6.0);
        EXPECT_NEAR(bent.value(0, ch), clip.motion.value(0, ch), 1e-9);
        EXPECT_NEAR(bent.value(last, ch), clip.motion.value(last, ch), 1e-9);
        for (int f = 0; f <= last; f += 3) {
            // The middle column's weight B_{2,4}(s) = 6 s² (1 − s)², 3/8 at its peak s = 1/2.
            const double t = double(f) / last, weight = 6 * t * t * (1 - t) * (1 - t);
            ASSERT_NEAR(bent.value(f, ch) - clip.motion.value(f, ch), shift * weight / 0.375, 1e-9) << "frame " << f;
        }
        // Swing 120 %: the values spread 1.2 times as far about the box centre (the straight end for a knee).
        const Motion swung = withGene(space, clip, QLatin1String(genes) + QStringLiteral(".swing"), 120.0);
        const double pivot = 0.5 * (box.minValue + box.maxValue);
        for (int f = 0; f <= last; f += 7) {
            const double in = clip.motion.value(f, ch), out = swung.value(f, ch);
            // The Phenotyper keeps the input's own turns: compare the change.
            ASSERT_NEAR(out - in, 0.2 * (unwrapChannelValue(clip, ch, f) - pivot), 1e-6) << "frame " << f;
        }
    }
}

TEST_P(StarterSpace, PositivePitchMovesTheBoneForwardAndSpreadOutward)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    const SearchSpace space = starterSearchSpace(clip).value();
    const BodyDirections body = bodyDirections(clip, roles);
    const std::vector<Eigen::Vector3d>&forward = body.forward, &left = body.left;
    const double h = bodyHeight(clip.skeleton);
    for (int side = 0; side < 2; ++side) {
        const QString s = side == 0 ? QStringLiteral("left") : QStringLiteral("right");
        const double outward = side == 0 ? 1.0 : -1.0;
        // +8° at the hip: the knee goes forward (about 8° of the thigh's length, 0.25 H × 0.14).
        const double knee = meanShift(clip, withGene(space, clip, s + QStringLiteral("Thigh.pitch"), 8.0), roles.legs[side].shin, forward);
        EXPECT_GT(knee / h, 0.015) << s.toStdString();
        // +4° spread: the knee goes outward.
        const double spread = meanShift(clip, withGene(space, clip, s + QStringLiteral("Thigh.spread"), 4.0), roles.legs[side].shin, left);
        EXPECT_GT(outward * spread / h, 0.006) << s.toStdString();
        // +8° at the knee bends it: the ankle goes backward.
        const double ankle = meanShift(clip, withGene(space, clip, s + QStringLiteral("Shin.pitch"), 8.0), roles.legs[side].foot, forward);
        EXPECT_LT(ankle / h, -0.004) << s.toStdString();
        // +20° spread of the arm: the elbow goes outward (or up).
        const double arm = meanShift(clip, withGene(space, clip, s + QStringLiteral("UpperArm.spread"), 20.0), roles.arms[side].forearm, left);
        EXPECT_GT(outward * arm / h, 0.008) << s.toStdString();
    }
}

TEST_P(StarterSpace, SymmetricGenesDriveBothSidesMirrored)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    const SearchSpace separate = starterSearchSpace(clip).value();
    const SearchSpace symmetric = starterSearchSpace(clip, {.symmetric = true}).value();
    ASSERT_TRUE(validateSearchSpace(symmetric, clip).ok());
    // Every left/right gene pair becomes one gene; the midline, timing and tempo stay.
    int paired = 0;
    for (const Gene& g : separate.genes)
        paired += g.name.startsWith(QLatin1String("left"));
    EXPECT_EQ(symmetric.genes.size(), separate.genes.size() - size_t(paired));
    const BodyDirections body = bodyDirections(clip, roles);
    const std::vector<Eigen::Vector3d>&forward = body.forward, &left = body.left;
    const double h = bodyHeight(clip.skeleton);
    const Motion pitched = withGene(symmetric, clip, QStringLiteral("thigh.pitch"), 8.0);
    const double l = meanShift(clip, pitched, roles.legs[0].shin, forward), r = meanShift(clip, pitched, roles.legs[1].shin, forward);
    EXPECT_GT(l / h, 0.015);
    // Both knees forward alike (within a third: on the Blender rig every hip channel sits about
    // 45° off the sagittal plane, so the swing on one channel is partly sideways).
    EXPECT_NEAR(l / r, 1.0, 0.35);
    const Motion spread = withGene(symmetric, clip, QStringLiteral("upperArm.spread"), 20.0);
    EXPECT_GT(meanShift(clip, spread, roles.arms[0].forearm, left) / h, 0.008);
    EXPECT_LT(meanShift(clip, spread, roles.arms[1].forearm, left) / h, -0.008); // mirrored: outward is the other way
    // The same gene values give the same motion as the separate genes set alike.
    Genome both = separate.defaultGenome();
    both[size_t(geneNamed(separate, QStringLiteral("leftThigh.pitch")))] = 8.0;
    both[size_t(geneNamed(separate, QStringLiteral("rightThigh.pitch")))] = 8.0;
    const Motion pair = applySearchSpace(separate, both, clip).value();
    for (size_t i = 0; i < pair.values().size(); ++i)
        ASSERT_NEAR(pair.values()[i], pitched.values()[i], 1e-9);
}

TEST_P(StarterSpace, TempoChangesTheFrameTimeOnlyAndTimingKeepsTheEnds)
{
    const Clip clip = test::loadInput(GetParam());
    const SearchSpace space = starterSearchSpace(clip).value();
    const Motion fast = withGene(space, clip, QStringLiteral("tempo"), 125.0);
    EXPECT_EQ(fast.frameCount(), clip.motion.frameCount());
    EXPECT_NEAR(fast.frameTime(), clip.motion.frameTime() / 1.25, 1e-15);
    EXPECT_EQ(fast.values(), clip.motion.values()); // every frame keeps its pose: a loop still loops
    const Motion slow = withGene(space, clip, QStringLiteral("tempo"), 80.0);
    EXPECT_NEAR(slow.frameTime(), clip.motion.frameTime() / 0.8, 1e-15);

    const int t2 = geneNamed(space, QStringLiteral("timing.t2"));
    const Motion late = withGene(space, clip, QStringLiteral("timing.t2"), space.genes[size_t(t2)].maximum);
    const int last = clip.motion.frameCount() - 1;
    double moved = 0;
    for (int c = 0; c < clip.motion.channelCount(); ++c) {
        ASSERT_NEAR(late.value(0, c), clip.motion.value(0, c), 1e-6) << "channel " << c;
        ASSERT_NEAR(late.value(last, c), clip.motion.value(last, c), 1e-6) << "channel " << c;
        moved = std::max(moved, std::abs(late.value(last / 2, c) - clip.motion.value(last / 2, c)));
    }
    EXPECT_GT(moved, 0.5); // degrees or file units: the middle of the clip comes later
}

INSTANTIATE_TEST_SUITE_P(Walks, StarterSpace, ::testing::ValuesIn(kWalks), test::labelName<test::ClipInput>);

// Names are hints, never the rule: the same clip with every joint renamed gets the same space
// (lattices on the same joints and channels, the same genes and ranges).
TEST(StarterSpaceNames, RenamedJointsGetTheSameSpace)
{
    const Clip clip = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    Clip renamed = clip;
    Skeleton s;
    for (int j = 0; j < clip.skeleton.jointCount(); ++j) {
        Joint joint = clip.skeleton.joint(j);
        joint.name = QStringLiteral("j%1").arg(j, 2, 10, QLatin1Char('0'));
        s.addJoint(joint);
    }
    renamed.skeleton = s;
    const SearchSpace a = starterSearchSpace(clip).value(), b = starterSearchSpace(renamed).value();
    ASSERT_EQ(a.deformers.size(), b.deformers.size());
    ASSERT_EQ(a.genes.size(), b.genes.size());
    for (size_t d = 0; d < a.deformers.size(); ++d) {
        const std::vector<ChannelRef> ca = deformerChannels(a.deformers[d]), cb = deformerChannels(b.deformers[d]);
        ASSERT_EQ(ca.size(), cb.size()) << d;
        for (size_t c = 0; c < ca.size(); ++c) {
            EXPECT_EQ(clip.skeleton.findJoint(ca[c].joint), renamed.skeleton.findJoint(cb[c].joint)) << d;
            EXPECT_EQ(ca[c].channel, cb[c].channel) << d;
        }
    }
    for (size_t g = 0; g < a.genes.size(); ++g) {
        EXPECT_EQ(a.genes[g].name, b.genes[g].name);
        EXPECT_EQ(a.genes[g].minimum, b.genes[g].minimum);
        EXPECT_EQ(a.genes[g].maximum, b.genes[g].maximum);
        EXPECT_EQ(a.genes[g].factor, b.genes[g].factor);
    }
}
