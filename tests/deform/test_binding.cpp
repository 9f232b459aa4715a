// What the editor proposes when binding, on every shared clip: a lattice point's gene is in
// degrees and moves its curve by exactly its value where it pulls hardest; a column time's in
// frames; a gene's mirror drives the same lattice point on the other side of the body with
// the sign that mirrors it (checked on the knees' paths in the body's own frame, not by the
// rule that made it); new deformers are named after body parts, by role.

#include "libevo/deform/binding.h"
#include "libevo/deform/bodyaxes.h"
#include "libevo/deform/channelref.h"
#include "libevo/deform/starterspace.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

class Binding : public ::testing::TestWithParam<test::ClipInput> {};

// The starter space's deformers without its genes: one lattice per limb joint (the channel
// that swings it forward), 5 × 2, over the whole clip.
SearchSpace starterLattices(const Clip& clip)
{
    auto starter = starterSearchSpace(clip);
    EXPECT_TRUE(starter.ok()) << qPrintable(starter.error().message);
    SearchSpace space = starter ? starter.value() : SearchSpace{};
    space.genes.clear();
    return space;
}

// The lattice whose first channel is on `joint`, or -1.
int latticeOn(const SearchSpace& space, const Clip& clip, int joint)
{
    for (int d = 0; d < int(space.deformers.size()); ++d) {
        const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(d)]);
        if (lattice && joint >= 0 && lattice->channels.front().ref.joint == clip.skeleton.joint(joint).name)
            return d;
    }
    return -1;
}

// Largest |change| of one channel between two motions (degrees wrapped for rotations).
double largestChange(const Motion& a, const Motion& b, int channel, bool rotation)
{
    double out = 0.0;
    for (int f = 0; f < a.frameCount(); ++f) {
        const double d = a.value(f, channel) - b.value(f, channel);
        out = std::max(out, std::abs(rotation ? std::remainder(d, 360.0) : d));
    }
    return out;
}

int channelOf(const Clip& clip, const SearchSpace& space, int deformer)
{
    auto index = resolveChannel(clip.skeleton, deformerChannels(space.deformers[size_t(deformer)]).front());
    EXPECT_TRUE(index.ok());
    return index ? index.value() : 0;
}

} // namespace

TEST_P(Binding, APointGeneMovesItsCurveByItsDegreesWhereItPullsHardest)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    SearchSpace space = starterLattices(clip);
    const int joint = roles.legs[0].thigh >= 0 ? roles.legs[0].thigh : roles.spine.empty() ? -1 : roles.spine.front();
    const int d = latticeOn(space, clip, joint);
    if (d < 0)
        GTEST_SKIP() << "no thigh or spine lattice";
    auto gene = suggestGene(space, clip, d, QStringLiteral("p2_1"));
    ASSERT_TRUE(gene.ok()) << qPrintable(gene.error().message);
    EXPECT_EQ(gene->unit, QStringLiteral("°"));
    EXPECT_EQ(gene->defaultValue, 0.0);
    EXPECT_EQ(gene->name, deformerName(space.deformers[size_t(d)]) + QStringLiteral(".p2_1"));
    const auto& lattice = std::get<LatticeDeformer>(space.deformers[size_t(d)]);
    const double height = lattice.channels.front().maxValue - lattice.channels.front().minValue;
    // Half a box height, in degrees where the point pulls hardest: less than half the box.
    EXPECT_GT(gene->maximum, 0.0);
    EXPECT_LE(gene->maximum, 0.5 * height + 0.05);
    EXPECT_DOUBLE_EQ(gene->minimum, -gene->maximum);
    space.genes.push_back(gene.value());
    const int ch = channelOf(clip, space, d);
    auto neutral = applySearchSpace(space, std::vector<double>{0.0}, clip);
    ASSERT_TRUE(neutral.ok());
    EXPECT_LT(largestChange(neutral.value(), clip.motion, ch, true), 1e-9); // the default is the input
    for (double value : {gene->maximum, 0.5 * gene->minimum}) {
        auto moved = applySearchSpace(space, std::vector<double>{value}, clip);
        ASSERT_TRUE(moved.ok());
        EXPECT_NEAR(largestChange(moved.value(), clip.motion, ch, true), std::abs(value), 1e-6 * (1.0 + std::abs(value)));
    }
}

