// Limits: a 100 MB BVH (140,000 frames, so also more than a 100,000-frame clip) and a 500-joint skeleton
// are generated here, then read, deformed (the starter search space's phenotype) and posed
// (FK) by evo_loadhelper in a child process, whose peak resident memory is the measure. Each
// must load, with memory bounded by what it decodes. The figures are printed for the README.

#include "libevo/io/motionformat.h"
#include "libevo/io/projectfile.h"
#include "tests/support/testdata.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace evo {
namespace {

constexpr qint64 kMB = 1024 * 1024;

QJsonObject runHelper(const QString& path)
{
    QProcess helper;
    helper.start(QStringLiteral(EVO_LOADHELPER_PATH), {path});
    if (!helper.waitForFinished(300000) || helper.exitStatus() != QProcess::NormalExit || helper.exitCode() != 0) {
        ADD_FAILURE() << "evo_loadhelper failed: " << helper.readAllStandardError().constData();
        return {};
    }
    return QJsonDocument::fromJson(helper.readAllStandardOutput()).object();
}

void appendFixed(std::string& out, double v)
{
    char buffer[32];
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, 4);
    out.append(buffer, end);
}

// Peak growth of the child over its start, in bytes.
qint64 growth(const QJsonObject& o, const char* peak)
{
    return (o[QLatin1String(peak)].toInteger() - o[QStringLiteral("baselinePeakKb")].toInteger()) * 1024;
}

void printFigures(const char* what, qint64 fileBytes, const QJsonObject& o)
{
    std::printf("[ figures  ] %s: file %.1f MB, %lld frames x %lld joints (%lld channels), decoded %.1f MB; "
                "read %lld ms (peak +%.0f MB), phenotype %lld ms (peak +%.0f MB), FK %lld ms, poses %.0f MB (peak +%.0f MB)\n",
                what, double(fileBytes) / kMB, o[QStringLiteral("frames")].toInteger(), o[QStringLiteral("joints")].toInteger(),
                o[QStringLiteral("channels")].toInteger(), double(o[QStringLiteral("decodedBytes")].toInteger()) / kMB,
                o[QStringLiteral("loadMs")].toInteger(), double(growth(o, "loadPeakKb")) / kMB,
                o[QStringLiteral("phenotypeMs")].toInteger(), double(growth(o, "phenotypePeakKb")) / kMB,
                o[QStringLiteral("posesMs")].toInteger(), double(o[QStringLiteral("posesBytes")].toInteger()) / kMB,
                double(growth(o, "posesPeakKb")) / kMB);
}

// The bounds, from the figures (100 MB BVH: read +197 MB, phenotype +406 MB, FK +595 MB):
// reading needs the file (it is mapped, and its pages count as resident) plus the decoded
// values; the phenotype a few copies of the values (the input, its unwrapped copy, the
// result); FK its poses on top of the clip. Each with room to spare.
void expectBoundedMemory(qint64 fileBytes, const QJsonObject& o)
{
    const qint64 decoded = o[QStringLiteral("decodedBytes")].toInteger();
    EXPECT_LE(growth(o, "loadPeakKb"), fileBytes + 2 * decoded + 100 * kMB);
    EXPECT_LE(growth(o, "phenotypePeakKb"), fileBytes + 4 * decoded + 150 * kMB);
    EXPECT_LE(growth(o, "posesPeakKb"), fileBytes + 4 * decoded + o[QStringLiteral("posesBytes")].toInteger() + 150 * kMB);
}

TEST(Limits, AHundredMegabyteBvhOfAHundredThousandFramesLoadsWithBoundedMemory)
{
    // The CMU skeleton (31 joints, 96 channels) and its frames, cycled to 140,000 frames written
    // with four decimals (its values are short: 750 bytes a frame): just over 100 MB.
    const QString source = test::sharedMotion(QStringLiteral("cmu_01_01_long.bvh"));
    QFile in(source);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    const QByteArray text = in.readAll();
    const qsizetype motionAt = text.indexOf("MOTION");
    ASSERT_GT(motionAt, 0);
    const Clip clip = readMotionFile(source).value().clip;
    const int frames = 140'000, channels = clip.motion.channelCount();

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("huge.bvh"));
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(text.left(motionAt));
    out.write(QByteArray("MOTION\nFrames: ") + QByteArray::number(frames) + "\nFrame Time: 0.008333\n");
    std::string chunk;
    for (int f = 0; f < frames; ++f) {
        const int from = f % clip.motion.frameCount();
        for (int c = 0; c < channels; ++c) {
            if (c)
                chunk += ' ';
            appendFixed(chunk, clip.motion.value(from, c));
        }
        chunk += '\n';
        if (chunk.size() > 1 << 20) {
            out.write(chunk.data(), qint64(chunk.size()));
            chunk.clear();
        }
    }
    out.write(chunk.data(), qint64(chunk.size()));
    out.close();
    const qint64 fileBytes = QFileInfo(path).size();
    ASSERT_GE(fileBytes, 100 * kMB);

    const QJsonObject o = runHelper(path);
    ASSERT_TRUE(o[QStringLiteral("ok")].toBool()) << qPrintable(o[QStringLiteral("error")].toString());
    EXPECT_EQ(o[QStringLiteral("frames")].toInt(), frames);
    EXPECT_EQ(o[QStringLiteral("channels")].toInt(), channels);
    EXPECT_TRUE(o[QStringLiteral("phenotypeOk")].toBool());
    printFigures("100 MB BVH", fileBytes, o);
    expectBoundedMemory(fileBytes, o);
    // Time: generous bounds for a loaded 2-core machine; the figures above are what counts.
    EXPECT_LT(o[QStringLiteral("loadMs")].toInteger(), 60000);
    EXPECT_LT(o[QStringLiteral("posesMs")].toInteger(), 60000);
}

