// evo_loadhelper FILE: reads a motion file, then runs the phenotype (the starter search space's
// default genome, applySearchSpace) and FK (computePoses with end sites) on it, and prints one
// line of JSON with what it read, how long each step took and the process's peak resident
// memory after each (getrusage ru_maxrss, kB) — its own process, so the peaks are the load's.
// On a read error: {"ok": false, "error": "..."}. Used by test_limits.

#include "libevo/deform/starterspace.h"
#include "libevo/io/motionformat.h"
#include "libevo/motion/forwardkinematics.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <sys/resource.h>

namespace {

qint64 peakKb()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: evo_loadhelper FILE\n");
        return 2;
    }
    QJsonObject out{{QStringLiteral("baselinePeakKb"), peakKb()}};
    auto print = [&out] {
        std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
        return 0;
    };
    QElapsedTimer timer;
    timer.start();
    evo::Result<evo::LoadedClip> loaded = evo::readMotionFile(QString::fromLocal8Bit(argv[1]));
    out[QStringLiteral("loadMs")] = timer.elapsed();
    out[QStringLiteral("loadPeakKb")] = peakKb();
    out[QStringLiteral("ok")] = loaded.ok();
    if (!loaded) {
        out[QStringLiteral("error")] = loaded.error().toString();
        return print();
    }
    const evo::Clip& clip = loaded->clip;
    out[QStringLiteral("frames")] = clip.motion.frameCount();
    out[QStringLiteral("joints")] = clip.skeleton.jointCount();
    out[QStringLiteral("channels")] = clip.motion.channelCount();
    out[QStringLiteral("decodedBytes")] = qint64(clip.motion.frameCount()) * clip.motion.channelCount() * qint64(sizeof(double));

    timer.restart();
    evo::Result<evo::SearchSpace> space = evo::starterSearchSpace(clip);
    if (space) {
        const std::vector<double> genome = space->defaultGenome();
        evo::Result<evo::Motion> motion = evo::applySearchSpace(space.value(), genome, clip);
        out[QStringLiteral("phenotypeOk")] = motion.ok();
        out[QStringLiteral("genes")] = int(genome.size());
    }
    out[QStringLiteral("phenotypeMs")] = timer.elapsed();
    out[QStringLiteral("phenotypePeakKb")] = peakKb();

    timer.restart();
    const evo::Poses poses = evo::computePoses(clip, true);
    out[QStringLiteral("posesMs")] = timer.elapsed();
    out[QStringLiteral("posesPeakKb")] = peakKb();
    out[QStringLiteral("posesBytes")] =
        qint64(poses.positions.size() * sizeof(Eigen::Vector3d) + poses.rotations.size() * sizeof(Eigen::Matrix3d)
               + poses.endSites.size() * sizeof(Eigen::Vector3d));
    return print();
}
