// SPDX-License-Identifier: GPL-3.0-or-later
// The kit emulator on a thread of its own for the length of a test: started on construction,
// stopped and joined on destruction.
#pragma once

#include "app/kit-emulator/emulator.h"

#include <atomic>
#include <thread>
#include <utility>

namespace gt::testing {

struct EmulatorThread {
  emu::Emulator emulator;
  std::atomic<bool> stop{false};
  std::thread thread;
  EmulatorThread(Recording r, emu::Options o) : emulator(std::move(r), std::move(o)) {
    emulator.open();
    thread = std::thread([this] { emulator.run(stop); });
  }
  ~EmulatorThread() {
    stop = true;
    thread.join();
  }
  EmulatorThread(const EmulatorThread&) = delete;
  EmulatorThread& operator=(const EmulatorThread&) = delete;
};

} // namespace gt::testing
