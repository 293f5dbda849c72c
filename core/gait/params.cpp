// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/gait/params.h"

#include <sstream>

namespace gt {

PipelineParams PipelineParams::paper() {
  PipelineParams p;
  p.cleaning.zeroPhaseOffline = false;
  p.cleaning.filterBeforeOrientation = true;
  p.orientation.method = OrientationMethod::PaperComplementary;
  p.orientation.estimateBiasInMotion = false;
  p.alignment.fusion = HeadingFusion::PaperVariance;
  p.alignment.pcaWindowCycles = 0.0;
  p.alignment.trackHeadingPerStride = false;
  p.alignment.correctSensorHeadingDrift = false;
  p.alignment.hingeRefinesThighs = false;
  p.alignment.strideRefinesShanks = false;
  p.events.toeOff = ToeOffMethod::ThighPitchValley;
  p.events.footStrike = FootStrikeMethod::ShankHeightValley;
  p.events.subSampleTiming = false;
  p.events.refineFootStrikeByImpact = false;
  p.events.toeOffRiseFraction = 0.0;
  p.spatial.zeroVelocity = ZeroVelocityModel::PaperStill;
  p.spatial.kneeAngle = KneeAngleMethod::SagittalDifference;
  p.spatial.priorRatioSd = 0.0; // plain least squares
  p.spatial.adaptiveFlatWindow = false;
  p.spatial.robustHuberM = 0.0;
  return p;
}

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
} // namespace

std::vector<std::pair<std::string, std::string>> describeParams(const PipelineParams& p) {
  std::vector<std::pair<std::string, std::string>> d;
  d.emplace_back("cleaning.preferred_standing_s", num(p.cleaning.preferredStandingS));
  d.emplace_back("cleaning.min_standing_s", num(p.cleaning.minStandingS));
  d.emplace_back("cleaning.low_pass_cutoff_hz", num(p.cleaning.lowPassCutoffHz));
  d.emplace_back("cleaning.zero_phase_offline", p.cleaning.zeroPhaseOffline ? "true" : "false");
  d.emplace_back("orientation.method", p.orientation.method == OrientationMethod::PaperComplementary
                                           ? "paper_complementary"
                                           : "inertial_tilt");
  d.emplace_back("orientation.still_rate_rad_s", num(p.orientation.stillRateRadS));
  d.emplace_back("orientation.still_weight_k", num(p.orientation.stillWeightK));
  d.emplace_back("orientation.tilt_tau_s", num(p.orientation.tiltTauS));
  d.emplace_back("orientation.estimate_bias_in_motion", p.orientation.estimateBiasInMotion ? "true" : "false");
  d.emplace_back("alignment.pca_window_s", num(p.alignment.pcaWindowS));
  d.emplace_back("alignment.pca_window_cycles", num(p.alignment.pcaWindowCycles));
  d.emplace_back("alignment.fusion",
                 p.alignment.fusion == HeadingFusion::PaperVariance ? "paper_variance" : "ratio_circular");
  d.emplace_back("alignment.stride_refine_walking_s", num(p.alignment.strideRefineWalkingS));
  d.emplace_back("alignment.track_heading_per_stride", p.alignment.trackHeadingPerStride ? "true" : "false");
  d.emplace_back("events.tau", num(p.events.tau));
  d.emplace_back("events.rule", std::string(shankEventRuleName(p.events.rule)));
  d.emplace_back("events.toe_off_correction_s", num(p.events.toeOffCorrectionS));
  d.emplace_back("events.foot_strike_correction_s", num(p.events.footStrikeCorrectionS));
  d.emplace_back("events.toe_off",
                 p.events.toeOff == ToeOffMethod::ThighPitchValley ? "thigh_pitch_valley" : "shank_gyro");
  d.emplace_back("events.foot_strike",
                 p.events.footStrike == FootStrikeMethod::ShankHeightValley ? "shank_height_valley" : "shank_gyro");
  d.emplace_back("spatial.zero_velocity",
                 p.spatial.zeroVelocity == ZeroVelocityModel::PaperStill ? "paper_still" : "lever_arm");
  d.emplace_back("cleaning.filter_before_orientation", p.cleaning.filterBeforeOrientation ? "true" : "false");
  d.emplace_back("spatial.knee_angle", p.spatial.kneeAngle == KneeAngleMethod::Hinge ? "hinge" : "sagittal_difference");
  d.emplace_back("spatial.adaptive_flat_window", p.spatial.adaptiveFlatWindow ? "true" : "false");
  d.emplace_back("spatial.lever_arm_ridge", num(p.spatial.leverArmRidge));
  d.emplace_back("spatial.lever_arm_prior_height_m", num(p.spatial.leverArmPriorHeightM));
  d.emplace_back("spatial.standing_window_before_step", p.spatial.standingWindowBeforeStep ? "true" : "false");
  d.emplace_back("spatial.distance_from_foot_paths", p.spatial.distanceFromFootPaths ? "true" : "false");
  d.emplace_back("spatial.prior_thigh_shank_ratio", num(p.spatial.priorThighShankRatio));
  d.emplace_back("spatial.prior_ratio_sd", num(p.spatial.priorRatioSd));
  d.emplace_back("subject.thigh_length_m", num(p.subject.thighLengthM));
  d.emplace_back("subject.shank_length_m", num(p.subject.shankLengthM));
  d.emplace_back("subject.hip_width_m", num(p.subject.hipWidthM));
  d.emplace_back("subject.standing_knee_flexion_deg", num(p.subject.standingKneeFlexionDeg));
  describePlausibility(p.plausibility, d);
  return d;
}

} // namespace gt
