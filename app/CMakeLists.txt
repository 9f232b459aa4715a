# app/: only main.cpp files and argument parsing.
qt_add_executable(motionevo WIN32 motionevo/main.cpp)
target_link_libraries(motionevo PRIVATE evo_ui)

qt_add_executable(motionevo-cli cli/main.cpp)
target_link_libraries(motionevo-cli PRIVATE evo evo_sketch) # evo_sketch (Qt Gui): `sheet`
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

install(TARGETS motionevo motionevo-cli RUNTIME DESTINATION bin)
install(TARGETS motionevo-import RUNTIME DESTINATION libexec/motionevo)
