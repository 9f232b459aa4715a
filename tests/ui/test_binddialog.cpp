// The Bind Gene dialog on a CMU walk and the Fox (offscreen): a clicked lattice point's gene
// comes in degrees with a range, "mirror" offers the other thigh's lattice and binds one gene
// to both, the midline has no mirror and says why, the choose-any mode lists only unbound
// attributes, and the bound gene moves the preview's curve by its value in degrees.

#include "ui/binddialog.h"
#include "ui/document.h"
#include "libevo/deform/channelref.h"
#include "libevo/motion/bodyroles.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QUndoStack>
#include <gtest/gtest.h>

#include <cmath>

using namespace evo;

namespace {

// The lattice whose first channel is on `joint` (the starter space has one per limb joint).
int latticeOn(const Document& doc, int joint)
{
    const SearchSpace& space = doc.space();
    for (int d = 0; d < int(space.deformers.size()); ++d) {
        const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(d)]);
        if (lattice && joint >= 0 && lattice->channels.front().ref.joint == doc.input().skeleton.joint(joint).name)
            return d;
    }
    return -1;
}

class BindGene : public ::testing::TestWithParam<const char*> {};

} // namespace

TEST_P(BindGene, APointBindsInDegreesAndMirrorsOntoTheOtherThigh)
{
    Document doc;
    ASSERT_TRUE(doc.open(test::sharedMotion(QString::fromUtf8(GetParam()))).ok());
    const BodyRoles roles = findBodyRoles(doc.input());
    const int left = latticeOn(doc, roles.legs[0].thigh), right = latticeOn(doc, roles.legs[1].thigh);
    ASSERT_GE(left, 0);
    ASSERT_GE(right, 0);
    ASSERT_LT(doc.space().findGene(left, QStringLiteral("p1_0")), 0) << "the starter space binds the middle column only";

    BindDialog dialog(doc.space(), doc.input(), left, QStringLiteral("p1_0"));
    EXPECT_TRUE(dialog.error().isEmpty()) << qPrintable(dialog.error());
    EXPECT_FALSE(dialog.attributeBox()->isEnabled()); // a clicked point: fixed
    EXPECT_EQ(dialog.maximumBox()->suffix(), QStringLiteral("°"));
    EXPECT_GT(dialog.maximumBox()->value(), 0.0);
    EXPECT_DOUBLE_EQ(dialog.minimumBox()->value(), -dialog.maximumBox()->value());
    ASSERT_TRUE(dialog.mirrorBox()->isEnabled()) << qPrintable(dialog.mirrorBox()->toolTip());
    EXPECT_TRUE(dialog.mirrorBox()->text().contains(deformerName(doc.space().deformers[size_t(right)]))) << qPrintable(dialog.mirrorBox()->text());
    ASSERT_TRUE(dialog.gene().has_value());
    EXPECT_TRUE(dialog.gene()->links.empty());
    dialog.mirrorBox()->setChecked(true);
    dialog.maximumBox()->setValue(6.0);
    dialog.minimumBox()->setValue(-4.0);
    const std::optional<Gene> gene = dialog.gene();
    ASSERT_TRUE(gene.has_value());
    ASSERT_EQ(gene->links.size(), 1u);
    EXPECT_EQ(gene->links[0].deformer, right);
    EXPECT_EQ(gene->links[0].attribute, QStringLiteral("p1_0"));
    EXPECT_EQ(gene->minimum, -4.0);
    EXPECT_EQ(gene->maximum, 6.0);

    // One undo step; the default stays 0° (the curve as it is), and 5° moves both thighs' curves
    // by 5° where the point pulls hardest.
    const int genes = int(doc.space().genes.size());
    const int steps = doc.undoStack()->count();
    ASSERT_TRUE(doc.bindGene(*gene).ok());
    ASSERT_EQ(int(doc.space().genes.size()), genes + 1);
    EXPECT_EQ(doc.space().genes.back().defaultValue, 0.0);
    EXPECT_EQ(doc.undoStack()->count(), steps + 1);
    doc.setPreviewGene(genes, 5.0);
    for (int d : {left, right}) {
        const int ch = resolveChannel(doc.input().skeleton, deformerChannels(doc.space().deformers[size_t(d)]).front()).value();
        double largest = 0.0;
        for (int f = 0; f < doc.input().motion.frameCount(); ++f)
            largest = std::max(largest, std::abs(std::remainder(doc.previewMotion().value(f, ch) - doc.input().motion.value(f, ch), 360.0)));
        EXPECT_NEAR(largest, 5.0, 1e-6) << "deformer " << d;
    }
    doc.undoStack()->undo();
    EXPECT_EQ(int(doc.space().genes.size()), genes);
}

TEST_P(BindGene, TheMidlineHasNoMirrorAndTheChooserListsOnlyUnboundAttributes)
{
    Document doc;
    ASSERT_TRUE(doc.open(test::sharedMotion(QString::fromUtf8(GetParam()))).ok());
    const BodyRoles roles = findBodyRoles(doc.input());
    ASSERT_FALSE(roles.spine.empty());
    const int spine = latticeOn(doc, roles.spine.front());
    ASSERT_GE(spine, 0);
    BindDialog midline(doc.space(), doc.input(), spine, QStringLiteral("p1_0"));
    EXPECT_FALSE(midline.mirrorBox()->isEnabled());
    EXPECT_TRUE(midline.mirrorBox()->toolTip().contains(QStringLiteral("midline"))) << qPrintable(midline.mirrorBox()->toolTip());
    EXPECT_TRUE(midline.gene().has_value());

    BindDialog chooser(doc.space(), doc.input(), spine, QString());
    EXPECT_TRUE(chooser.attributeBox()->isEnabled());
    const QStringList all = attributeNames(doc.space().deformers[size_t(spine)]);
    int listed = 0;
    for (const QString& a : all) {
        const bool bound = doc.space().findGene(spine, a) >= 0;
        EXPECT_EQ(chooser.attributeBox()->findText(a) >= 0, !bound) << qPrintable(a);
        listed += !bound;
    }
    EXPECT_EQ(chooser.attributeBox()->count(), listed);
    chooser.attributeBox()->setCurrentText(QStringLiteral("t1"));
    ASSERT_TRUE(chooser.gene().has_value());
    EXPECT_EQ(chooser.gene()->unit, QStringLiteral("frames"));
    EXPECT_EQ(chooser.maximumBox()->suffix(), QStringLiteral(" frames"));
}

INSTANTIATE_TEST_SUITE_P(Clips, BindGene, ::testing::Values("cmu_02_01_walk.bvh", "khronos_fox.glb", "makehuman_walk1.bvh"));
