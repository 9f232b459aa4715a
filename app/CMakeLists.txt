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

install(TARGETS motionevo motionevo-cli RUNTIME DESTINATION bin)
