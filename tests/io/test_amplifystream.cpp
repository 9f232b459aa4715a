// The streamed manifest (issue 16, flat memory): JsonArrayWriter writes QJsonDocument's indented
// bytes an element at a time, readJsonArray reads them back an element at a time; on real amplify
// runs the manifest file is byte for byte the one QJsonDocument makes of the whole run; a
// cancelled run leaves the previous manifest; a damaged shard manifest is named by merge.

#include "libevo/io/amplifyfolder.h"
#include "libevo/io/amplifymerge.h"
#include "libevo/io/jsonstream.h"
#include "libevo/io/sessionfile.h"
#include "tests/support/testdata.h"

#include <QBuffer>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace evo;

namespace {

QByteArray bytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray streamed(const QJsonObject& head, const std::vector<QJsonObject>& elements)
{
    QByteArray out;
    QBuffer buffer(&out);
    buffer.open(QIODevice::WriteOnly);
    JsonArrayWriter writer(buffer, head, QStringLiteral("variants"), QStringLiteral("test.json"));
    EXPECT_TRUE(writer.begin().ok());
    for (const QJsonObject& e : elements)
        EXPECT_TRUE(writer.append(e).ok());
    EXPECT_TRUE(writer.finish().ok());
    return out;
}

QByteArray whole(QJsonObject head, const std::vector<QJsonObject>& elements)
{
    QJsonArray array;
    for (const QJsonObject& e : elements)
        array.append(e);
    head[QStringLiteral("variants")] = array;
    return QJsonDocument(head).toJson(QJsonDocument::Indented);
}

// Objects with what Qt's writer treats specially: empty containers, escapes, non-ASCII text,
// doubles that need all their digits, 64-bit integers, nulls, deep nesting.
QJsonObject awkward(int k)
{
    return QJsonObject{{QStringLiteral("file"), QStringLiteral("variant_%1.bvh").arg(k)},
                       {QStringLiteral("empty"), QJsonObject()},
                       {QStringLiteral("none"), QJsonArray()},
                       {QStringLiteral("text"), QStringLiteral("quote \" backslash \\ newline \n tab \t é ✓ \x01")},
                       {QStringLiteral("numbers"), QJsonArray{0.1, -0.0, 1e300, 5e-324, 1.0 / 3.0, qint64(1) << 53, -k}},
                       {QStringLiteral("deep"),
                        QJsonObject{{QStringLiteral("a"), QJsonArray{QJsonArray{QJsonObject{{QStringLiteral("b"), QJsonValue::Null}}}}}}},
                       {QStringLiteral("flags"), QJsonArray{true, false}}};
}

Result<QByteArray> readBack(const QByteArray& text, std::vector<QJsonObject>& elements)
{
    QBuffer buffer;
    buffer.setData(text);
    buffer.open(QIODevice::ReadOnly);
    return readJsonArray(buffer, "variants", QStringLiteral("test.json"), [&](const QByteArray& e) -> Status {
        elements.push_back(QJsonDocument::fromJson(e).object());
        return Ok{};
    });
}

EvolutionSession sampleSession()
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    EXPECT_TRUE(project.ok());
    auto session = openSession(project.value());
    EXPECT_TRUE(session.ok());
    return std::move(session.value());
}

} // namespace

TEST(AmplifyStream, WriterGivesQJsonDocumentsBytes)
{
    // Keys before and after "variants" (Qt sorts them), no elements, one, many.
    const QJsonObject head{{QStringLiteral("aardvark"), 1},
                           {QStringLiteral("zebra"), QJsonObject{{QStringLiteral("variants"), QJsonArray{1}}}},
                           {QStringLiteral("text"), QStringLiteral("v\n")},
                           {QStringLiteral("empty"), QJsonArray()}};
    for (int n : {0, 1, 3, 40}) {
        std::vector<QJsonObject> elements;
        for (int k = 0; k < n; ++k)
            elements.push_back(awkward(k));
        EXPECT_EQ(streamed(head, elements), whole(head, elements)) << n << " elements";
        EXPECT_EQ(streamed(QJsonObject(), elements), whole(QJsonObject(), elements)) << n << " elements, no head";
    }
    EXPECT_EQ(JsonArrayWriter::elementText(QJsonObject()), QByteArray("        {\n        }"));
}