TEST_P(Binding, TimeScaleAndTempoGenesAreInFramesAndPercent)
{
    const Clip clip = test::loadInput(GetParam());
    SearchSpace space = starterLattices(clip);
    if (space.deformers.empty())
        GTEST_SKIP() << "no starter lattice";
    const auto& lattice = std::get<LatticeDeformer>(space.deformers.front());
    auto time = suggestGene(space, clip, 0, QStringLiteral("t2"));
    ASSERT_TRUE(time.ok()) << qPrintable(time.error().message);
    EXPECT_EQ(time->unit, QStringLiteral("frames"));
    const double spacing = (lattice.endFrame - lattice.startFrame) / (lattice.columns - 1);
    EXPECT_NEAR(time->maximum - time->defaultValue, 0.45 * spacing, 0.051);
    auto scale = suggestGene(space, clip, 0, QStringLiteral("scale"));
    ASSERT_TRUE(scale.ok());
    EXPECT_EQ(scale->unit, QStringLiteral("%"));
    EXPECT_DOUBLE_EQ(scale->defaultValue, 100.0);
    // 120 % through the gene is the lattice's own scale at 1.2.
    space.genes = {scale.value()};
    auto viaGene = applySearchSpace(space, std::vector<double>{120.0}, clip);
    SearchSpace direct = space;
    direct.genes.clear();
    attributeValues(direct.deformers.front())[LatticeDeformer::kScale] = 1.2;
    auto viaAttribute = applySearchSpace(direct, {}, clip);
    ASSERT_TRUE(viaGene.ok() && viaAttribute.ok());
    const int ch = channelOf(clip, space, 0);
    EXPECT_LT(largestChange(viaGene.value(), viaAttribute.value(), ch, true), 1e-9);
}

TEST_P(Binding, AMirroredGeneMovesBothKneesForwardTogether)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    if (roles.kind == BodyKind::Other)
        GTEST_SKIP() << "no legs found";
    SearchSpace space = starterLattices(clip);
    const int left = latticeOn(space, clip, roles.legs[0].thigh), right = latticeOn(space, clip, roles.legs[1].thigh);
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    auto gene = suggestGene(space, clip, left, QStringLiteral("offset"));
    ASSERT_TRUE(gene.ok()) << qPrintable(gene.error().message);
    auto mirrored = withMirror(space, clip, gene.value());
    ASSERT_TRUE(mirrored.ok()) << qPrintable(mirrored.error().message);
    ASSERT_EQ(mirrored->links.size(), 1u);
    EXPECT_EQ(mirrored->links[0].deformer, right);
    EXPECT_EQ(mirrored->links[0].attribute, QStringLiteral("offset"));
    space.genes.push_back(mirrored.value());
    // Both thighs turn by the gene's degrees (each lattice's own box), and their knees move the
    // same way along the body's forward axis.
    const double value = mirrored->maximum;
    auto moved = applySearchSpace(space, std::vector<double>{value}, clip);
    ASSERT_TRUE(moved.ok());
    EXPECT_NEAR(largestChange(moved.value(), clip.motion, channelOf(clip, space, left), true), value, 1e-6 * value);
    EXPECT_NEAR(largestChange(moved.value(), clip.motion, channelOf(clip, space, right), true), value, 1e-6 * value);
    Clip after = clip;
    after.motion = moved.value();
    const Poses before = computePoses(clip), posed = computePoses(after);
    const std::vector<Eigen::Matrix3d> body = detail::bodyFrames(before, roles);
    double forward[2] = {0, 0}, lateral[2] = {0, 0};
    for (int f = 0; f < before.frameCount; ++f) {
        for (int side = 0; side < 2; ++side) {
            const int knee = roles.legs[side].shin, hip = roles.legs[side].thigh;
            const Eigen::Vector3d was = body[size_t(f)].transpose() * (before.position(f, knee) - before.position(f, hip));
            const Eigen::Vector3d now = body[size_t(f)].transpose() * (posed.position(f, knee) - posed.position(f, hip));
            forward[side] += now.x() - was.x();
            lateral[side] += side == 0 ? now.y() - was.y() : was.y() - now.y(); // outward positive
        }
    }
    EXPECT_GT(forward[0] * forward[1], 0.0) << "the knees move forward " << forward[0] << " and " << forward[1];
    EXPECT_GT(std::min(std::abs(forward[0]), std::abs(forward[1])), 0.5 * std::max(std::abs(forward[0]), std::abs(forward[1])));
    // Mirrored, not copied: any sideways motion is outward on both sides or inward on both.
    if (std::abs(lateral[0]) > 0.1 * std::abs(forward[0]) && std::abs(lateral[1]) > 0.1 * std::abs(forward[1]))
        EXPECT_GT(lateral[0] * lateral[1], 0.0);
    // The mirror of the mirror is the gene's own attribute: the right lattice mirrors back.
    auto back = mirrorTarget(space, clip, Gene{QStringLiteral("r"), right, QStringLiteral("p1_0"), -1, 1, 0, QStringLiteral("°"), 1.0, {}});
    ASSERT_TRUE(back.ok()) << qPrintable(back.error().message);
    EXPECT_EQ(back->deformer, left);
}

