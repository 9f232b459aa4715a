// The Debian packages as a user's machine gets them: `cpack -G DEB` from this build makes
// motionevo (the app) and motionevo-cli (the command line, for farm nodes); then their control
// fields, their files, and the desktop entry, AppStream metadata and MIME type checked by the
// tools the desktop itself uses. Label `package`.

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

// The two packages, built once (ctest runs every test in a process of its own, and cpack takes
// a while): their paths, and one folder both were unpacked into, as a machine that installed
// motionevo (and so motionevo-cli) has them.
struct Built {
    QTemporaryDir dir;
    QString app, cli, root, log;
};

const Built& packages()
{
    static Built* built = [] {
        auto* b = new Built;
        const ProcessRun cpack = run(QStringLiteral("cpack"), {QStringLiteral("-G"), QStringLiteral("DEB"), QStringLiteral("-B"), b->dir.path()},
                                     QStringLiteral(EVO_BUILD_DIR));
        b->log = cpack.out;
        const QDir dir(b->dir.path());
        if (cpack.exitCode == 0 && dir.entryList({QStringLiteral("*.deb")}).size() == 2) {
            b->app = dir.filePath(QStringLiteral("motionevo_0.1.0_amd64.deb"));
            b->cli = dir.filePath(QStringLiteral("motionevo-cli_0.1.0_amd64.deb"));
            b->root = dir.filePath(QStringLiteral("root"));
            for (const QString& deb : {b->app, b->cli})
                run(QStringLiteral("dpkg-deb"), {QStringLiteral("-x"), deb, b->root});
        }
        return b;
    }();
    return *built;
}

QString field(const QString& deb, const char* name)
{
    return run(QStringLiteral("dpkg-deb"), {QStringLiteral("-f"), deb, QString::fromLatin1(name)}).out.trimmed();
}

// The files a package installs, sorted, without the leading "./" and without folders.
QStringList contents(const QString& deb)
{
    QStringList files;
    for (const QString& line : run(QStringLiteral("dpkg-deb"), {QStringLiteral("-c"), deb}).out.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
        if (!line.startsWith(QLatin1Char('d')))
            files << line.section(QLatin1String(" ./"), 1).section(QLatin1String(" -> "), 0, 0);
    files.sort();
    return files;
}

bool dependsOn(const QString& depends, const QString& package)
{
    return depends.contains(QRegularExpression(QStringLiteral("(^|, )%1( \\(|,|$)").arg(QRegularExpression::escape(package))));
}

QString installed(const QString& path)
{
    return QDir(packages().root).filePath(path);
}

void checkControlFieldsAndComputedDependencies()
{
    const QString app = packages().app, cli = packages().cli;
    EXPECT_EQ(field(app, "Package"), QStringLiteral("motionevo"));
    EXPECT_EQ(field(cli, "Package"), QStringLiteral("motionevo-cli"));
    for (const QString& deb : {app, cli}) {
        EXPECT_EQ(field(deb, "Version"), QStringLiteral("0.1.0"));
        EXPECT_EQ(field(deb, "Architecture"), QStringLiteral("amd64"));
        EXPECT_EQ(field(deb, "Section"), QStringLiteral("graphics"));
    }
    EXPECT_TRUE(field(cli, "Description").startsWith(QStringLiteral("MotionEvo's command line, for scripts and render farms\n")))
        << field(cli, "Description").toStdString();
    // Computed by dpkg-shlibdeps from each package's binaries. The app: the Qt 6 and Qt3D
    // libraries, and the command line package of the same version (its import helper).
    const QString appDepends = field(app, "Depends");
    for (const char* package : {"libqt6core6", "libqt6gui6", "libqt6widgets6", "libqt6concurrent6", "libqt63dcore6",
                                "libqt63drender6", "libqt63dextras6", "libassimp5", "libstdc++6"})
        EXPECT_TRUE(dependsOn(appDepends, QString::fromLatin1(package))) << package << " missing from: " << appDepends.toStdString();
    EXPECT_TRUE(appDepends.contains(QStringLiteral("motionevo-cli (= 0.1.0)"))) << appDepends.toStdString();
    EXPECT_EQ(field(app, "Recommends"), QStringLiteral("libgl1-mesa-dri"));
    // The command line: Qt Core, Concurrent and Gui and Assimp, nothing of the desktop.
    const QString cliDepends = field(cli, "Depends");
    for (const char* package : {"libqt6core6", "libqt6gui6", "libqt6concurrent6", "libassimp5", "libstdc++6"})
        EXPECT_TRUE(dependsOn(cliDepends, QString::fromLatin1(package))) << package << " missing from: " << cliDepends.toStdString();
    for (const char* desktop : {"libqt6widgets6", "libqt63dcore6", "libqt63drender6", "libqt6opengl6", "libqt6openglwidgets6", "motionevo"})
        EXPECT_FALSE(dependsOn(cliDepends, QString::fromLatin1(desktop))) << desktop << " in: " << cliDepends.toStdString();
    EXPECT_EQ(field(cli, "Recommends"), QString());
}

void checkWhatEachPackageHolds()
{
    const QStringList cli = contents(packages().cli), app = contents(packages().app);
    EXPECT_EQ(cli, (QStringList{QStringLiteral("usr/bin/motionevo-cli"), QStringLiteral("usr/libexec/motionevo/motionevo-import"),
                                QStringLiteral("usr/share/doc/motionevo-cli/README.md"),
                                QStringLiteral("usr/share/motionevo/samples/walk.bvh"),
                                QStringLiteral("usr/share/motionevo/samples/walk.motionevo")}))
        << cli.join(QLatin1Char(' ')).toStdString();
    EXPECT_TRUE(app.contains(QStringLiteral("usr/bin/motionevo")));
    for (const QString& file : cli)
        EXPECT_FALSE(app.contains(file)) << file.toStdString() << " is in both packages";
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
                             "usr/share/motionevo/samples/walk.bvh", "usr/share/doc/motionevo/README.md",
                             "usr/share/doc/motionevo-cli/README.md"})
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
    ASSERT_FALSE(packages().app.isEmpty()) << "cpack made not the two packages:\n" << packages().log.toStdString();
    {
        SCOPED_TRACE("control fields and computed dependencies");
        checkControlFieldsAndComputedDependencies();
    }
    {
        SCOPED_TRACE("what each package holds");
        checkWhatEachPackageHolds();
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
