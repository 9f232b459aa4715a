// Crowd amplification on the bundled sample project: the files and their manifest, scores
// that re-evaluating the written files reproduces, determinism, sharding, library parents,
// best-effort marking, timing variety, and the errors.

#include "libevo/deform/loop.h"
#include "libevo/deform/starterspace.h"
#include "libevo/evolve/amplify.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/sessionfile.h"
#include "libevo/motion/bodyparts.h"
#include "tests/support/testdata.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace evo;

namespace {

Project sampleProject()
{
    auto p = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    EXPECT_TRUE(p.ok()) << qPrintable(p.error().toString());
    return p.ok() ? p.value() : Project{};
}

EvolutionSession sampleSession()
{
    auto s = openSession(sampleProject());
    EXPECT_TRUE(s.ok()) << qPrintable(s.error().toString());
    return std::move(s.value());
}

QByteArray bytes(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << qPrintable(path);
    return f.readAll();
}

QJsonObject manifest(const QString& path)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes(path), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << qPrintable(error.errorString());
    return doc.object();
}

// Runs amplifyToFolder into `dir` and expects success.
AmplifyReport run(const EvolutionSession& session, const AmplifyOptions& options, const QString& dir,
                  const QString& format = QStringLiteral("bvh"), const BreedControl& control = {})
{
    AmplifyOutput output;
    output.outDir = dir;
    output.format = format;
    output.projectName = QStringLiteral("walk.motionevo");
    output.keepVariants = true;
    auto report = amplifyToFolder(session, options, output, control);
    EXPECT_TRUE(report.ok()) << qPrintable(report.error().toString());
    return report.ok() ? std::move(report.value()) : AmplifyReport{};
}

AmplifyOptions options(int count, std::uint64_t seed, QStringList filters = {QStringLiteral("balance"), QStringLiteral("collision")})
{
    AmplifyOptions o;
    o.count = count;
    o.seed = seed;
    o.enabledFilters = filters;
    return o;
}

QStringList variantFiles(const QString& dir)
{
    return QDir(dir).entryList({QStringLiteral("variant_*")}, QDir::Files, QDir::Name);
}

bool nearRelative(double a, double b, double relative)
{
    return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

} // namespace

TEST(Amplify, WritesCountFilesNamedByNumberAndAManifest)
{
    QTemporaryDir dir;
    const AmplifyReport report = run(sampleSession(), options(30, 3), dir.path());
    QStringList expected;
    for (int k = 1; k <= 30; ++k)
        expected << QStringLiteral("variant_%1.bvh").arg(k, 2, 10, QLatin1Char('0'));
    EXPECT_EQ(variantFiles(dir.path()), expected); // 30 is two digits: variant_01 … variant_30
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("manifest.json"))));
    EXPECT_EQ(report.variants.size(), 30u);
    EXPECT_EQ(report.firstVariant, 0);
    EXPECT_EQ(report.endVariant, 30);
    EXPECT_EQ(variantFileName(0, 10000, QStringLiteral("bvh")), QStringLiteral("variant_00001.bvh"));
    EXPECT_EQ(variantFileName(9999, 10000, QStringLiteral("GLB")), QStringLiteral("variant_10000.glb"));
    EXPECT_EQ(variantFileName(6, 7, QStringLiteral("fbx")), QStringLiteral("variant_7.fbx"));
    EXPECT_EQ(manifestFileName(2, 5), QStringLiteral("manifest.shard-2-of-5.json"));
}

