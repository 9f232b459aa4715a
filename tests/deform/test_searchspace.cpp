// apply(searchSpace, genome, input) on real clips: the defaults reproduce the input, and
// thousands of seeded random genomes keep every promise the deformers make.

#include "libevo/deform/searchspace.h"
#include "libevo/deform/starterspace.h"
#include "libevo/io/projectfile.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <QFileInfo>
#include <gtest/gtest.h>

#include <random>

#include "libevo/motion/rotation.h"

using namespace evo;

namespace {

Clip sampleWalk()
{
    return test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
}

// Seed 1's setup as the bundled sample project keeps it: 6 lattices over 2–3 joints each,
// 14 genes in box heights (no units): leftArm (genes 0–2), rightArm (3–5), leftLeg (6–7),
// rightLeg (8–9), spine (10–11), head (12–13). The Phenotyper's promises are tested on it.
SearchSpace seedSpace()
{
    auto project = loadProject(QStringLiteral(EVO_TEST_DATA "/projects/seed1_walk.motionevo"));
    EXPECT_TRUE(project.ok());
    return project.ok() ? project->space : SearchSpace{};
}

Genome randomGenome(const SearchSpace& space, std::mt19937_64& rng)
{
    Genome g;
    for (const Gene& gene : space.genes)
        g.push_back(std::uniform_real_distribution<double>(gene.minimum, gene.maximum)(rng));
    return g;
}

// The starter space plus a partial-window lattice with time genes and a displacement
// deformer with a mask and pins, so the properties cover every kind of attribute.
SearchSpace richSpace(const Clip& clip)
{
    SearchSpace space = seedSpace();
    const int frames = clip.motion.frameCount();
    const ChannelRef spine{QStringLiteral("Spine"), Channel::Xrotation};
    LatticeDeformer partial = LatticeDeformer::create(QStringLiteral("spinePart"), {{spine, -30, 30}}, 8, 20, 5, 3);
    const int p = int(space.deformers.size());
    space.deformers.emplace_back(partial);
    for (const char* a : {"t1", "t2", "t3", "shift", "p2_1", "p1_0", "scale"}) {
        const double value = partial.attributes[size_t(partial.attributeNames().indexOf(QLatin1String(a)))];
        const bool time = a[0] == 't' || (a[0] == 's' && a[1] == 'h');
        space.genes.push_back({QStringLiteral("part.%1").arg(QLatin1String(a)), p, QLatin1String(a),
                               value - (time ? 4.0 : 0.5), value + (time ? 4.0 : 0.5), value});
    }
    DisplacementDeformer disp = DisplacementDeformer::create(
        QStringLiteral("blueprint"),
        {{QStringLiteral("LeftForeArm"), Channel::Xrotation}, {QStringLiteral("RightForeArm"), Channel::Xrotation},
         {QStringLiteral("Neck"), Channel::Zrotation}},
        2);
    disp.maskedJoints = {QStringLiteral("RightForeArm")};
    disp.pins = {{{QStringLiteral("LeftForeArm"), Channel::Xrotation}, 5, 12.5},
                 {{QStringLiteral("LeftForeArm"), Channel::Xrotation}, frames - 6, -3.0},
                 {{QStringLiteral("Neck"), Channel::Zrotation}, 10, 4.0}};
    const int q = int(space.deformers.size());
    const QStringList names = disp.attributeNames();
    space.deformers.emplace_back(disp);
    for (const QString& name : names)
        space.genes.push_back({QStringLiteral("blueprint.") + name, q, name, -8.0, 8.0, 0.0});
    return space;
}

} // namespace

TEST(SearchSpace, DefaultGenomeReproducesEverySharedClipBitForBit)
{
    QStringList files = test::sharedMotions({QStringLiteral("bvh"), QStringLiteral("fbx"), QStringLiteral("glb")});
    files << QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh");
    for (const QString& file : files) {
        SCOPED_TRACE(qPrintable(QFileInfo(file).fileName()));
        const Clip clip = test::loadOrFail(file).clip;
        auto space = starterSearchSpace(clip);
        ASSERT_TRUE(space.ok()) << qPrintable(space.error().message);
        EXPECT_GE(space->genes.size(), 12u);
        auto phenotyper = Phenotyper::prepare(space.value(), clip);
        ASSERT_TRUE(phenotyper.ok()) << qPrintable(phenotyper.error().message);
        auto motion = phenotyper->apply(space->defaultGenome());
        ASSERT_TRUE(motion.ok());
        EXPECT_EQ(motion->values(), clip.motion.values());
    }
}

