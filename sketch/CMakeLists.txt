# evo_sketch: the character geometry and the QPainter drawings (pose sketches, contact sheets,
# the loop's wrap chart). Qt Gui only: no Widgets, no Qt3D, no OpenGL, so the headless build
# (EVO_BUILD_GUI=OFF) has `motionevo-cli sheet` and `loop --plot` too.
add_library(evo_sketch STATIC
  charactermesh.cpp charactermesh.h
  posesketch.cpp posesketch.h
  wrapchart.cpp wrapchart.h
  sheet.cpp sheet.h
)
target_include_directories(evo_sketch PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(evo_sketch PUBLIC evo Qt6::Gui)
