# SPDX-License-Identifier: GPL-3.0-or-later
# The session file, over SQLite's C API: plain C++, no Qt.
find_package(SQLite3 REQUIRED)
add_library(gt_session STATIC
  schema.cpp    # the schema and its migrations, what the other parts share
  recorder.cpp  # writing a session while it is recorded
  reader.cpp    # reading it back
  edits.cpp     # the cached analysis, the library's edits, recovery
  session_csv.cpp  # import and export through the recording CSV of core/io
)
target_include_directories(gt_session PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gt_session PUBLIC gt_protocol gt_io gt_gait PRIVATE gt_sqlite SQLite::SQLite3 gt_warnings)
set_target_properties(gt_session PROPERTIES POSITION_INDEPENDENT_CODE ON)

