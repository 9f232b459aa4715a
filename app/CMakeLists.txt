# app/: the entry points: argument parsing and dispatch only.

# motionevo-cli: one file per group of commands (app/cli/command.h has the table).
qt_add_executable(motionevo-cli
  cli/main.cpp
  cli/command.cpp cli/command.h
  cli/common.cpp cli/common.h
  cli/clipcommands.cpp
  cli/projectcommands.cpp
  cli/crowdcommands.cpp
  cli/sheetcommand.cpp
)
target_link_libraries(motionevo-cli PRIVATE evo evo_sketch) # evo_sketch (Qt Gui): `sheet`, `loop --plot`
# `bench` without a project times the bundled sample.
qt_add_resources(motionevo-cli "cli_samples"
  PREFIX "/samples"
  BASE "${PROJECT_SOURCE_DIR}/resources/samples"
  FILES "${PROJECT_SOURCE_DIR}/resources/samples/walk.motionevo")

# The import helper (libevo/io/importhelper.h): Assimp runs in it, in a process of its own.
qt_add_executable(motionevo-import import/main.cpp)
target_link_libraries(motionevo-import PRIVATE evo)
# libevo finds the helper beside the program or in ../libexec/motionevo; programs run from
# elsewhere in the build tree (the tests) find this build's.
set_source_files_properties("${PROJECT_SOURCE_DIR}/libevo/io/importhelper.cpp" TARGET_DIRECTORY evo
  PROPERTIES COMPILE_DEFINITIONS "EVO_IMPORT_HELPER_IN_BUILD=\"$<TARGET_FILE:motionevo-import>\"")

# Two packages (packaging/CMakeLists.txt): motionevo-cli has the command line and the import
# helper, motionevo the desktop app.
install(TARGETS motionevo-cli RUNTIME DESTINATION bin COMPONENT cli)
install(TARGETS motionevo-import RUNTIME DESTINATION libexec/motionevo COMPONENT cli)

if(EVO_BUILD_GUI)
  qt_add_executable(motionevo WIN32 motionevo/main.cpp)
  target_link_libraries(motionevo PRIVATE evo_ui)
  install(TARGETS motionevo RUNTIME DESTINATION bin COMPONENT gui)
endif()
