// SPDX-License-Identifier: GPL-3.0-or-later
// The kinematic walker: footprints planned along a path, a stance foot that rolls over its heel
// and toe without sliding, a pelvis carried over the stance foot, swing legs driven by smooth
// joint-angle curves, and both legs placed by inverse kinematics between hip and ankle. The body
// is a pure function of time, so any instant can be evaluated exactly (docs/simulator.md).
#pragma once

#include "core/gait/result.h"
#include "core/sim/curves.h"
#include "core/sim/path.h"
#include "core/sim/random.h"
#include "core/sim/scenario.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace gt::sim {

// The body at one instant, in the global frame (X right, Y forward at the start, Z up; origin
// on the ground below the standing ankles). Segment frames: x along the knee's flexion axis (to
// the subject's right for both legs), y forward, z from the distal to the proximal joint; the
// thigh's origin is the hip centre, the shank's the knee centre.
struct BodyState {
  double timeS = 0.0;
  Eigen::Vector3d pelvisM = Eigen::Vector3d::Zero();
  Eigen::Quaterniond pelvis = Eigen::Quaterniond::Identity();
  std::array<Eigen::Vector3d, kJointCount> jointM{};
  std::array<Eigen::Quaterniond, kSegmentCount> segment{};
  std::array<Eigen::Quaterniond, 2> foot{};
  std::array<Eigen::Vector3d, 2> heelM{}, toeM{};
  std::array<double, 2> kneeFlexionRad{};
  std::array<bool, 2> stance{};
  Eigen::Vector3d walkingDirection = Eigen::Vector3d::UnitY(); // f(t): the path's tangent
  double reachDeficitM = 0.0; // > 0 only if a leg could not reach its ankle: the foot slid by this much

  Eigen::Vector3d segmentOriginM(Segment s) const;
};

struct Footprint {
  Side side = Side::Left;
  double timeS = 0.0; // foot strike
  Eigen::Vector2d heelM = Eigen::Vector2d::Zero();
  double yawRad = 0.0; // foot's long axis, counter-clockwise from +Y
};

struct WalkingBout {
  double moveS = 0.0; // the body starts to move (end of the standing still before it)
  double firstToeOffS = 0.0;
  double closingStrikeS = 0.0; // the last foot strike: both feet stand again
  double settledS = 0.0;       // the body is still again, but for the knees straightening
};

struct TurnTiming {
  double startS = 0.0, midS = 0.0, endS = 0.0;
  double angleRad = 0.0;
};

class Walker {
public:
  // Draws the stride-to-stride variability from `rng`.
  Walker(const Scenario& scenario, Rng& rng);

  BodyState state(double t) const;
  double durationS() const { return durationS_; }

  const std::vector<GaitEvent>& events() const { return events_; } // sorted by time
  const std::vector<Footprint>& footprints() const { return footprints_; }
  // Where the heels stood before the first step.
  const std::array<Footprint, 2>& standingFeet() const { return standing_; }
  const std::vector<WalkingBout>& bouts() const { return bouts_; }
  const std::vector<TurnTiming>& turns() const { return turns_; }
  const BodyModel& body() const { return body_; }

private:
  struct Stance {
    Side side = Side::Left;
    double fs = 0.0, ff = 0.0, ho = 0.0, to = 0.0; // +-infinity where the stance has no such event
    Eigen::Vector2d heel = Eigen::Vector2d::Zero();
    double yaw = 0.0;
    double pitchHs = 0.0, pitchTo = 0.0;
    double pre = 0.0;                        // the support weight starts moving to this foot this long before fs
    double upEnd = 0.0;                      // and has arrived here
    double downStart = 0.0, downEnd = 0.0;   // the weight leaves the foot (infinite: never)
    double trailStart = 0.0, trailEnd = 0.0; // the foot turns from its planned roll to trailing
    double nominalStanceS = 0.0;
    double cycleS = 0.0;     // local gait cycle
    bool regular = false;    // a stance of steady walking (not the first or a standing one)
    bool closing = false;    // fs is the last step of a bout, beside the other foot
    bool initiation = false; // to is the first toe off of a bout
    double moveS = 0.0;      // for an initiation: when the body starts to move
    // A trailing foot's planned roll reaches rollPitch at rollToS (the other foot's strike) with
    // rate rollRate and acceleration rollAcc; before, rollPitch y^3 (a + b y + c y^2) from heel
    // off, after, continued with the acceleration fading.
    double rollToS = 0.0, rollPitch = 0.0, rollRate = 0.0, rollAcc = 0.0, rollA = 0.0, rollB = 0.0, rollC = 0.0;
    bool shapedRoll = false;
    double heightAtStrikeM = 0.0; // pelvis height at which this leg lands with its target knee
    double heightSlopeMS = 0.0;   // and its rate and acceleration just after the strike
    double heightCurvatureMS2 = 0.0;
    Eigen::Vector3d landingVelocity = Eigen::Vector3d::Zero(); // of the heel as it touches: the pad stops it
  };
  struct Swing {
    Side side = Side::Left;
    int prev = 0, next = 0; // stance indices of the same foot
    double to = 0.0, fs = 0.0;
    Eigen::Vector3d q0, dq0, q1, dq1;            // leg-line sagittal, frontal (outward) and knee angles, and rates
    double kneePeakRad = 0.0, kneePeakAt = 0.33; // knee: toe off, peak, glide, strike
    double kneeGlideRad = 0.0, kneeGlideAt = 0.86, kneeGlideAccRadS2 = 0.0; // the most extended point
    double circumduction = 0.0;
    double ankle0 = 0.0, dankle0 = 0.0, ankle1 = 0.0, dankle1 = 0.0; // foot pitch against the shank's
    double ankleMid = 0.0;
    double yaw0 = 0.0, yaw1 = 0.0;
    double lift = 0.0;
  };
  struct PelvisGeometry {
    double s = 0.0;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    Eigen::Vector3d f, l; // walking direction and its right
    Eigen::Matrix3d rotation;
    std::array<Eigen::Vector3d, 2> hipOffset; // from the pelvis centre, by Side
    double activity = 0.0;
  };
  struct FootPose {
    Eigen::Vector3d ankle;
    double yaw = 0.0, pitch = 0.0;
  };
  struct LegPose {
    Eigen::Vector3d knee, ankle; // ankle as reached (differs from the target only if out of reach)
    Eigen::Quaterniond thigh, shank;
    double kneeRad = 0.0;
    double deficitM = 0.0;
  };
  LegPose solveLeg(Side side, const Eigen::Vector3d& hip, const Eigen::Vector3d& ankle, double footYaw,
                   const PelvisGeometry& g) const;
  // The shank's forward tilt in the foot's vertical plane: foot pitch = ankle angle - this.
  double shankTilt(const LegPose& leg, double footYaw) const;
  double swingAnkle(const Swing& sw, double x) const;
  double swingKnee(const Swing& sw, double x) const;

