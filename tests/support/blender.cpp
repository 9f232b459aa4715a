#include "tests/support/blender.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

namespace evo::test {

namespace {

QString dumpScript()
{
    return QStringLiteral(EVO_SHARED_MOTIONS "/../tools/blender_dump.py");
}

} // namespace

bool haveBlender()
{
    return !QStandardPaths::findExecutable(QStringLiteral("blender")).isEmpty() && QFileInfo::exists(dumpScript());
}

namespace {

// Runs `script` in a headless Blender on `path` with `extra` arguments after the output
// path, and returns the JSON object it wrote; `log` gets Blender's output.
Result<QJsonObject> runBlender(const QString& script, const QString& path, const QStringList& extra, QString& log)
{
    QTemporaryDir dir;
    const QString json = dir.filePath(QStringLiteral("dump.json"));
    QProcess blender;
    // A clean environment: another Python first on PATH would make Blender's embedded Python
    // lose Debian's NumPy (see ../shared/tools/README.md).
    QProcessEnvironment env;
    env.insert(QStringLiteral("PATH"), QStringLiteral("/usr/bin:/bin"));
    env.insert(QStringLiteral("HOME"), dir.path());
    blender.setProcessEnvironment(env);
    blender.setProcessChannelMode(QProcess::MergedChannels);
    blender.start(QStringLiteral("blender"), QStringList{QStringLiteral("-b"), QStringLiteral("--factory-startup"),
                                                        QStringLiteral("--python"), script, QStringLiteral("--"),
                                                        QFileInfo(path).absoluteFilePath(), json}
                                                 + extra);
    if (!blender.waitForFinished(180000)) {
        blender.kill();
        return Error{path, 0, QStringLiteral("Blender did not finish within 3 minutes")};
    }
    log = QString::fromUtf8(blender.readAll());
    QFile file(json);
    if (blender.exitCode() != 0 || !file.open(QIODevice::ReadOnly))
        return Error{path, 0, QStringLiteral("Blender could not import it:\n%1").arg(log.right(3000))};
    return QJsonDocument::fromJson(file.readAll()).object();
}

} // namespace

Result<BlenderScene> blenderRead(const QString& path, double fps)
{
    QString log;
    auto dumped = runBlender(dumpScript(), path, {QStringLiteral("--fps"), QString::number(fps, 'g', 17)}, log);
    if (!dumped)
        return dumped.error();
    const QJsonObject& root = dumped.value();
    BlenderScene scene;
    scene.fps = root.value(QStringLiteral("fps")).toDouble();
    for (const QJsonValue& a : root.value(QStringLiteral("armatures")).toArray()) {
        const QJsonObject o = a.toObject();
        BlenderArmature armature;
        armature.name = o.value(QStringLiteral("name")).toString();
        for (const QJsonValue& b : o.value(QStringLiteral("bones")).toArray())
            armature.bones << b.toString();
        for (const QJsonValue& f : o.value(QStringLiteral("positions")).toArray()) {
            std::vector<Eigen::Vector3d> frame;
            for (const QJsonValue& p : f.toArray()) {
                const QJsonArray xyz = p.toArray();
                frame.emplace_back(xyz.at(0).toDouble(), xyz.at(1).toDouble(), xyz.at(2).toDouble());
            }
            armature.positions.push_back(std::move(frame));
        }
        scene.armatures.push_back(std::move(armature));
    }
    if (scene.armatures.empty())
        return Error{path, 0, QStringLiteral("Blender found no armature in it:\n%1").arg(log.right(3000))};
    return scene;
}

Result<BlenderProperties> blenderProperties(const QString& path)
{
    QString log;
    auto dumped = runBlender(QStringLiteral(EVO_TEST_SUPPORT "/blender_properties.py"), path, {}, log);
    if (!dumped)
        return dumped.error();
    BlenderProperties out;
    for (const char* kind : {"objects", "actions"}) {
        const QJsonObject blocks = dumped.value().value(QLatin1String(kind)).toObject();
        for (auto it = blocks.begin(); it != blocks.end(); ++it)
            (kind[0] == 'o' ? out.objects : out.actions)[it.key()] = it.value().toObject();
    }
    return out;
}

Result<std::vector<BoneTarget>> matchBones(const BlenderArmature& armature, const Skeleton& skeleton)
{
    std::vector<BoneTarget> targets;
    for (const QString& bone : armature.bones) {
        BoneTarget t{skeleton.findJoint(bone), false};
        if (t.joint < 0 && bone.endsWith(QLatin1String("_end"))) {
            const int joint = skeleton.findJoint(QStringView(bone).chopped(4));
            if (joint >= 0 && skeleton.joint(joint).endSite)
                t = {joint, true};
        }
        if (t.joint < 0)
            return Error{QString(), 0, QStringLiteral("Blender bone \"%1\" is neither a joint nor an End Site").arg(bone)};
        targets.push_back(t);
    }
    return targets;
}

const Eigen::Vector3d& targetPosition(const Poses& poses, BoneTarget target, int frame)
{
    const size_t i = size_t(frame) * size_t(poses.jointCount) + size_t(target.joint);
    return target.endSite ? poses.endSites[i] : poses.positions[i];
}

} // namespace evo::test
