// SPDX-License-Identifier: GPL-3.0-or-later
// Every stage's parameters in one value, so an analysis can be repeated and described.
#pragma once

#include "core/gait/alignment.h"
#include "core/gait/cleaning.h"
#include "core/gait/events.h"
#include "core/gait/orientation.h"
#include "core/gait/plausibility.h"
#include "core/gait/result.h"
#include "core/gait/spatial.h"

#include <string>
#include <utility>
#include <vector>

namespace gt {

struct PipelineParams {
  CleaningParams cleaning;
  OrientationParams orientation;
  AlignmentParams alignment;
  EventParams events;
  SpatialParams spatial;
  PlausibilityParams plausibility;
  SubjectInfo subject;

  // The paper's method as written, stage by stage, for the ablation benchmark.
  static PipelineParams paper();
};

// name = value pairs for provenance records (analysis JSON, reports).
std::vector<std::pair<std::string, std::string>> describeParams(const PipelineParams& p);

} // namespace gt
