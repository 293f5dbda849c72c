# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop integration and the Debian package (cpack -G DEB in the build folder).
if(GT_BUILD_GUI)
  install(FILES org.gaittracker.GaitTracker.desktop DESTINATION share/applications)
  install(FILES org.gaittracker.GaitTracker.metainfo.xml DESTINATION share/metainfo)
  install(FILES gaittracker.svg DESTINATION share/icons/hicolor/scalable/apps RENAME org.gaittracker.GaitTracker.svg)
  install(FILES gaittracker-session.xml DESTINATION share/mime/packages RENAME gaittracker.xml)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gaittracker)
set(CPACK_PACKAGE_VENDOR "The GaitTracker developers")
set(CPACK_PACKAGE_CONTACT "The GaitTracker developers <maintainers@gaittracker.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${PROJECT_HOMEPAGE_URL})
# The libraries the executables link come from dpkg-shlibdeps; what Qt loads as plugins at run
# time (the X11 platform, Qt3D's OpenGL renderer, the SVG icon engine) and software OpenGL for
# machines without a GPU driver are listed by hand.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(GT_BUILD_GUI)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6gui6, libqt63drender6, libqt6svg6, libgl1-mesa-dri, libglx-mesa0")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bluez, rfkill")
endif()
include(CPack)
