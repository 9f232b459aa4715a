// The one main() of the widget and view tests (evo_add_gui_test in tests/CMakeLists.txt): a
// QApplication named after the test (its own settings, organization "MotionEvoTests"), on the
// platform the test asks for — EVO_GUI_PLATFORM "offscreen" (widgets only: forced, unless
// pictures are asked for with EVO_RENDER_SNAPSHOT_DIR) or "xcb" (views that draw: ctest sets
// QT_QPA_PLATFORM). Listing the tests at build time needs no window system at all.

#include <QApplication>
#include <QString>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    if (GTEST_FLAG_GET(list_tests))
        return RUN_ALL_TESTS();
    if (QStringLiteral(EVO_GUI_PLATFORM) == QLatin1String("offscreen") && qEnvironmentVariableIsEmpty("EVO_RENDER_SNAPSHOT_DIR"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionEvoTests"));
    QApplication::setApplicationName(QStringLiteral(EVO_GUI_TEST_NAME));
    return RUN_ALL_TESTS();
}