TEST(Amplify, ManifestScoresAreThoseOfTheWrittenFiles)
{
    QTemporaryDir dir;
    const EvolutionSession session = sampleSession();
    const AmplifyReport report = run(session, options(30, 8, {QStringLiteral("balance"), QStringLiteral("collision"), QStringLiteral("skate")}),
                                     dir.path());
    const QJsonObject m = manifest(dir.filePath(QStringLiteral("manifest.json")));
    EXPECT_EQ(m[QStringLiteral("project")].toString(), QStringLiteral("walk.motionevo"));
    EXPECT_EQ(m[QStringLiteral("count")].toInt(), 30);
    EXPECT_EQ(m[QStringLiteral("seed")].toString(), QStringLiteral("8"));
    EXPECT_EQ(m[QStringLiteral("format")].toString(), QStringLiteral("bvh"));
    EXPECT_EQ(m[QStringLiteral("parents")].toArray(), QJsonArray{QStringLiteral("default")}); // no generation yet
    EXPECT_EQ(m[QStringLiteral("filters")].toArray(),
              (QJsonArray{QStringLiteral("balance"), QStringLiteral("collision"), QStringLiteral("skate")}));
    EXPECT_EQ(m[QStringLiteral("applicable")].toObject(),
              (QJsonObject{{QStringLiteral("balance"), true}, {QStringLiteral("collision"), true}, {QStringLiteral("skate"), true}}));
    EXPECT_TRUE(m[QStringLiteral("notes")].toObject().isEmpty());
    EXPECT_EQ(m[QStringLiteral("units")].toObject(),
              (QJsonObject{{QStringLiteral("balance"), QStringLiteral("cm")},
                           {QStringLiteral("collision"), QStringLiteral("cm3")},
                           {QStringLiteral("skate"), QStringLiteral("cm/s")}}));
    const QJsonArray variants = m[QStringLiteral("variants")].toArray();
    ASSERT_EQ(variants.size(), 30);

    const IndividualEvaluator& evaluator = session.evaluator();
    const SearchSpace& space = evaluator.phenotyper().space();
    int differing = 0;
    double skateSum = 0.0, balanceSum = 0.0;
    for (qsizetype k = 0; k < variants.size(); ++k) {
        const QJsonObject v = variants[k].toObject();
        const QString file = v[QStringLiteral("file")].toString();
        EXPECT_EQ(file, QStringLiteral("variant_%1.bvh").arg(k + 1, 2, 10, QLatin1Char('0')));
        Genome genome;
        for (const QJsonValue g : v[QStringLiteral("genome")].toArray())
            genome.push_back(g.toDouble());
        ASSERT_EQ(genome.size(), space.genes.size());
        for (size_t g = 0; g < genome.size(); ++g) {
            EXPECT_GE(genome[g], space.genes[g].minimum);
            EXPECT_LE(genome[g], space.genes[g].maximum);
        }
        EXPECT_EQ(genome, report.variants[size_t(k)].genome); // numbers round-trip exactly
        differing += genome != space.defaultGenome();
        EXPECT_EQ(v[QStringLiteral("parents")].toArray(), QJsonArray{QStringLiteral("default")});
        EXPECT_EQ(v[QStringLiteral("seed")].toString(), QString::number(report.variants[size_t(k)].seed));

        // The file is the genome's phenotype, and re-scoring it gives the manifest's scores.
        const Clip clip = test::loadOrFail(dir.filePath(file)).clip;
        EXPECT_EQ(clip.motion.values(), evaluator.phenotype(genome, report.filters).values()); // with its feet locked
        const FilterScores again = evaluator.score(clip.motion, computePoses(clip, true), report.filters);
        const QJsonObject s = v[QStringLiteral("scores")].toObject();
        EXPECT_TRUE(nearRelative(s[QStringLiteral("balance")].toDouble(), again.balance, 1e-9)) << k;
        EXPECT_TRUE(nearRelative(s[QStringLiteral("collision")].toDouble(), again.collision, 1e-9)) << k;
        EXPECT_TRUE(nearRelative(s[QStringLiteral("skate")].toDouble(), again.skate, 1e-9)) << k;
        EXPECT_EQ(s[QStringLiteral("pass")].toBool(), again.pass()) << k;
        EXPECT_EQ(s[QStringLiteral("bestEffort")].toBool(), !again.pass()) << k;
        EXPECT_GE(s[QStringLiteral("tries")].toInt(), 1);
        EXPECT_LE(s[QStringLiteral("tries")].toInt(), report.filters.maxTries);
        balanceSum += s[QStringLiteral("balance")].toDouble(); // what a child adds: 0 for some
        skateSum += s[QStringLiteral("skate")].toDouble();
        const QJsonObject t = v[QStringLiteral("timing")].toObject();
        EXPECT_EQ(t[QStringLiteral("offset")].toInt(), 0);
        EXPECT_EQ(t[QStringLiteral("speed")].toDouble(), 1.0);
        EXPECT_EQ(t[QStringLiteral("frames")].toInt(), 32);
    }
    EXPECT_GE(differing, 28); // 14 genes mutating at 30%: a clone is unchanged with probability 0.7^14 ≈ 0.7%
    EXPECT_GT(skateSum, 0.0);
    EXPECT_GT(balanceSum, 0.0); // real scores, not a disabled filter's 0
}

