# SPDX-License-Identifier: GPL-3.0-or-later
# ui/device: QtCore + QtSerialPort, no widgets (serial worker, live session, recorder glue).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/device/CMakeLists.txt)
  add_subdirectory(device)
endif()
# ui/library: the session library's widgets (ui/report is added from the top level: the CLI needs it).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/library/CMakeLists.txt)
  add_subdirectory(library)
endif()
