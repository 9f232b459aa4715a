# evo_ui: widgets and views. May use every Qt module; talks to libevo through its API.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
add_library(evo_ui STATIC
  channelcolours.cpp channelcolours.h
  channeltree.cpp channeltree.h
  curveview.cpp curveview.h
  deformeroutliner.cpp deformeroutliner.h
  document.cpp document.h
  evolutioncontroller.cpp evolutioncontroller.h
  evolutionpanels.cpp evolutionpanels.h
  exportdialog.cpp exportdialog.h
  exportjob.cpp exportjob.h
  fieldkeys.cpp fieldkeys.h
  figures.cpp figures.h
  filefilters.cpp filefilters.h
  genepanel.cpp genepanel.h
  historypanels.cpp historypanels.h
  inspectorpanel.cpp inspectorpanel.h
  mainwindow.cpp mainwindow.h editcommands.cpp projectfiles.cpp
  binddialog.cpp binddialog.h
  statusline.cpp statusline.h
  takedialog.cpp takedialog.h
  populationview.cpp populationview.h populationexport.cpp populationlibrary.cpp populationtiles.cpp
  timelinebar.cpp timelinebar.h
)
target_include_directories(evo_ui PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(evo_ui PUBLIC evo Qt6::Widgets Qt6::Concurrent)

target_link_libraries(evo_ui PUBLIC evo_sketch)

# ui/render: the 3D character view (Qt3D behind the CharacterScene interface) and the population's
# tile grid (TileView, plain OpenGL).
find_package(Qt6 REQUIRED COMPONENTS 3DCore 3DRender 3DExtras 3DInput 3DLogic OpenGL OpenGLWidgets)
target_sources(evo_ui PRIVATE
  render/characterscene.h
  render/playback.cpp render/playback.h
  render/qt3dcharacterscene.cpp render/qt3dcharacterscene.h
  render/tilelayout.cpp render/tilelayout.h
  render/tileview.cpp render/tileview.h render/tileviewdecor.cpp
)
target_link_libraries(evo_ui PUBLIC Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput Qt6::3DLogic Qt6::OpenGL Qt6::OpenGLWidgets)
