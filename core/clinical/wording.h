// SPDX-License-Identifier: GPL-3.0-or-later
// What the analysis says in its flags and sources, put in plain words for a clinician.
#pragma once

#include "core/gait/result.h"

#include <string>
#include <string_view>
#include <vector>

namespace gt::clinical {

// One flag (a single bit of gt::QualityFlag) as a phrase: "in a turn".
std::string_view qualityFlagWords(std::uint32_t flag);

// One line per walk-level flag with its cause ("Not trusted: ..."), then one line per stride
// flag that occurs: "4 of 38 strides were in a turn: ...". Empty when none is flagged.
std::vector<std::string> qualitySummary(const AnalysisResult& result);

// The walk's distance, speed and cadence are not trusted (a walk-level plausibility flag).
inline bool walkFiguresTrusted(const AnalysisResult& result) { return result.quality == 0; }

// One line for the top of a window or page when the analysis swapped sensors back or a
// plausibility check flagged anything: the legs reassigned, the walk's first cause, or how many
// strides hold implausible values. Empty when none of these.
std::string plausibilityHeadline(const AnalysisResult& result);

// "estimated from this walk", "entered by the clinician", ...
std::string_view sourceWords(ValueSource source);

// What the report must say is modelled rather than measured, one line each, with the values
// and where they came from.
std::vector<std::string> modelledNotMeasured(const AnalysisResult& result);

// "1.23" or "n/a" for an unknown value.
std::string fixed(double value, int decimals);

} // namespace gt::clinical
