// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/export/bvh.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace gt::io {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

// The root turns through any heading, the legs bend mostly about the lateral axis: each takes
// the order whose middle angle stays small, away from gimbal lock.
constexpr int kRootOrder[3] = {1, 0, 2}; // Yrotation Xrotation Zrotation
constexpr int kLegOrder[3] = {0, 2, 1};  // Xrotation Zrotation Yrotation

std::string channelNames(const int (&order)[3]) {
  std::string s;
  for (int axis : order) s += std::string(s.empty() ? "" : " ") + "XYZ"[axis] + "rotation";
  return s;
}

// Angles (a, b, c) in degrees with R = R_i(a) R_j(b) R_k(c), b in [-90, 90].
Eigen::Vector3d taitBryanDeg(const Eigen::Matrix3d& R, const int (&order)[3]) {
  const int i = order[0], j = order[1], k = order[2];
  const bool cyclic = (j == (i + 1) % 3);
  const double s = cyclic ? 1.0 : -1.0;
  const double b = std::asin(std::clamp(s * R(i, k), -1.0, 1.0));
  const double a = std::atan2(-s * R(j, k), R(k, k));
  const double c = std::atan2(-s * R(i, j), R(i, i));
  return Eigen::Vector3d(a, b, c) * kDegPerRad;
}

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6f", std::isfinite(v) ? v : 0.0);
  return buffer;
}

Eigen::Vector3d joint(const gt::Pose& p, gt::Joint j) {
  return toBvhFrame(p.jointGlobalM[static_cast<std::size_t>(j)].cast<double>());
}

Eigen::Matrix3d segment(const gt::Pose& p, gt::Segment s) {
  return toBvhFrame(gt::at(p.segmentFromStanding, s).cast<double>().normalized()).toRotationMatrix();
}

// The pelvis frame: X along the hip bar (right hip to left hip), Z horizontal forward.
Eigen::Matrix3d pelvis(const gt::Pose& p) {
  Eigen::Vector3d across = joint(p, gt::Joint::LeftHip) - joint(p, gt::Joint::RightHip);
  if (!(across.norm() > 1e-9)) across = Eigen::Vector3d::UnitX();
  across.normalize();
  Eigen::Vector3d forward = across.cross(Eigen::Vector3d::UnitY());
  if (!(forward.norm() > 1e-9)) forward = Eigen::Vector3d::UnitZ();
  forward.normalize();
  Eigen::Matrix3d R;
  R.col(0) = across;
  R.col(1) = forward.cross(across);
  R.col(2) = forward;
  return R;
}

double lengthOr(double value, const gt::Pose& p, gt::Joint a, gt::Joint b) {
  if (std::isfinite(value) && value > 0.0) return value;
  return (joint(p, a) - joint(p, b)).norm();
}

void put(std::ostream& out, const std::string& s) { out.write(s.data(), std::ssize(s)); }

} // namespace

Eigen::Vector3d toBvhFrame(const Eigen::Vector3d& v) { return {-v.x(), v.z(), v.y()}; }

Eigen::Quaterniond toBvhFrame(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d v = toBvhFrame(Eigen::Vector3d(q.x(), q.y(), q.z()));
  return {q.w(), v.x(), v.y(), v.z()};
}

BvhSummary writeBvh(const gt::AnalysisResult& r, std::ostream& out) {
  BvhSummary summary;
  if (r.poses.empty() || !(r.rateHz > 0.0)) {
    put(out, "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition " +
                 channelNames(kRootOrder) +
                 "\n  End Site\n  {\n    OFFSET 0 0 0\n  }\n}\nMOTION\nFrames: 0\nFrame Time: " +
                 number(r.rateHz > 0.0 ? 1.0 / r.rateHz : 0.01) + "\n");
    return summary;
  }
  const gt::Pose& first = r.poses.front();
  const double thigh = lengthOr(r.limbs.thighM, first, gt::Joint::LeftHip, gt::Joint::LeftKnee);
  const double shank = lengthOr(r.limbs.shankM, first, gt::Joint::LeftKnee, gt::Joint::LeftAnkle);
  const double halfHip = 0.5 * lengthOr(r.hipWidthM, first, gt::Joint::LeftHip, gt::Joint::RightHip);

  std::string text = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0.000000 0.000000 0.000000\n"
                     "  CHANNELS 6 Xposition Yposition Zposition " +
                     channelNames(kRootOrder) + "\n";
  for (gt::Side side : gt::kBothSides) {
    const std::string name = side == gt::Side::Left ? "Left" : "Right";
    const double x = side == gt::Side::Left ? halfHip : -halfHip; // BVH X points to the left
    text += "  JOINT " + name + "UpLeg\n  {\n    OFFSET " + number(x) + " 0.000000 0.000000\n    CHANNELS 3 " +
            channelNames(kLegOrder) + "\n    JOINT " + name + "Leg\n    {\n      OFFSET 0.000000 " + number(-thigh) +
            " 0.000000\n      CHANNELS 3 " + channelNames(kLegOrder) +
            "\n      End Site\n      {\n        OFFSET 0.000000 " + number(-shank) + " 0.000000\n      }\n    }\n  }\n";
  }
  const std::int64_t frames = r.poses.back().index - first.index + 1;
  text += "}\nMOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: " + number(1.0 / r.rateHz) + "\n";
  put(out, text);

  std::size_t k = 0;
  for (std::int64_t g = first.index; g <= r.poses.back().index; ++g) {
    if (k + 1 < r.poses.size() && r.poses[k + 1].index <= g) ++k;
    if (r.poses[k].index != g) ++summary.heldFrames;
    const gt::Pose& p = r.poses[k];
    const Eigen::Matrix3d P = pelvis(p);
    const Eigen::Vector3d root = 0.5 * (joint(p, gt::Joint::LeftHip) + joint(p, gt::Joint::RightHip));
    std::string line = number(root.x()) + " " + number(root.y()) + " " + number(root.z());
    auto angles = [&](const Eigen::Matrix3d& R, const int(&order)[3]) {
      const Eigen::Vector3d a = taitBryanDeg(R, order);
      line += " " + number(a.x()) + " " + number(a.y()) + " " + number(a.z());
    };
    angles(P, kRootOrder);
    for (gt::Side side : gt::kBothSides) {
      const Eigen::Matrix3d T = segment(p, gt::thighOf(side));
      const Eigen::Matrix3d S = segment(p, gt::shankOf(side));
      angles(P.transpose() * T, kLegOrder);
      angles(T.transpose() * S, kLegOrder);
    }
    put(out, line + "\n");
    ++summary.frames;
  }
  return summary;
}

} // namespace gt::io
