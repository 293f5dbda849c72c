// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/export/opensim.h"
#include "core/io/text.h"

#include <cmath>
#include <string>

namespace gt::io {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The bodies of Rajagopal 2015 (and gait2392) that carry our segments, in gt::Segment order.
constexpr const char* kImuLabels[gt::kSegmentCount] = {"femur_l_imu", "femur_r_imu", "tibia_l_imu", "tibia_r_imu"};

void put(std::ostream& out, const std::string& s) { out.write(s.data(), std::ssize(s)); }

double poseTime(const gt::AnalysisResult& r, const gt::Pose& p) {
  return r.t0S + static_cast<double>(p.index) / r.rateHz;
}

std::string fixed6(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", v);
  return buffer;
}

void appendOrNaN(std::string& line, double v) {
  // OpenSim reads numbers with std::stod, which takes "nan": an unknown value stays unknown.
  if (std::isfinite(v)) {
    appendShortest(line, v);
  } else {
    line += "nan";
  }
}

} // namespace

Eigen::Vector3d toOpenSimFrame(const Eigen::Vector3d& v) { return {v.y(), v.z(), v.x()}; }

Eigen::Quaterniond toOpenSimFrame(const Eigen::Quaterniond& q) {
  // Under a proper rotation M the vector part of a quaternion turns like a vector.
  const Eigen::Vector3d v = toOpenSimFrame(Eigen::Vector3d(q.x(), q.y(), q.z()));
  return {q.w(), v.x(), v.y(), v.z()};
}

void writeOrientationsSto(const gt::AnalysisResult& r, std::ostream& out) {
  std::string text = "GaitTracker segment orientations from standing, OpenSim ground frame (X forward, Y up)\n";
  text += "DataRate=" + fixed6(r.rateHz) + "\nDataType=Quaternion\nversion=3\nendheader\ntime";
  for (const char* label : kImuLabels) text += std::string("\t") + label;
  text += '\n';
  put(out, text);
  for (const gt::Pose& p : r.poses) {
    std::string line;
    appendShortest(line, poseTime(r, p));
    for (int s = 0; s < gt::kSegmentCount; ++s) {
      const Eigen::Quaterniond q = toOpenSimFrame(p.segmentFromStanding[static_cast<std::size_t>(s)].cast<double>());
      line += '\t';
      for (int k = 0; k < 4; ++k) {
        if (k) line += ',';
        appendOrNaN(line, k == 0 ? q.w() : k == 1 ? q.x() : k == 2 ? q.y() : q.z());
      }
    }
    put(out, line + "\n");
  }
}

void writeJointAnglesMot(const gt::AnalysisResult& r, std::ostream& out) {
  const char* columns[] = {"pelvis_rotation", "pelvis_tx",     "pelvis_tz",       "hip_flexion_l", "hip_adduction_l",
                           "knee_angle_l",    "hip_flexion_r", "hip_adduction_r", "knee_angle_r"};
  std::string text = "GaitTracker joint angles\nversion=1\nnRows=" + std::to_string(r.poses.size()) +
                     "\nnColumns=" + std::to_string(std::size(columns) + 1) +
                     "\ninDegrees=yes\n\nUnits are S.I. units (seconds, meters); angles are in degrees.\n"
                     "Ground frame: X forward, Y up, Z right. Hip angles are relative to an upright pelvis "
                     "facing the walking direction (the pelvis carries no sensor).\n\nendheader\ntime";
  for (const char* c : columns) text += std::string("\t") + c;
  text += '\n';
  put(out, text);
  double lastHeadingDeg = gt::kNaN;
  for (const gt::Pose& p : r.poses) {
    const Eigen::Vector3d leftHip = p.jointGlobalM[static_cast<std::size_t>(gt::Joint::LeftHip)].cast<double>();
    const Eigen::Vector3d rightHip = p.jointGlobalM[static_cast<std::size_t>(gt::Joint::RightHip)].cast<double>();
    // The modelled pelvis lies across the walking direction: forward is Z x (left to right).
    const Eigen::Vector3d across = rightHip - leftHip;
    const Eigen::Vector3d forward(-across.y(), across.x(), 0.0);
    double headingDeg = std::atan2(-forward.x(), forward.y()) * kDegPerRad;
    // Unwrapped, so that turning past 180 deg does not spin the model round.
    if (std::isfinite(lastHeadingDeg)) headingDeg += 360.0 * std::round((lastHeadingDeg - headingDeg) / 360.0);
    if (std::isfinite(headingDeg)) lastHeadingDeg = headingDeg;
    const Eigen::Vector3d mid = toOpenSimFrame(0.5 * (leftHip + rightHip));
    const double values[] = {headingDeg,
                             mid.x(),
                             mid.z(),
                             p.sagittalDeg[static_cast<std::size_t>(gt::Segment::LeftThigh)],
                             -p.frontalDeg[static_cast<std::size_t>(gt::Segment::LeftThigh)],
                             p.kneeFlexionDeg[0],
                             p.sagittalDeg[static_cast<std::size_t>(gt::Segment::RightThigh)],
                             -p.frontalDeg[static_cast<std::size_t>(gt::Segment::RightThigh)],
                             p.kneeFlexionDeg[1]};
    std::string line;
    appendShortest(line, poseTime(r, p));
    for (double v : values) {
      line += '\t';
      appendOrNaN(line, v);
    }
    put(out, line + "\n");
  }
}

} // namespace gt::io
