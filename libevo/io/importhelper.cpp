#include "libevo/io/importhelper.h"

#include <QDataStream>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>

#include <cstring>

namespace evo {

namespace {

constexpr quint32 kMagic = 0x4D455649; // "MEVI"
constexpr quint16 kVersion = 1;

bool isProgram(const QString& path)
{
    const QFileInfo info(path);
    return info.isFile() && info.isExecutable();
}

QString unreadable(const QString& why)
{
    return QStringLiteral("cannot import: the import helper's answer is unreadable (%1)").arg(why);
}

} // namespace

QString importHelperPath()
{
    if (qEnvironmentVariableIsSet("MOTIONEVO_IMPORT_HELPER"))
        return qEnvironmentVariable("MOTIONEVO_IMPORT_HELPER");
    const QString name = QString::fromLatin1(kImportHelperName);
    // /proc/self/exe rather than QCoreApplication: libevo may run without an application object.
    const QDir programDir = QFileInfo(QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath()).dir();
    for (const QString& candidate : {programDir.filePath(name), programDir.filePath(QStringLiteral("../libexec/motionevo/") + name)}) {
        if (isProgram(candidate))
            return QFileInfo(candidate).canonicalFilePath();
    }
#ifdef EVO_IMPORT_HELPER_IN_BUILD
    if (isProgram(QStringLiteral(EVO_IMPORT_HELPER_IN_BUILD)))
        return QStringLiteral(EVO_IMPORT_HELPER_IN_BUILD);
#endif
    return {};
}

QByteArray encodeImport(const Result<LoadedClip>& result)
{
    QByteArray answer;
    QDataStream out(&answer, QIODevice::WriteOnly);
    out.setVersion(QDataStream::Qt_6_4);
    out << kMagic << kVersion << quint8(result.ok());
    if (!result) {
        out << qint32(result.error().line) << result.error().message;
        return answer;
    }
    const Clip& clip = result->clip;
    out << clip.name << qint32(clip.skeleton.jointCount());
    for (const Joint& joint : clip.skeleton.joints()) {
        out << joint.name << qint32(joint.parent) << joint.offset.x() << joint.offset.y() << joint.offset.z();
        out << quint8(joint.channels.size());
        for (Channel channel : joint.channels)
            out << quint8(channel);
        out << quint8(joint.endSite.has_value());
        if (joint.endSite)
            out << joint.endSite->x() << joint.endSite->y() << joint.endSite->z();
    }
    const Motion& motion = clip.motion;
    const std::vector<double>& values = motion.values();
    out << qint32(motion.channelCount()) << motion.frameTime() << quint64(values.size());
    out.writeRawData(reinterpret_cast<const char*>(values.data()), int(values.size() * sizeof(double)));
    out << result->warnings << result->takes << clip.metresPerUnit;
    return answer;
}

Result<LoadedClip> decodeImport(const QByteArray& answer, const QString& fileName)
{
    QDataStream in(answer);
    in.setVersion(QDataStream::Qt_6_4);
    auto fail = [&](const QString& why) { return Error{fileName, 0, unreadable(why)}; };
    // What is left to read: no count in the answer may ask for more than that.
    auto remaining = [&] { return qint64(answer.size()) - in.device()->pos(); };

    quint32 magic = 0;
    quint16 version = 0;
    quint8 ok = 0;
    in >> magic >> version >> ok;
    if (in.status() != QDataStream::Ok || magic != kMagic)
        return fail(QStringLiteral("%1 bytes, not an import answer").arg(answer.size()));
    if (version != kVersion)
        return fail(QStringLiteral("version %1, expected %2").arg(version).arg(kVersion));
    if (!ok) {
        qint32 line = 0;
        QString message;
        in >> line >> message;
        if (in.status() != QDataStream::Ok || message.isEmpty())
            return fail(QStringLiteral("a truncated error"));
        return Error{fileName, line, message};
    }

    LoadedClip loaded;
    qint32 jointCount = 0;
    in >> loaded.clip.name >> jointCount;
    if (in.status() != QDataStream::Ok || jointCount < 0 || jointCount > remaining())
        return fail(QStringLiteral("a truncated skeleton"));
    for (qint32 j = 0; j < jointCount; ++j) {
        Joint joint;
        qint32 parent = -1;
        quint8 channelCount = 0;
        in >> joint.name >> parent >> joint.offset.x() >> joint.offset.y() >> joint.offset.z() >> channelCount;
        for (quint8 c = 0; c < channelCount && in.status() == QDataStream::Ok; ++c) {
            quint8 channel = 0;
            in >> channel;
            if (channel > quint8(Channel::Zrotation))
                return fail(QStringLiteral("channel %1 of joint %2").arg(channel).arg(j));
            joint.channels.push_back(Channel(channel));
        }
        quint8 hasEnd = 0;
        in >> hasEnd;
        if (hasEnd) {
            Eigen::Vector3d end;
            in >> end.x() >> end.y() >> end.z();
            joint.endSite = end;
        }
        if (in.status() != QDataStream::Ok)
            return fail(QStringLiteral("joint %1 is truncated").arg(j));
        joint.parent = parent;
        loaded.clip.skeleton.addJoint(std::move(joint));
    }
    if (const Status skeleton = loaded.clip.skeleton.validate(); !skeleton)
        return fail(skeleton.error().message);

    qint32 channelCount = 0;
    double frameTime = 0;
    quint64 valueCount = 0;
    in >> channelCount >> frameTime >> valueCount;
    if (in.status() != QDataStream::Ok || channelCount <= 0 || valueCount % quint64(channelCount) != 0
        || valueCount > quint64(remaining()) / sizeof(double))
        return fail(QStringLiteral("a truncated motion"));
    std::vector<double> values(valueCount);
    const qint64 bytes = qint64(valueCount * sizeof(double));
    if (in.readRawData(reinterpret_cast<char*>(values.data()), int(bytes)) != bytes)
        return fail(QStringLiteral("a truncated motion"));
    loaded.clip.motion = Motion(channelCount, frameTime, std::move(values));
    in >> loaded.warnings >> loaded.takes >> loaded.clip.metresPerUnit;
    if (in.status() != QDataStream::Ok)
        return fail(QStringLiteral("truncated after the motion"));
    if (!in.atEnd())
        return fail(QStringLiteral("%1 bytes after the end").arg(remaining()));
    if (const Status valid = loaded.clip.validate(); !valid)
        return fail(valid.error().message);
    return loaded;
}

Result<LoadedClip> importInHelper(const QString& helper, const QByteArray& bytes, const ReadOptions& options)
{
    const QString& file = options.fileName;
    QProcess process;
    process.setProgram(helper);
    QStringList arguments{file};
    if (!options.take.isEmpty())
        arguments << options.take;
    process.setArguments(arguments);
    process.start(QIODevice::ReadWrite);
    if (!process.waitForStarted())
        return Error{file, 0, QStringLiteral("cannot import: the import helper %1 did not start: %2").arg(helper, process.errorString())};
    process.write(bytes);
    process.closeWriteChannel();
    const auto cancelled = [&] { return options.cancel && options.cancel->load(); };
    QElapsedTimer clock;
    clock.start();
    while (process.state() != QProcess::NotRunning) { // checks cancel every 50 ms
        if (cancelled() || clock.elapsed() > kImportTimeoutSeconds * qint64(1000)) {
            process.kill();
            process.waitForFinished();
            if (cancelled())
                return Error{file, 0, QStringLiteral("cannot import: cancelled")};
            return Error{file, 0, QStringLiteral("cannot import: the importer did not finish within %1 minutes; the "
                                                 "file is probably damaged")
                                      .arg(kImportTimeoutSeconds / 60)};
        }
        process.waitForFinished(50); // and reads and writes the pipes meanwhile
    }
    if (cancelled())
        return Error{file, 0, QStringLiteral("cannot import: cancelled")};
    if (process.exitStatus() == QProcess::CrashExit) {
        // On Unix, QProcess reports the terminating signal as the exit code of a crash.
        const int signal = process.exitCode();
        return Error{file, 0, QStringLiteral("cannot import: the importer (Assimp) crashed on this file (%1); the file "
                                             "is damaged or uses something Assimp cannot read. MotionEvo itself was "
                                             "not affected.")
                                  .arg(signal > 0 ? QString::fromLocal8Bit(strsignal(signal))
                                                  : QStringLiteral("no signal reported"))};
    }
    if (process.exitCode() != 0) {
        const QString said = QString::fromLocal8Bit(process.readAllStandardError()).trimmed().section(QLatin1Char('\n'), -1);
        return Error{file, 0, QStringLiteral("cannot import: the import helper stopped with exit code %1%2")
                                  .arg(process.exitCode())
                                  .arg(said.isEmpty() ? QString() : QStringLiteral(": ") + said)};
    }
    return decodeImport(process.readAllStandardOutput(), file);
}

} // namespace evo
