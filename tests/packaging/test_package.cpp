// The Debian package as a user's machine gets it: `cpack -G DEB` from this build, then its
// control fields, its files, and the desktop entry, AppStream metadata and MIME type checked
// by the tools the desktop itself uses. Label `package`.

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace {

struct ProcessRun {
    int exitCode = -1;
    QString out; // stdout and stderr
};

ProcessRun run(const QString& program, const QStringList& args, const QString& workingDir = {})
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    if (!workingDir.isEmpty())
        p.setWorkingDirectory(workingDir);
    p.start(program, args);
    if (!p.waitForFinished(300000)) {
        p.kill();
        return {-1, QStringLiteral("%1 did not finish").arg(program)};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAll())};
}

// The package, built once (ctest runs every test in a process of its own, and cpack takes a
// while): its path and where it was unpacked.
struct Built {
    QTemporaryDir dir;
    QString deb, root, log;
};

const Built& package()
{
    static Built* built = [] {
        auto* b = new Built;
        const ProcessRun cpack = run(QStringLiteral("cpack"), {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("-B"), b->dir.path()},
                                     QStringLiteral(EVO_BUILD_DIR));
        b->log = cpack.out;
        const QStringList debs = QDir(b->dir.path()).entryList({QStringLiteral("*.deb")});
        if (cpack.exitCode == 0 && debs.size() == 1) {
            b->deb = QDir(b->dir.path()).filePath(debs.front());
            b->root = QDir(b->dir.path()).filePath(QStringLiteral("root"));
            run(QStringLiteral("dpkg-deb"), {QStringLiteral("-x"), b->deb, b->root});
        }
        return b;
    }();
    return *built;
}

QString field(const char* name)
{
    return run(QStringLiteral("dpkg-deb"), {QStringLiteral("-f"), package().deb, QString::fromLatin1(name)}).out.trimmed();
}

QString installed(const QString& path)
{
    return QDir(package().root).filePath(path);
}


void checkControlFieldsAndComputedDependencies()
{
    EXPECT_EQ(field("Package"), QStringLiteral("motionevo"));
    EXPECT_EQ(field("Version"), QStringLiteral("0.1.0"));
    EXPECT_EQ(field("Architecture"), QStringLiteral("amd64"));
    EXPECT_EQ(field("Section"), QStringLiteral("graphics"));
    // Computed by dpkg-shlibdeps from the binaries: the Qt 6 and Qt3D libraries and Assimp.
    const QString depends = field("Depends");
    for (const char* package : {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6concurrent6", "libqt63dcore6",
                                "libqt63drender6", "libqt63dextras6", "libassimp5", "libstdc++6"})
        EXPECT_TRUE(depends.contains(QRegularExpression(QStringLiteral("(^|, )%1( \\(|,|$)").arg(QRegularExpression::escape(QString::fromLatin1(package))))))
            << package << " missing from: " << depends.toStdString();
    EXPECT_EQ(field("Recommends"), QStringLiteral("libgl1-mesa-dri"));
}

