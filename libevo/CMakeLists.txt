# libevo: the engine. Qt Core + Concurrent, Eigen and Assimp only.
set(EVO_SOURCES
  core/error.cpp
  core/numbers.cpp
  motion/channel.cpp
  motion/skeleton.cpp
  motion/motion.cpp
  motion/rotation.cpp
  motion/rotationchannels.cpp
  motion/signedaxis.cpp
  motion/reframe.cpp
  motion/forwardkinematics.cpp
  curves/channelcurve.cpp
  deform/channelref.cpp
  deform/deformers.cpp
  deform/lattice.cpp
  deform/scaleoffset.cpp
  deform/displacement.cpp
  deform/searchspace.cpp
  deform/genotypes.cpp
  deform/starterspace.cpp
  deform/bodyaxes.cpp
  deform/binding.cpp
  deform/loop.cpp
  io/motionformat.cpp
  io/atomicsave.cpp
  io/bvhformat.cpp
  io/bvhreader.cpp
  io/bvhwriter.cpp
  io/assimpformat.cpp
  io/assimpscene.cpp
  io/assimpiosystem.cpp
  io/importhelper.cpp
  io/fbxwriter.cpp
  io/gltfwriter.cpp
  io/colladawriter.cpp
  io/jsonreport.cpp
  io/contactsjson.cpp
  io/projectfile.cpp
  io/jsonreader.cpp
  io/jsonstream.cpp
  io/filterreport.cpp
  io/pipeline.cpp
  io/exportprofile.cpp
  filters/obb.cpp
  filters/selfcollision.cpp
  motion/bodyparts.cpp
  motion/bodyroles.cpp
  motion/mirror.cpp
  motion/retarget.cpp
  motion/massmodel.cpp
  filters/convexhull.cpp
  filters/contacts.cpp
  filters/balance.cpp
  filters/footskate.cpp
  filters/judging.cpp
  core/random.cpp
  evolve/reproduction.cpp
  evolve/dispersion.cpp
  evolve/evaluation.cpp
  evolve/filtertable.cpp
  evolve/breeding.cpp
  evolve/session.cpp
  io/sessionfile.cpp
  evolve/benchmark.cpp
  evolve/amplify.cpp
  evolve/footlock.cpp
  evolve/variety.cpp
  io/amplifyfolder.cpp
  io/bodyreport.cpp
  io/retargetmap.cpp
  io/amplifymerge.cpp
)
list(TRANSFORM EVO_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(EVO_SOURCES "${EVO_SOURCES}" CACHE INTERNAL "libevo sources")

add_library(evo STATIC ${EVO_SOURCES})
target_include_directories(evo PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(evo
  PUBLIC Qt6::Core Eigen3::Eigen
  PRIVATE Qt6::Concurrent assimp::assimp)

# The dependency rule (DESIGN.md §4): the engine never links GUI modules.
# Checked on the evaluated link interface at generate time, so adding e.g.
# Qt6::Widgets to evo stops the configure step.
function(evo_forbid_gui_links target)
  get_target_property(libs ${target} LINK_LIBRARIES)
  get_target_property(ilibs ${target} INTERFACE_LINK_LIBRARIES)
  list(APPEND libs ${ilibs})
  foreach(lib IN LISTS libs)
    if(lib MATCHES "Qt6?::(Gui|Widgets|OpenGL|OpenGLWidgets|3D.*)|OpenGL::|^GL$")
      message(FATAL_ERROR "${target} links ${lib}: libevo must stay Qt Core/Concurrent + Eigen + Assimp")
    endif()
  endforeach()
endfunction()
# Deferred to the end of the top-level directory so later target_link_libraries calls are seen too.
cmake_language(DEFER DIRECTORY "${PROJECT_SOURCE_DIR}" CALL evo_forbid_gui_links evo)