TEST(SearchSpace, TheSampleProjectKeepsTheSeedsSetup)
{
    // Seed 1's experiment: lattices on 14 channels (arms, legs, spine, head), 14 genes, in the
    // attributes' own units (a project saved before genes had units: factor 1, no unit).
    const SearchSpace space = seedSpace();
    int channels = 0;
    for (const Deformer& d : space.deformers)
        channels += int(deformerChannels(d).size());
    EXPECT_EQ(space.deformers.size(), 6u);
    EXPECT_EQ(channels, 14);
    ASSERT_EQ(space.genes.size(), 14u);
    EXPECT_EQ(space.genes.front().name, QStringLiteral("leftArm.swing"));
    for (const Gene& g : space.genes) {
        EXPECT_EQ(g.unit, QString());
        EXPECT_EQ(g.factor, 1.0);
        EXPECT_TRUE(g.links.empty());
    }
    EXPECT_TRUE(validateSearchSpace(space, sampleWalk()).ok());
}

TEST(SearchSpace, RandomGenomesKeepEveryPromise)
{
    const Clip input = sampleWalk();
    const Clip pristine = input;
    const SearchSpace space = richSpace(input);
    auto prepared = Phenotyper::prepare(space, input);
    ASSERT_TRUE(prepared.ok()) << qPrintable(prepared.error().message);
    const Phenotyper& phenotyper = prepared.value();

    // Channels no deformer reads, frames outside the partial window on its channel.
    std::vector<bool> deformed(size_t(input.motion.channelCount()), false);
    for (const Deformer& d : space.deformers)
        for (const ChannelRef& ref : deformerChannels(d))
            deformed[size_t(resolveChannel(input.skeleton, ref).value())] = true;
    const int spine = resolveChannel(input.skeleton, {QStringLiteral("Spine"), Channel::Xrotation}).value();
    const int rightFore = resolveChannel(input.skeleton, {QStringLiteral("RightForeArm"), Channel::Xrotation}).value();
    const int leftFore = resolveChannel(input.skeleton, {QStringLiteral("LeftForeArm"), Channel::Xrotation}).value();
    const int neck = resolveChannel(input.skeleton, {QStringLiteral("Neck"), Channel::Zrotation}).value();
    const int last = input.motion.frameCount() - 1;
    const LatticeDeformer& arm = std::get<LatticeDeformer>(space.deformers[0]);
    const int armChannel = resolveChannel(input.skeleton, arm.channels[0].ref).value();
    const LatticeDeformer& partial = std::get<LatticeDeformer>(space.deformers[6]);

    std::mt19937_64 rng(20261213);
    for (int trial = 0; trial < 2000; ++trial) {
        const Genome genome = randomGenome(space, rng);
        auto result = phenotyper.apply(genome);
        ASSERT_TRUE(result.ok()) << qPrintable(result.error().message);
        const Motion& m = result.value();
        ASSERT_EQ(m.frameCount(), input.motion.frameCount());
        ASSERT_EQ(m.channelCount(), input.motion.channelCount());
        ASSERT_EQ(m.frameTime(), input.motion.frameTime());
        for (double v : m.values())
            ASSERT_TRUE(std::isfinite(v)) << "trial " << trial;
        for (int c = 0; c < m.channelCount(); ++c) {
            if (deformed[size_t(c)])
                continue;
            for (int f = 0; f <= last; ++f)
                ASSERT_EQ(m.value(f, c), input.motion.value(f, c)) << "untouched channel " << c;
        }
        // The partial lattice changes its channel only inside frames 8–20 (the starter's
        // spine lattice does not use Spine.Xrotation on this clip).
        for (int f = 0; f <= last; ++f) {
            if (f < 8 || f > 20)
                ASSERT_EQ(m.value(f, spine), input.motion.value(f, spine)) << "frame " << f;
        }
        // Its column times stay strictly increasing whatever the time genes say.
        std::vector<double> attrs = partial.attributes;
        for (size_t g = 0; g < space.genes.size(); ++g)
            if (space.genes[g].deformer == 6)
                attrs[size_t(partial.attributeNames().indexOf(space.genes[g].attribute))] = genome[g];
        const std::vector<double> times = partial.columnTimes(attrs);
        for (size_t i = 1; i < times.size(); ++i)
            ASSERT_GT(times[i], times[i - 1]);
        // Whole-clip lattices keep the loop: first and last frames move by scale/offset only, alike.
        const double armStart = m.value(0, armChannel) - input.motion.value(0, armChannel);
        const double armEnd = m.value(last, armChannel) - input.motion.value(last, armChannel);
        const double gap = input.motion.value(last, armChannel) - input.motion.value(0, armChannel);
        const double scale = genome[0];
        ASSERT_NEAR(armEnd - armStart, (scale - 1.0) * gap, 1e-9);
        // Displacement: pins are met, masked joints are untouched.
        ASSERT_NEAR(m.value(5, leftFore), 12.5, 1e-6);
        ASSERT_NEAR(m.value(last - 5, leftFore), -3.0, 1e-6);
        ASSERT_NEAR(m.value(10, neck), 4.0, 1e-6);
        for (int f = 0; f <= last; ++f)
            ASSERT_EQ(m.value(f, rightFore), input.motion.value(f, rightFore));
    }
    EXPECT_EQ(input.motion, pristine.motion); // evaluation never modifies its input
    EXPECT_EQ(input.skeleton, pristine.skeleton);
}

