// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/gait/event_detectors.h"
#include "core/gait/math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gt {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;

double refined(const std::vector<double>& x, std::size_t i) {
  if (i == 0 || i + 1 >= x.size()) return static_cast<double>(i);
  return static_cast<double>(i) + parabolicOffset(x[i - 1], x[i], x[i + 1]);
}

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Mid-swing peaks: local maxima while walking above `minPeak`, taken by height with at least
// `separation` samples between two of them (one swing per leg and half cycle at most).
std::vector<std::size_t> swingPeaks(const std::vector<double>& x, const std::vector<bool>& walking, double minPeak,
                                    double separation, std::size_t begin, std::size_t end) {
  std::vector<std::size_t> byHeight;
  for (std::size_t k : localMaxima(x, begin, end)) {
    if (walking[k] && x[k] > minPeak) byHeight.push_back(k);
  }
  return tallestSeparated(x, std::move(byHeight), separation);
}

// The deepest local minimum of x in [lo, hi) with a value below `below`; hi when none.
std::size_t deepestMinimum(const std::vector<double>& x, std::size_t lo, std::size_t hi, double below) {
  std::size_t best = hi;
  for (std::size_t k : localMinima(x, lo, hi)) {
    if (x[k] < below && (best == hi || x[k] < x[best])) best = k;
  }
  return best;
}
} // namespace

namespace {

// Mid-swing. Aminian and Salarian: peaks above 50 deg/s, at least 0.5 s apart. Trojaniello:
// the threshold is a fraction of this recording's own swing peaks (the median of the largest,
// one per expected cycle) and the separation half its cycle, so that slow and small swings
// are found. False when the adaptive rule finds no swing at all.
bool classicSwingThreshold(const std::vector<double>& x, const std::vector<bool>& walking, bool adaptive,
                           double cycleSamples, double rateHz, std::size_t begin, std::size_t end, double& minPeak,
                           double& separation) {
  minPeak = 50.0 * kDegToRad;
  separation = 0.5 * rateHz;
  if (!adaptive) return true;
  std::vector<double> heights;
  for (std::size_t k : localMaxima(x, begin, end)) {
    if (walking[k] && x[k] > 0.0) heights.push_back(x[k]);
  }
  if (heights.empty()) return false;
  minPeak = 0.3 * medianOfLargest(std::move(heights), expectedCycles(walking, begin, end, cycleSamples));
  separation = 0.5 * cycleSamples;
  return true;
}

// Toe off before the swing peak `p`, never earlier than halfway back to the previous swing of
// this leg (that half holds the stance and the previous foot strike); `p` when none. `toLo`
// gets the start of the window searched.
std::size_t classicToeOff(const std::vector<double>& x, ShankEventRule rule, std::size_t begin, std::size_t prev,
                          std::size_t p, double cycleSamples, std::size_t within, std::size_t& toLo) {
  toLo = prev == begin ? begin : (prev + p) / 2;
  if (rule == ShankEventRule::Aminian2002) {
    // The deepest trough before mid-swing: the shank rotating back fastest as the toe leaves.
    return deepestMinimum(x, toLo, p, x[p]);
  }
  if (rule == ShankEventRule::Salarian2004) {
    // The deepest trough within 1.5 s before mid-swing, below -20 deg/s.
    toLo = std::max(toLo, p >= within ? p - within : begin);
    return deepestMinimum(x, toLo, p, -20.0 * kDegToRad);
  }
  // Trojaniello: within 0.45 cycle before mid-swing, the last trough that is deep, i.e. within
  // 30 % of the window's depth range from its lowest point (earlier troughs belong to the stance).
  toLo = std::max(toLo, p >= static_cast<std::size_t>(0.45 * cycleSamples)
                            ? p - static_cast<std::size_t>(0.45 * cycleSamples)
                            : begin);
  std::size_t to = p;
  const std::size_t low = deepestMinimum(x, toLo, p, x[p]);
  if (low < p) {
    const double level = x[low] + 0.3 * (x[p] - x[low]);
    for (std::size_t k : localMinima(x, toLo, p)) {
      if (x[k] <= level) to = k;
    }
  }
  return to;
}

// Foot strike after the swing peak `p`, before `fsHi`: the first trough (Aminian, Salarian);
// Trojaniello: the first trough at least half as deep as the window's deepest (a small wobble
// in terminal swing is not the strike). `fsHi` when none.
std::size_t classicFootStrike(const std::vector<double>& x, bool adaptive, std::size_t p, std::size_t fsHi) {
  const std::vector<std::size_t> minima = localMinima(x, p + 1, fsHi);
  if (!adaptive) return minima.empty() ? fsHi : minima.front();
  const std::size_t low = deepestMinimum(x, p + 1, fsHi, x[p]);
  if (low < fsHi) {
    const double level = x[p] - 0.5 * (x[p] - x[low]);
    for (std::size_t k : minima) {
      if (x[k] <= level) return k;
    }
  }
  return fsHi;
}

} // namespace

