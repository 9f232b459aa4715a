// Merging a sharded amplify run: three shards of 80 variants merge into exactly the manifest the
// unsharded run writes; a deleted and a truncated file are named with the shard to re-run; that
// shard re-run rewrites only the two files and the merge then gives the same manifest again.

#include "libevo/io/amplifymerge.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/sessionfile.h"
#include "tests/support/testdata.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace evo;

namespace {

QByteArray bytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void amplifyInto(const EvolutionSession& session, const QString& dir, int shard, int shards)
{
    AmplifyOptions options;
    options.count = 80;
    options.seed = 9;
    options.shardIndex = shard;
    options.shardCount = shards;
    AmplifyOutput output;
    output.outDir = dir;
    output.projectName = QStringLiteral("walk.motionevo");
    auto report = amplifyToFolder(session, options, output);
    ASSERT_TRUE(report.ok()) << qPrintable(report.error().toString());
}

} // namespace

TEST(AmplifyMerge, ShardsMergeIntoTheSingleRunsManifestAndDamageIsNamed)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok());
    auto session = openSession(project.value());
    ASSERT_TRUE(session.ok());
    QTemporaryDir single, sharded;
    amplifyInto(session.value(), single.path(), 1, 1);
    for (int i = 1; i <= 3; ++i)
        amplifyInto(session.value(), sharded.path(), i, 3);
    const QString manifest = QDir(sharded.path()).filePath(QStringLiteral("manifest.json"));
    EXPECT_FALSE(QFile::exists(manifest));

    auto merged = mergeShards(sharded.path());
    ASSERT_TRUE(merged.ok()) << qPrintable(merged.error().toString());
    EXPECT_TRUE(merged->ok());
    EXPECT_EQ(merged->shards, 3);
    EXPECT_EQ(merged->variants, 80);
    const QByteArray expected = bytes(QDir(single.path()).filePath(QStringLiteral("manifest.json")));
    ASSERT_FALSE(expected.isEmpty());
    EXPECT_EQ(bytes(manifest), expected);
    EXPECT_TRUE(expected.contains("\"sha256\""));

    // Damage: one file deleted (shard 1), one truncated (shard 3); shard 2 loses its manifest.
    const QString gone = QDir(sharded.path()).filePath(QStringLiteral("variant_05.bvh"));
    const QString cut = QDir(sharded.path()).filePath(QStringLiteral("variant_77.bvh"));
    const QString shard2 = QDir(sharded.path()).filePath(QStringLiteral("manifest.shard-2-of-3.json"));
    ASSERT_TRUE(QFile::remove(gone));
    ASSERT_TRUE(QFile::resize(cut, QFileInfo(cut).size() / 2));
    ASSERT_TRUE(QFile::rename(shard2, shard2 + QStringLiteral(".bak")));
    QFile::remove(manifest);
    auto refused = mergeShards(sharded.path());
    ASSERT_TRUE(refused.ok()) << qPrintable(refused.error().toString());
    ASSERT_EQ(refused->problems.size(), 3u);
    EXPECT_EQ(refused->problems[0].shard, 1);
    EXPECT_EQ(refused->problems[0].file, QStringLiteral("variant_05.bvh"));
    EXPECT_EQ(refused->problems[0].problem, QStringLiteral("missing"));
    EXPECT_EQ(refused->problems[1].shard, 2);
    EXPECT_EQ(refused->problems[1].file, QStringLiteral("manifest.shard-2-of-3.json"));
    EXPECT_EQ(refused->problems[2].shard, 3);
    EXPECT_EQ(refused->problems[2].file, QStringLiteral("variant_77.bvh"));
    EXPECT_TRUE(refused->problems[2].problem.startsWith(QStringLiteral("damaged"))) << qPrintable(refused->problems[2].problem);
    EXPECT_EQ(refused->rerun, (std::vector<int>{1, 2, 3}));
    EXPECT_FALSE(QFile::exists(manifest));

    // Re-running the tasks mends exactly the damage: an intact file is not rewritten.
    const QString intact = QDir(sharded.path()).filePath(QStringLiteral("variant_06.bvh"));
    const QDateTime before = QFileInfo(intact).lastModified();
    for (int i : refused->rerun)
        amplifyInto(session.value(), sharded.path(), i, 3);
    EXPECT_EQ(QFileInfo(intact).lastModified(), before);
    auto again = mergeShards(sharded.path());
    ASSERT_TRUE(again.ok());
    EXPECT_TRUE(again->ok());
    EXPECT_EQ(bytes(manifest), expected);
    for (const QString& name : QDir(single.path()).entryList({QStringLiteral("variant_*")}))
        EXPECT_EQ(bytes(QDir(sharded.path()).filePath(name)), bytes(QDir(single.path()).filePath(name))) << qPrintable(name);
}

TEST(AmplifyMerge, NothingToMergeAndMixedRunsAreErrors)
{
    QTemporaryDir empty;
    auto none = mergeShards(empty.path());
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(none.error().message.contains(QStringLiteral("no shard manifest"))) << qPrintable(none.error().message);

    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok());
    auto session = openSession(project.value());
    ASSERT_TRUE(session.ok());
    QTemporaryDir dir;
    amplifyInto(session.value(), dir.path(), 1, 2);
    AmplifyOptions other;
    other.count = 80;
    other.seed = 10; // another run
    other.shardIndex = 2;
    other.shardCount = 2;
    AmplifyOutput output;
    output.outDir = dir.path();
    output.projectName = QStringLiteral("walk.motionevo");
    ASSERT_TRUE(amplifyToFolder(session.value(), other, output).ok());
    auto mixed = mergeShards(dir.path());
    ASSERT_FALSE(mixed.ok());
    EXPECT_TRUE(mixed.error().message.contains(QStringLiteral("\"seed\" differ"))) << qPrintable(mixed.error().message);
}
