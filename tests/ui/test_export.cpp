// Exporting from the population view: file names from the pattern, never replacing a file
// without being told to, cancelling between files.

#include "libevo/io/motionformat.h"
#include "libevo/motion/bodyroles.h"
#include "tests/support/testdata.h"
#include "ui/exportjob.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace evo;

namespace {

ExportItem individual(const Clip& clip, int generation, int index)
{
    ExportItem item;
    item.generation = generation;
    item.index = index;
    item.clip = clip;
    return item;
}

} // namespace

TEST(Export, FileNamesFollowThePattern)
{
    ExportItem ind;
    ind.generation = 3;
    ind.index = 7;
    EXPECT_EQ(exportFileName(QStringLiteral("{project}_g{generation}_{index}"), QStringLiteral("walk"), ind, QStringLiteral("fbx")),
              QStringLiteral("walk_g3_7.fbx"));
    EXPECT_EQ(exportFileName(QStringLiteral("{name}"), QStringLiteral("walk"), ind, QStringLiteral("bvh")), QStringLiteral("g3-7.bvh"));
    ExportItem entry;
    entry.name = QStringLiteral("Proud: v2/final?");
    entry.index = 1;
    // Spaces become '_' too, unless kept.
    EXPECT_EQ(exportFileName(QStringLiteral("{project} {name}"), QStringLiteral("walk"), entry, QStringLiteral("glb")),
              QStringLiteral("walk_Proud__v2_final_.glb"));
    EXPECT_EQ(exportFileName(QStringLiteral("{project} {name}"), QStringLiteral("walk"), entry, QStringLiteral("glb"), true),
              QStringLiteral("walk Proud_ v2_final_.glb"));
    EXPECT_EQ(exportFileName(QStringLiteral("  {name}\t"), QString(), entry, QStringLiteral("bvh")),
              QStringLiteral("Proud__v2_final_.bvh")); // trimmed first: no '_' for the outer spaces
    EXPECT_EQ(exportFileName(QStringLiteral("{project}_{generation}"), QStringLiteral("walk"), entry, QStringLiteral("bvh")),
              QStringLiteral("walk_library.bvh"));
    // Nothing hidden, nothing empty, no way out of the folder.
    EXPECT_EQ(exportFileName(QStringLiteral("../{name}"), QString(), entry, QStringLiteral("bvh")),
              QStringLiteral("_Proud__v2_final_.bvh"));
    EXPECT_EQ(exportFileName(QString(), QString(), ind, QStringLiteral("bvh")), QStringLiteral("motion.bvh"));

    // A pattern that names several items alike: numbered, case-insensitively unique.
    std::vector<ExportItem> items(3, ind);
    EXPECT_EQ(exportFileNames(QStringLiteral("Walk"), QString(), items, QStringLiteral("bvh")),
              (QStringList{QStringLiteral("Walk.bvh"), QStringLiteral("Walk_2.bvh"), QStringLiteral("Walk_3.bvh")}));
    EXPECT_EQ(exportFileNames(QStringLiteral("Walk"), QString(), items, QStringLiteral("bvh"), true),
              (QStringList{QStringLiteral("Walk.bvh"), QStringLiteral("Walk 2.bvh"), QStringLiteral("Walk 3.bvh")}));
}

TEST(Export, ExistingFilesAreKeptUnlessOverwriting)
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    Clip faster = walk;
    faster.motion = Motion(walk.motion.channelCount(), walk.motion.frameTime() / 2,
                           std::vector<double>(walk.motion.values().begin(), walk.motion.values().end()));
    QTemporaryDir dir;
    ExportRequest request;
    request.folder = dir.filePath(QStringLiteral("out")); // created by the export
    request.pattern = QStringLiteral("{project}_{index}");
    std::vector<ExportItem> items{individual(walk, 0, 0), individual(walk, 0, 1)};
    ExportPlan plan = planExport(items, request, QStringLiteral("walk"), walk).value();
    ASSERT_EQ(plan.paths.size(), 2);
    EXPECT_TRUE(plan.existing.isEmpty());
    ExportOutcome first = runExport(plan, false);
    EXPECT_EQ(first.written, 2);
    EXPECT_TRUE(first.errors.isEmpty()) << first.errors.join(QLatin1Char('\n')).toStdString();
    const Clip back = test::loadOrFail(plan.paths[1]).clip;
    EXPECT_EQ(back.motion, walk.motion); // the BVH writer's numbers read back bit for bit
    EXPECT_EQ(test::maxPositionDifference(back, walk), 0.0);
    const QByteArray before = test::fileContents(plan.paths[0]);

    // Again, with a different motion: the plan sees both files; without overwrite they stay.
    std::vector<ExportItem> again{individual(faster, 0, 0), individual(faster, 0, 1)};
    ExportPlan second = planExport(again, request, QStringLiteral("walk"), walk).value();
    EXPECT_EQ(second.existing, second.paths);
    ExportOutcome kept = runExport(second, false);
    EXPECT_EQ(kept.written, 0);
    EXPECT_EQ(kept.skipped, 2);
    EXPECT_EQ(test::fileContents(plan.paths[0]), before);
    ExportOutcome replaced = runExport(second, true);
    EXPECT_EQ(replaced.written, 2);
    EXPECT_NEAR(test::loadOrFail(plan.paths[0]).clip.motion.frameTime(), walk.motion.frameTime() / 2, 1e-9);
}

