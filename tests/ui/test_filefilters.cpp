// The file dialogs' filter lists (ui/filefilters.cpp): what the Open, Import / New from Motion
// and Export Skeleton dialogs offer, exactly, and that it is the format registry's.

#include "libevo/io/motionformat.h"
#include "tests/support/testdata.h"
#include "ui/filefilters.h"

#include <gtest/gtest.h>

using namespace evo;

TEST(FileFilters, TheDialogsOfferTheRegistrysFormats)
{
    const QString motions = QStringLiteral("Motion files (*.bvh *.fbx *.glb *.gltf *.dae);;BVH (*.bvh);;FBX (*.fbx);;"
                                           "glTF 2.0 binary (*.glb);;glTF 2.0 (*.gltf);;Collada (*.dae)");
    EXPECT_EQ(motionFileFilters(), motions);
    EXPECT_EQ(skeletonFileFilters(), motions + QStringLiteral(";;All files (*)"));
    EXPECT_EQ(openFileFilters(),
              QStringLiteral("MotionEvo projects and motions (*.motionevo *.bvh *.fbx *.glb *.gltf *.dae);;"
                             "MotionEvo projects (*.motionevo);;")
                  + motions + QStringLiteral(";;All files (*)"));
    // The motion part is the registry's, so a new format shows up with no edit here.
    EXPECT_EQ(motionFileFilters(), readableFormatFilters().join(QStringLiteral(";;")));
}
