// SPDX-License-Identifier: GPL-3.0-or-later
// The reconstructed skeleton as BVH, so that a walk opens in Blender or any motion viewer
// (docs/exports.md). Hierarchy: Hips (the hip midpoint, six channels) with LeftUpLeg -> LeftLeg
// and RightUpLeg -> RightLeg (thigh and shank, three rotation channels each) and an end site at
// each ankle. Lengths are the analysis's limb lengths and hip width, in metres.
//
// BVH frame: Y up, Z forward (the first straight walk), X to the subject's left, a right-handed
// frame; (x, y, z)_bvh = (-x, z, y)_ours. The rest pose is the standing posture (segments
// vertical), so each segment's rotation from standing is its global rotation in the file.
#pragma once

#include "core/gait/result.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <ostream>

namespace gt::io {

Eigen::Vector3d toBvhFrame(const Eigen::Vector3d& ours);
Eigen::Quaterniond toBvhFrame(const Eigen::Quaterniond& ours);

struct BvhSummary {
  std::int64_t frames = 0;
  std::int64_t heldFrames = 0; // frames inside gaps, holding the last pose before the gap
};

// BVH needs one frame per period: a gap in the poses holds the last pose before it (counted in
// the summary, for the caller to say so).
BvhSummary writeBvh(const gt::AnalysisResult& result, std::ostream& out);

} // namespace gt::io