TEST(Amplify, SameSeedSameBytesWithAnyThreadCountOtherSeedOtherFiles)
{
    QTemporaryDir dir;
    const EvolutionSession session = sampleSession();
    const QString a = dir.filePath(QStringLiteral("a")), b = dir.filePath(QStringLiteral("b")),
                  c = dir.filePath(QStringLiteral("c"));
    BreedControl one;
    one.threads = 1;
    run(session, options(40, 21), a);
    run(session, options(40, 21), b, QStringLiteral("bvh"), one);
    run(session, options(40, 22), c);
    const QStringList files = variantFiles(a);
    ASSERT_EQ(files.size(), 40);
    int different = 0;
    for (const QString& f : files) {
        EXPECT_EQ(bytes(a + QLatin1Char('/') + f), bytes(b + QLatin1Char('/') + f)) << qPrintable(f);
        different += bytes(a + QLatin1Char('/') + f) != bytes(c + QLatin1Char('/') + f);
    }
    EXPECT_EQ(bytes(a + QStringLiteral("/manifest.json")), bytes(b + QStringLiteral("/manifest.json")));
    EXPECT_GE(different, 39);
}

TEST(Amplify, AVariantIsTheSameInALongerRun)
{
    // Variant k depends on the seed and k only: a run of 60 begins with the run of 30.
    QTemporaryDir dir;
    const EvolutionSession session = sampleSession();
    const QString shorter = dir.filePath(QStringLiteral("30")), longer = dir.filePath(QStringLiteral("60"));
    run(session, options(30, 5), shorter);
    run(session, options(60, 5), longer);
    for (const QString& f : variantFiles(shorter))
        EXPECT_EQ(bytes(shorter + QLatin1Char('/') + f), bytes(longer + QLatin1Char('/') + f)) << qPrintable(f);
}

TEST(Amplify, ThreeShardsWriteExactlyTheUnshardedFiles)
{
    QTemporaryDir dir;
    EvolutionSession session = sampleSession();
    const QStringList filters{QStringLiteral("balance"), QStringLiteral("collision"), QStringLiteral("dispersion")};
    const QString whole = dir.filePath(QStringLiteral("whole")), parts = dir.filePath(QStringLiteral("parts"));
    const AmplifyReport all = run(session, options(80, 13, filters), whole);
    EXPECT_EQ(all.dispersed, 4 * extraCandidates(all.filters.dispersion, kAmplifyBlock)); // 4 blocks of 25
    EXPECT_GT(all.dispersed, 0);
    QJsonArray merged;
    const std::vector<std::pair<int, int>> expected{{0, 25}, {25, 50}, {50, 80}}; // blocks 0 | 1 | 2, 3
    for (int i = 1; i <= 3; ++i) {
        AmplifyOptions o = options(80, 13, filters);
        o.shardIndex = i;
        o.shardCount = 3;
        const AmplifyReport shard = run(session, o, parts);
        EXPECT_EQ(shard.firstVariant, expected[size_t(i - 1)].first);
        EXPECT_EQ(shard.endVariant, expected[size_t(i - 1)].second);
        const QJsonObject m = manifest(parts + QLatin1Char('/') + manifestFileName(i, 3));
        EXPECT_EQ(m[QStringLiteral("shard")].toString(), QStringLiteral("%1/3").arg(i));
        for (const QJsonValue v : m[QStringLiteral("variants")].toArray())
            merged.append(v);
    }
    const QStringList files = variantFiles(whole);
    ASSERT_EQ(files.size(), 80);
    EXPECT_EQ(variantFiles(parts), files);
    for (const QString& f : files)
        EXPECT_EQ(bytes(whole + QLatin1Char('/') + f), bytes(parts + QLatin1Char('/') + f)) << qPrintable(f);
    EXPECT_EQ(merged, manifest(whole + QStringLiteral("/manifest.json"))[QStringLiteral("variants")].toArray());

    EXPECT_EQ(shardVariants(80, 1, 3).end, 25);
    // More shards than blocks: some are empty (2 blocks over 4 shards: -, 0, -, 1).
    EXPECT_EQ(shardVariants(30, 1, 4).first, shardVariants(30, 1, 4).end);
    EXPECT_EQ(shardVariants(30, 2, 4).end, 25);
    EXPECT_EQ(shardVariants(30, 3, 4).first, shardVariants(30, 3, 4).end);
    EXPECT_EQ(shardVariants(30, 4, 4).first, 25);
    EXPECT_EQ(shardVariants(30, 4, 4).end, 30);
}

