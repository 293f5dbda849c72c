// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/clinical/norms.h"

#include <cmath>
#include <cstdio>

namespace gt::clinical {

namespace {

constexpr std::string_view kPerry = "Perry";
constexpr std::string_view kStanceSpeed = "CGA stance data";
constexpr std::string_view kBohannon = "Bohannon & Andrews 2011";
constexpr std::string_view kSixMinute = "Resp. Res. 23:104 (2022)";
constexpr std::string_view kRamakrishnan = "Ramakrishnan et al. 2019";
constexpr std::string_view kLewek = "Lewek & Sykes 2019";

std::string twoDecimals(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

} // namespace

Verdict judge(const Norm& norm, double value) {
  if (!std::isfinite(value)) return Verdict::NoLimit;
  if (!std::isfinite(norm.low) && !std::isfinite(norm.high)) return Verdict::NoLimit;
  if (std::isfinite(norm.low) && value < norm.low) return Verdict::Below;
  if (std::isfinite(norm.high) && value > norm.high) return Verdict::Above;
  return Verdict::Within;
}

std::optional<Norm> strideNorm(std::string_view key, double walkingSpeedMS) {
  if (key == "swing_ratio") {
    // Perry's 60/40 split holds near 1.2-1.4 m/s; the stance share grows as walking slows, so
    // the figure expected at the patient's own speed is given too. Neither source gives a range.
    std::string text = "about 0.40";
    if (std::isfinite(walkingSpeedMS) && walkingSpeedMS > 0.0) {
      const double stancePct = -3.5 * walkingSpeedMS + 64.2;
      text += "; " + twoDecimals(1.0 - stancePct / 100.0) + " at " + twoDecimals(walkingSpeedMS) + " m/s";
    }
    return Norm{kNaN, kNaN, text, std::string(kPerry) + "; " + std::string(kStanceSpeed)};
  }
  if (key == "speed_m_s") return walkingSpeedNorm();
  if (key == "knee_peak_swing_deg") return Norm{60.0, 70.0, "60-70 deg", std::string(kPerry)};
  return std::nullopt;
}

Norm walkingSpeedNorm() {
  // The mean comfortable speeds of healthy adults range over age and sex from 0.94 m/s (women
  // 80-99) to 1.43 m/s (men 40-49); the report takes that span as the normal range.
  return Norm{0.94, 1.43, "0.94-1.43 m/s", std::string(kBohannon)};
}

Norm sixMinuteWalkNorm() {
  // Healthy women 581 +- 66 m, men 609 +- 80 m: below the women's mean - 2 SD (449 m) is below
  // the healthy range for either sex.
  return Norm{581.0 - 2.0 * 66.0, kNaN, "women 581 \u00B1 66 m, men 609 \u00B1 80 m", std::string(kSixMinute)};
}

Norm symmetryNorm() { return Norm{kNaN, kNaN, "0 is symmetric; no validated cut-off", std::string(kRamakrishnan)}; }

PublishedMdc walkingSpeedMdc(double baselineSpeedMS) {
  // MDC95 by baseline speed group: below 0.4 m/s 0.10, 0.4-0.8 m/s 0.15, above 0.8 m/s 0.18 m/s.
  if (!std::isfinite(baselineSpeedMS)) return {};
  const double mdc = baselineSpeedMS < 0.4 ? 0.10 : baselineSpeedMS <= 0.8 ? 0.15 : 0.18;
  return PublishedMdc{mdc, "chronic stroke", std::string(kLewek)};
}

const std::vector<CycleTarget>& kneeCycleTargets() {
  // Perry's phases of the cycle: loading response 0-10 %, toe off at 60 %, initial swing 60-73 %.
  static const std::vector<CycleTarget> targets = {
      {0.0, 10.0, 15.0, 20.0, "loading response: 15-20 deg"},
      {58.0, 62.0, 38.0, 42.0, "toe off: about 40 deg"},
      {60.0, 73.0, 60.0, 70.0, "initial swing peak: 60-70 deg"},
  };
  return targets;
}

std::string_view kneeCycleTargetsSource() { return kPerry; }

const std::vector<Source>& sources() {
  static const std::vector<Source> list = {
      {kPerry, "Perry J. Gait Analysis: Normal and Pathological Function (stance about 60 %, swing about 40 % of "
               "the cycle; knee 15-20 deg in loading response, about 40 deg at toe off, 60-70 deg peak in swing)."},
      {kStanceSpeed, "Stance phase duration against walking speed: stance % = 64.2 - 3.5 x speed (m/s). "
                     "clinicalgaitanalysis.com/data/stance.html"},
      {kBohannon, "Bohannon RW, Andrews AW. Normal walking speed: a descriptive meta-analysis. "
                  "Physiotherapy 97:182-189, 2011."},
      {kSixMinute, "Six-minute walk distance of healthy adults aged 21-78: women 581 \u00B1 66 m, men 609 \u00B1 80 m. "
                   "Respiratory Research 23:104, 2022."},
      {kRamakrishnan, "Ramakrishnan et al. 2019, on symmetry indices: no validated clinical cut-off."},
      {kLewek, "Lewek MD, Sykes R. Minimal detectable change for gait speed depends on baseline speed in "
               "individuals with chronic stroke. J Neurol Phys Ther, 2019."},
  };
  return list;
}

} // namespace gt::clinical