void checkProgramsSampleAndDesktopFiles()
{
    for (const char* program : {"usr/bin/motionevo", "usr/bin/motionevo-cli", "usr/libexec/motionevo/motionevo-import"}) {
        const QFileInfo info(installed(QString::fromLatin1(program)));
        EXPECT_TRUE(info.isFile() && info.isExecutable()) << program;
    }
    for (const char* file : {"usr/share/applications/org.motionevo.motionevo.desktop",
                             "usr/share/metainfo/org.motionevo.motionevo.metainfo.xml", "usr/share/mime/packages/motionevo.xml",
                             "usr/share/icons/hicolor/scalable/apps/motionevo.svg", "usr/share/motionevo/samples/walk.motionevo",
                             "usr/share/motionevo/samples/walk.bvh", "usr/share/doc/motionevo/README.md"})
        EXPECT_TRUE(QFileInfo(installed(QString::fromLatin1(file))).isFile()) << file;
    for (int size : {16, 24, 32, 48, 64, 128, 256}) {
        const QImage icon(installed(QStringLiteral("usr/share/icons/hicolor/%1x%1/apps/motionevo.png").arg(size)));
        EXPECT_EQ(icon.size(), QSize(size, size)) << size;
    }
    // The installed command line runs on the installed sample.
    const ProcessRun info = run(installed(QStringLiteral("usr/bin/motionevo-cli")),
                         {QStringLiteral("info"), installed(QStringLiteral("usr/share/motionevo/samples/walk.bvh"))});
    ASSERT_EQ(info.exitCode, 0) << info.out.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(info.out.toUtf8()).object().value(QStringLiteral("joint_count")).toInt(), 21);
    // It imports through the import helper (no warning that Assimp runs in its own process).
    const ProcessRun fox = run(installed(QStringLiteral("usr/bin/motionevo-cli")),
                               {QStringLiteral("info"), QStringLiteral(EVO_SHARED_MOTIONS "/khronos_fox.glb")});
    ASSERT_EQ(fox.exitCode, 0) << fox.out.toStdString();
    EXPECT_FALSE(fox.out.contains(QStringLiteral("warning"))) << fox.out.toStdString();
    EXPECT_EQ(QJsonDocument::fromJson(fox.out.toUtf8()).object().value(QStringLiteral("joint_count")).toInt(), 24);
}

void checkDesktopEntryAndAppStream()
{
    const ProcessRun desktop = run(QStringLiteral("desktop-file-validate"),
                            {installed(QStringLiteral("usr/share/applications/org.motionevo.motionevo.desktop"))});
    EXPECT_EQ(desktop.exitCode, 0);
    EXPECT_EQ(desktop.out, QString()) << desktop.out.toStdString(); // not even a hint
    const ProcessRun appstream = run(QStringLiteral("appstreamcli"),
                              {QStringLiteral("validate"), QStringLiteral("--no-net"), QStringLiteral("--pedantic"),
                               installed(QStringLiteral("usr/share/metainfo/org.motionevo.motionevo.metainfo.xml"))});
    EXPECT_EQ(appstream.exitCode, 0) << appstream.out.toStdString();
    EXPECT_FALSE(appstream.out.contains(QStringLiteral("P: "))) << appstream.out.toStdString(); // no pedantic remarks
}

void checkMimeType()
{
    // What dpkg's trigger does on the user's machine: build the MIME database from the package.
    const QString mime = installed(QStringLiteral("usr/share/mime"));
    const ProcessRun update = run(QStringLiteral("update-mime-database"), {mime});
    ASSERT_EQ(update.exitCode, 0) << update.out.toStdString();
    QFile globs(QDir(mime).filePath(QStringLiteral("globs2")));
    ASSERT_TRUE(globs.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(globs.readAll()).contains(QStringLiteral(":application/x-motionevo:*.motionevo")));
    QFile desktop(installed(QStringLiteral("usr/share/applications/org.motionevo.motionevo.desktop")));
    ASSERT_TRUE(desktop.open(QIODevice::ReadOnly));
    const QString entry = QString::fromUtf8(desktop.readAll());
    EXPECT_TRUE(entry.contains(QStringLiteral("\nMimeType=application/x-motionevo;\n")));
    EXPECT_TRUE(entry.contains(QStringLiteral("\nExec=motionevo %f\n"))); // the file double-clicked is passed on
}

} // namespace

TEST(Package, DebianPackageInstallsAndIntegratesWithTheDesktop)
{
    ASSERT_FALSE(package().deb.isEmpty()) << "cpack made no package:\n" << package().log.toStdString();
    {
        SCOPED_TRACE("control fields and computed dependencies");
        checkControlFieldsAndComputedDependencies();
    }
    {
        SCOPED_TRACE("the programs, the sample and the desktop files");
        checkProgramsSampleAndDesktopFiles();
    }
    {
        SCOPED_TRACE("desktop-file-validate and appstreamcli");
        checkDesktopEntryAndAppStream();
    }
    {
        SCOPED_TRACE("project files get their MIME type and open in MotionEvo");
        checkMimeType();
    }
}
