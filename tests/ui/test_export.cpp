// Exporting from the population view: file names from the pattern, never replacing a file
// without being told to, cancelling between files.

#include "ui/exportjob.h"
#include "tests/support/testdata.h"

#include <QApplication>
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
    EXPECT_EQ(exportFileName(QStringLiteral("{project} {name}"), QStringLiteral("walk"), entry, QStringLiteral("glb")),
              QStringLiteral("walk Proud_ v2_final_.glb"));
    EXPECT_EQ(exportFileName(QStringLiteral("{project}_{generation}"), QStringLiteral("walk"), entry, QStringLiteral("bvh")),
              QStringLiteral("walk_library.bvh"));
    // Nothing hidden, nothing empty, no way out of the folder.
    EXPECT_EQ(exportFileName(QStringLiteral("../{name}"), QString(), entry, QStringLiteral("bvh")),
              QStringLiteral("_Proud_ v2_final_.bvh"));
    EXPECT_EQ(exportFileName(QString(), QString(), ind, QStringLiteral("bvh")), QStringLiteral("motion.bvh"));

    // A pattern that names several items alike: numbered, case-insensitively unique.
    std::vector<ExportItem> items(3, ind);
    EXPECT_EQ(exportFileNames(QStringLiteral("Walk"), QString(), items, QStringLiteral("bvh")),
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
    ExportPlan plan = planExport(items, request, QStringLiteral("walk"));
    ASSERT_EQ(plan.paths.size(), 2);
    EXPECT_TRUE(plan.existing.isEmpty());
    ExportOutcome first = runExport(plan, false);
    EXPECT_EQ(first.written, 2);
    EXPECT_TRUE(first.errors.isEmpty()) << first.errors.join('\n').toStdString();
    const Clip back = test::loadOrFail(plan.paths[1]).clip;
    EXPECT_EQ(back.motion, walk.motion); // the BVH writer's numbers read back bit for bit
    EXPECT_EQ(test::maxPositionDifference(back, walk), 0.0);
    const QByteArray before = test::fileContents(plan.paths[0]);

    // Again, with a different motion: the plan sees both files; without overwrite they stay.
    std::vector<ExportItem> again{individual(faster, 0, 0), individual(faster, 0, 1)};
    ExportPlan second = planExport(again, request, QStringLiteral("walk"));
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
    const ExportPlan plan = planExport(items, request, QStringLiteral("walk"));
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

TEST(Export, AnUnwritableFolderIsReported)
{
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    QTemporaryDir dir;
    QFile blocker(dir.filePath(QStringLiteral("file")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    ExportRequest request;
    request.folder = dir.filePath(QStringLiteral("file/sub")); // a file where a folder should be
    const ExportPlan plan = planExport({individual(walk, 0, 0)}, request, QStringLiteral("walk"));
    const ExportOutcome outcome = runExport(plan, false);
    EXPECT_EQ(outcome.written, 0);
    ASSERT_EQ(outcome.errors.size(), 1);
    EXPECT_TRUE(outcome.errors[0].endsWith(QStringLiteral(": cannot create the folder"))) << outcome.errors[0].toStdString();
}

int main(int argc, char** argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionEvoTests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
