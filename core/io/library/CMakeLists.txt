# SPDX-License-Identifier: GPL-3.0-or-later
# The session library: the index beside the session files, and patient archives to share
# (optionally pseudonymised and encrypted with libsodium). Plain C++, no Qt.
find_package(SQLite3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
add_library(gt_library STATIC
  library.cpp
  archive.cpp
)
target_include_directories(gt_library PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gt_library PUBLIC gt_session gt_clinical gt_io PRIVATE gt_sqlite SQLite::SQLite3 PkgConfig::SODIUM gt_warnings)
set_target_properties(gt_library PROPERTIES POSITION_INDEPENDENT_CODE ON)
