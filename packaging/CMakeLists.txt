# Installation layout and the Debian packages (`cpack -G DEB` in the build directory):
#   motionevo-cli  the command line and the import helper, the samples: Qt Core, Concurrent, Gui
#                  and Assimp only, for farm nodes (the headless build makes only this one);
#   motionevo      the desktop app, its desktop entry, metadata, MIME type and icons; depends on
#                  motionevo-cli of the same version (the app imports through its helper).
include(GNUInstallDirs)
set(linux "${CMAKE_CURRENT_SOURCE_DIR}/linux")

# The bundled sample, to start from (the app and `bench` also have it built in).
install(FILES "${PROJECT_SOURCE_DIR}/resources/samples/walk.motionevo" "${PROJECT_SOURCE_DIR}/resources/samples/walk.bvh"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/motionevo/samples" COMPONENT cli)
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/motionevo-cli" COMPONENT cli)

if(EVO_BUILD_GUI)
  # The desktop entry, AppStream metadata, the .motionevo MIME type and the icon: double-clicking a
  # project opens it in MotionEvo (dpkg's triggers update the desktop, MIME and icon caches).
  install(FILES "${linux}/org.motionevo.motionevo.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications" COMPONENT gui)
  install(FILES "${linux}/org.motionevo.motionevo.metainfo.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo" COMPONENT gui)
  install(FILES "${linux}/motionevo-mime.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME motionevo.xml COMPONENT gui)
  install(FILES "${linux}/motionevo.svg" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps" COMPONENT gui)
  foreach(size 16 24 32 48 64 128 256)
    install(FILES "${linux}/icons/${size}x${size}/motionevo.png"
            DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps" COMPONENT gui)
  endforeach()
  install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/motionevo" COMPONENT gui)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME motionevo)
set(CPACK_PACKAGE_VENDOR "MotionEvo")
set(CPACK_PACKAGE_CONTACT "MotionEvo developers <dev@motionevo.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEB_COMPONENT_INSTALL ON)
# Each package's description below starts with its own summary line; an empty common summary
# keeps CPack from putting the project's description before it.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Dependencies are computed from each package's binaries (dpkg-shlibdeps): Qt 6, Assimp and what
# they need, and for the app Qt Widgets and Qt3D. The Qt platform and Qt3D renderer plugins come
# with libqt6gui6 and libqt63drender6, which that finds.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON) # motionevo: Depends motionevo-cli (= version)

set(CPACK_DEBIAN_CLI_PACKAGE_NAME motionevo-cli)
set(CPACK_DEBIAN_CLI_DESCRIPTION
    "MotionEvo's command line, for scripts and render farms
motionevo-cli runs MotionEvo's engine without a display: it reads BVH, FBX, glTF and Collada
clips, builds starter projects, breeds scripted generations, amplifies a library into crowds of
motion variants (sharded across a farm's array tasks and merged), retargets, loops and mirrors
clips, and exports for Blender, Unity, Unreal and Maya. It needs no Qt Widgets, Qt3D or OpenGL.")
set(CPACK_DEBIAN_GUI_PACKAGE_NAME motionevo)
set(CPACK_DEBIAN_GUI_DESCRIPTION
    "Interactive evolution of motion variants from one clip
MotionEvo grows whole families of stylised motion variants from one input clip by interactive
evolution: lattice deformers on the animation curves bound to genes, a population of animated
characters to pick parents from, balance, self-collision and look-alike filters, a library, and
export to BVH, FBX and glTF.")
# Software OpenGL is only a recommendation of the app (a GPU driver does as well).
set(CPACK_DEBIAN_GUI_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
cpack_add_component(cli DISPLAY_NAME "Command line")
if(EVO_BUILD_GUI)
  cpack_add_component(gui DISPLAY_NAME "Desktop app" DEPENDS cli)
endif()
