// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/gait/footprints.h"
#include "core/gait/lengths.h"
#include "core/gait/math.h"
#include "core/gait/strides.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace gt {

PerSide<std::vector<Eigen::Vector3d>> placeFootprints(const PerSide<LegTrack>& legs, const SegmentAngles& ang,
                                                      const std::vector<double>& heading, std::size_t standingEndFrame,
                                                      const BodyDimensions& body, const SpatialParams& sp) {
  const double h = sp.ankleHeightM;
  const double w = body.hipWidthM, lt = body.thighM, ls = body.shankM;
  PerSide<std::vector<Eigen::Vector3d>> footprints;
  for (Side side : kBothSides) {
    std::vector<Eigen::Vector3d>& fps = footprints[side];
    fps.assign(legs[side].stances.size(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d l = rightOf(heading[standingEndFrame]);
    fps[0] = (side == Side::Left ? -0.5 : 0.5) * w * l + Eigen::Vector3d(0, 0, h);
  }
  PerSide<std::size_t> latest{{0, 0}};
  for (const StrikeRef& it : strikesInTimeOrder(stancesOf(legs))) {
    const Side os = otherSide(it.side);
    const LegTrack& S = legs[it.side];
    const LegTrack& O = legs[os];
    std::vector<Eigen::Vector3d>& mine = footprints[it.side];
    const std::size_t j = it.j;
    const StanceToStance& before = S.integrations[j - 1];
    std::vector<Eigen::Vector3d> estimates;
    if (before.valid) estimates.push_back(mine[j - 1] + before.endFlatM - before.startFlatM);
    const std::size_t c = latest[os];
    const double tf = S.stances[j].footStrikePos;
    if (before.valid) {
      const Eigen::Vector3d ankleO = footprints[os][c] + ankleFromFootprint(O, c, tf);
      const Eigen::Vector3d hipS = ankleO - legVectorAtM(ang, os, tf, lt, ls) + hipOffsetM(os, tf, heading, w);
      const Eigen::Vector3d ankleS = hipS + legVectorAtM(ang, it.side, tf, lt, ls);
      estimates.push_back(ankleS - (before.ankleAt(tf) - before.endFlatM));
    }
    Eigen::Vector3d fp = mine[j - 1];
    if (!estimates.empty()) {
      fp = Eigen::Vector3d::Zero();
      for (const auto& e : estimates) fp += e;
      fp /= static_cast<double>(estimates.size());
    }
    fp.z() = h; // level ground
    mine[j] = fp;
    latest[it.side] = j;
  }
  return footprints;
}

std::vector<Footprint> footprintsInTimeOrder(const PerSide<std::vector<Stance>>& stances,
                                             const PerSide<std::vector<Eigen::Vector3d>>& footprints,
                                             const std::vector<double>& timeS, const std::vector<double>& heading) {
  std::vector<Footprint> out;
  if (timeS.empty()) return out;
  const auto at = [&](Side side, std::size_t j) {
    const double pos = stances[side][j].footStrikePos;
    const auto k = static_cast<std::size_t>(std::clamp(std::round(pos), 0.0, static_cast<double>(timeS.size() - 1)));
    return Footprint{side, timeAtPosition(timeS, pos), footprints[side][j], heading[k]};
  };
  for (Side side : kBothSides) {
    if (!stances[side].empty()) out.push_back(at(side, 0));
  }
  for (const StrikeRef& it : strikesInTimeOrder(stances)) out.push_back(at(it.side, it.j));
  return out;
}

std::vector<PathPoint> footprintPath(const std::vector<Footprint>& prints) {
  std::vector<PathPoint> path;
  PerSide<std::optional<Eigen::Vector3d>> last;
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  double distanceM = 0.0;
  for (const Footprint& f : prints) {
    last[f.side] = f.positionM;
    if (!last.left() || !last.right()) continue; // the path starts between the two standing feet
    const Eigen::Vector3d next = 0.5 * (*last.left() + *last.right());
    if (!path.empty()) distanceM += horizontal(next - mid).norm();
    mid = next;
    path.push_back(PathPoint{f.timeS, distanceM});
  }
  return path;
}

} // namespace gt