TEST(SearchSpace, GenomesAreCheckedGeneByGene)
{
    const Clip clip = sampleWalk();
    const SearchSpace space = seedSpace();
    const Phenotyper phenotyper = Phenotyper::prepare(space, clip).value();
    Genome genome = space.defaultGenome();
    genome.pop_back();
    EXPECT_EQ(phenotyper.apply(genome).error().message, QStringLiteral("the genome has 13 values but the search space 14 genes"));
    genome = space.defaultGenome();
    genome[3] = 2.5;
    EXPECT_EQ(phenotyper.apply(genome).error().message,
              QStringLiteral("gene 3 (\"rightArm.swing\"): 2.5 is outside its range 0.5 to 1.6"));
    genome[3] = NAN;
    EXPECT_FALSE(phenotyper.apply(genome).ok());
}

TEST(SearchSpace, ValidationNamesTheBrokenPart)
{
    const Clip clip = sampleWalk();
    const SearchSpace good = seedSpace();
    ASSERT_TRUE(validateSearchSpace(good, clip).ok());

    SearchSpace badRange = good;
    badRange.genes[1].minimum = 0.5;
    EXPECT_EQ(validateSearchSpace(badRange, clip).error().message,
              QStringLiteral("gene 1 (\"leftArm.bend\"): the default 0 is outside 0.5 to 1.2"));
    SearchSpace inverted = good;
    inverted.genes[1].maximum = -1.5;
    EXPECT_EQ(validateSearchSpace(inverted, clip).error().message,
              QStringLiteral("gene 1 (\"leftArm.bend\"): the minimum -1.2 must be below the maximum -1.5"));
    SearchSpace unknown = good;
    unknown.genes[0].attribute = QStringLiteral("p9_9");
    EXPECT_EQ(validateSearchSpace(unknown, clip).error().message,
              QStringLiteral("gene 0 (\"leftArm.swing\"): deformer 0 (\"leftArm\") has no attribute \"p9_9\""));
    SearchSpace missingJoint = good;
    std::get<LatticeDeformer>(missingJoint.deformers[2]).channels[0].ref.joint = QStringLiteral("Tail");
    EXPECT_EQ(validateSearchSpace(missingJoint, clip).error().message,
              QStringLiteral("deformer 2 (\"leftLeg\"): the skeleton has no joint \"Tail\""));
    SearchSpace twice = good;
    twice.genes[2].attribute = QStringLiteral("scale");
    EXPECT_EQ(validateSearchSpace(twice, clip).error().message,
              QStringLiteral("gene 2 (\"leftArm.raise\"): attribute \"scale\" of deformer 0 (\"leftArm\") is bound twice"));
}

