// SPDX-License-Identifier: GPL-3.0-or-later
// The press-drag gesture shared by the timeline and the chart panes: a plain drag scrubs the
// playhead, a Shift+drag selects a time range to zoom to. One class so that both widgets
// behave alike (a zoom made on a chart and one made on the timeline end the same way).
#pragma once

#include "ui/playback_controller.h"

#include <algorithm>

namespace gt::ui {

class ScrubGesture {
public:
  void press(PlaybackController& playback, double timeS, bool selectRange) {
    if (selectRange) {
      selecting_ = true;
      fromS_ = toS_ = timeS;
    } else {
      scrubbing_ = true;
      playback.seek(timeS);
    }
  }
  // True when the selection changed, so the widget repaints it.
  bool move(PlaybackController& playback, double timeS) {
    if (scrubbing_) playback.seek(timeS);
    if (!selecting_) return false;
    toS_ = timeS;
    return true;
  }
  // Ends the gesture; a selection of some width becomes the view range.
  void release(PlaybackController& playback) {
    if (selecting_ && toS_ != fromS_) playback.setViewRange(fromS_, toS_);
    selecting_ = scrubbing_ = false;
  }
  bool selecting() const { return selecting_; }
  double selectionStartS() const { return std::min(fromS_, toS_); }
  double selectionEndS() const { return std::max(fromS_, toS_); }

private:
  bool scrubbing_ = false;
  bool selecting_ = false;
  double fromS_ = 0.0;
  double toS_ = 0.0;
};

} // namespace gt::ui
