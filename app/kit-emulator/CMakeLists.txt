# SPDX-License-Identifier: GPL-3.0-or-later
# The emulator's engine is a library: the executable, the device tests and the latency benchmark
# drive the same code.
add_library(gt_emulator STATIC emulator.cpp)
target_include_directories(gt_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gt_emulator PUBLIC gt_protocol gt_gait PRIVATE gt_warnings util)
add_executable(gaittracker-kit-emulator main.cpp)
target_link_libraries(gaittracker-kit-emulator PRIVATE gt_emulator gt_io gt_sim gt_warnings)
install(TARGETS gaittracker-kit-emulator RUNTIME DESTINATION bin)
