# Installation layout and the Debian package (`cpack -G DEB` in the build directory).
include(GNUInstallDirs)
set(linux "${CMAKE_CURRENT_SOURCE_DIR}/linux")

# The desktop entry, AppStream metadata, the .motionevo MIME type and the icon: double-clicking a
# project opens it in MotionEvo (dpkg's triggers update the desktop, MIME and icon caches).
install(FILES "${linux}/org.motionevo.motionevo.desktop" DESTINATION "${CMAKE_INSTALL_DATADIR}/applications")
install(FILES "${linux}/org.motionevo.motionevo.metainfo.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/metainfo")
install(FILES "${linux}/motionevo-mime.xml" DESTINATION "${CMAKE_INSTALL_DATADIR}/mime/packages" RENAME motionevo.xml)
install(FILES "${linux}/motionevo.svg" DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps")
foreach(size 16 24 32 48 64 128 256)
  install(FILES "${linux}/icons/${size}x${size}/motionevo.png"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps")
endforeach()
# The bundled sample, to start from (the app also has it built in).
install(FILES "${PROJECT_SOURCE_DIR}/resources/samples/walk.motionevo" "${PROJECT_SOURCE_DIR}/resources/samples/walk.bvh"
        DESTINATION "${CMAKE_INSTALL_DATADIR}/motionevo/samples")
install(FILES "${PROJECT_SOURCE_DIR}/README.md" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/motionevo")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME motionevo)
set(CPACK_PACKAGE_VENDOR "MotionEvo")
set(CPACK_PACKAGE_CONTACT "MotionEvo developers <dev@motionevo.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Interactive evolution of motion variants from one clip")
set(CPACK_PACKAGE_DESCRIPTION
    "MotionEvo grows whole families of stylised motion variants from one input clip by interactive
evolution: lattice deformers on the animation curves bound to genes, a population of animated
characters to pick parents from, balance, self-collision and look-alike filters, a library, and
export to BVH, FBX and glTF; motionevo-cli amplifies a library into crowds.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Dependencies are computed from the binaries (dpkg-shlibdeps: Qt 6, Qt3D, Assimp and what they
# need). The Qt platform and Qt3D renderer plugins come with libqt6gui6 and libqt63drender6,
# which that finds; software OpenGL is only a recommendation (a GPU driver does as well).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