TEST_P(Binding, MirroringRefusesTheMidlineAndBoundTargets)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    SearchSpace space = starterLattices(clip);
    const int spine = roles.spine.empty() ? -1 : latticeOn(space, clip, roles.spine.front());
    if (spine >= 0) {
        auto gene = suggestGene(space, clip, spine, QStringLiteral("offset"));
        ASSERT_TRUE(gene.ok());
        auto mirrored = withMirror(space, clip, gene.value());
        ASSERT_FALSE(mirrored.ok());
        EXPECT_TRUE(mirrored.error().message.contains(QStringLiteral("midline"))) << qPrintable(mirrored.error().message);
    }
    const int left = latticeOn(space, clip, roles.legs[0].thigh), right = latticeOn(space, clip, roles.legs[1].thigh);
    if (left < 0 || right < 0)
        return;
    auto taken = suggestGene(space, clip, right, QStringLiteral("offset"));
    ASSERT_TRUE(taken.ok());
    space.genes.push_back(taken.value());
    auto again = suggestGene(space, clip, right, QStringLiteral("offset"));
    ASSERT_FALSE(again.ok());
    EXPECT_TRUE(again.error().message.contains(taken->name)) << qPrintable(again.error().message);
    auto gene = suggestGene(space, clip, left, QStringLiteral("offset"));
    ASSERT_TRUE(gene.ok());
    auto mirrored = withMirror(space, clip, gene.value());
    ASSERT_FALSE(mirrored.ok());
    EXPECT_TRUE(mirrored.error().message.contains(taken->name)) << qPrintable(mirrored.error().message);
}

TEST_P(Binding, DeformersAreNamedAfterBodyPartsByRole)
{
    const Clip clip = test::loadInput(GetParam());
    const BodyRoles roles = findBodyRoles(clip);
    if (roles.kind == BodyKind::Other)
        GTEST_SKIP() << "no legs found";
    const BodyRoles::Leg& l = roles.legs[0];
    const bool quadruped = roles.kind == BodyKind::Quadruped;
    EXPECT_EQ(bodyPartName(clip, {l.thigh}), quadruped ? QStringLiteral("left hind thigh") : QStringLiteral("left thigh"));
    EXPECT_EQ(bodyPartName(clip, {l.thigh, l.shin, l.foot}), quadruped ? QStringLiteral("left hind leg") : QStringLiteral("left leg"));
    EXPECT_EQ(bodyPartName(clip, {l.thigh, l.shin, roles.legs[1].thigh}), quadruped ? QStringLiteral("hind legs") : QStringLiteral("legs"));
    if (roles.spine.size() >= 2)
        EXPECT_EQ(bodyPartName(clip, roles.spine), QStringLiteral("spine"));
    EXPECT_EQ(mirroredJoint(roles, l.shin), roles.legs[1].shin);
    EXPECT_EQ(mirroredJoint(roles, mirroredJoint(roles, l.foot)), l.foot);
    EXPECT_EQ(mirroredJoint(roles, roles.pelvis), roles.pelvis);
    SearchSpace space;
    space.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("left leg"), {latticeChannelFor(clip, 0)}, 0, 1));
    EXPECT_EQ(freeDeformerName(space, QStringLiteral("left leg")), QStringLiteral("left leg 2"));
    EXPECT_EQ(freeDeformerName(space, QStringLiteral("spine")), QStringLiteral("spine"));
}

INSTANTIATE_TEST_SUITE_P(SharedClips, Binding, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