TEST(AmplifyStream, ReaderGivesBackTheElementsAndTheRest)
{
    const QJsonObject head{{QStringLiteral("aardvark"), QStringLiteral("[{\"variants\": [")},
                           {QStringLiteral("zebra"), QJsonObject{{QStringLiteral("variants"), QJsonArray{1, 2}}}}};
    std::vector<QJsonObject> elements;
    for (int k = 0; k < 30; ++k)
        elements.push_back(awkward(k));
    QJsonObject big = awkward(99); // one element longer than a read (64 KiB)
    big[QStringLiteral("long")] = QString(100000, QLatin1Char('x'));
    elements.push_back(big);
    for (const QByteArray& text :
         {whole(head, elements),
          QJsonDocument(QJsonObject{{QStringLiteral("variants"), QJsonArray{elements[0], elements[1]}}}).toJson(QJsonDocument::Compact)}) {
        std::vector<QJsonObject> read;
        auto rest = readBack(text, read);
        ASSERT_TRUE(rest.ok()) << qPrintable(rest.error().toString());
        QJsonObject expected = QJsonDocument::fromJson(text).object();
        EXPECT_EQ(read.size(), size_t(expected[QStringLiteral("variants")].toArray().size()));
        for (size_t k = 0; k < read.size(); ++k)
            EXPECT_EQ(read[k], expected[QStringLiteral("variants")][qsizetype(k)].toObject()) << k;
        expected[QStringLiteral("variants")] = QJsonArray();
        EXPECT_EQ(QJsonDocument::fromJson(rest.value()).object(), expected);
    }
}

TEST(AmplifyStream, ReaderRefusesBrokenText)
{
    const QByteArray good = whole(QJsonObject{{QStringLiteral("a"), 1}}, {awkward(0), awkward(1)});
    for (const QByteArray& text : {good.left(good.size() / 2), good.left(good.indexOf("},") + 1), // cut inside, after an element
                                   QByteArray(R"({"variants": [{"a": 1} {"b": 2}]})"),            // no comma
                                   QByteArray(R"({"variants": [{"a": 1},]})"),                    // a comma too many
                                   QByteArray(R"({"variants": [{"a": 1}, 2]})"),                  // not an object
                                   QByteArray(R"({"variants": [{"a": "}]})")}) {                  // ends in a string
        std::vector<QJsonObject> read;
        auto rest = readBack(text, read);
        ASSERT_FALSE(rest.ok()) << text.constData();
        EXPECT_EQ(rest.error().file, QStringLiteral("test.json"));
        EXPECT_TRUE(rest.error().message.contains(QStringLiteral(" at byte "))) << qPrintable(rest.error().message);
    }
}

// Real runs: the file amplifyToFolder streams equals amplifyManifest's QJsonDocument of the same
// run (its variants kept, the files' hashes computed here): timing with loops checked, contacts,
// dispersion, a shard, an empty shard.
TEST(AmplifyStream, StreamedManifestIsTheQJsonDocumentOfTheRun)
{
    const EvolutionSession session = sampleSession();
    QTemporaryDir dir;
    struct Case {
        int count, shard, shards;
        TimingVariety timing;
        QStringList filters;
    };
    const std::vector<Case> cases{{60, 1, 1, {0.5, 0.8, 1.25}, {QStringLiteral("balance"), QStringLiteral("dispersion")}},
                                  {80, 2, 3, {}, {QStringLiteral("balance"), QStringLiteral("collision")}},
                                  {30, 1, 4, {}, {}}}; // 2 blocks over 4 shards: shard 1 is empty
    int run = 0;
    for (const Case& c : cases) {
        AmplifyOptions options;
        options.count = c.count;
        options.seed = 21;
        options.shardIndex = c.shard;
        options.shardCount = c.shards;
        options.timing = c.timing;
        options.enabledFilters = c.filters;
        AmplifyOutput output;
        output.outDir = dir.filePath(QString::number(run++));
        output.projectName = QStringLiteral("walk.motionevo");
        output.keepVariants = true;
        auto report = amplifyToFolder(session, options, output);
        ASSERT_TRUE(report.ok()) << qPrintable(report.error().toString());
        ASSERT_EQ(report->variants.size(), size_t(report->endVariant - report->firstVariant));
        std::vector<QByteArray> hashes;
        for (const AmplifiedVariant& v : report->variants)
            hashes.push_back(
                QCryptographicHash::hash(bytes(QDir(output.outDir).filePath(variantFileName(v.index, c.count, QStringLiteral("bvh")))),
                                         QCryptographicHash::Sha256)
                    .toHex());
        const QByteArray file = bytes(QDir(output.outDir).filePath(manifestFileName(c.shard, c.shards)));
        EXPECT_EQ(file, amplifyManifest(report.value(), options, output, nullptr, nullptr, &hashes)) << "case " << run;
        EXPECT_EQ(file.count("\"sha256\""), qsizetype(hashes.size()));
        if (c.timing.maxOffset > 0.0)
            EXPECT_TRUE(file.contains("\"loops\"") && file.contains("\"contacts\""));
    }
}