TEST(Amplify, LibraryParentsAreTheOnlyParents)
{
    QTemporaryDir dir;
    EvolutionSession session = sampleSession();
    session.filters = session.filters.none();
    ASSERT_TRUE(session.breed({}).ok());
    ASSERT_TRUE(session.addToLibrary(3, QStringLiteral("stride")).ok());
    ASSERT_TRUE(session.addToLibrary(7, QStringLiteral("sway")).ok());
    session.ga.mutationProbability = 0.0; // then every gene comes from one of the two
    AmplifyOptions o = options(25, 4);
    o.fromLibrary = true;
    const AmplifyReport report = run(session, o, dir.path());
    ASSERT_EQ(report.parents.size(), 2u);
    EXPECT_EQ(report.parents[0].source, QStringLiteral("library:stride"));
    EXPECT_EQ(report.parents[1].source, QStringLiteral("library:sway"));
    const Genome& stride = session.library()[0].genome;
    const Genome& sway = session.library()[1].genome;
    ASSERT_NE(stride, sway);
    int crossed = 0;
    for (const AmplifiedVariant& v : report.variants) {
        ASSERT_EQ(v.parents.size(), 2u);
        EXPECT_EQ(std::set<int>(v.parents.begin(), v.parents.end()), (std::set<int>{0, 1}));
        for (size_t g = 0; g < v.genome.size(); ++g)
            EXPECT_TRUE(v.genome[g] == stride[g] || v.genome[g] == sway[g]);
        crossed += v.genome != stride && v.genome != sway;
    }
    EXPECT_GE(crossed, 10);
    const QJsonArray first = manifest(dir.filePath(QStringLiteral("manifest.json")))[QStringLiteral("variants")][0]
                                 .toObject()[QStringLiteral("parents")]
                                 .toArray();
    for (const QJsonValue p : first)
        EXPECT_TRUE(p.toString() == QStringLiteral("library:stride") || p.toString() == QStringLiteral("library:sway"));

    // Without --from-library: the current generation, all of it or a selection.
    auto fromGeneration = amplify(session, options(25, 4), {});
    ASSERT_TRUE(fromGeneration.ok());
    ASSERT_EQ(fromGeneration->parents.size(), 25u);
    EXPECT_EQ(fromGeneration->parents[24].source, QStringLiteral("g0:24"));
    AmplifyOptions selected = options(25, 4);
    selected.selection = {2, 5};
    auto fromSelection = amplify(session, selected, {});
    ASSERT_TRUE(fromSelection.ok());
    ASSERT_EQ(fromSelection->parents.size(), 2u);
    EXPECT_EQ(fromSelection->parents[1].source, QStringLiteral("g0:5"));
    selected.selection = {2, 25};
    EXPECT_EQ(amplify(session, selected, {}).error().message, QStringLiteral("generation 0 has no individual 25"));
}

TEST(Amplify, EveryVariantPassesOrIsMarkedBestEffort)
{
    EvolutionSession session = sampleSession();
    // A balance threshold at the input's own score, 0 (judged against itself): only children
    // that add nothing in the worst tenth of their frames pass at first.
    const FilterScores input = session.evaluator()
                                   .evaluate(session.evaluator().phenotyper().space().defaultGenome(), session.filters)
                                   .scores;
    session.filters.balance.tolerance = input.balance;
    session.filters.maxTries = 3;
    const auto report = amplify(session, options(50, 17), {});
    ASSERT_TRUE(report.ok()) << qPrintable(report.error().toString());
    int passed = 0;
    for (const AmplifiedVariant& v : report->variants) {
        EXPECT_NE(v.scores.pass(), v.bestEffort);
        if (v.bestEffort)
            EXPECT_EQ(v.tries, 3);
        passed += v.scores.pass();
        const FilterScores again = session.evaluator().evaluate(v.genome, report->filters).scores;
        EXPECT_EQ(again, v.scores);
    }
    EXPECT_GT(report->rejected, 0);
    EXPECT_GT(passed, 0);
    EXPECT_EQ(report->bestEffort, 50 - passed);
}