  void plan(const Scenario& sc, Rng& rng);
  void planWeights();
  void planTrailingRolls();
  void planSwings();

  PelvisGeometry pelvisGeometry(double t) const;
  double pelvisHeight(double t, const PelvisGeometry& g) const;
  // Hip-centre height (of the pelvis centre) at which this stance's leg has its target knee.
  double supportHeight(const Stance& st, double t, const PelvisGeometry& g) const;
  double activity(double t) const;      // 0 standing, 1 walking: sway, rotation, obliquity
  double kneeReadiness(double t) const; // 0 standing with straight knees, 1 ready to walk
  static double ramps(const std::vector<std::array<double, 4>>& list, double t);
  double kneeTargetRad(const Stance& st, double t) const;
  double stancePitch(const Stance& st, double t) const;   // as planned, before the trailing foot adapts
  double trailingShare(const Stance& st, double t) const; // 0: planned roll, 1: follows its knee target
  double supportShare(const Stance& st, double t) const;  // 1 while the foot carries weight, 0 once it only trails
  // The stance foot. Given the hip, a trailing foot raises its heel as far as its knee's target
  // flexion needs ("solving the trailing leg"); without it the planned roll is used and the foot
  // is placed as the pelvis sees it (padOffset).
  FootPose stanceFoot(const Stance& st, double t, const Eigen::Vector3d* hip = nullptr) const;
  // How far the foot's bones have moved against its sole: the heel pad and shoe compress as they
  // stop the landing heel, and spring back as the foot leaves the ground. The pelvis is stopped
  // more gently, as if the pad went on compressing; the landing knee absorbs the difference.
  Eigen::Vector3d padOffset(const Stance& st, double t, bool asThePelvisSeesIt = false) const;
  // Pitch about the toe at which the ankle lies `d` from the hip (on the heel-up branch); +inf
  // when every pitch is nearer than d, the pitch of the nearest ankle when none is near enough.
  double toePitchForDistance(const Stance& st, const Eigen::Vector3d& hip, double d, const Eigen::Vector3d& pad) const;
  FootPose swingFoot(const Swing& sw, double t, const Eigen::Vector3d& hip, const PelvisGeometry& g) const;
  Eigen::Vector3d legAngles(Side side, const Eigen::Vector3d& hip, const Eigen::Vector3d& ankle,
                            const PelvisGeometry& g) const;
  double kneeYaw(Side side, double footYaw, const PelvisGeometry& g) const;
  // Where foot `side` is at t: a stance index, or a swing index (negative: -1 - swing).
  int locate(Side side, double t) const;
  double hipToAnkleM(double kneeRad) const;

  BodyModel body_;
  GaitPattern gait_;
  Path path_;
  MonotoneSpline progress_;                          // pelvis arc length along the path
  MonotoneSpline stepCounter_;                       // even at right foot strikes, odd at left ones
  std::vector<std::array<double, 4>> activityRamps_; // per bout: up start, up end, down start, down end
  std::vector<std::array<double, 4>> kneeRamps_;
  std::array<std::vector<Stance>, 2> stances_;
  std::array<std::vector<Swing>, 2> swings_;
  std::array<KeypointCurve, 2> kneeEarly_; // over stance fraction, radians
  std::vector<GaitEvent> events_;
  std::vector<Footprint> footprints_;
  std::array<Footprint, 2> standing_{};
  std::vector<WalkingBout> bouts_;
  std::vector<TurnTiming> turns_;
  double durationS_ = 0.0;
};

} // namespace gt::sim
