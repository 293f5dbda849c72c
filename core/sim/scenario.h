// SPDX-License-Identifier: GPL-3.0-or-later
// Everything a simulated recording depends on, as plain values. A scenario and a seed give one
// recording and its truth; docs/simulator.md explains the model and where each figure comes from.
#pragma once

#include "core/gait/types.h"

#include <Eigen/Geometry>

#include <string>
#include <string_view>
#include <vector>

namespace gt::sim {

// Segment lengths between joint centres and the foot's rigid geometry. Proportions of body
// height from Winter, "Biomechanics and Motor Control of Human Movement" (thigh 0.245 H, shank
// 0.246 H, ankle height 0.039 H, foot length 0.152 H).
struct BodyModel {
  double thighM = 0.43;
  double shankM = 0.43;
  double hipWidthM = 0.18;    // hip joint centre distance
  double ankleHeightM = 0.07; // ankle joint centre above the sole
  double heelBackM = 0.05;    // heel contact point behind the ankle
  double toeForwardM = 0.18;  // toe roll point ahead of the ankle: the last point to leave the ground

  static BodyModel forHeight(double heightM);
};

enum class PatternKind : int { Normal, Hemiplegic, QuadricepsWeakness, AsymmetricStep, SlowElderly, VerySlowStroke };
std::string_view patternName(PatternKind k);

// One leg's gait. Knee figures are hinge flexion in degrees; pitches are of the foot's sole
// against the ground.
struct SidePattern {
  double stanceFraction = 0.6;   // of the gait cycle
  double stepLengthFactor = 1.0; // this foot's step (ending at its foot strike) against the mean step
  double kneeFootStrikeDeg = 8.0;
  double kneeLoadingDeg = 17.0;  // peak of the loading response (20 % of stance)
  double kneeMidstanceDeg = 5.0; // minimum in mid stance
  double kneeToeOffTargetDeg = 35.0;
  double kneePeakSwingDeg = 63.0;
  double kneePeakSwingPhase = 0.33; // of the swing
  double heelStrikePitchDeg = 20.0; // toe up at foot strike
  double toeOffPitchDeg = 55.0;     // heel up at toe off
  double ankleMidSwingDeg = 2.0;    // foot against the shank in mid swing (dorsiflexion positive)
  double footFlatFraction = 0.12;   // foot strike to foot flat, of the cycle
  double heelOffFraction = 0.25;    // heel off to toe off, of the cycle
  double circumductionDeg = 0.0;    // extra abduction of the leg in mid swing
  double hipHikeDeg = 0.0;          // raises this side of the pelvis in its swing, against the normal drop
  double minClearanceM = 0.008;     // the swing foot is lifted when it would come closer to the ground
  double heelImpactDownMS = 0.2;    // the heel's velocity as it touches the ground, stopped by the heel pad
  double heelImpactForwardMS = -0.15;
};

struct GaitPattern {
  PatternKind kind = PatternKind::Normal;
  Side affected = Side::Right; // for the one-sided patterns
  std::array<SidePattern, 2> side{};
  double speedMS = 1.2;         // on straight ground
  double cadenceStepsMin = 0.0; // 0: from speed and walk ratio
  double stepLengthM = 0.0;     // 0: from speed and walk ratio
  double walkRatioM = 0.0065;   // step length over cadence, m per (step/min)
  double strideTimeCv = 0.02;
  double stepLengthCv = 0.03;
  double stepWidthM = 0.09; // heel to heel, across the walking direction
  double stepWidthSdM = 0.01;
  double toeOutDeg = 7.0;
  double pelvisRotationDeg = 4.0;  // about the vertical, each way
  double pelvisObliquityDeg = 4.0; // swing-side drop
  double lateralSwayM = 0.02;      // toward the stance foot
  double turnSlowing = 0.25;       // speed factor 1 / (1 + turnSlowing * |curvature| m)

  // Figures for a pattern at a speed (docs/simulator.md gives their sources).
  static GaitPattern preset(PatternKind kind, double speedMS, Side affected = Side::Right);
};

struct WalkSegment {
  enum class Kind : int { Straight, Turn, Stop };
  Kind kind = Kind::Straight;
  double lengthM = 0.0;  // Straight
  double angleDeg = 0.0; // Turn: counter-clockwise positive
  double radiusM = 0.5;  // Turn: of the pelvis path
  double stopS = 0.0;    // Stop: time standing still