TEST(Amplify, TimingResamplesAndRotatesTheLoop)
{
    const Clip input = sampleProject().input;
    const Motion& m = input.motion;
    ASSERT_EQ(m.frameCount(), 32);
    // Speed: round(F / r) frames at the same frame time, the first frame kept.
    for (const auto& [speed, frames] : std::vector<std::pair<double, int>>{{2.0, 16}, {0.7, 46}, {1.3, 25}, {1.0, 32}}) {
        const Motion fast = applyTiming(m, input.skeleton, 1, speed, 0);
        EXPECT_EQ(fast.frameCount(), frames) << speed;
        EXPECT_EQ(fast.frameTime(), m.frameTime());
        for (int c = 0; c < m.channelCount(); ++c)
            EXPECT_EQ(fast.value(0, c), m.value(0, c));
    }
    const Motion twice = applyTiming(m, input.skeleton, 1, 2.0, 0);
    for (int c = 0; c < m.channelCount(); ++c)
        EXPECT_NEAR(twice.value(5, c), m.value(10, c), 1e-12); // frame k samples source frame 2k
    const Motion slow = applyTiming(m, input.skeleton, 1, 0.5, 0); // 64 frames: midpoints between
    for (int c = 0; c < m.channelCount(); ++c)
        EXPECT_NEAR(slow.value(7, c), 0.5 * (m.value(3, c) + m.value(4, c)), 1e-12);
    EXPECT_EQ(applyTiming(m, input.skeleton, 1, 1.0, 0), m);

    // Offset: frame 0 is source frame `offset`, exactly; the wrapped frames walk on.
    const Motion rotated = applyTiming(m, input.skeleton, 1, 1.0, 5);
    ASSERT_EQ(rotated.frameCount(), 32);
    for (int f = 0; f < 27; ++f)
        for (int c = 0; c < m.channelCount(); ++c)
            ASSERT_EQ(rotated.value(f, c), m.value(f + 5, c));
    // Root channels Xposition Yposition Zposition: the walk advances 130/30 cm a frame along z.
    const double step = m.value(31, 2) - m.value(30, 2);
    EXPECT_NEAR(rotated.value(27, 2), m.value(31, 2) + step, 1e-9); // no jump back at the wrap
    EXPECT_EQ(rotated.value(27, 1), m.value(0, 1));                  // height (the up axis) repeats
    for (int c = 3; c < m.channelCount(); ++c)
        EXPECT_EQ(rotated.value(27, c), m.value(0, c));

    // A rotation crossing ±180° is interpolated the short way.
    Skeleton one;
    one.addJoint(Joint{QStringLiteral("Root"), -1, Eigen::Vector3d::Zero(), {Channel::Yrotation}, std::nullopt});
    const Motion turn(1, 0.1, std::vector<double>{170.0, -170.0});
    const Motion half = applyTiming(turn, one, 1, 0.5, 0);
    ASSERT_EQ(half.frameCount(), 4);
    EXPECT_NEAR(half.value(1, 0), 180.0, 1e-12);
    EXPECT_NEAR(half.value(3, 0), -180.0, 1e-12); // from -170 on to the wrap's 170 ≡ -190
}

// Contact spans follow the frames applyTiming() moves: resampled to the frames whose sample
// falls in the span, rotated by the offset, split at the wrap, joined across it.
TEST(Amplify, ContactsAreRetimedWithTheirVariant)
{
    using Spans = std::vector<std::pair<int, int>>;
    const std::vector<FootContacts> feet{{QStringLiteral("leftFoot"), {{2, 5}, {8, 9}}}, {QStringLiteral("rightFoot"), {{0, 1}, {8, 9}}}};
    auto spans = [](const std::vector<FootContacts>& c, size_t foot) { return c.at(foot).spans; };
    EXPECT_EQ(retimedContacts(feet, 10, 10, 0), feet); // as bred
    const auto rotated = retimedContacts(feet, 10, 10, 3);
    EXPECT_EQ(rotated[0].foot, QStringLiteral("leftFoot"));
    EXPECT_EQ(spans(rotated, 0), (Spans{{0, 2}, {5, 6}, {9, 9}})); // [2, 5] straddles the wrap
    EXPECT_EQ(spans(rotated, 1), (Spans{{5, 8}}));                 // [8, 9] and [0, 1] meet
    // Twice as fast: timed frame k samples frame 2k; [8, 9] keeps only frame 8's sample.
    EXPECT_EQ(spans(retimedContacts(feet, 10, 5, 0), 0), (Spans{{1, 2}, {4, 4}}));
    // Half as fast: 20 frames sampling k / 2; [2, 5] holds samples 4 … 10.
    EXPECT_EQ(spans(retimedContacts(feet, 10, 20, 0), 0), (Spans{{4, 10}, {16, 18}}));
    // A span past a shorter motion's end is cut there, one wholly past it dropped.
    EXPECT_EQ(spans(retimedContacts(feet, 7, 7, 0), 0), (Spans{{2, 5}}));
}

