find_package(GTest REQUIRED)
# Tests brace-initialise value types (Gene, ReadOptions, BodyFrame …) by their leading fields and
# leave the rest to their default member initializers; clang 14's -Wmissing-field-initializers
# (in -Wextra) flags exactly that, so in test code it alone is off.
set(EVO_TEST_WARNINGS $<$<CXX_COMPILER_ID:GNU,Clang>:-Wno-missing-field-initializers>)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Real clips shared with the project (CI has ../shared beside the checkout).
set(EVO_SHARED_MOTIONS "${PROJECT_SOURCE_DIR}/../shared/motions" CACHE PATH "Folder of the shared test motions")
if(NOT EXISTS "${EVO_SHARED_MOTIONS}/SOURCES.md")
  message(FATAL_ERROR "The shared motions are missing: expected ${EVO_SHARED_MOTIONS} (set EVO_SHARED_MOTIONS)")
endif()

add_library(evo_testsupport STATIC support/testdata.cpp support/testdata.h support/blender.cpp support/blender.h)
target_include_directories(evo_testsupport PUBLIC "${PROJECT_SOURCE_DIR}")
target_compile_definitions(evo_testsupport PUBLIC
  EVO_SHARED_MOTIONS="${EVO_SHARED_MOTIONS}"
  EVO_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/resources/samples"
  EVO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  EVO_TEST_SUPPORT="${CMAKE_CURRENT_SOURCE_DIR}/support"
  EVO_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions"
  EVO_CLI_PATH="$<TARGET_FILE:motionevo-cli>")
target_link_libraries(evo_testsupport PUBLIC evo GTest::gtest)

