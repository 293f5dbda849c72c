// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/sim/simulate.h"

#include "core/sim/truth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gt::sim {

namespace {

// Independent random streams, so that one feature's draws never move another's.
enum StreamTag : std::uint64_t { kGait = 1, kErrorDraws = 2, kNoise = 3, kJitter = 4, kDrops = 5, kClocks = 6 };

double boundedNormal(Rng& rng, double sd) { return sd * std::clamp(rng.normal(), -3.0, 3.0); }

} // namespace

Rng gaitStream(std::uint64_t seed) { return Rng::stream(seed, kGait); }

Simulation simulate(const Scenario& sc, std::uint64_t seed) {
  const double rate = sc.timing.rateHz;
  if (!(rate >= 10.0 && rate <= 2000.0))
    throw std::invalid_argument("sample rate out of range: " + std::to_string(rate));
  Rng gaitRng = gaitStream(seed);
  const Walker walker(sc, gaitRng);
  const SensorRig rig(sc, walker, seed);

  Simulation sim;
  Recording& rec = sim.recording;
  rec.rateHz = rate;
  rec.t0S = 0.0;
  rec.metadata["source"] = "gaittracker simulator";
  rec.metadata["scenario"] = sc.name;
  rec.metadata["seed"] = std::to_string(seed);
  if (sc.imu.enabled) {
    for (SensorRange& r : rec.ranges) r = SensorRange{sc.imu.accFullScaleMs2, sc.imu.gyrFullScaleRadS};
  }

  Rng drawRng = Rng::stream(seed, kErrorDraws);
  std::array<ImuErrorModel, kSegmentCount> errors = {
      ImuErrorModel(sc.imu, rate, drawRng), ImuErrorModel(sc.imu, rate, drawRng), ImuErrorModel(sc.imu, rate, drawRng),
      ImuErrorModel(sc.imu, rate, drawRng)};
  Rng noiseRng = Rng::stream(seed, kNoise);
  Rng jitterRng = Rng::stream(seed, kJitter);
  Rng dropRng = Rng::stream(seed, kDrops);

  const BodyState standing = walker.state(walker.bouts().empty() ? 0.0 : walker.bouts().front().moveS);
  const std::int64_t frames = static_cast<std::int64_t>(std::floor(walker.durationS() * rate)) + 1;
  rec.frames.reserve(static_cast<std::size_t>(frames));
  sim.truth.poses.reserve(static_cast<std::size_t>(frames));
  sim.extras.walkingDirection.reserve(static_cast<std::size_t>(frames));
  SensorBandwidth bandwidth(sc.imu, rate);
  int dropLeft = 0;
  double previousSampleS = 0.0;
  for (std::int64_t k = 0; k < frames; ++k) {
    // Draws for every frame, kept or not, so that drops do not shift the noise.
    const double jitter = boundedNormal(jitterRng, sc.timing.jitterSdS);
    const bool startDrop = dropRng.uniform() < sc.timing.dropProbability;
    const int burst = 1 + static_cast<int>(dropRng.uniform() * std::max(sc.timing.maxDropBurst, 1));
    if (dropLeft == 0 && startDrop && k > 0) dropLeft = burst;
    const double gridS = static_cast<double>(k) / rate;
    const double sampleS = std::max(gridS + jitter, 0.0);
    std::array<ImuSample, kSegmentCount> imu{};
    const auto exact = bandwidth.advance(rig, sampleS);
    for (Segment seg : kAllSegments) {
      at(imu, seg) = at(errors, seg).apply(at(exact, seg), sampleS, sampleS - previousSampleS, noiseRng);
    }
    previousSampleS = sampleS;
    if (dropLeft > 0) {
      --dropLeft;
      continue;
    }
    rec.frames.push_back(Frame{k, imu});
    const BodyState body = walker.state(gridS);
    sim.truth.poses.push_back(truthPose(body, standing, k));
    sim.extras.walkingDirection.push_back(body.walkingDirection.cast<float>());
    sim.extras.maxReachDeficitM = std::max(sim.extras.maxReachDeficitM, body.reachDeficitM);
  }

  AnalysisResult& truth = sim.truth;
  truth.rateHz = rate;
  truth.t0S = 0.0;
  fillTruth(walker, truth);

  SimTruthExtras& ex = sim.extras;
  ex.body = sc.body;
  ex.sensors = rig.truth();
  ex.footprints = walker.footprints();
  ex.standingFeet = walker.standingFeet();

  if (sc.streams.enabled) {
    Rng clockRng = Rng::stream(seed, kClocks);
    for (Segment seg : kAllSegments) {
      const auto tag = static_cast<std::uint64_t>(index(seg)); // a number naming the segment's random streams
      StreamClock& c = at(ex.clocks, seg);
      c.offsetS = clockRng.symmetric(sc.streams.maxOffsetS);
      c.driftPpm = clockRng.symmetric(sc.streams.maxDriftPpm);
      Rng draws = Rng::stream(seed, 100 + tag);
      ImuErrorModel model(sc.imu, rate, draws);
      Rng noise = Rng::stream(seed, 200 + tag);
      const double speed = 1.0 + c.driftPpm * 1e-6;
      // The sensor samples when its own clock reads k / rate, with jitter against that schedule.
      const std::int64_t first = static_cast<std::int64_t>(std::ceil(c.offsetS * rate));
      const std::int64_t last = static_cast<std::int64_t>(std::floor((c.offsetS + speed * walker.durationS()) * rate));
      double previous = 0.0;
      SensorBandwidth streamBandwidth(sc.imu, rate);
      for (std::int64_t k = first; k <= last; ++k) {
        const double clockS = static_cast<double>(k) / rate;
        const double trueS = std::clamp((clockS - c.offsetS) / speed + boundedNormal(clockRng, sc.streams.jitterSdS),
                                        0.0, walker.durationS());
        const bool dropped = clockRng.uniform() < sc.streams.dropProbability;
        const ImuSample s = model.apply(at(streamBandwidth.advance(rig, trueS), seg), trueS, trueS - previous, noise);
        previous = trueS;
        if (!dropped) at(sim.streams, seg).push_back(StreamSample{clockS, s});
      }
    }
  }
  return sim;
}

} // namespace gt::sim