TEST(SearchSpace, GeneFactorsAndLinksMapTheGenesUnitsToAttributes)
{
    // A gene in degrees driving a lattice offset (box heights) and, mirrored, a second one.
    const Clip clip = sampleWalk();
    const ChannelRef a{QStringLiteral("LeftUpLeg"), Channel::Xrotation}, b{QStringLiteral("RightUpLeg"), Channel::Xrotation};
    SearchSpace space;
    space.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("l"), {{a, -40, 40}}, 0, clip.motion.frameCount() - 1));
    space.deformers.emplace_back(LatticeDeformer::create(QStringLiteral("r"), {{b, -20, 20}}, 0, clip.motion.frameCount() - 1));
    space.deformers.emplace_back(TempoDeformer::create(QStringLiteral("tempo")));
    Gene pitch{QStringLiteral("pitch"), 0, QStringLiteral("offset"), -20, 20, 0, QStringLiteral("°"), 1.0 / 80};
    pitch.links = {{1, QStringLiteral("offset"), -1.0 / 40}};
    space.genes = {pitch, {QStringLiteral("tempo"), 2, QStringLiteral("tempo"), 80, 125, 100, QStringLiteral("%"), 0.01}};
    ASSERT_TRUE(validateSearchSpace(space, clip).ok());
    EXPECT_EQ(space.effectiveAttributes(0, Genome{10, 100})[LatticeDeformer::kOffset], 0.125);
    EXPECT_EQ(space.effectiveAttributes(1, Genome{10, 100})[LatticeDeformer::kOffset], -0.25);
    EXPECT_EQ(space.effectiveAttributes(2, Genome{10, 125}), std::vector<double>{1.25});
    EXPECT_EQ(space.effectiveAttributes(2, Genome{10, 100}), std::vector<double>{1.0}); // the default: exactly the attribute
    const int chA = resolveChannel(clip.skeleton, a).value(), chB = resolveChannel(clip.skeleton, b).value();
    const Motion m = applySearchSpace(space, Genome{10, 80}, clip).value();
    for (int f = 0; f < clip.motion.frameCount(); ++f) {
        ASSERT_NEAR(m.value(f, chA) - clip.motion.value(f, chA), 10.0, 1e-9);
        ASSERT_NEAR(m.value(f, chB) - clip.motion.value(f, chB), -10.0, 1e-9);
    }
    EXPECT_NEAR(m.frameTime(), clip.motion.frameTime() / 0.8, 1e-15);
    // Moving the default moves every attribute the gene drives, so the motion at the new default
    // is the old one at that value.
    SearchSpace moved = space;
    moved.setGeneDefault(0, 10);
    EXPECT_EQ(moved.genes[0].defaultValue, 10);
    EXPECT_EQ(applySearchSpace(moved, moved.defaultGenome(), clip).value().values(),
              applySearchSpace(space, Genome{10, 100}, clip).value().values());
    EXPECT_EQ(moved.findGene(1, QStringLiteral("offset")), 0); // found by its link

    SearchSpace zero = space;
    zero.genes[0].links[0].factor = 0;
    EXPECT_EQ(validateSearchSpace(zero, clip).error().message,
              QStringLiteral("gene 0 (\"pitch\"): the factor 0 on \"offset\" must be finite and not 0"));
    SearchSpace twice = space;
    twice.genes[0].links.push_back({0, QStringLiteral("offset"), 1.0});
    EXPECT_EQ(validateSearchSpace(twice, clip).error().message,
              QStringLiteral("gene 0 (\"pitch\"): attribute \"offset\" of deformer 0 (\"l\") is bound twice"));
    SearchSpace stopped = space;
    stopped.genes[1].minimum = 0;
    EXPECT_EQ(validateSearchSpace(stopped, clip).error().message,
              QStringLiteral("gene 1 (\"tempo\"): the tempo of deformer 2 (\"tempo\") must stay above 0 over the gene's range"));
}

TEST(SearchSpace, ScaleOffsetIsSeedThreesFormula)
{
    const Clip clip = sampleWalk();
    const ChannelRef knee{QStringLiteral("LeftLeg"), Channel::Xrotation};
    const int ch = resolveChannel(clip.skeleton, knee).value();
    SearchSpace space;
    space.deformers.emplace_back(ScaleOffsetDeformer::create(QStringLiteral("so"), {{knee, 20.0}}));
    space.genes = {{QStringLiteral("s"), 0, knee.label() + QStringLiteral(".s"), 0.0, 3.0, 1.0},
                   {QStringLiteral("o"), 0, knee.label() + QStringLiteral(".o"), -10.0, 10.0, 0.0}};
    const Motion m = applySearchSpace(space, Genome{2.0, 3.0}, clip).value();
    for (int f = 0; f < clip.motion.frameCount(); ++f)
        EXPECT_NEAR(m.value(f, ch), 20.0 + 2.0 * (clip.motion.value(f, ch) - 20.0) + 3.0, 1e-12);
}