  static WalkSegment straight(double m) { return {Kind::Straight, m, 0.0, 0.5, 0.0}; }
  static WalkSegment turn(double deg, double radiusM) { return {Kind::Turn, 0.0, deg, radiusM, 0.0}; }
  static WalkSegment stop(double s) { return {Kind::Stop, 0.0, 0.0, 0.5, s}; }
};

struct Protocol {
  double standingS = 5.0; // standing still before the first step
  std::vector<WalkSegment> segments;
  // > 0: the segments repeat until this much time has passed since the first step, then the
  // subject stops where they are (the six-minute walk test).
  double repeatUntilS = 0.0;
  double endStandingS = 2.0;
  Side firstFoot = Side::Right;
};

// Where a sensor sits on its segment and how it is turned. Positions are in the segment frame:
// origin at the proximal joint centre, x to the subject's right, y forward, z up the segment.
struct SensorPlacement {
  Eigen::Vector3d positionM = Eigen::Vector3d::Zero();
  Eigen::Quaterniond sensorToSegment = Eigen::Quaterniond::Identity();
};

struct MountingSpec {
  // Lateral: on the outer face, sensor x up the segment and z out of the skin (as the
  // real-marzia recordings are mounted). Random: any orientation.
  enum class Style : int { Lateral, Random };
  Style style = Style::Lateral;
  double shiftM = 0.0;      // the robustness test's perturbation: moved by this much, random direction on the skin
  double rotationDeg = 0.0; // and turned by this much about a random axis
};

// Motion of the sensor against the bone (wobbling soft tissue, skin sliding with the muscles).
struct SoftTissueSpec {
  bool enabled = true;
  // Amplitude of the damped oscillation after each foot strike; with the frequencies and decay
  // below sized on the real walks' impact and its decay (sim_vs_real, docs/simulator.md).
  double impactThighM = 0.0035;
  double impactShankM = 0.0025;
  double impactRotationDeg = 1.0; // random axis
  double impactPitchDeg = 1.0;    // and a forward jolt of the distal end (the heel's impact)
  double thighFrequencyHz = 12.0;
  double shankFrequencyHz = 16.0;
  double decayS = 0.06;
  double thighShiftPerRadM = 0.003; // along the thigh, with knee flexion
  double thighTwistPerRad = 0.02;   // about the thigh, rad per rad of knee flexion
  double shankShiftPerRadM = 0.001;
  double shankTwistPerRad = 0.008;
  // Wobble while walking: the sensor turns against the bone all through the gait cycle (muscle
  // contraction and the mass's own ringing), a sum of random sinusoids between the two
  // frequencies, faded in and out with each bout. RMS per axis; sized against the gyroscopes'
  // 5-15 Hz band of the real walks (docs/simulator.md, sim_vs_real: the real shank reads
  // 0.76-1.13 rad/s there, the ringing after each strike alone gave 0.30-0.39). With 0.4 / 0.5
  // deg the band matches (0.78-1.45 of the real) but the simulated stride and distance errors
  // reach 1.16-1.46 times the real ones, since the analysis reads a turning sensor as a turning
  // bone and carries it to the ankle over the lever arm; these values (0.62-1.15 of the band)
  // keep both at 0.88-1.20 times.
  double wobbleThighDeg = 0.3;
  double wobbleShankDeg = 0.35;
  double wobbleLowHz = 4.0;
  double wobbleHighHz = 14.0;
  // A standing body is never quite still (sway, tremor): the real walks' quietest second of
  // standing reads a gyro SD of 0.005-0.012 rad/s and an acc SD of about 0.04 m/s^2 per axis,
  // where the MPU-9250's noise alone gives 0.001 and 0.021. RMS per axis, 1-8 Hz, always on.
  double restTurnDeg = 0.014;
  double restShiftM = 2.8e-5;
  double restLowHz = 1.0;
  double restHighHz = 8.0;
};

// A strap that slips after the standing calibration: the sensor turns about the segment and
// slides down it.
struct SlipSpec {
  bool enabled = false;
  Segment segment = Segment::LeftThigh;
  double atS = 20.0;
  double durationS = 0.5;
  double rotationDeg = 10.0;
  double shiftM = 0.02;
};

// InvenSense MPU-9250 product specification rev 1.1, sections 3.1-3.2, and an MPU-6000 Allan
// variance for the bias walk (/work/shared/references.md).
struct ImuErrorSpec {
  bool enabled = true;
  double gyrNoiseDensity = 0.01 * 0.017453292519943295; // rad/s/sqrt(Hz)
  double accNoiseDensity = 300e-6 * 9.80665;            // m/s^2/sqrt(Hz)
  double gyrOffsetMaxRadS = 5.0 * 0.017453292519943295; // uniform within +-, per axis
  Eigen::Vector3d accOffsetMaxMs2{0.060 * 9.80665, 0.060 * 9.80665, 0.080 * 9.80665};
  double scaleErrorMax = 0.03;
  double crossAxisMax = 0.02;
  double gyrBiasWalk = 1.3e-4 * 0.017453292519943295;    // rad/s per sqrt(s): 4.6 deg/h stability over ~100 s
  double accBiasWalk = 1e-4;                             // m/s^2 per sqrt(s)
  double gyrThermalMaxRadS = 0.1 * 0.017453292519943295; // warm-up drift reached after a few thermal time constants
  double accThermalMaxMs2 = 0.005 * 9.80665;
  double thermalTauS = 300.0;
  double gyrFullScaleRadS = 1000.0 * 0.017453292519943295;
  double accFullScaleMs2 = 8.0 * 9.80665;
  int bits = 16;
  // The chip's digital low-pass before the output register (MPU-9250 register map, CONFIG and
  // ACCEL_CONFIG2: A_DLPF_CFG = 4 gives 21.2 Hz for the accelerometer, DLPF_CFG = 3 41 Hz for
  // the gyroscope): a second-order Butterworth run on the exact readings at `filterOversampling`
  // times the output rate. Without it the heel pad's few-millisecond impact folds into the
  // recorded band: the simulated walks read 3-8 times the real walks' acc RMS at 30-50 Hz; with
  // the gyroscope at 20 Hz too, 0.2-0.6 times their gyro RMS at 15-50 Hz (sim_vs_real). 0: no filter.
  double accBandwidthHz = 21.2;
  double gyrBandwidthHz = 41.0;
  int filterOversampling = 4;