TEST(Export, CancelStopsBetweenFiles)
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    QTemporaryDir dir;
    ExportRequest request;
    request.folder = dir.path();
    request.pattern = QStringLiteral("{index}");
    std::vector<ExportItem> items;
    for (int i = 0; i < 5; ++i)
        items.push_back(individual(walk, 1, i));
    const ExportPlan plan = planExport(items, request, QStringLiteral("walk"), walk).value();
    std::atomic<bool> cancel{false};
    int calls = 0;
    const ExportOutcome outcome = runExport(plan, false, &cancel, [&](int done, int total) {
        ++calls;
        EXPECT_EQ(total, 5);
        if (done == 2)
            cancel.store(true);
    });
    EXPECT_TRUE(outcome.cancelled);
    EXPECT_EQ(outcome.written, 2);
    EXPECT_EQ(calls, 2);
    EXPECT_TRUE(QFile::exists(plan.paths[1]));
    EXPECT_FALSE(QFile::exists(plan.paths[2]));
}

// An engine profile: every file written in the engine's units and axes, planned once on the
// input (the CMU walk, 25 units tall and without units, arrives 1.75 m tall in metres, Z up for
// Blender); an unknown profile is refused before anything is written.
TEST(Export, AnEngineProfileWritesEveryFileInItsUnitsAndAxes)
{
    const Clip walk = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    QTemporaryDir dir;
    ExportRequest request;
    request.folder = dir.path();
    request.pattern = QStringLiteral("{index}");
    request.extension = QStringLiteral("bvh");
    request.profile = QStringLiteral("blender");
    auto plan = planExport({individual(walk, 0, 0), individual(walk, 0, 1)}, request, QStringLiteral("walk"), walk);
    ASSERT_TRUE(plan.ok()) << qPrintable(plan.error().message);
    ASSERT_TRUE(plan->profile.has_value());
    EXPECT_NEAR(plan->profile->size.heightMetres, 1.75, 1e-9);
    const ExportOutcome outcome = runExport(plan.value(), false);
    EXPECT_EQ(outcome.written, 2);
    ASSERT_TRUE(outcome.errors.isEmpty()) << outcome.errors.join(QLatin1Char('\n')).toStdString();
    const Clip written = test::loadOrFail(plan->paths[0]).clip;
    const BodyRoles roles = findBodyRoles(written);
    EXPECT_EQ(roles.up.name(), QStringLiteral("+Z"));
    EXPECT_NEAR(roles.height, 1.75, 0.02); // metres (what the body finder measures, as the plan did)
    request.profile = QStringLiteral("godot");
    auto refused = planExport({individual(walk, 0, 0)}, request, QStringLiteral("walk"), walk);
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().message.contains(QStringLiteral("godot")));
}