TEST(Limits, AFiveHundredJointSkeletonLoadsWithBoundedMemory)
{
    // A root and ten limbs of 50 joints (the last 49): 500 joints, 1,503 channels, 100 frames
    // of every joint swinging.
    QByteArray bvh = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
    int joints = 1;
    for (int limb = 0; limb < 10; ++limb) {
        const int length = limb == 9 ? 49 : 50;
        for (int j = 0; j < length; ++j, ++joints)
            bvh += "JOINT J" + QByteArray::number(joints) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
        bvh += "End Site\n{\nOFFSET 0 1 0\n}\n";
        for (int j = 0; j < length; ++j)
            bvh += "}\n";
    }
    bvh += "}\n";
    ASSERT_EQ(joints, 500);
    const int channels = 6 + 3 * 499, frames = 100;
    bvh += "MOTION\nFrames: " + QByteArray::number(frames) + "\nFrame Time: 0.033333\n";
    std::string motion;
    for (int f = 0; f < frames; ++f) {
        for (int c = 0; c < channels; ++c) {
            if (c)
                motion += ' ';
            appendFixed(motion, 10.0 * std::sin(0.1 * f + 0.01 * c));
        }
        motion += '\n';
    }
    bvh.append(motion.data(), qsizetype(motion.size()));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("wide.bvh"));
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(bvh);
    out.close();

    const QJsonObject o = runHelper(path);
    ASSERT_TRUE(o[QStringLiteral("ok")].toBool()) << qPrintable(o[QStringLiteral("error")].toString());
    EXPECT_EQ(o[QStringLiteral("joints")].toInt(), 500);
    EXPECT_EQ(o[QStringLiteral("channels")].toInt(), channels);
    EXPECT_TRUE(o[QStringLiteral("phenotypeOk")].toBool());
    printFigures("500-joint BVH", bvh.size(), o);
    expectBoundedMemory(bvh.size(), o);
}

// Runs the real motionevo-cli with `arguments` (its output dropped) and returns its own peak
// resident memory in kB (wait4's ru_maxrss: this child's, not the test's), or -1 when it failed.
long cliPeakKb(const QStringList& arguments)
{
    std::vector<std::string> strings{EVO_CLI_PATH};
    for (const QString& a : arguments)
        strings.push_back(a.toStdString());
    std::vector<char*> argv;
    for (std::string& s : strings)
        argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
        return -1;
    int status = 0;
    rusage usage{};
    if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return -1;
    return usage.ru_maxrss;
}

// Issue 16, flat memory: amplify streams its manifest and keeps no per-variant state, so 20,000
// variants peak where 2,000 do. Before, every variant's entry stayed in memory to be written at
// the end as one QJsonDocument (8.5 kB a variant at the peak: +154 MB for the 18,000 more; now
// +0.1 MB). A tiny project (the sample walk cut to 4 frames, files of 5 kB) keeps it short:
// 20,000 variants in ~10 s on 2 cores.
TEST(Limits, AmplifyPeakMemoryDoesNotGrowWithTheCount)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok()) << qPrintable(project.error().toString());
    const Clip& walk = project->input;
    const int frames = 4, channels = walk.motion.channelCount();
    std::vector<double> values(walk.motion.values().begin(), walk.motion.values().begin() + frames * channels);
    const Clip tiny{QStringLiteral("tiny"), walk.skeleton, Motion(channels, walk.motion.frameTime(), std::move(values)),
                    walk.metresPerUnit,     walk.axes,     {}};
    QTemporaryDir dir;
    const QString clip = dir.filePath(QStringLiteral("tiny.bvh")), tinyProject = dir.filePath(QStringLiteral("tiny.motionevo"));
    ASSERT_TRUE(writeMotionFile(clip, tiny).ok());
    ASSERT_EQ(cliPeakKb({QStringLiteral("init"), clip, QStringLiteral("--out"), tinyProject}) > 0, true);

    auto amplifyPeakKb = [&](int count) {
        const QString out = dir.filePath(QString::number(count));
        const long peak = cliPeakKb({QStringLiteral("amplify"), tinyProject, QStringLiteral("--count"), QString::number(count),
                                     QStringLiteral("--filters"), QStringLiteral("balance,collision"), QStringLiteral("--seed"),
                                     QStringLiteral("7"), QStringLiteral("--out"), out});
        EXPECT_TRUE(QFileInfo(out + QStringLiteral("/manifest.json")).size() > count * 1000LL) << count;
        EXPECT_TRUE(QDir(out).removeRecursively());
        return peak;
    };
    const long small = amplifyPeakKb(2'000), large = amplifyPeakKb(20'000);
    ASSERT_GT(small, 0);
    ASSERT_GT(large, 0);
    std::printf("[ figures  ] amplify peak: 2,000 variants %.1f MB, 20,000 variants %.1f MB (%+.1f MB)\n", small / 1024.0, large / 1024.0,
                (large - small) / 1024.0);
    // Ten times the variants, the same peak: within 10 % (threads, allocator arenas) plus 2 MB.
    EXPECT_LE(large, small + small / 10 + 2048);
}

} // namespace
} // namespace evo