// With the feet locked (a new session's default) the manifest gives each variant the lock's
// spans on its own timed frames.
TEST(Amplify, ManifestCarriesEachVariantsContacts)
{
    QTemporaryDir dir;
    const EvolutionSession session = sampleSession();
    ASSERT_TRUE(session.filters.footLock);
    const std::vector<FootContacts> input = session.evaluator().footLock().contacts();
    ASSERT_EQ(input.size(), 2u);
    EXPECT_EQ(input[0].foot, QStringLiteral("leftFoot"));
    EXPECT_EQ(input[1].foot, QStringLiteral("rightFoot"));
    AmplifyOptions o = options(25, 6);
    o.timing = {0.5, 0.8, 1.25};
    const AmplifyReport report = run(session, o, dir.path());
    const QJsonArray variants = manifest(dir.filePath(QStringLiteral("manifest.json")))[QStringLiteral("variants")].toArray();
    ASSERT_EQ(variants.size(), 25);
    for (int k = 0; k < 25; ++k) {
        const AmplifiedVariant& v = report.variants[size_t(k)];
        EXPECT_EQ(v.contacts, retimedContacts(input, 32, v.frames, v.offset)) << k;
        const QJsonObject contacts = variants[k].toObject()[QStringLiteral("contacts")].toObject();
        ASSERT_EQ(contacts.keys(), (QStringList{QStringLiteral("leftFoot"), QStringLiteral("rightFoot")})) << k;
        for (const FootContacts& foot : v.contacts) {
            const QJsonArray spans = contacts[foot.foot].toArray();
            ASSERT_EQ(spans.size(), qsizetype(foot.spans.size())) << k;
            for (size_t i = 0; i < foot.spans.size(); ++i) {
                EXPECT_EQ(spans[qsizetype(i)].toArray(), (QJsonArray{foot.spans[i].first, foot.spans[i].second})) << k;
                EXPECT_LT(foot.spans[i].second, v.frames);
            }
        }
    }
    // Off: no contacts anywhere.
    AmplifyOptions off = options(3, 6);
    off.footLock = false;
    const AmplifyReport free = run(session, off, dir.filePath(QStringLiteral("free")));
    EXPECT_TRUE(free.variants[0].contacts.empty());
    EXPECT_FALSE(manifest(dir.filePath(QStringLiteral("free/manifest.json")))[QStringLiteral("variants")][0].toObject().contains(
        QStringLiteral("contacts")));
}

TEST(Amplify, TimedVariantsAreTheUntimedOnesRetimed)
{
    QTemporaryDir dir;
    const EvolutionSession session = sampleSession();
    const QString plain = dir.filePath(QStringLiteral("plain")), timed = dir.filePath(QStringLiteral("timed"));
    run(session, options(25, 6), plain);
    AmplifyOptions o = options(25, 6);
    o.timing = {0.5, 0.8, 1.25};
    const AmplifyReport report = run(session, o, timed);
    const QJsonArray variants = manifest(timed + QStringLiteral("/manifest.json"))[QStringLiteral("variants")].toArray();
    ASSERT_EQ(variants.size(), 25);
    std::set<int> offsets;
    for (int k = 0; k < 25; ++k) {
        const AmplifiedVariant& v = report.variants[size_t(k)];
        EXPECT_GE(v.speed, 0.8);
        EXPECT_LE(v.speed, 1.25);
        EXPECT_EQ(v.frames, int(std::lround(32 / v.speed)));
        EXPECT_GE(v.offset, 0);
        EXPECT_LT(v.offset, 0.5 * v.frames);
        offsets.insert(v.offset);
        const QJsonObject t = variants[k].toObject()[QStringLiteral("timing")].toObject();
        EXPECT_EQ(t[QStringLiteral("offset")].toInt(), v.offset);
        EXPECT_EQ(t[QStringLiteral("speed")].toDouble(), v.speed);
        const QString file = variantFileName(k, 25, QStringLiteral("bvh"));
        const Clip untimed = test::loadOrFail(plain + QLatin1Char('/') + file).clip;
        const Clip retimed = test::loadOrFail(timed + QLatin1Char('/') + file).clip;
        ASSERT_EQ(retimed.motion.frameCount(), v.frames);
        EXPECT_EQ(retimed.motion.frameTime(), untimed.motion.frameTime());
        EXPECT_EQ(retimed.motion, applyTiming(untimed.motion, untimed.skeleton, 1, v.speed, v.offset)) << k;
        // Timing never changes what was bred.
        EXPECT_EQ(variants[k].toObject()[QStringLiteral("genome")],
                  manifest(plain + QStringLiteral("/manifest.json"))[QStringLiteral("variants")][k].toObject()[QStringLiteral("genome")]);
    }
    EXPECT_GE(offsets.size(), 8u);
}

