// Autosave recovery after a killed process: the real motionevo opens a motion file (a starter
// project, unsaved, so it is autosaved), autosaves it (MOTIONEVO_AUTOSAVE_SECONDS=1), is
// SIGKILLed; a new window here then offers the autosave and restores exactly what was open.
// Every XDG folder points into a temporary folder, so the autosave and settings are private.

#include "ui/document.h"
#include "ui/mainwindow.h"
#include "tests/support/testdata.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>

#include <gtest/gtest.h>

namespace evo {
namespace {

void answerNextMessageBox(QMessageBox::StandardButton button)
{
    QTimer::singleShot(0, [button] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* box = qobject_cast<QMessageBox*>(w))
                box->button(button)->click();
    });
}

TEST(Recovery, TheAutosaveOfAKilledAppIsOfferedAndRestoresWhatWasOpen)
{
    const QString motion = QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh");
    const QString autosave = MainWindow::autosavePath();
    ASSERT_TRUE(autosave.startsWith(qEnvironmentVariable("XDG_DATA_HOME"))) << qPrintable(autosave);
    ASSERT_FALSE(QFile::exists(autosave));

    QElapsedTimer clock;
    clock.start();
    QProcess app;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment(); // DISPLAY, XDG_*, QT_QPA_PLATFORM
    env.insert(QStringLiteral("MOTIONEVO_AUTOSAVE_SECONDS"), QStringLiteral("1"));
    app.setProcessEnvironment(env);
    app.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    app.start(QStringLiteral(EVO_APP_PATH), {motion});
    ASSERT_TRUE(app.waitForStarted(10000));
    // Waits for a complete autosave (QSaveFile: it appears only whole) that loads.
    Result<Project> saved = Error{};
    while (clock.elapsed() < 15000 && app.state() == QProcess::Running) {
        if (QFile::exists(autosave) && (saved = loadProject(autosave)).ok())
            break;
        QThread::msleep(50);
    }
    const qint64 autosavedMs = clock.elapsed();
    ASSERT_EQ(app.state(), QProcess::Running) << "motionevo exited early";
    ASSERT_TRUE(saved.ok()) << "no autosave within 15 s";
    app.kill(); // SIGKILL: no clean exit, so the autosave stays
    ASSERT_TRUE(app.waitForFinished(10000));
    EXPECT_EQ(app.exitStatus(), QProcess::CrashExit);
    ASSERT_TRUE(QFile::exists(autosave));

    // What was open: the starter project of the motion file.
    const Project opened = Document::load(motion).value().project;
    EXPECT_EQ(saved.value(), opened);

    MainWindow window;
    answerNextMessageBox(QMessageBox::Yes);
    ASSERT_TRUE(window.offerRecovery());
    EXPECT_EQ(window.document()->project(), opened);
    EXPECT_TRUE(window.document()->filePath().isEmpty()); // Save asks where to keep it
    EXPECT_TRUE(window.document()->isModified());
    answerNextMessageBox(QMessageBox::Discard);
    window.close(); // a clean exit removes the autosave
    EXPECT_FALSE(QFile::exists(autosave));
    std::printf("[ figures  ] autosave appeared %lld ms after start; whole test %lld ms\n",
                static_cast<long long>(autosavedMs), static_cast<long long>(clock.elapsed()));
}

} // namespace
} // namespace evo
