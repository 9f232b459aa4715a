// The boolean mirror gene on every shared clip: off, the phenotype is the one without it, bit for
// bit; on, it is that phenotype mirrored (mirrorClip), whatever the other genes; a body without
// sides gets no mirror gene, with the reason; the gene survives a project file.

#include "libevo/deform/genotypes.h"
#include "libevo/deform/searchspace.h"
#include "libevo/deform/starterspace.h"
#include "libevo/io/projectfile.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/mirror.h"
#include "tests/support/testdata.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace evo;

namespace {

class MirrorGene : public ::testing::TestWithParam<test::ClipInput> {};

} // namespace

TEST_P(MirrorGene, OffIsTheSpaceWithoutItAndOnIsItsMirrorImage)
{
    const Clip clip = test::loadInput(GetParam());
    StarterOptions options;
    options.mirror = true;
    auto space = starterSearchSpace(clip, options);
    if (findBodyRoles(clip).kind == BodyKind::Other) {
        ASSERT_FALSE(space.ok());
        EXPECT_TRUE(space.error().message.startsWith(QStringLiteral("no mirror gene: no left and right side found"))) << qPrintable(space.error().message);
        return;
    }
    ASSERT_TRUE(space.ok()) << qPrintable(space.error().message);
    const auto plain = starterSearchSpace(clip).value();
    ASSERT_EQ(space->genes.size(), plain.genes.size() + 1);
    const Gene& gene = space->genes.back();
    EXPECT_EQ(gene.name, QStringLiteral("mirror"));
    EXPECT_EQ(gene.minimum, 0.0);
    EXPECT_EQ(gene.maximum, 1.0);
    EXPECT_EQ(gene.defaultValue, 0.0);
    EXPECT_EQ(gene.unit, QStringLiteral("on/off"));
    // One mirror is enough: a second would undo the first.
    auto twice = addMirrorGene(space.value(), clip, QStringLiteral("mirror2"));
    ASSERT_FALSE(twice.ok());
    EXPECT_TRUE(twice.error().message.contains(QStringLiteral("a second mirror would undo it"))) << qPrintable(twice.error().message);
    const Phenotyper with = Phenotyper::prepare(space.value(), clip).value();
    const Phenotyper without = Phenotyper::prepare(plain, clip).value();
    // Some other genes away from their defaults, so the mirror works on a deformed motion.
    Genome genome = plain.defaultGenome();
    for (size_t g = 0; g < genome.size(); g += 3)
        genome[g] = plain.genes[g].minimum + 0.7 * (plain.genes[g].maximum - plain.genes[g].minimum);
    const Motion deformed = without.applyValid(genome);
    for (double off : {0.0, 0.49}) {
        Genome g = genome;
        g.push_back(off);
        EXPECT_EQ(with.applyValid(g), deformed) << "mirror " << off;
    }
    Clip expected{clip.name, clip.skeleton, deformed, clip.metresPerUnit, clip.axes};
    expected = mirrorClip(expected).value();
    const double height = findBodyRoles(clip).height;
    for (double on : {0.5, 1.0}) {
        Genome g = genome;
        g.push_back(on);
        const Clip mirrored{clip.name, clip.skeleton, with.applyValid(g), clip.metresPerUnit, clip.axes};
        EXPECT_LE(test::maxPositionDifference(mirrored, expected), 1e-9 * height) << "mirror " << on;
        EXPECT_GT(test::maxPositionDifference(mirrored, Clip{clip.name, clip.skeleton, deformed, 0.0, {}}), 0.01 * height);
    }
}

INSTANTIATE_TEST_SUITE_P(SharedClips, MirrorGene, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);

TEST(MirrorGeneFile, SurvivesAProjectFile)
{
    const Clip walk = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    StarterOptions options;
    options.mirror = true;
    Project project;
    project.input = walk;
    project.space = starterSearchSpace(walk, options).value();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_TRUE(saveProject(path, project).ok());
    auto loaded = loadProject(path);
    ASSERT_TRUE(loaded.ok()) << qPrintable(loaded.error().toString());
    EXPECT_EQ(loaded->space, project.space);
    EXPECT_TRUE(std::holds_alternative<MirrorDeformer>(loaded->space.deformers.back()));
}
