// The deformer outliner on the bundled sample and a CMU walk (offscreen): a row per deformer
// saying what it is, rename / delete / window / grid as undo steps that refuse what would break
// the search space, and a list that keeps its place when the space changes.

#include "ui/deformeroutliner.h"
#include "ui/document.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// The first lattice of the space and the genes bound to it.
int firstLattice(const SearchSpace& space)
{
    for (int d = 0; d < int(space.deformers.size()); ++d)
        if (std::holds_alternative<LatticeDeformer>(space.deformers[size_t(d)]))
            return d;
    return -1;
}

int genesOn(const SearchSpace& space, int deformer)
{
    int n = 0;
    for (const Gene& g : space.genes)
        for (const GeneLink& b : g.bindings())
            if (b.deformer == deformer) {
                ++n;
                break;
            }
    return n;
}

class Outliner : public ::testing::TestWithParam<const char*> {};

} // namespace

TEST_P(Outliner, ListsRenamesDeletesAndEditsAsUndoSteps)
{
    Document doc;
    const QString path = QString::fromUtf8(GetParam()).startsWith(QLatin1Char(':')) ? QString::fromUtf8(GetParam())
                                                                                     : test::sharedMotion(QString::fromUtf8(GetParam()));
    ASSERT_TRUE(doc.open(path).ok());
    DeformerOutliner outliner(&doc);
    const SearchSpace before = doc.space();
    ASSERT_GT(before.deformers.size(), 1u);
    ASSERT_EQ(outliner.tree()->topLevelItemCount(), int(before.deformers.size()));

    const int d = firstLattice(before);
    ASSERT_GE(d, 0);
    const auto& lattice = std::get<LatticeDeformer>(before.deformers[size_t(d)]);
    const QStringList row = DeformerOutliner::describe(doc, d);
    ASSERT_EQ(row.size(), 6);
    EXPECT_EQ(row[0], lattice.name);
    EXPECT_EQ(row[1], QStringLiteral("Lattice"));
    EXPECT_TRUE(row[2].contains(lattice.channels.front().ref.label())) << qPrintable(row[2]);
    EXPECT_EQ(row[3], QStringLiteral("frames %1–%2").arg(lattice.startFrame, 0, 'g', 6).arg(lattice.endFrame, 0, 'g', 6));
    EXPECT_EQ(row[4], QStringLiteral("%1 × %2").arg(lattice.columns).arg(lattice.rows));
    EXPECT_EQ(outliner.tree()->topLevelItem(d)->text(0), lattice.name);

    // Rename: a new name is one step; an empty or a taken name is refused and changes nothing.
    const int steps = doc.undoStack()->count();
    ASSERT_TRUE(doc.renameDeformer(d, QStringLiteral("  swing  ")).ok());
    EXPECT_EQ(deformerName(doc.space().deformers[size_t(d)]), QStringLiteral("swing"));
    EXPECT_EQ(outliner.tree()->topLevelItem(d)->text(0), QStringLiteral("swing"));
    EXPECT_FALSE(doc.renameDeformer(d, QStringLiteral(" ")).ok());
    const QString other = deformerName(before.deformers[size_t(d == 0 ? 1 : 0)]);
    EXPECT_FALSE(doc.renameDeformer(d, other).ok());
    EXPECT_EQ(doc.undoStack()->count(), steps + 1);
    doc.undoStack()->undo();
    EXPECT_EQ(deformerName(doc.space().deformers[size_t(d)]), lattice.name);

    // Window: inside the clip and ordered, else refused.
    const int last = doc.input().motion.frameCount() - 1;
    EXPECT_FALSE(doc.setLatticeWindow(d, 5.0, 5.0).ok());
    EXPECT_FALSE(doc.setLatticeWindow(d, 0.0, last + 1.0).ok());
    ASSERT_TRUE(doc.setLatticeWindow(d, 1.0, last - 1.0).ok());
    const auto& windowed = std::get<LatticeDeformer>(doc.space().deformers[size_t(d)]);
    EXPECT_EQ(windowed.startFrame, 1.0);
    EXPECT_EQ(windowed.endFrame, last - 1.0);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.space() == before);

    // Grid: refused while genes drive its points (the starter space binds them), allowed on a
    // lattice without genes, back at the identity.
    if (genesOn(before, d) > 0) {
        const Status refused = doc.setLatticeGrid(d, lattice.columns + 2, lattice.rows + 1);
        ASSERT_FALSE(refused.ok());
        EXPECT_TRUE(refused.error().message.contains(QStringLiteral("unbind them"))) << qPrintable(refused.error().message);
    }
    doc.addDeformer(LatticeDeformer::create(QStringLiteral("free"), lattice.channels, 0.0, last), QStringLiteral("Add lattice free"));
    const int free = int(doc.space().deformers.size()) - 1;
    EXPECT_EQ(outliner.tree()->topLevelItemCount(), free + 1);
    EXPECT_EQ(DeformerOutliner::describe(doc, free)[5], QStringLiteral("none"));
    ASSERT_TRUE(doc.setLatticeGrid(free, 7, 4).ok());
    const auto& regridded = std::get<LatticeDeformer>(doc.space().deformers[size_t(free)]);
    EXPECT_EQ(regridded.columns, 7);
    EXPECT_EQ(regridded.rows, 4);
    EXPECT_EQ(int(regridded.attributes.size()), regridded.attributeCount());

    // Delete takes the deformer's genes with it; undo brings both back.
    outliner.setCurrentDeformer(d);
    const int genes = int(doc.space().genes.size());
    outliner.removeCurrent();
    EXPECT_EQ(doc.space().deformers.size(), before.deformers.size()); // one added, one removed
    EXPECT_EQ(int(doc.space().genes.size()), genes - genesOn(before, d));
    EXPECT_EQ(outliner.tree()->topLevelItemCount(), int(before.deformers.size()));
    doc.undoStack()->undo(); // the delete
    doc.undoStack()->undo(); // the grid
    doc.undoStack()->undo(); // the added lattice
    EXPECT_TRUE(doc.space() == before);
    EXPECT_EQ(outliner.tree()->topLevelItemCount(), int(before.deformers.size()));
}

// Renaming in the list itself: the edited text becomes the deformer's name as one undo step.
TEST(Outliner, TypingANameInTheListRenames)
{
    Document doc;
    ASSERT_TRUE(doc.open(QStringLiteral(":/samples/walk.motionevo")).ok());
    DeformerOutliner outliner(&doc);
    const QString old = deformerName(doc.space().deformers[0]);
    QTreeWidgetItem* item = outliner.tree()->topLevelItem(0);
    item->setText(0, QStringLiteral("hips bob"));
    EXPECT_TRUE(QTest::qWaitFor([&] { return deformerName(doc.space().deformers[0]) == QStringLiteral("hips bob"); }, 2000));
    EXPECT_EQ(doc.undoStack()->undoText(), QStringLiteral("Rename %1 to hips bob").arg(old));
    doc.undoStack()->undo();
    EXPECT_EQ(outliner.tree()->topLevelItem(0)->text(0), old);
}

INSTANTIATE_TEST_SUITE_P(Clips, Outliner, ::testing::Values(":/samples/walk.motionevo", "cmu_02_01_walk.bvh", "khronos_fox.glb"),
                         [](const auto& info) {
                             std::string name = info.param;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c)))
                                     c = '_';
                             return name;
                         });