  static ImuErrorSpec none();
};

// The kit's common clock: when each frame is really sampled, and frames lost on the way.
struct TimingSpec {
  double rateHz = 100.0;
  double jitterSdS = 1e-4;       // of the true sampling instant about its grid time
  double dropProbability = 2e-4; // per frame, for the start of a burst
  int maxDropBurst = 3;
};

// Four sensors each with its own clock (the WitMotion kit): offsets and drifts between them.
struct StreamSpec {
  bool enabled = false;
  double maxOffsetS = 0.5;   // each clock reads true time plus an offset within +-
  double maxDriftPpm = 50.0; // and runs fast or slow within +-
  double jitterSdS = 5e-5;   // of each sampling instant about its own clock's schedule
  double dropProbability = 5e-4;
};

struct Scenario {
  std::string name;
  std::string description;
  BodyModel body;
  GaitPattern gait;
  Protocol protocol;
  std::array<SensorPlacement, kSegmentCount> placement{}; // nominal; filled by defaultPlacement()
  MountingSpec mounting;
  SoftTissueSpec softTissue;
  SlipSpec slip;
  ImuErrorSpec imu;
  TimingSpec timing;
  StreamSpec streams;
  double gravityMs2 = 9.81;
};

// Thigh sensor on the outer face at 55 % of the thigh, shank sensor on the outer front of the
// shank at 40 %, sensor x up the segment and z out of the skin. (MountingSpec::Style::Random
// replaces the orientation with a random one drawn from the seed.)
std::array<SensorPlacement, kSegmentCount> defaultPlacement(const BodyModel& body);

// The named scenarios (gaittracker-cli simulate --list).
std::vector<std::string> scenarioNames();
// Throws std::invalid_argument for an unknown name.
Scenario scenario(std::string_view name);

} // namespace gt::sim
