# Files compiled into the application: the bundled samples.
qt_add_resources(evo_ui "samples"
  PREFIX "/samples"
  BASE "${CMAKE_CURRENT_SOURCE_DIR}/samples"
  FILES "${CMAKE_CURRENT_SOURCE_DIR}/samples/walk.bvh" "${CMAKE_CURRENT_SOURCE_DIR}/samples/walk.motionevo")
# The window icon, when the installed theme icon is not there (a build run in place).
qt_add_resources(evo_ui "icons"
  PREFIX "/icons"
  BASE "${PROJECT_SOURCE_DIR}/packaging/linux/icons/256x256"
  FILES "${PROJECT_SOURCE_DIR}/packaging/linux/icons/256x256/motionevo.png")
