# SPDX-License-Identifier: GPL-3.0-or-later
# The PDF report: QtGui only (QPdfWriter, QPainter), so the CLI renders it without widgets and
# the app's menu calls the same code.
find_package(Qt6 REQUIRED COMPONENTS Gui)
add_library(gt_report STATIC
  drawing.cpp
  plots.cpp
  report.cpp
)
target_include_directories(gt_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gt_report PUBLIC Qt6::Gui gt_clinical gt_gait PRIVATE gt_io gt_warnings)
