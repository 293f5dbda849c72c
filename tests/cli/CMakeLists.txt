# SPDX-License-Identifier: GPL-3.0-or-later
gt_add_test(NAME test_cli_analyze SOURCES test_cli_analyze.cpp LIBS gt_io LABELS cli io)
add_dependencies(test_cli_analyze gaittracker-cli)
gt_add_test(NAME test_cli_orientation SOURCES test_cli_orientation.cpp LIBS gt_io Eigen3::Eigen LABELS cli gait)
add_dependencies(test_cli_orientation gaittracker-cli)
gt_add_test(NAME test_cli_report SOURCES test_cli_report.cpp LIBS gt_session LABELS cli report export TIMEOUT 120)
add_dependencies(test_cli_report gaittracker-cli)
gt_add_test(NAME test_cli_simulate SOURCES test_cli_simulate.cpp LIBS gt_io LABELS cli sim)
add_dependencies(test_cli_simulate gaittracker-cli)
