// SPDX-License-Identifier: GPL-3.0-or-later
// A long walk (the six-minute walk test): distance, laps and turns, the distance walked in each
// minute (fatigue shows as a falling distance per minute) and the mean speed.
#pragma once

#include "core/gait/footprints.h"
#include "core/gait/result.h"

#include <optional>
#include <vector>

namespace gt::clinical {

// Cumulative distance along the path of docs/definitions.md (midpoints of the latest left and
// right footprints, from the standing feet), against the time each footprint was set down: the
// analysis's own footprints (AnalysisResult::footprints), not placed again here.
using gt::PathPoint;
std::vector<PathPoint> distanceOverTime(const AnalysisResult& result);

inline constexpr double kLongWalkMinS = 300.0; // shorter walks get no long-walk section
inline constexpr double kSixMinutesS = 360.0;

struct LongWalk {
  double firstFootStrikeS = kNaN;
  double durationS = kNaN;   // first to last foot strike, pauses included (the test's clock runs on)
  double distanceM = kNaN;   // the analysis's distance
  double meanSpeedMS = kNaN; // the analysis's walking speed
  int turns = 0;
  int laps = 0;                           // straight walks between turns
  std::vector<double> distancePerMinuteM; // minute by minute from the first foot strike
  double lastMinuteS = 0.0;               // length of the last entry (the others are 60 s)
  double sixMinuteDistanceM = kNaN;       // in the first six minutes; NaN when the walk was shorter
};

// None when the walk lasted less than `minDurationS`.
std::optional<LongWalk> longWalk(const AnalysisResult& result, double minDurationS = kLongWalkMinS);

} // namespace gt::clinical