// A target skeleton: every file is the motion on that skeleton (the CMU walk on MakeHuman's Z-up
// rig: its joints, each limb pointing as the walk's, its feet held at the walk's contacts);
// a skeleton the motion cannot go onto is refused before anything is written, naming the file.
TEST(Export, ATargetSkeletonWritesEveryFileOnIt)
{
    const Clip walk = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))).clip;
    const Clip makehuman = test::loadOrFail(test::sharedMotion(QStringLiteral("makehuman_walk1.bvh"))).clip;
    QTemporaryDir dir;
    ExportRequest request;
    request.folder = dir.path();
    request.pattern = QStringLiteral("{index}");
    request.extension = QStringLiteral("bvh");
    request.targetSkeleton = test::sharedMotion(QStringLiteral("makehuman_walk1.bvh"));
    auto plan = planExport({individual(walk, 0, 0), individual(walk, 0, 1)}, request, QStringLiteral("walk"), walk);
    ASSERT_TRUE(plan.ok()) << qPrintable(plan.error().message);
    ASSERT_TRUE(plan->retargeter.has_value());
    const ExportOutcome outcome = runExport(plan.value(), false);
    EXPECT_EQ(outcome.written, 2);
    const Clip written = test::loadOrFail(plan->paths[1]).clip;
    EXPECT_EQ(written.skeleton.jointCount(), makehuman.skeleton.jointCount());
    EXPECT_EQ(written.motion.frameCount(), walk.motion.frameCount());
    // Arms as the walk's (to the file's 6 decimals); legs within a degree, bent to hold the feet
    // at the walk's contacts.
    for (const LimbAngle& limb : limbAngles(walk, written, plan->retargeter->map()))
        EXPECT_LT(limb.meanDegrees, limb.limb.contains(QStringLiteral("arm")) ? 0.05 : 1.0) << qPrintable(limb.limb);
    request.targetSkeleton = test::sharedMotion(QStringLiteral("khronos_fox.glb"));
    auto refused = planExport({individual(walk, 0, 0)}, request, QStringLiteral("walk"), walk);
    ASSERT_FALSE(refused.ok());
    EXPECT_TRUE(refused.error().message.contains(QStringLiteral("quadruped"))) << qPrintable(refused.error().message);
    EXPECT_TRUE(refused.error().file.endsWith(QStringLiteral("khronos_fox.glb")));
}