TEST(Amplify, RefusesBadOptionsWithClearMessages)
{
    EvolutionSession session = sampleSession();
    QTemporaryDir dir;
    AmplifyOutput output;
    output.outDir = dir.path();
    auto message = [&](const AmplifyOptions& o, const QString& format = QStringLiteral("bvh")) {
        output.format = format;
        auto r = amplifyToFolder(session, o, output);
        return r.ok() ? QStringLiteral("(no error)") : r.error().message;
    };
    AmplifyOptions library = options(10, 1);
    library.fromLibrary = true;
    EXPECT_EQ(message(library), QStringLiteral("the library is empty: there are no library motions to breed from"));
    AmplifyOptions shard = options(10, 1);
    shard.shardIndex = 3;
    shard.shardCount = 2;
    EXPECT_EQ(message(shard), QStringLiteral("shard 3 of 2 does not exist: shards are numbered 1 to 2"));
    shard.shardIndex = 1;
    shard.shardCount = 0;
    EXPECT_EQ(message(shard), QStringLiteral("the shard count must be at least 1, not 0"));
    EXPECT_EQ(message(options(10, 1, {QStringLiteral("balance"), QStringLiteral("beauty")})),
              QStringLiteral("unknown filter \"beauty\"; expected balance, collision, skate or dispersion"));
    EXPECT_EQ(message(options(10, 1), QStringLiteral("obj")),
              QStringLiteral("unknown format \"obj\"; expected one of: bvh, fbx, glb, gltf, dae"));
    EXPECT_EQ(message(options(0, 1)), QStringLiteral("the count must be 1 to 10000000, not 0"));
    AmplifyOptions timing = options(10, 1);
    timing.timing.maxOffset = 1.5;
    EXPECT_EQ(message(timing), QStringLiteral("the timing offset must be a fraction of the clip from 0 to 1, not 1.5"));
    timing.timing = {0.0, 2.0, 1.0};
    EXPECT_EQ(message(timing), QStringLiteral("the speed range must be A:B with 0.1 ≤ A ≤ B ≤ 10, not 2:1"));
    EXPECT_TRUE(variantFiles(dir.path()).isEmpty()); // refused before any work
}

