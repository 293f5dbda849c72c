// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 7-10 assembled: strides from events, stride lengths, limb lengths, footprints, the
// skeleton over time, and the parameters of Sec. 5.3.2 with their quality flags and summaries.
#pragma once

#include "core/gait/cleaning.h"
#include "core/gait/events.h"
#include "core/gait/params.h"
#include "core/gait/result.h"
#include "core/gait/skeleton.h"

#include <array>
#include <optional>
#include <vector>

namespace gt {

// A stride's direction as the shank's own integration measured it, for refining the alignment.
struct StrideDirection {
  Side side = Side::Left;
  double midPos = 0.0;     // fractional frame position of the stride's middle
  double headingRad = 0.0; // counter-clockwise from +Y
  bool straight = false;   // no turn and not at the start or end of a bout
};

struct GaitInput {
  const SkeletonInput* skeleton = nullptr;
  const SegmentAngles* angles = nullptr;
  const std::array<SideEventPositions, 2>* events = nullptr; // by Side
  std::size_t standingEndFrame = 0;                          // last frame of the standing period
  const std::vector<bool>* walking = nullptr;
  const std::vector<bool>* gapBefore = nullptr; // samples missing just before the frame
  const SensorFaults* faults = nullptr;
  const std::vector<Turn>* turns = nullptr;
  std::vector<StrideDirection>* strideDirections = nullptr; // filled when given
  // Each shank sensor's lever arm (sensor frame, m), by Side: estimated and stored when empty,
  // reused when set. It does not depend on the heading, so a second pass can take the first's.
  std::array<std::optional<Eigen::Vector3d>, 2>* shankLeverArmsM = nullptr;
};

// Fills events, strides, limb lengths, hip width, poses, summaries, distance, speed, cadence
// and their warnings in `result`.
void buildGait(const GaitInput& in, const PipelineParams& params, AnalysisResult& result);

// Per-side summaries over the strides a clinician would average: those without a turn, a gap,
// a sensor fault, irregular timing or gait initiation/termination (all strides if none is clean).
std::array<SideSummary, 2> summarise(const std::vector<Stride>& strides);
inline constexpr std::uint32_t kExcludedFromSummary =
    kQualityTurn | kQualityGap | kQualitySensorFault | kQualityIrregularTiming | kQualityGaitStartStop;

} // namespace gt