# evo_add_test(NAME SOURCES... [LIBS ...] [LABELS ...]): one GoogleTest executable whose
# cases ctest lists one by one.
function(evo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE evo_testsupport GTest::gtest_main ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${EVO_TEST_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

evo_add_test(test_core SOURCES core/test_numbers.cpp)
evo_add_test(test_motion SOURCES
  motion/test_rotation.cpp
  motion/test_forwardkinematics.cpp
  motion/test_skeleton.cpp
  motion/test_bodyroles.cpp
  motion/test_mirror.cpp
  motion/test_retarget.cpp)
evo_add_test(test_io SOURCES
  io/test_bvh_shared.cpp
  io/test_bvh_malformed.cpp
  io/test_bvh_quirks.cpp
  io/test_assimp_import.cpp
  io/test_assimp_scene.cpp
  io/test_projectfile.cpp
  io/test_failingspans.cpp
  LIBS assimp::assimp)
evo_add_test(test_deform SOURCES
  curves/test_channelcurve.cpp
  deform/test_lattice.cpp
  deform/test_deformers.cpp
  deform/test_searchspace.cpp
  deform/test_starterspace.cpp
  deform/test_genotypes.cpp
  deform/test_binding.cpp
  deform/test_loop.cpp
  deform/test_mirrorgene.cpp)
evo_add_test(test_resources SOURCES resources/test_sample.cpp)
# The format registry: claims, filters, writable keys, a round trip per writable format over
# every shared clip (read back through the import helper, as the app reads).
evo_add_test(test_formats SOURCES io/test_motionformat.cpp)
add_dependencies(test_formats motionevo-import)
evo_add_test(test_bvh_interop SOURCES io/test_bvh_interop.cpp LABELS interop)
evo_add_test(test_gltf SOURCES io/test_gltfwriter.cpp)
evo_add_test(test_gltf_interop SOURCES io/test_gltf_interop.cpp LABELS interop)
evo_add_test(test_fbx SOURCES io/test_fbxwriter.cpp)
evo_add_test(test_fbx_interop SOURCES io/test_fbx_interop.cpp LABELS interop)
evo_add_test(test_collada SOURCES io/test_colladawriter.cpp)
evo_add_test(test_collada_interop SOURCES io/test_collada_interop.cpp LABELS interop)
evo_add_test(test_exportprofile SOURCES io/test_exportprofile.cpp)
evo_add_test(test_profile_interop SOURCES io/test_profile_interop.cpp LABELS interop)
evo_add_test(test_contacts_interop SOURCES io/test_contacts_interop.cpp LABELS interop)
# The Debian package (cpack from this build tree), label package.
evo_add_test(test_package SOURCES packaging/test_package.cpp LIBS Qt6::Core Qt6::Gui LABELS package)
target_compile_definitions(test_package PRIVATE EVO_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(test_package motionevo motionevo-cli)
evo_add_test(test_cli SOURCES app/test_cli.cpp LIBS Qt6::Core Qt6::Gui LABELS cli)
target_compile_definitions(test_cli PRIVATE EVO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
add_dependencies(test_cli motionevo-cli)

# No layer includes one above it (core ← motion ← curves/filters ← deform ← evolve ← io ← sketch ←
# ui ← app), libevo stays free of Qt Gui, Widgets and Qt3D, and sketch of Widgets, Qt3D and
# OpenGL; the fixtures with violations must fail.
add_test(NAME Layering.NoLayerIncludesOneAboveIt
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake")
add_test(NAME Layering.AnUpwardIncludeIsCaught
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/violation -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake")
set_tests_properties(Layering.AnUpwardIncludeIsCaught PROPERTIES
  PASS_REGULAR_EXPRESSION "libevo/motion/upward.h \\(motion\\) includes libevo/evolve/amplify.h \\(evolve\\)")
add_test(NAME Layering.Qt3DInSketchIsCaught
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/layering/violation -P "${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake")
set_tests_properties(Layering.Qt3DInSketchIsCaught PROPERTIES
  PASS_REGULAR_EXPRESSION "sketch/usesqt3d.h includes <Qt3DCore>: sketch is Qt Gui only")

# The headless build (EVO_BUILD_GUI=OFF) configured and built for real beside this one (in
# BUILD-headless, at the same depth, so ccache finds its objects): no Qt
# Widgets, Qt3D or OpenGL asked for or linked, its CLI runs, and its package is motionevo-cli
# alone (label package).
add_test(NAME Headless.BuildsTheCliWithoutWidgetsQt3DOrOpenGL
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}-headless
                 -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -DSAMPLE=${PROJECT_SOURCE_DIR}/resources/samples/walk.bvh -DSHARED=${EVO_SHARED_MOTIONS}
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/packaging/headless_build.cmake")
set_tests_properties(Headless.BuildsTheCliWithoutWidgetsQt3DOrOpenGL PROPERTIES LABELS package TIMEOUT 1200 RUN_SERIAL TRUE)

# A real one-node Slurm cluster runs the farm script (label farm; skipped only without Slurm).
add_test(NAME Farm.SlurmArrayMergesIntoTheSingleRun
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/farm/slurm_array.sh" "$<TARGET_FILE:motionevo-cli>"
                 "${PROJECT_SOURCE_DIR}/resources/samples/walk.motionevo" "${PROJECT_SOURCE_DIR}/packaging/slurm/amplify.sbatch")
set_tests_properties(Farm.SlurmArrayMergesIntoTheSingleRun PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

add_subdirectory(bench)
if(EVO_BUILD_FUZZERS AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(fuzz)
endif()
# The project and Assimp fuzzers' regression inputs and seeds, read by the plain build.
evo_add_test(test_fuzz_regressions SOURCES io/test_fuzz_regressions.cpp)
target_compile_definitions(test_fuzz_regressions PRIVATE EVO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
# Assimp in its own process (motionevo-import), on real clips and on inputs that crash it.
evo_add_test(test_importhelper SOURCES io/test_importhelper.cpp)
target_compile_definitions(test_importhelper PRIVATE EVO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
add_dependencies(test_importhelper motionevo-import)

evo_add_test(test_collision SOURCES filters/test_selfcollision.cpp filters/test_obb.cpp)
evo_add_test(test_balance SOURCES filters/test_balance.cpp filters/test_convexhull.cpp motion/test_massmodel.cpp)
evo_add_test(test_evolve SOURCES evolve/test_reproduction.cpp evolve/test_dispersion.cpp evolve/test_session.cpp
  evolve/test_frozenjoints.cpp evolve/test_variety.cpp evolve/test_footlock.cpp evolve/test_retargetfeet.cpp)
evo_add_test(test_amplify SOURCES evolve/test_amplify.cpp io/test_amplifymerge.cpp io/test_amplifystream.cpp)

find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
# evo_add_gui_test(NAME PLATFORM offscreen|xcb SOURCES... [APP widgets|gui|core] [LIBS ...]
#                  [VIEWS] [ORGANIZATION O] [APPLICATION A] [PRIVATE_XDG]): a widget, view or
# drawing test with the shared main (support/guimain.cpp: APP is the kind of application,
# widgets by default; ORGANIZATION and APPLICATION name its settings, MotionEvoTests and the
# test by default; PRIVATE_XDG gives it private XDG folders), label gui; offscreen for widgets
# and pictures, xcb for views that draw (the suite runs under Xvfb). Links evo_ui unless APP is
# gui (drawings: evo_sketch). VIEWS: the test's windows hold a Qt3D or OpenGL view (label
# gui-views): the sanitized run checks those without LeakSanitizer (tests/run).
function(evo_add_gui_test name)
  cmake_parse_arguments(ARG "PRIVATE_XDG;VIEWS" "PLATFORM;APP;ORGANIZATION;APPLICATION" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_APP)
    set(ARG_APP widgets)
  endif()
  if(NOT ARG_ORGANIZATION)
    set(ARG_ORGANIZATION MotionEvoTests)
  endif()
  if(NOT ARG_APPLICATION)
    set(ARG_APPLICATION ${name})
  endif()
  set(ui evo_ui)
  if(ARG_APP STREQUAL "gui")
    set(ui evo_sketch)
  endif()
  add_executable(${name} ${ARG_SOURCES} support/guimain.cpp support/guimain.h)
  target_link_libraries(${name} PRIVATE evo_testsupport ${ui} Qt6::Widgets Qt6::Test GTest::gtest ${ARG_LIBS})
  target_compile_options(${name} PRIVATE ${EVO_TEST_WARNINGS})
  target_compile_definitions(${name} PRIVATE EVO_GUI_PLATFORM="${ARG_PLATFORM}" EVO_GUI_APP="${ARG_APP}"
                             EVO_GUI_ORGANIZATION="${ARG_ORGANIZATION}" EVO_GUI_APPLICATION="${ARG_APPLICATION}"
                             $<$<BOOL:${ARG_PRIVATE_XDG}>:EVO_GUI_PRIVATE_XDG>)
  # One label (gtest_discover_tests splits a list of them): gui, or gui-views for VIEWS tests;
  # ctest's -L is a regular expression, so -L gui selects both and -L views the second.
  set(label gui)
  if(ARG_VIEWS)
    set(label gui-views)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label} ENVIRONMENT QT_QPA_PLATFORM=${ARG_PLATFORM})
endfunction()

evo_add_gui_test(test_editor PLATFORM offscreen VIEWS SOURCES ui/test_editor.cpp)
target_compile_definitions(test_editor PRIVATE EVO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")

# The graph editor: channel colours, the curve view's axes, picking and lattices (offscreen).
evo_add_gui_test(test_grapheditor PLATFORM offscreen VIEWS SOURCES ui/test_grapheditor.cpp)

# The 3D character view and the editor preview's camera (Qt3D needs X: xcb), sharing
# scenetest.cpp; the population's tile grid (OpenGL) and the timeline bar, drawn under X.
evo_add_gui_test(test_render PLATFORM xcb VIEWS SOURCES ui/render/test_characterview.cpp ui/render/scenetest.cpp ui/render/scenetest.h)
evo_add_gui_test(test_previewcamera PLATFORM xcb VIEWS SOURCES ui/render/test_previewcamera.cpp ui/render/scenetest.cpp ui/render/scenetest.h)
evo_add_gui_test(test_tileview PLATFORM xcb VIEWS SOURCES ui/render/test_tileview.cpp)
target_compile_definitions(test_tileview PRIVATE EVO_GUI_NO_VSYNC)

# The editor's layout: dock widths, the channel tree's place, the toolbar, the status line.
evo_add_gui_test(test_layout PLATFORM offscreen VIEWS SOURCES ui/test_layout.cpp)

# The designer's loop in the population view, under X (the grid draws).
evo_add_gui_test(test_outliner PLATFORM offscreen SOURCES ui/test_outliner.cpp)
evo_add_gui_test(test_binddialog PLATFORM offscreen SOURCES ui/test_binddialog.cpp)

# The evolution controller (no widgets: a QCoreApplication for its jobs and signals).
evo_add_gui_test(test_evolutioncontroller PLATFORM offscreen APP core SOURCES ui/test_evolutioncontroller.cpp)

evo_add_gui_test(test_population PLATFORM xcb VIEWS SOURCES ui/test_population.cpp)

# The 2D pose sketches and contact sheets (QPainter on a QImage; a QGuiApplication, offscreen).
evo_add_gui_test(test_posesketch PLATFORM offscreen APP gui SOURCES sketch/test_posesketch.cpp)
evo_add_gui_test(test_sheet PLATFORM offscreen APP gui SOURCES sketch/test_sheet.cpp)
# The population view's docks on a real session, without the 3D grid.
evo_add_gui_test(test_panels PLATFORM offscreen SOURCES ui/test_panels.cpp)
# Every shortcut of the real main window unique, and the keys reaching it from the docks' fields (X).
evo_add_gui_test(test_shortcuts PLATFORM xcb VIEWS SOURCES ui/test_shortcuts.cpp)
evo_add_gui_test(test_export PLATFORM offscreen SOURCES ui/test_export.cpp ui/test_filefilters.cpp)

# Faults and limits (issue 8): atomic saves under injected faults and kills. The helper runs
# as a child process that the test SIGKILLs mid-save.
add_executable(evo_savehelper support/savehelper.cpp)
target_link_libraries(evo_savehelper PRIVATE evo_testsupport)
evo_add_test(test_atomicsave SOURCES io/test_atomicsave.cpp LABELS faults)
target_compile_definitions(test_atomicsave PRIVATE EVO_SAVEHELPER_PATH="$<TARGET_FILE:evo_savehelper>")
add_dependencies(test_atomicsave evo_savehelper)

# Autosave recovery: starts the real motionevo under X, SIGKILLs it, recovers in-process (named
# as the app, so both use the same autosavePath(); private XDG folders, inherited by the app).
evo_add_gui_test(test_recovery PLATFORM xcb VIEWS ORGANIZATION MotionEvo APPLICATION MotionEvo PRIVATE_XDG SOURCES ui/test_recovery.cpp)
target_compile_definitions(test_recovery PRIVATE EVO_APP_PATH="$<TARGET_FILE:motionevo>")
add_dependencies(test_recovery motionevo)

# Limits: big generated inputs read, deformed and posed in a child process that reports its
# peak memory.
add_executable(evo_loadhelper support/loadhelper.cpp)
target_link_libraries(evo_loadhelper PRIVATE evo)
evo_add_test(test_limits SOURCES io/test_limits.cpp LABELS limits)
target_compile_definitions(test_limits PRIVATE EVO_LOADHELPER_PATH="$<TARGET_FILE:evo_loadhelper>")
add_dependencies(test_limits evo_loadhelper motionevo-cli) # and the CLI: amplify's peak memory
# The population view's size guard, under X (the view draws).
evo_add_gui_test(test_largeclip PLATFORM xcb VIEWS SOURCES ui/test_largeclip.cpp)
# Filters judged against the input (issue 12), over every shared clip.
evo_add_test(test_filters SOURCES filters/test_judged.cpp)
