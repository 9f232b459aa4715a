# The headless build as a farm node makes it (cmake -P this file, from ctest):
#   cmake -DEVO_BUILD_GUI=OFF, build, cpack
# then checks that nothing of the desktop was asked for or linked, that its CLI and import helper
# run, and that its one package is motionevo-cli without Widgets, Qt3D or OpenGL dependencies.
# Arguments: SOURCE_DIR, BUILD_DIR, CXX, LAUNCHER (may be empty), SAMPLE (a BVH file), SHARED (the
# shared motions: a GLB read through the import helper).
cmake_minimum_required(VERSION 3.20)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# Configure and build from scratch, so a stale cache cannot hide a find_package.
file(REMOVE_RECURSE "${BUILD_DIR}")
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BUILD_DIR}" -G Ninja -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX} ${launcher} -DEVO_BUILD_GUI=OFF)
run("${CMAKE_COMMAND}" --build "${BUILD_DIR}" -j2)

set(failures 0)
macro(fail message)
  message(SEND_ERROR "${message}")
  math(EXPR failures "${failures} + 1")
endmacro()

# 1. find_package asked only for what is built.
file(STRINGS "${BUILD_DIR}/CMakeCache.txt" found REGEX "^Qt6[A-Za-z0-9]*_DIR:")
set(asked)
foreach(line IN LISTS found)
  string(REGEX REPLACE "_DIR:.*" "" module "${line}")
  list(APPEND asked "${module}")
endforeach()
foreach(module Qt6Core Qt6Concurrent Qt6Gui)
  if(NOT module IN_LIST asked)
    fail("the headless build did not find ${module}: ${asked}")
  endif()
endforeach()
foreach(module IN LISTS asked)
  if(module MATCHES "^Qt6(Widgets|OpenGL|OpenGLWidgets|3D.*)$")
    fail("the headless build asked for ${module} (found: ${asked})")
  endif()
endforeach()

# 2. What is built: the CLI and the import helper, not the app.
set(cli "${BUILD_DIR}/app/motionevo-cli")
set(helper "${BUILD_DIR}/app/motionevo-import")
foreach(program "${cli}" "${helper}")
  if(NOT EXISTS "${program}")
    fail("not built: ${program}")
  endif()
endforeach()
if(EXISTS "${BUILD_DIR}/app/motionevo")
  fail("the headless build built the desktop app")
endif()

# 3. What they link (their own NEEDED entries): Qt Core (and Gui for the CLI's pictures), never
#    Widgets, Qt3D or OpenGL.
foreach(program "${cli}" "${helper}")
  run(readelf -d "${program}")
  string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*\\[([^]]+)\\]" needed "${out}")
  string(REGEX REPLACE "\\(NEEDED\\)[^[]*\\[" "" needed "${needed}")
  string(REPLACE "]" "" needed "${needed}")
  if(NOT "libQt6Core.so.6" IN_LIST needed)
    fail("${program} does not link Qt Core: ${needed}")
  endif()
  foreach(library IN LISTS needed)
    if(library MATCHES "^lib(Qt6(Widgets|OpenGL|OpenGLWidgets|3D[A-Za-z]*)|GL|GLX|OpenGL|EGL)\\.so")
      fail("${program} links ${library}")
    endif()
  endforeach()
  message(STATUS "${program}: ${needed}")
endforeach()

# 4. They run: the CLI reads the sample, and a GLB through the import helper (no warning that
#    Assimp had to run in the CLI's own process).
execute_process(COMMAND "${cli}" info "${SAMPLE}" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "\"joint_count\":21[,}]")
  fail("motionevo-cli info ${SAMPLE}: exit ${code}\n${out}\n${err}")
endif()
execute_process(COMMAND "${cli}" info "${SHARED}/khronos_fox.glb" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES "\"joint_count\":24[,}]" OR err MATCHES "warning")
  fail("motionevo-cli info khronos_fox.glb: exit ${code}\n${out}\n${err}")
endif()

# 5. Its package: motionevo-cli alone, with dependencies computed from those two programs.
set(packages "${BUILD_DIR}/packages")
run(cpack -G DEB -B "${packages}" WORKING_DIRECTORY "${BUILD_DIR}")
file(GLOB debs RELATIVE "${packages}" "${packages}/*.deb")
if(NOT debs STREQUAL "motionevo-cli_0.1.0_amd64.deb")
  fail("the headless build packaged ${debs}, not motionevo-cli_0.1.0_amd64.deb alone")
else()
  run(dpkg-deb -f "${packages}/${debs}" Depends)
  string(STRIP "${out}" depends)
  foreach(package libqt6core6 libqt6gui6 libassimp5)
    if(NOT depends MATCHES "(^|, )${package}( |,|$)")
      fail("motionevo-cli's Depends lacks ${package}: ${depends}")
    endif()
  endforeach()
  if(depends MATCHES "libqt6widgets|libqt63d|libqt6opengl|libgl1|libopengl|motionevo")
    fail("motionevo-cli depends on the desktop: ${depends}")
  endif()
  message(STATUS "motionevo-cli Depends: ${depends}")
endif()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} check(s) failed")
endif()
message(STATUS "headless build: checked")
