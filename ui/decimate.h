// SPDX-License-Identifier: GPL-3.0-or-later
// Plot decimation: at most two points per pixel column (the column's minimum and maximum, in the
// order they occurred), so that a line through them touches every sample's value and a chart's
// cost depends on its width, not on the length of the recording.
#pragma once

#include <QList>
#include <QPointF>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gt::ui {

// `timesS` ascending; `valueAt(i)` the value of sample i (NaN samples are skipped). One sample on
// each side of [startS, endS] is kept so that the line reaches the edges.
template <class ValueAt>
QList<QPointF> decimateMinMax(const std::vector<double>& timesS, ValueAt valueAt, double startS, double endS,
                              int columns) {
  QList<QPointF> out;
  if (timesS.empty() || endS <= startS || columns < 1) return out;
  auto first = std::lower_bound(timesS.begin(), timesS.end(), startS);
  auto last = std::upper_bound(timesS.begin(), timesS.end(), endS);
  std::size_t i0 = static_cast<std::size_t>(first - timesS.begin());
  std::size_t i1 = static_cast<std::size_t>(last - timesS.begin()); // one past
  if (i0 > 0) --i0;
  if (i1 < timesS.size()) ++i1;
  auto push = [&](std::size_t i) {
    const double v = valueAt(i);
    if (std::isfinite(v)) out.append(QPointF(timesS[i], v));
  };
  if (i1 - i0 <= static_cast<std::size_t>(2 * columns)) {
    out.reserve(static_cast<qsizetype>(i1 - i0));
    for (std::size_t i = i0; i < i1; ++i) push(i);
    return out;
  }
  out.reserve(2 * columns + 2);
  const double columnS = (endS - startS) / columns;
  long column = -1;
  std::size_t minI = 0, maxI = 0;
  double minV = 0.0, maxV = 0.0;
  bool any = false;
  auto flush = [&] {
    if (!any) return;
    if (minI == maxI) {
      push(minI);
    } else {
      push(std::min(minI, maxI));
      push(std::max(minI, maxI));
    }
    any = false;
  };
  for (std::size_t i = i0; i < i1; ++i) {
    const long c = static_cast<long>(std::floor((timesS[i] - startS) / columnS));
    if (c != column) {
      flush();
      column = c;
    }
    const double v = valueAt(i);
    if (!std::isfinite(v)) continue;
    if (!any || v < minV) {
      minV = v;
      minI = i;
    }
    if (!any || v > maxV) {
      maxV = v;
      maxI = i;
    }
    any = true;
  }
  flush();
  return out;
}

} // namespace gt::ui
