// SPDX-License-Identifier: GPL-3.0-or-later
// gaittracker-kit-emulator: a kit (or four WitMotion modules) on a pseudo-terminal, for the demo,
// the tests and anyone without the hardware. See --help.
#include "app/kit-emulator/emulator.h"
#include "core/io/errors.h"
#include "core/io/recording_csv.h"
#include "core/sim/scenario.h"
#include "core/sim/simulate.h"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

namespace {

std::atomic<bool> gStop{false};
void onSignal(int) { gStop = true; }

constexpr const char* kUsage =
    "usage: gaittracker-kit-emulator --recording REC.csv | --scenario NAME [options]\n"
    "  --scenario NAME            stream a simulated walk (gaittracker-cli simulate --list)\n"
    "  --protocol kit|witmotion   what to speak (default kit; witmotion opens four ports)\n"
    "  --link PATH                keep a symbolic link PATH to the pty (PATH-0..3 for witmotion)\n"
    "  --baud N                   pace the output to N baud (default 115200)\n"
    "  --speed X                  X times real time (default 1)\n"
    "  --autostart                stream without waiting for the START command\n"
    "  --loop                     start the recording again at its end\n"
    "  --drop-rate R              drop a fraction R of the frames\n"
    "  --corrupt-rate R           flip one bit in a fraction R of the frames\n"
    "  --disconnect-at S --disconnect-for N   close the pty at recording time S for N seconds\n"
    "  --stall-at S --stall-for N             send nothing for N seconds, then the backlog\n"
    "  --first-counter N          the device's sample counter at the start (to test its wrap)\n"
    "  --clock-offset M:S --clock-drift M:PPM WitMotion module M's clock error\n"
    "  --seed N                   seed of the fault generator and of the simulated walk\n";

bool number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(v);
}

int usage(const std::string& why) {
  std::cerr << "gaittracker-kit-emulator: " << why << "\n" << kUsage;
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  gt::emu::Options o;
  std::string recording, scenarioName;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    double x = 0.0;
    if (a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--autostart") {
      o.startStreaming = true;
    } else if (a == "--loop") {
      o.loop = true;
    } else if (!value(v)) {
      return usage("unknown option or missing value: " + a);
    } else if (a == "--recording") {
      recording = v;
    } else if (a == "--scenario") {
      scenarioName = v;
    } else if (a == "--link") {
      o.linkPath = v;
    } else if (a == "--protocol") {
      if (v != "kit" && v != "witmotion") return usage("--protocol is kit or witmotion");
      o.protocol = v == "kit" ? gt::emu::Protocol::Kit : gt::emu::Protocol::WitMotion;
    } else if (a == "--clock-offset" || a == "--clock-drift") {
      const auto colon = v.find(':');
      double m = 0.0;
      if (colon == std::string::npos || !number(v.substr(0, colon), m) || !number(v.substr(colon + 1), x) || m < 0 ||
          m > 3) {
        return usage(a + " takes MODULE:VALUE with MODULE 0-3");
      }
      (a == "--clock-offset" ? o.clockOffsetS : o.clockDriftPpm)[static_cast<std::size_t>(m)] = x;
    } else if (!number(v, x)) {
      return usage(a + " needs a number, not '" + v + "'");
    } else if (a == "--baud") {
      o.baud = static_cast<int>(x);
    } else if (a == "--speed") {
      o.speed = x;
    } else if (a == "--drop-rate") {
      o.dropRate = x;
    } else if (a == "--corrupt-rate") {
      o.corruptRate = x;
    } else if (a == "--disconnect-at") {
      o.disconnectAtS = x;
    } else if (a == "--disconnect-for") {
      o.disconnectForS = x;
    } else if (a == "--stall-at") {
      o.stallAtS = x;
    } else if (a == "--stall-for") {
      o.stallForS = x;
    } else if (a == "--first-counter") {
      o.firstCounter = static_cast<std::uint32_t>(x);
    } else if (a == "--seed") {
      o.seed = static_cast<std::uint64_t>(x);
    } else {
      return usage("unknown option " + a);
    }
  }
  if (recording.empty() == scenarioName.empty()) return usage("give one of --recording REC.csv and --scenario NAME");
  try {
    gt::emu::Emulator emulator(recording.empty() ? gt::sim::simulate(gt::sim::scenario(scenarioName), o.seed).recording
                                                 : gt::io::readRecordingCsv(recording),
                               o);
    emulator.open();
    const auto slaves = emulator.slavePaths();
    const auto links = emulator.linkPaths();
    for (std::size_t i = 0; i < slaves.size(); ++i) {
      std::cout << "port " << slaves[i];
      if (i < links.size()) std::cout << " (link " << links[i] << ")";
      std::cout << "\n";
    }
    std::cout.flush();
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    emulator.run(gStop);
    const auto& c = emulator.counters();
    std::cout << "sent " << c.samplesSent.load() << " samples; dropped " << c.framesDropped.load() << ", corrupted "
              << c.framesCorrupted.load() << ", lost " << c.framesLost.load() << "\n";
    for (const std::string& l : links) std::remove(l.c_str());
  } catch (const std::exception& e) {
    std::cerr << "gaittracker-kit-emulator: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
