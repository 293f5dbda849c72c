// SPDX-License-Identifier: GPL-3.0-or-later
// The four IMUs: where each sits on its segment, how it moves against the bone, what it would
// read if it were perfect (specific force and angular rate from the exact kinematics), and the
// errors of a real MPU-9250.
#pragma once

#include "core/gait/types.h"
#include "core/sim/random.h"
#include "core/sim/scenario.h"
#include "core/sim/walker.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace gt::sim {

// What is true of one sensor's mounting. Positions and orientations are in the segment frame
// (see BodyState); sensorToSegment maps sensor-frame vectors into it.
struct SensorTruth {
  Segment segment = Segment::LeftThigh;
  SensorPlacement nominal; // as the scenario places it
  SensorPlacement mounted; // as it really sits from the start (perturbed, or randomly turned)
  bool slips = false;
  double slipStartS = 0.0, slipEndS = 0.0;
  SensorPlacement afterSlip; // where it sits once the strap has slipped (= mounted without a slip)
};

// A sensor's exact pose in the global frame: sensor-frame vectors map by `orientation`.
struct SensorPose {
  Eigen::Vector3d positionM = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// What a perfect sensor reads, in its own frame, in double precision.
struct ExactImu {
  Eigen::Vector3d accSensorMs2 = Eigen::Vector3d::Zero(); // specific force: acceleration minus gravity
  Eigen::Vector3d gyrSensorRadS = Eigen::Vector3d::Zero();
};

class SensorRig {
public:
  // Draws the mounting perturbations, random orientations and soft-tissue impacts from `seed`.
  SensorRig(const Scenario& scenario, const Walker& walker, std::uint64_t seed);

  SensorPose pose(Segment segment, const BodyState& body) const;
  // Differentiates the exact kinematics: sixth-order-accurate central differences over a 0.5 ms
  // step of the walker, which is a smooth function of time.
  std::array<ExactImu, kSegmentCount> exact(double t) const;
  const std::array<SensorTruth, kSegmentCount>& truth() const { return truth_; }

  static constexpr double kStepS = 5e-4;

private:
  struct Impact {
    double timeS;
    Eigen::Vector3d shiftM;   // amplitude and direction, segment frame
    Eigen::Vector3d rotation; // rad, segment frame
  };
  // One axis of a slow random turn or shift: a sum of sinusoids.
  struct Sinusoid {
    double amplitude, frequencyHz, phaseRad;
  };
  using Wave = std::array<std::vector<Sinusoid>, 3>;
  SensorPlacement placementAt(Segment s, double t) const;
  double walkingEnvelope(double t) const; // 1 while walking, 0 standing, eased between
  const Walker& walker_;
  Eigen::Vector3d gravity_;
  SoftTissueSpec soft_;
  std::array<SensorTruth, kSegmentCount> truth_{};
  std::array<std::vector<Impact>, kSegmentCount> impacts_{};
  std::array<Wave, kSegmentCount> wobble_{}, restTurn_{}, restShift_{};
};

// The chip's digital low-passes (ImuErrorSpec::accBandwidthHz, gyrBandwidthHz): a second-order Butterworth on every
// channel of the exact readings, stepped at `filterOversampling` times the output rate by the
// trapezoidal rule (so an uneven step, the sampling jitter, needs no new coefficients).
class SensorBandwidth {
public:
  SensorBandwidth(const ImuErrorSpec& spec, double rateHz);
  // The filtered readings at t, stepping from the previous call's time; the first call starts
  // the filter settled on the exact readings there. Off (bandwidth 0 or errors off): exact(t).
  std::array<ExactImu, kSegmentCount> advance(const SensorRig& rig, double t);

private:
  static constexpr int kChannels = 6 * kSegmentCount;
  using Channels = Eigen::Matrix<double, kChannels, 1>;
  static Channels pack(const std::array<ExactImu, kSegmentCount>& e);
  bool on_ = false, started_ = false;
  double maxStepS_ = 0.0, lastS_ = 0.0;
  Channels omega_ = Channels::Zero(); // per channel, rad/s
  Channels y_ = Channels::Zero(), dy_ = Channels::Zero(), u_ = Channels::Zero();
};

// One sensor's MPU-9250-like errors, drawn once, with their slow random states.
class ImuErrorModel {
public:
  ImuErrorModel(const ImuErrorSpec& spec, double rateHz, Rng& draws);
  // The reading at time t, dt after the previous one (for the bias walks); `noise` supplies the
  // white noise and the walks' steps.
  ImuSample apply(const ExactImu& exact, double t, double dt, Rng& noise);

private:
  struct Axis3 {
    Eigen::Matrix3d gain = Eigen::Matrix3d::Identity(); // scale and cross-axis
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d thermal = Eigen::Vector3d::Zero(); // reached after a few time constants
    Eigen::Vector3d walk = Eigen::Vector3d::Zero();
    double noiseSd = 0.0, walkSd = 0.0, fullScale = 0.0;
  };
  Eigen::Vector3f measure(Axis3& a, const Eigen::Vector3d& truth, double t, double dt, Rng& noise) const;
  ImuErrorSpec spec_;
  Axis3 acc_, gyr_;
};

} // namespace gt::sim
