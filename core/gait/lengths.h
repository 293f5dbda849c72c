// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 8b: thigh and shank length from the strides (Sec. 5.3.1, Eq. 16), and the hip width
// that ties the two legs together.
#pragma once

#include "core/gait/legs.h"
#include "core/gait/result.h"
#include "core/gait/skeleton.h"
#include "core/gait/spatial.h"
#include "core/gait/strides.h"

#include <optional>
#include <string>
#include <vector>

namespace gt {

// The hip joint centre distance: entered, or SpatialParams' population value.
struct HipWidth {
  double widthM = kNaN;
  ValueSource source = ValueSource::Population;
};
HipWidth chooseHipWidth(const SubjectInfo& subject, const SpatialParams& params);

// From side `from`'s hip to the other hip at fractional frame `position`, along the walking
// frame's right at that frame.
Eigen::Vector3d hipOffsetM(Side from, double position, const std::vector<double>& walkingHeadingRad, double hipWidthM);

// Eq. 16's rows, with the ankles' own measured motion around each foot strike (see
// docs/design.md): each stride with one foot strike of the other foot inside it gives
// |stride| = known + l_t * thighCoef + l_s * shankCoef.
// A stride's double pendulum (thigh and shank as links from the hips, the feet's roll left out):
// along the stride's direction, the two steps at the other foot's strike and at this foot's
// next strike add up to thighM * thighCoef + shankM * shankCoef. Eq. 16's rows share it.
struct PendulumCoefficients {
  double thighCoef = 0.0;
  double shankCoef = 0.0;
};
struct LengthEquations {
  std::vector<LengthEquation> rows;              // in time order of their strides (the convergence follows the walk)
  std::vector<std::optional<std::size_t>> rowOf; // per stride given: its row, if it has one
  // Per stride given, where it has the other foot's strike and its own integration; also where
  // the other foot's integrations, which only the row's known term needs, are missing.
  std::vector<std::optional<PendulumCoefficients>> pendulumOf;
};
LengthEquations lengthEquations(const PerSide<LegTrack>& legs, const std::vector<StrideRef>& strides,
                                const SegmentAngles& angles, const std::vector<double>& walkingHeadingRad,
                                double hipWidthM);

// The limb lengths the rest of the analysis uses: entered ones, else the Eq. 16 fit when it has
// SpatialParams::minStridesForEstimate rows and plausible values, else the population values
// (with a warning when there was walking to estimate them from).
struct LimbLengthEstimate {
  LimbLengths limbs;
  std::vector<double> residualsM; // per row of the fit
  double residualScaleM = 0.01;   // robust scale of the residuals, for the poor-fit flag
  std::vector<std::string> warnings;
  bool provisional() const { return limbs.source == ValueSource::Population; }
};
LimbLengthEstimate estimateLimbLengths(const std::vector<LengthEquation>& rows, const SubjectInfo& subject,
                                       bool walkingFound, const SpatialParams& params);

} // namespace gt
