#include "tests/support/testdata.h"

#include "libevo/motion/forwardkinematics.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QtEndian>
#include <gtest/gtest.h>

#include <cmath>

namespace evo::test {

QString sharedMotion(const QString& name)
{
    return QDir(QStringLiteral(EVO_SHARED_MOTIONS)).filePath(name);
}

QString motionPath(const QString& path)
{
    return QFileInfo(path).isAbsolute() ? path : sharedMotion(path);
}

QStringList sharedMotions(const QStringList& extensions)
{
    QStringList patterns;
    for (const QString& e : extensions)
        patterns << QStringLiteral("*.") + e;
    QStringList out;
    const QDir dir(QStringLiteral(EVO_SHARED_MOTIONS));
    for (const QString& name : dir.entryList(patterns, QDir::Files, QDir::Name))
        out << dir.filePath(name);
    return out;
}

QByteArray fileContents(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

LoadedClip loadOrFail(const QString& path, const QString& take)
{
    ReadOptions options;
    options.take = take;
    auto loaded = readMotionFile(path, options);
    if (!loaded) {
        ADD_FAILURE() << qPrintable(loaded.error().toString());
        return {};
    }
    return std::move(loaded.value());
}

const std::vector<ClipInput>& sharedClipInputs()
{
    static const std::vector<ClipInput> clips = {
        {"cmu_02_01_walk", "cmu_02_01_walk.bvh", ""},
        {"cmu_01_01_long", "cmu_01_01_long.bvh", ""},
        {"mass_walk", "mass_walk.bvh", ""},
        {"mass_run", "mass_run.bvh", ""},
        {"makehuman_walk1", "makehuman_walk1.bvh", ""},
        {"makehuman_zombieWalk1", "makehuman_zombieWalk1.bvh", ""},
        {"cmu_07_01_walk_blender", "cmu_07_01_walk_blender.fbx", ""},
        {"kenney_character", "ufbx_maya_kenney_character_7700_binary.fbx", ""},
        {"assimp_skeleton", "assimp_animation_with_skeleton.fbx", ""},
        {"fox_survey", "khronos_fox.glb", "0"},
        {"fox_walk", "khronos_fox.glb", "1"},
        {"fox_run", "khronos_fox.glb", "2"},
    };
    return clips;
}

QJsonObject glbJson(const QByteArray& glb)
{
    if (glb.size() < 20)
        return {};
    const quint32 length = qFromLittleEndian<quint32>(glb.constData() + 12);
    return QJsonDocument::fromJson(glb.mid(20, qsizetype(length))).object();
}

Clip loadInput(const ClipInput& input)
{
    return loadOrFail(motionPath(QString::fromUtf8(input.path)), QString::fromUtf8(input.take)).clip;
}

double maxPositionDifference(const Clip& a, const Clip& b)
{
    const Poses pa = computePoses(a), pb = computePoses(b);
    if (pa.frameCount != pb.frameCount || pa.jointCount != pb.jointCount)
        return INFINITY;
    double worst = 0.0;
    for (size_t i = 0; i < pa.positions.size(); ++i)
        worst = std::max(worst, (pa.positions[i] - pb.positions[i]).norm());
    return worst;
}

} // namespace evo::test
