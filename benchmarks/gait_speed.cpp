// SPDX-License-Identifier: GPL-3.0-or-later
// How fast the core analysis is (issue 2): a six-minute walk of four sensors at 100 Hz analysed
// whole, the orientation filter's cost per sensor sample (ours and the paper's), and with
// `--memory` the peak resident memory of analysing a one-hour recording. Prints figures; asserts
// nothing. Run it on a quiet machine: `gait_speed --benchmark_repetitions=5`.
#include "core/gait/orientation.h"
#include "core/gait/pipeline.h"
#include "core/sim/simulate.h"

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace {

const gt::Recording& sixMinuteWalk() {
  static const gt::Recording r = gt::sim::simulate(gt::sim::scenario("six-minute-walk"), 1).recording;
  return r;
}

void analyzeSixMinuteWalk(benchmark::State& state) {
  const gt::Recording& rec = sixMinuteWalk();
  for (auto _ : state) {
    const gt::AnalysisResult r = gt::analyze(rec);
    benchmark::DoNotOptimize(r.poses.data());
  }
  state.counters["frames"] = static_cast<double>(rec.frames.size());
  state.counters["recording_s"] = rec.durationS();
}

// One sensor's samples of the walk, run through the filter again and again.
void orientationUpdate(benchmark::State& state, gt::OrientationMethod method) {
  const gt::Recording& rec = sixMinuteWalk();
  const auto shank = static_cast<std::size_t>(gt::Segment::LeftShank);
  gt::OrientationParams params;
  params.method = method;
  gt::OrientationFilter filter(params, rec.rateHz);
  filter.reset(rec.frames.front().imu[shank].accSensorMs2.cast<double>(), Eigen::Vector3d::Zero());
  const double dtS = 1.0 / rec.rateHz;
  std::size_t k = 0;
  for (auto _ : state) {
    const gt::ImuSample& s = rec.frames[k].imu[shank];
    filter.update(s.gyrSensorRadS.cast<double>(), s.accSensorMs2.cast<double>(), dtS);
    benchmark::DoNotOptimize(filter.orientation());
    if (++k == rec.frames.size()) k = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void orientationOurs(benchmark::State& state) { orientationUpdate(state, gt::OrientationMethod::InertialTilt); }
void orientationPaper(benchmark::State& state) { orientationUpdate(state, gt::OrientationMethod::PaperComplementary); }

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss; // kilobytes on Linux
}

// Ten six-minute walks end to end, each after the standing start of the next: an hour, with
// stops that the analysis treats as the pauses they are.
int measureHourMemory() {
  const gt::Recording& walk = sixMinuteWalk();
  gt::Recording hour;
  hour.rateHz = walk.rateHz;
  hour.ranges = walk.ranges;
  const std::int64_t span = walk.frames.back().index + 1;
  hour.frames.reserve(walk.frames.size() * 10);
  for (int part = 0; part < 10; ++part) {
    for (gt::Frame f : walk.frames) {
      f.index += part * span;
      hour.frames.push_back(f);
    }
  }
  const long beforeKb = peakRssKb();
  const gt::AnalysisResult r = gt::analyze(hour);
  const long afterKb = peakRssKb();
  std::printf("one-hour recording: %zu frames, %.0f s, %zu strides\n", hour.frames.size(), hour.durationS(),
              r.strides.size());
  std::printf("peak resident memory: %.1f MB in all (%.1f MB before the analysis, the recording included)\n",
              static_cast<double>(afterKb) / 1024.0, static_cast<double>(beforeKb) / 1024.0);
  return 0;
}

} // namespace

BENCHMARK(analyzeSixMinuteWalk)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(orientationOurs);
BENCHMARK(orientationPaper);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--memory") == 0) return measureHourMemory();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
