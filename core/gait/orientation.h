// SPDX-License-Identifier: GPL-3.0-or-later
// Section 4.1.1: from each sensor's local frame to its reference frame (Z against gravity,
// heading as at the start). Quaternions map sensor-frame vectors into the reference frame:
// v_ref = q v_sensor q*.
#pragma once

#include "core/gait/math.h"
#include "core/gait/types.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace gt {

enum class OrientationMethod : int {
  PaperComplementary = 0, // Eq. 3 gyro update, Madgwick gradient descent, Eq. 4-5 adaptive fusion
  InertialTilt = 1,       // ours: accelerometer low-passed in an almost-inertial frame, bias in motion
};

struct OrientationParams {
  OrientationMethod method = OrientationMethod::InertialTilt;
  // Eq. 5: c (rad/s) is the rate below which the sensor counts as still, k shapes the weight.
  double stillRateRadS = 0.1;
  double stillWeightK = 2.5;
  // Eq. 4: beta_w is the gyroscope's divergence rate, beta_a the accelerometer's convergence
  // rate; only their ratio matters. The paper gives no values: these make gamma 0.01 per
  // 100 Hz sample in motion (a tilt time constant of one second) and 0.11 when still.
  double paperBetaGyrRadS = 0.05;
  double paperBetaAccRadS = 0.000505;
  int paperGradientIterations = 5;
  // Ours: time constant of the inertial-frame accelerometer low-pass that the tilt follows.
  // Linear accelerations average out in an inertial frame over a few strides, gravity does not.
  double tiltTauS = 3.0;
  // A fast turn breaks the low-pass's premise twice: the turn's own acceleration (the velocity
  // reverses in a 180 deg turn) and an accelerometer offset, fixed in the sensor, swinging round
  // with it in the inertial frame. Both leave a tilt transient that lasts a time constant. While
  // the heading turns faster than turnRateRadS, and turnRecoveryS after, the tilt follows a
  // faster low-pass (turnTiltTauS); the slow one restarts from it. turnRateRadS 0: off.
  double turnRateRadS = 0.8;
  double turnRecoveryS = 3.0;
  double turnTiltTauS = 1.0;
  bool estimateBiasInMotion = true;
  double biasTauS = 100.0;         // how slowly the in-motion bias estimate may move
  double maxBiasChangeRadS = 0.05; // clamp on the change from the standing estimate
  double restGyrRadS = 0.035;      // at rest: rate below 2 deg/s ...
  double restAccMs2 = 0.5;         // ... and acceleration within this of its local mean ...
  double restMinS = 1.5;           // ... for at least this long
  double restBiasTauS = 2.0;       // bias learning while at rest
};

// The reference frame's attitude from a gravity reading: Z against gravity, heading from the
// horizontal projection of the sensor's X axis, or of its Y axis turned by -90 deg about Z when
// X is within 30 deg of vertical (Eq. 2's Euler angles are singular there).
Eigen::Quaterniond attitudeFromGravity(const Eigen::Vector3d& accSensorMs2);

// What the filter knows besides the attitude, returned by value so tests and plots can look in.
struct OrientationDiagnostics {
  Eigen::Vector3d gyrBiasRadS = Eigen::Vector3d::Zero();
  bool atRest = false;
  double accWeight = 0.0; // the paper's gamma for the last sample; 0 for ours
};

class OrientationFilter {
public:
  OrientationFilter(const OrientationParams& params, double rateHz);

  // Start from a still posture: the mean accelerometer and gyroscope reading of the standing period.
  void reset(const Eigen::Vector3d& gravitySensorMs2, const Eigen::Vector3d& gyrBiasRadS);

  // One sample. `dtS` is the time since the previous sample (one period, or more across a gap:
  // the rotation in a gap is taken at the mean of the rates either side of it).
  void update(const Eigen::Vector3d& gyrSensorRadS, const Eigen::Vector3d& accSensorMs2, double dtS);

  const Eigen::Quaterniond& orientation() const { return q_; } // sensor to reference
  OrientationDiagnostics diagnostics() const;

private:
  void updatePaper(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc, double dtS);
  void updateInertialTilt(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc, double dtS);
  void updateRest(const Eigen::Vector3d& gyrRaw, const Eigen::Vector3d& acc, double dtS);

  OrientationParams p_;
  double rateHz_;
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d biasStanding_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lastGyr_ = Eigen::Vector3d::Zero();
  bool haveLast_ = false;
  double gamma_ = 0.0;
  // Inertial-tilt state: the gyro-integrated attitude, the tilt correction on top of it, the
  // accelerometer low-passed in the gyro frame.
  Eigen::Quaterniond qGyr_ = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond qTilt_ = Eigen::Quaterniond::Identity();
  std::array<Biquad, 3> accInertialLp_{};
  std::array<Biquad, 3> accInertialFastLp_{}; // the turn's low-pass
  double yawRateLpRadS_ = 0.0;                // the heading's rate of change, smoothed
  double sinceTurnS_ = 1e9;                   // time since the heading last turned fast
  double fastShare_ = 0.0;                    // weight of the fast low-pass in the tilt
  // Rest detection.
  Eigen::Vector3d accSensorLp_ = Eigen::Vector3d::Zero();
  double restS_ = 0.0;
  bool atRest_ = false;
};

// The filter over one sensor's samples, as `gaittracker-cli orientation` runs it: the first
// still stretch of at least `minStillS` gives the initial gravity and gyroscope offset (if none is
// found, the first second's mean and no offset). `index` is the grid index of each sample.
struct OrientationSeries {
  std::vector<Eigen::Quaterniond> sensorToRef;
  bool foundStill = false;
  double stillStartS = 0.0, stillEndS = 0.0;
};
OrientationSeries estimateOrientation(const std::vector<ImuSample>& samples, const std::vector<std::int64_t>& index,
                                      double rateHz, const OrientationParams& params, double minStillS = 1.0);

} // namespace gt