TEST(Export, AnUnwritableFolderIsReported)
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    QTemporaryDir dir;
    QFile blocker(dir.filePath(QStringLiteral("file")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    ExportRequest request;
    request.folder = dir.filePath(QStringLiteral("file/sub")); // a file where a folder should be
    const ExportPlan plan = planExport({individual(walk, 0, 0)}, request, QStringLiteral("walk"), walk).value();
    const ExportOutcome outcome = runExport(plan, false);
    EXPECT_EQ(outcome.written, 0);
    ASSERT_EQ(outcome.errors.size(), 1);
    EXPECT_TRUE(outcome.errors[0].endsWith(QStringLiteral(": cannot create the folder"))) << outcome.errors[0].toStdString();
}

// The Format list is the registry's writable formats, in its order, each shown by its
// description with its key as the value "export/format" remembers; a key stored by an earlier
// version ("gltf") is chosen again, an unknown one falls back to BVH.
TEST(Export, TheFormatListIsTheRegistrysWritableFormats)
{
    QSettings().remove(QStringLiteral("export"));
    const QStringList descriptions{QStringLiteral("BVH — same skeleton and channels as the input"),
                                   QStringLiteral("FBX 7.4 binary — Maya, MotionBuilder, Blender, Unreal, Unity"),
                                   QStringLiteral("glTF 2.0 binary (.glb) — game engines, the web"),
                                   QStringLiteral("glTF 2.0 (.gltf, one file)"),
                                   QStringLiteral("Collada 1.4 (.dae) — Blender, older tools")};
    {
        ExportDialog dialog(1, 0, 0, QStringLiteral("walk"));
        auto* format = dialog.findChild<QComboBox*>();
        ASSERT_NE(format, nullptr);
        QStringList texts, keys;
        for (int i = 0; i < format->count(); ++i) {
            texts << format->itemText(i);
            keys << format->itemData(i).toString();
        }
        EXPECT_EQ(texts, descriptions);
        EXPECT_EQ(keys, writableFormatKeys());
        EXPECT_EQ(dialog.request().extension, QStringLiteral("bvh"));
    }
    QSettings().setValue(QStringLiteral("export/format"), QStringLiteral("gltf"));
    {
        ExportDialog dialog(1, 0, 0, QStringLiteral("walk"));
        EXPECT_EQ(dialog.request().extension, QStringLiteral("gltf"));
        EXPECT_EQ(dialog.findChild<QComboBox*>()->currentText(), descriptions[3]);
    }
    QSettings().setValue(QStringLiteral("export/format"), QStringLiteral("obj"));
    EXPECT_EQ(ExportDialog(1, 0, 0, QStringLiteral("walk")).request().extension, QStringLiteral("bvh"));
    QSettings().remove(QStringLiteral("export"));
}

// The dialog's preview names the real first file of the chosen source, and the "Keep spaces"
// choice is remembered.
TEST(Export, TheDialogPreviewsTheRealFirstFileName)
{
    QSettings().remove(QStringLiteral("export"));
    auto firstItem = [](ExportRequest::Source source) {
        ExportItem item;
        if (source == ExportRequest::Source::Library) {
            item.name = QStringLiteral("Proud walk");
            item.index = 0;
        } else {
            item.generation = 8;
            item.index = source == ExportRequest::Source::Selection ? 4 : 0;
            item.name = QStringLiteral("g8-%1").arg(item.index);
        }
        return item;
    };
    auto radio = [](QDialog& dialog, const QString& start) -> QRadioButton* {
        for (QRadioButton* b : dialog.findChildren<QRadioButton*>())
            if (b->text().startsWith(start))
                return b;
        return nullptr;
    };
    {
        ExportDialog dialog(2, 3, 25, QStringLiteral("walk"), firstItem);
        auto* format = dialog.findChild<QComboBox*>();
        ASSERT_NE(format, nullptr);
        format->setCurrentIndex(format->findData(QStringLiteral("fbx")));
        // The selection is chosen first: its first individual is #4.
        EXPECT_EQ(dialog.preview(), QStringLiteral("First file: walk_g8_4.fbx (and 1 more)"));
        radio(dialog, QStringLiteral("The whole generation"))->setChecked(true);
        EXPECT_EQ(dialog.preview(), QStringLiteral("First file: walk_g8_0.fbx (and 24 more)"));
        auto* pattern = dialog.findChild<QLineEdit*>(QStringLiteral("pattern"));
        pattern->setText(QStringLiteral("{name}"));
        radio(dialog, QStringLiteral("The library"))->setChecked(true);
        EXPECT_EQ(dialog.preview(), QStringLiteral("First file: Proud_walk.fbx (and 2 more)"));
        auto* keep = dialog.findChild<QCheckBox*>();
        ASSERT_NE(keep, nullptr);
        EXPECT_EQ(keep->text(), QStringLiteral("Keep spaces"));
        keep->setChecked(true);
        EXPECT_EQ(dialog.preview(), QStringLiteral("First file: Proud walk.fbx (and 2 more)"));
        EXPECT_TRUE(dialog.request().keepSpaces);
        EXPECT_EQ(dialog.request().source, ExportRequest::Source::Library);
        auto* target = dialog.findChild<QLineEdit*>(QStringLiteral("targetSkeleton"));
        ASSERT_NE(target, nullptr);
        EXPECT_EQ(dialog.request().targetSkeleton, QString()); // the input's own skeleton by default
        target->setText(QStringLiteral(" /rigs/hero.fbx "));
        EXPECT_EQ(dialog.request().targetSkeleton, QStringLiteral("/rigs/hero.fbx"));
        dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        EXPECT_EQ(dialog.result(), QDialog::Accepted);
    }
    // Remembered: the next dialog keeps spaces, with the last pattern and format.
    ExportDialog again(0, 1, 0, QStringLiteral("walk"), firstItem);
    EXPECT_TRUE(again.request().keepSpaces);
    EXPECT_EQ(again.request().extension, QStringLiteral("fbx"));
    EXPECT_EQ(again.request().targetSkeleton, QStringLiteral("/rigs/hero.fbx"));
    EXPECT_EQ(again.preview(), QStringLiteral("File: Proud walk.fbx"));
    // And a plan made from the request keeps them in its paths.
    ExportRequest request = again.request();
    request.folder = QStringLiteral("/tmp/out");
    request.targetSkeleton.clear();
    ExportItem entry = firstItem(ExportRequest::Source::Library);
    EXPECT_EQ(planExport({entry}, request, QStringLiteral("walk"), entry.clip).value().paths, QStringList{QStringLiteral("/tmp/out/Proud walk.fbx")});
    request.keepSpaces = false;
    EXPECT_EQ(planExport({entry}, request, QStringLiteral("walk"), entry.clip).value().paths, QStringList{QStringLiteral("/tmp/out/Proud_walk.fbx")});
    QSettings().remove(QStringLiteral("export"));
}
