cmake_minimum_required(VERSION 3.25)
project(MotionEvo VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Interactive evolutionary design of motion variants")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# EVO_BUILD_GUI=OFF is the headless build for farm nodes: libevo, motionevo-cli and the import
# helper, with Qt Core, Concurrent and Gui (the contact sheet draws with QPainter) but no Qt
# Widgets, Qt3D or OpenGL; `cpack` then makes the motionevo-cli package only.
option(EVO_BUILD_GUI "Build the desktop app (Qt Widgets, Qt3D, OpenGL)" ON)
if(EVO_BUILD_GUI)
  option(EVO_BUILD_TESTS "Build the test suite and benchmarks" ON)
else()
  option(EVO_BUILD_TESTS "Build the test suite and benchmarks" OFF)
  if(EVO_BUILD_TESTS)
    message(FATAL_ERROR "The test suite tests the desktop app too: build it with EVO_BUILD_GUI=ON")
  endif()
endif()
option(EVO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" ON)

# Only what is built is asked for: ui/CMakeLists.txt adds Widgets, Qt3D and OpenGL.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent Gui)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)

qt_standard_project_setup()
# Programs link only the libraries they use: Qt Gui's link interface brings OpenGL (libGLX,
# libOpenGL), which motionevo-cli never calls, and a farm node need not install.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_link_options(LINKER:--as-needed)
endif()
# Every target: the warnings (tests/run makes them errors with EVO_WERROR=ON), and Qt's strict
# string rules: no implicit const char* ↔ QString or QString → QUrl conversions, no Q_FOREACH.
option(EVO_WERROR "Treat compiler warnings as errors" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
  if(EVO_WERROR)
    add_compile_options(-Werror)
  endif()
endif()
add_compile_definitions(QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING QT_NO_FOREACH)
add_compile_definitions(MOTIONEVO_VERSION="${PROJECT_VERSION}")

# Sources of libevo are listed once, so the fuzz targets can compile the same files
# with sanitizer instrumentation.
add_subdirectory(libevo)
add_subdirectory(sketch)
if(EVO_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(EVO_BUILD_GUI)
  add_subdirectory(resources)
endif()
add_subdirectory(app)
add_subdirectory(packaging)

if(EVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
