// The one main() of the GUI tests (evo_add_gui_test in tests/CMakeLists.txt), set by defines:
// - EVO_GUI_APP: "widgets" (a QApplication), "gui" (a QGuiApplication: QPainter only) or "core"
//   (a QCoreApplication: signals, timers and jobs, no window system);
// - EVO_GUI_PLATFORM: "offscreen" (forced, unless pictures are asked for with
//   EVO_RENDER_SNAPSHOT_DIR) or "xcb" (views that draw: ctest sets QT_QPA_PLATFORM; without
//   $DISPLAY they run offscreen and haveDisplay() is false);
// - EVO_GUI_NO_VSYNC: a default OpenGL surface with a depth buffer and no vsync (the tile
//   view's frame rates measure drawing, not the screen's refresh);
// - EVO_GUI_ORGANIZATION and EVO_GUI_APPLICATION: the names QSettings uses ("MotionEvoTests"
//   and the test's name, so tests never touch a user's settings);
// - EVO_GUI_PRIVATE_XDG: private XDG config, data and cache folders for this process and the
//   programs it starts.
// Listing the tests at build time needs no window system at all.

#include "tests/support/guimain.h"

#include <QApplication>
#include <QDir>
#include <QGuiApplication>
#include <QString>
#include <QSurfaceFormat>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

namespace {
bool gHaveDisplay = false;
}

bool evo::test::haveDisplay()
{
    return gHaveDisplay;
}

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    if (GTEST_FLAG_GET(list_tests))
        return RUN_ALL_TESTS();
    const QLatin1String app(EVO_GUI_APP);
    if (QLatin1String(EVO_GUI_PLATFORM) == QLatin1String("offscreen")) {
        if (qEnvironmentVariableIsEmpty("EVO_RENDER_SNAPSHOT_DIR"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
    } else {
        gHaveDisplay = !qEnvironmentVariableIsEmpty("DISPLAY");
        if (!gHaveDisplay)
            qputenv("QT_QPA_PLATFORM", "offscreen");
    }
#ifdef EVO_GUI_NO_VSYNC
    QSurfaceFormat format;
    format.setDepthBufferSize(24);
    format.setSwapInterval(0);
    QSurfaceFormat::setDefaultFormat(format);
#endif
#ifdef EVO_GUI_PRIVATE_XDG
    QTemporaryDir home;
    for (const char* name : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
        qputenv(name, QDir(home.path()).filePath(QString::fromLatin1(name)).toLocal8Bit());
#endif
    std::unique_ptr<QCoreApplication> application;
    if (app == QLatin1String("widgets"))
        application = std::make_unique<QApplication>(argc, argv);
    else if (app == QLatin1String("gui"))
        application = std::make_unique<QGuiApplication>(argc, argv);
    else
        application = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral(EVO_GUI_ORGANIZATION));
    QCoreApplication::setApplicationName(QStringLiteral(EVO_GUI_APPLICATION));
    return RUN_ALL_TESTS();
}
