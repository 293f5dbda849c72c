// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/gait/skeleton.h"
#include "core/gait/math.h"

#include <algorithm>
#include <cmath>

namespace gt {

FrameAngles anglesAt(const std::array<Eigen::Quaterniond, kSegmentCount>& fromStanding, double headingRad,
                     const std::array<Eigen::Vector3d, 2>& kneeAxis, KneeAngleMethod method) {
  FrameAngles a;
  const Eigen::Vector3d f = forwardOf(headingRad), l = rightOf(headingRad);
  for (Segment seg : kAllSegments) {
    const auto si = static_cast<std::size_t>(index(seg));
    const Eigen::Vector3d u = fromStanding[si] * Eigen::Vector3d(0, 0, -1);
    a.longAxis[si] = u;
    a.sagittalRad[si] = std::atan2(u.dot(f), -u.z());
    // The paper's alpha_y = asin(-u.l); abduction moves the left leg's distal end to -l and
    // the right leg's to +l.
    const double lateral = std::clamp(u.dot(l), -1.0, 1.0);
    a.frontalRad[si] = sideOf(seg) == Side::Left ? std::asin(-lateral) : std::asin(lateral);
  }
  for (Side side : kBothSides) {
    const auto thigh = static_cast<std::size_t>(index(thighOf(side)));
    const auto shank = static_cast<std::size_t>(index(shankOf(side)));
    const auto si = static_cast<std::size_t>(index(side));
    if (method == KneeAngleMethod::SagittalDifference) {
      a.kneeFlexionRad[si] = a.sagittalRad[thigh] - a.sagittalRad[shank];
    } else {
      // Shank relative to thigh, both rotations from standing: a hinge of angle kappa about the
      // axis gives R_t^T R_s = rotation by -kappa (flexion moves the foot backwards).
      const Eigen::Quaterniond rel = fromStanding[thigh].conjugate() * fromStanding[shank];
      a.kneeFlexionRad[si] = -twistAngleRad(rel, kneeAxis[si]);
    }
  }
  return a;
}

Eigen::Vector3d kneeAxisFor(double facingRad) {
  return quatAboutZ(-(std::isfinite(facingRad) ? facingRad : 0.0)) * Eigen::Vector3d::UnitX();
}

SegmentAngles computeSegmentAngles(const SkeletonInput& in, const SpatialParams& params,
                                   const std::array<std::vector<double>, kSegmentCount>& twistRad, FrameRange window) {
  SegmentAngles out;
  const std::size_t n = in.timeS->size();
  std::array<Eigen::Vector3d, 2> kneeAxis;
  for (Side side : kBothSides) {
    const auto thigh = static_cast<std::size_t>(index(thighOf(side)));
    std::vector<double> windowTwist;
    for (std::size_t k = window.begin; k < std::min(window.end, n); ++k) windowTwist.push_back(twistRad[thigh][k]);
    kneeAxis[static_cast<std::size_t>(index(side))] =
        kneeAxisFor(windowTwist.empty() ? 0.0 : circularMeanRad(windowTwist, {}));
  }
  for (std::size_t s = 0; s < kSegmentCount; ++s) {
    out.longAxis[s].resize(n);
    out.sagittalRad[s].resize(n);
    out.frontalRad[s].resize(n);
  }
  for (auto& k : out.kneeFlexionRad) k.resize(n);
  std::array<Eigen::Quaterniond, kSegmentCount> q;
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t s = 0; s < kSegmentCount; ++s) q[s] = (*in.motion[s].fromStanding)[k].cast<double>();
    const FrameAngles a = anglesAt(q, (*in.walkingHeadingRad)[k], kneeAxis, params.kneeAngle);
    for (std::size_t s = 0; s < kSegmentCount; ++s) {
      out.longAxis[s][k] = a.longAxis[s].cast<float>();
      out.sagittalRad[s][k] = static_cast<float>(a.sagittalRad[s]);
      out.frontalRad[s][k] = static_cast<float>(a.frontalRad[s]);
    }
    for (std::size_t side = 0; side < 2; ++side)
      out.kneeFlexionRad[side][k] = static_cast<float>(a.kneeFlexionRad[side]);
  }
  return out;
}

Eigen::Vector3d legVectorM(const SegmentAngles& a, Side side, std::size_t k, double thighM, double shankM) {
  return thighM * a.axis(thighOf(side), k) + shankM * a.axis(shankOf(side), k);
}

Eigen::Vector3d legVectorAtM(const SegmentAngles& a, Side side, double position, double thighM, double shankM) {
  const std::size_t n = a.longAxis[0].size();
  if (n == 0) return Eigen::Vector3d::Zero();
  const double p = std::clamp(position, 0.0, static_cast<double>(n - 1));
  const auto i = static_cast<std::size_t>(std::floor(p));
  const std::size_t j = std::min(i + 1, n - 1);
  const double f = p - static_cast<double>(i);
  return (1.0 - f) * legVectorM(a, side, i, thighM, shankM) + f * legVectorM(a, side, j, thighM, shankM);
}

} // namespace gt
