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

option(EVO_BUILD_TESTS "Build the test suite and benchmarks" ON)
option(EVO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" ON)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Concurrent Gui Widgets)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp 5.2 REQUIRED)

qt_standard_project_setup()
add_compile_definitions(MOTIONEVO_VERSION="${PROJECT_VERSION}")

# Sources of libevo are listed once, so the fuzz targets can compile the same files
# with sanitizer instrumentation.
add_subdirectory(libevo)
add_subdirectory(ui)
add_subdirectory(resources)
add_subdirectory(app)
add_subdirectory(packaging)

if(EVO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