SideEventPositions detectClassicShankEvents(const std::vector<double>& x, const std::vector<bool>& walking,
                                            double cycleS, double rateHz, ShankEventRule rule, std::size_t begin,
                                            std::size_t end) {
  SideEventPositions out;
  end = std::min({end, x.size(), walking.size()});
  if (begin + 3 >= end) return out;
  const bool adaptive = rule == ShankEventRule::Trojaniello2014;
  if (adaptive && !(cycleS > 0.0)) return out;
  const double cycleSamples = cycleS * rateHz;
  double minPeak = 0.0, separation = 0.0;
  if (!classicSwingThreshold(x, walking, adaptive, cycleSamples, rateHz, begin, end, minPeak, separation)) return out;
  const std::vector<std::size_t> peaks = swingPeaks(x, walking, minPeak, separation, begin, end);

  std::vector<TroughEvent> toeOffs, footStrikes;
  const auto within = static_cast<std::size_t>(1.5 * rateHz); // Salarian's search either side of mid-swing
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    const std::size_t p = peaks[i];
    const std::size_t prev = i > 0 ? peaks[i - 1] : begin;
    const std::size_t next = i + 1 < peaks.size() ? peaks[i + 1] : end;
    std::size_t toLo = begin;
    const std::size_t to = classicToeOff(x, rule, begin, prev, p, cycleSamples, within, toLo);
    if (to < p && to > begin) {
      out.toeOff.push_back(refined(x, to));
      const std::size_t reach = cycleS > 0.0 ? static_cast<std::size_t>(0.45 * cycleSamples) : p;
      const std::size_t rivalLo = std::min(to, std::max(toLo, p >= reach ? p - reach : begin));
      toeOffs.push_back(TroughEvent{p, to, rivalLo, p});
    }
    // Foot strike: Salarian within 1.5 s, Trojaniello within 0.35 cycle of mid-swing.
    std::size_t fsHi = next;
    if (rule == ShankEventRule::Salarian2004) fsHi = std::min(fsHi, p + within);
    if (adaptive) fsHi = std::min(fsHi, p + static_cast<std::size_t>(0.35 * cycleSamples) + 1);
    fsHi = std::min(fsHi, end);
    const std::size_t fs = classicFootStrike(x, adaptive, p, fsHi);
    if (fs < fsHi && fs + 1 < end) {
      out.footStrike.push_back(refined(x, fs));
      // Rivals are looked for where a strike could be (0.35 cycle after mid-swing), not in
      // the stance that a first-trough rule's window also spans.
      const std::size_t rivalHi =
          cycleS > 0.0 ? std::min(fsHi, p + static_cast<std::size_t>(0.35 * cycleSamples) + 1) : fsHi;
      footStrikes.push_back(TroughEvent{p, fs, p + 1, std::min(rivalHi, fs + footStrikeRivalSamples(rateHz))});
    }
    out.swingPeak.push_back(static_cast<double>(p));
  }
  out.toeOffConfidence = troughConfidences(x, toeOffs, rateHz);
  out.footStrikeConfidence = troughConfidences(x, footStrikes, rateHz);
  return out;
}

std::size_t footStrikeRivalSamples(double rateHz) { return static_cast<std::size_t>(std::round(0.08 * rateHz)) + 1; }

std::vector<double> troughConfidences(const std::vector<double>& x, const std::vector<TroughEvent>& events,
                                      double rateHz) {
  std::vector<double> amplitude;
  for (const TroughEvent& e : events) amplitude.push_back(x[e.peak] - x[e.trough]);
  const double typical = median(amplitude);
  const auto apart = static_cast<std::size_t>(std::max(1.0, std::round(0.04 * rateHz)));
  std::vector<double> out;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const TroughEvent& e = events[i];
    const double ratio = typical > 0.0 ? amplitude[i] / typical : 0.0;
    const double size = clamp01((ratio - 0.45) / (0.85 - 0.45));
    double rival = 0.0;
    for (std::size_t k : localMinima(x, e.lo, e.hi)) {
      const std::size_t gap = k > e.trough ? k - e.trough : e.trough - k;
      if (gap >= apart) rival = std::max(rival, x[e.peak] - x[k]);
    }
    const double rivalRatio = amplitude[i] > 0.0 ? rival / amplitude[i] : 1.0;
    const double distinct = clamp01((1.0 - rivalRatio) / 0.3);
    out.push_back(size * distinct);
  }
  return out;
}

} // namespace gt