TEST(AmplifyStream, ACancelledRunLeavesThePreviousManifestAndNoTemporaryFile)
{
    const EvolutionSession session = sampleSession();
    QTemporaryDir dir;
    AmplifyOptions options;
    options.count = 400;
    options.seed = 5;
    AmplifyOutput output;
    output.outDir = dir.path();
    output.projectName = QStringLiteral("walk.motionevo");
    ASSERT_TRUE(amplifyToFolder(session, options, output).ok());
    const QString manifest = dir.filePath(QStringLiteral("manifest.json"));
    const QByteArray before = bytes(manifest);
    ASSERT_FALSE(before.isEmpty());

    options.seed = 6; // another run over the folder, cancelled after its first blocks
    std::atomic<bool> cancel{false};
    BreedControl control;
    control.cancel = &cancel;
    int reports = 0;
    std::mutex lock;
    control.progress = [&](int, int) {
        const std::lock_guard guard(lock);
        if (++reports == 3)
            cancel = true;
    };
    auto cancelled = amplifyToFolder(session, options, output, control);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.error().message, QStringLiteral("cancelled"));
    EXPECT_EQ(bytes(manifest), before);
    EXPECT_EQ(QDir(dir.path()).entryList({QStringLiteral("*manifest*")}, QDir::Files | QDir::Hidden),
              QStringList{QStringLiteral("manifest.json")});
}

TEST(AmplifyStream, MergeNamesATruncatedShardManifestAndWritesNothing)
{
    const EvolutionSession session = sampleSession();
    QTemporaryDir dir;
    for (int i = 1; i <= 2; ++i) {
        AmplifyOptions options;
        options.count = 80;
        options.seed = 3;
        options.shardIndex = i;
        options.shardCount = 2;
        AmplifyOutput output;
        output.outDir = dir.path();
        output.projectName = QStringLiteral("walk.motionevo");
        ASSERT_TRUE(amplifyToFolder(session, options, output).ok());
    }
    const QString shard2 = dir.filePath(manifestFileName(2, 2));
    const QByteArray text = bytes(shard2);
    ASSERT_TRUE(QFile::resize(shard2, text.size() - 200)); // inside its last variant
    auto merged = mergeShards(dir.path());
    ASSERT_TRUE(merged.ok()) << qPrintable(merged.error().toString());
    ASSERT_EQ(merged->problems.size(), 1u);
    EXPECT_EQ(merged->problems[0].shard, 2);
    EXPECT_EQ(merged->problems[0].file, manifestFileName(2, 2));
    EXPECT_TRUE(merged->problems[0].problem.startsWith(QStringLiteral("damaged manifest (the text ends early at byte ")))
        << qPrintable(merged->problems[0].problem);
    EXPECT_EQ(merged->rerun, std::vector<int>{2});
    EXPECT_EQ(QDir(dir.path()).entryList({QStringLiteral("manifest.json*")}, QDir::Files | QDir::Hidden), QStringList());
}