TEST(SearchSpace, PhenotypeChangesTheWorldPoseNotJustNumbers)
{
    // A sanity check through FK: bending the left arm's lattice moves the left hand and
    // leaves the right hand where it was.
    const Clip clip = sampleWalk();
    const SearchSpace space = seedSpace();
    Genome genome = space.defaultGenome();
    genome[1] = 1.2; // leftArm.bend, at its maximum
    Clip varied = clip;
    varied.motion = applySearchSpace(space, genome, clip).value();
    const Poses a = computePoses(clip), b = computePoses(varied);
    const int leftHand = clip.skeleton.findJoint(u"LeftHand"), rightHand = clip.skeleton.findJoint(u"RightHand");
    double leftMoved = 0, rightMoved = 0;
    for (int f = 0; f < a.frameCount; ++f) {
        leftMoved = std::max(leftMoved, (a.position(f, leftHand) - b.position(f, leftHand)).norm());
        rightMoved = std::max(rightMoved, (a.position(f, rightHand) - b.position(f, rightHand)).norm());
    }
    EXPECT_GT(leftMoved, 5.0); // centimetres
    EXPECT_EQ(rightMoved, 0.0);
}

namespace {
// The sample walk with Spine.Zrotation written one full turn higher from frame 11 on: the same
// poses, as some exporters write them.
Clip wrappedWalk(int& channel)
{
    Clip clip = sampleWalk();
    channel = resolveChannel(clip.skeleton, {QStringLiteral("Spine"), Channel::Zrotation}).value();
    for (int f = 11; f < clip.motion.frameCount(); ++f)
        clip.motion.setValue(f, channel, clip.motion.value(f, channel) + 360.0);
    return clip;
}
} // namespace

TEST(SearchSpace, PinsOnWrappedRotationsMeanThePoseAndNeverSpin)
{
    int ch = 0;
    const Clip clip = wrappedWalk(ch);
    const ChannelRef spine{QStringLiteral("Spine"), Channel::Zrotation};
    DisplacementDeformer d = DisplacementDeformer::create(QStringLiteral("d"), {spine}, 1);
    d.pins = {{spine, 5, clip.motion.value(5, ch)}, {spine, 20, clip.motion.value(20, ch) - 360.0 + 4.0}};
    SearchSpace space;
    space.deformers.emplace_back(d);
    for (const QString& name : d.attributeNames())
        space.genes.push_back({name, 0, name, -10, 10, 0});
    const Motion m = applySearchSpace(space, Genome{3.0, 2.0, -1.0}, clip).value();
    EXPECT_NEAR(m.value(5, ch), clip.motion.value(5, ch), 1e-6);
    // The second pin asks for the pose 4° past the input's; the input writes that frame a turn up.
    EXPECT_NEAR(unwrapDegrees(m.value(20, ch), clip.motion.value(20, ch)), clip.motion.value(20, ch) + 4.0, 1e-6);
    for (int f = 1; f < m.frameCount(); ++f) {
        const double step = unwrapDegrees(m.value(f, ch), m.value(f - 1, ch)) - m.value(f - 1, ch);
        EXPECT_LT(std::abs(step), 20.0) << "frame " << f; // no full spin between the pins
        EXPECT_NEAR(m.value(f, ch) - clip.motion.value(f, ch), unwrapDegrees(m.value(f, ch), clip.motion.value(f, ch)) - clip.motion.value(f, ch), 1e-9)
            << "the input's own turns are kept";
    }
}

TEST(SearchSpace, IdentityDisplacementOnAWrappedChannelIsBitExact)
{
    int ch = 0;
    const Clip clip = wrappedWalk(ch);
    const ChannelRef spine{QStringLiteral("Spine"), Channel::Zrotation};
    DisplacementDeformer d = DisplacementDeformer::create(QStringLiteral("d"), {spine}, 2);
    SearchSpace space;
    space.deformers.emplace_back(d);
    EXPECT_EQ(applySearchSpace(space, Genome{}, clip).value().values(), clip.motion.values());
}

TEST(SearchSpace, APinOnAMaskedJointIsRefused)
{
    const Clip clip = sampleWalk();
    const ChannelRef spine{QStringLiteral("Spine"), Channel::Zrotation};
    DisplacementDeformer d = DisplacementDeformer::create(QStringLiteral("d"), {spine}, 1);
    d.maskedJoints = {QStringLiteral("Spine")};
    d.pins = {{spine, 3, 10.0}};
    SearchSpace space;
    space.deformers.emplace_back(d);
    EXPECT_EQ(validateSearchSpace(space, clip).error().message,
              QStringLiteral("deformer 0 (\"d\"): the pin on Spine.Zrotation is on a masked joint, which is never changed; "
                             "unmask the joint or remove the pin"));
}