// Every format the registry writes amplifies (gltf too, which the old hand-written list left
// out): the same seed breeds the same three variants in each, named by the format's key, the
// manifest naming the format and each file's hash, every file reading back to the BVH run's
// poses within the single-precision floats FBX, glTF and Collada store. A .gltf is whole (its
// buffer embedded), so the folder holds the three files and the manifest, nothing beside them.
TEST(Amplify, EveryWritableFormatWritesVariantsThatReadBack)
{
    const EvolutionSession session = sampleSession();
    QTemporaryDir reference;
    run(session, options(3, 5), reference.path());
    for (const QString& key : writableFormatKeys()) {
        SCOPED_TRACE(key.toStdString());
        QTemporaryDir dir;
        const AmplifyReport report = run(session, options(3, 5), dir.path(), key.toUpper());
        ASSERT_EQ(report.variants.size(), 3u);
        QStringList names;
        for (int k = 1; k <= 3; ++k)
            names << QStringLiteral("variant_%1.%2").arg(k).arg(key);
        EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden, QDir::Name), QStringList{QStringLiteral("manifest.json")} + names);
        const QJsonObject m = manifest(dir.filePath(QStringLiteral("manifest.json")));
        EXPECT_EQ(m[QStringLiteral("format")].toString(), key);
        const QJsonArray variants = m[QStringLiteral("variants")].toArray();
        ASSERT_EQ(variants.size(), 3);
        for (int k = 0; k < 3; ++k) {
            const QString path = dir.filePath(names[k]);
            EXPECT_EQ(variants[k][QStringLiteral("file")].toString(), names[k]);
            EXPECT_EQ(variants[k][QStringLiteral("sha256")].toString(),
                      QString::fromLatin1(QCryptographicHash::hash(bytes(path), QCryptographicHash::Sha256).toHex()));
            const LoadedClip expected = test::loadOrFail(reference.filePath(QStringLiteral("variant_%1.bvh").arg(k + 1)));
            const LoadedClip back = test::loadOrFail(path);
            EXPECT_EQ(back.clip.skeleton.jointCount(), expected.clip.skeleton.jointCount());
            EXPECT_EQ(back.clip.motion.frameCount(), expected.clip.motion.frameCount());
            EXPECT_LE(test::maxPositionDifference(expected.clip, back.clip), 1e-3 * bodyHeight(expected.clip.skeleton));
        }
    }
}

TEST(Amplify, ReportsProgressAndStopsWhenCancelled)
{
    const EvolutionSession session = sampleSession();
    std::atomic<int> last{0}, calls{0};
    BreedControl control;
    control.progress = [&](int done, int total) {
        EXPECT_EQ(total, 60);
        int seen = last.load();
        while (done > seen && !last.compare_exchange_weak(seen, done)) {
        }
        ++calls;
    };
    ASSERT_TRUE(amplify(session, options(60, 2), {}, control).ok());
    EXPECT_EQ(last.load(), 60);
    EXPECT_EQ(calls.load(), 3); // once per block

    std::atomic<bool> cancel{false};
    std::atomic<int> sunk{0};
    control = {};
    control.cancel = &cancel;
    control.threads = 1;
    auto stopAfterFirst = [&](const AmplifiedVariant&, const Motion&) -> Status {
        ++sunk;
        cancel = true;
        return Ok{};
    };
    const auto cancelled = amplify(session, options(100, 2), stopAfterFirst, control);
    ASSERT_FALSE(cancelled.ok());
    EXPECT_EQ(cancelled.error().message, QStringLiteral("cancelled"));
    EXPECT_EQ(sunk.load(), 1); // nothing more is sunk once cancelled
}

// Variants of a looped clip stay seamless: on each shared mocap walk made into a loop, with the
// starter space and the feet locked, every one of 50 variants bred for a timing offset still
// loops (its wrap within 1.5 × its typical step), checked and recorded per variant.
TEST(Amplify, EveryVariantOfALoopedMocapWalkStillLoops)
{
    for (const char* name : {"cmu_02_01_walk.bvh", "cmu_01_01_long.bvh", "mass_walk.bvh", "cmu_07_01_walk_blender.fbx"}) {
        SCOPED_TRACE(name);
        const Clip raw = test::loadOrFail(test::sharedMotion(QString::fromLatin1(name))).clip;
        auto loop = makeLoop(raw);
        ASSERT_TRUE(loop.ok()) << qPrintable(loop.error().message);
        Project project;
        project.input = loop->clip;
        project.space = starterSearchSpace(loop->clip).value();
        auto session = openSession(project);
        ASSERT_TRUE(session.ok()) << qPrintable(session.error().toString());
        AmplifyOptions o;
        o.count = 50;
        o.seed = 5;
        o.footLock = true; // the lock lets go towards a loop's ends, or it would break the wrap
        o.timing.maxOffset = 1.0;
        const auto report = amplify(session.value(), o, {});
        ASSERT_TRUE(report.ok()) << qPrintable(report.error().message);
        double worst = 0.0;
        for (const AmplifiedVariant& v : report->variants) {
            EXPECT_GE(v.wrap, 0.0);
            EXPECT_TRUE(v.loops) << "variant " << v.index << " wraps by " << v.wrap;
            worst = std::max(worst, v.wrap);
        }
        EXPECT_EQ(report->notLooping, 0);
        std::printf("[ figures  ] %s: the worst of 50 variants wraps by %.4f of body height (the loop: %.4f)\n", name, worst,
                    loop->wrapAfter);
    }
}
