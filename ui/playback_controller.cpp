// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/playback_controller.h"

#include "ui/session_model.h"

#include <algorithm>
#include <cmath>

namespace gt::ui {

namespace {
// About one display frame: the playhead moves as smoothly as the screen can show.
constexpr int kTickMs = 16;
// A zoomed view pages forward so that the playhead lands this far into it.
constexpr double kPageLeadFraction = 0.05;
constexpr double kMinViewS = 0.5;
constexpr double kWholeViewMaxS = 90.0;
constexpr double kLongSessionViewS = 20.0;
} // namespace

const std::vector<double>& PlaybackController::speedSteps() {
  static const std::vector<double> steps = {0.1, 0.25, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
  return steps;
}

PlaybackController::PlaybackController(const SessionModel* model, QObject* parent) : QObject(parent), model_(model) {
  tick_.setTimerType(Qt::PreciseTimer);
  tick_.setInterval(kTickMs);
  connect(&tick_, &QTimer::timeout, this, &PlaybackController::onTick);
  connect(model_, &SessionModel::reset, this, &PlaybackController::onModelReset);
  connect(model_, &SessionModel::posesAppended, this, &PlaybackController::onPosesAppended);
}

void PlaybackController::setLiveWindowS(double windowS) {
  liveWindowS_ = std::max(windowS, kMinViewS);
  if (model_->isLive()) keepPlayheadInView();
}

void PlaybackController::seek(double timeS) {
  if (model_->isLive()) {
    // Moving the playhead away from the newest sample leaves live; seeking to it rejoins.
    setFollowLive(timeS >= model_->endS());
  }
  setTime(timeS);
}

void PlaybackController::play() {
  if (playing_ || !model_->hasPoses()) return;
  if (!model_->isLive() && timeS_ >= model_->endS()) setTime(model_->startS());
  if (model_->isLive() && followLive_) return; // already moving with the stream
  playing_ = true;
  pace_.start();
  tick_.start();
  emit playingChanged(true);
}

void PlaybackController::pause() {
  if (!playing_) return;
  playing_ = false;
  tick_.stop();
  emit playingChanged(false);
}

void PlaybackController::togglePlay() {
  if (playing_) {
    pause();
  } else {
    play();
  }
}

void PlaybackController::setSpeed(double speed) {
  const double s = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (s == speed_) return;
  speed_ = s;
  emit speedChanged(speed_);
}

void PlaybackController::faster() {
  for (double s : speedSteps()) {
    if (s > speed_ + 1e-9) return setSpeed(s);
  }
}

void PlaybackController::slower() {
  const auto& steps = speedSteps();
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    if (*it < speed_ - 1e-9) return setSpeed(*it);
  }
}

void PlaybackController::stepSamples(int count) {
  if (!model_->hasPoses()) return;
  pause();
  const double rate = model_->rateHz();
  const double t0 = model_->result().t0S;
  const double k = std::round((timeS_ - t0) * rate) + count;
  seek(t0 + k / rate);
}

void PlaybackController::stepStrides(int count) {
  const auto& strikes = model_->footStrikesS();
  if (strikes.empty() || count == 0) return;
  pause();
  const double slackS = 0.5 / std::max(model_->rateHz(), 1.0);
  auto next = std::upper_bound(strikes.begin(), strikes.end(), timeS_ + slackS);
  std::ptrdiff_t target = 0;
  if (count > 0) {
    target = (next - strikes.begin()) + count - 1;
  } else {
    auto before = std::lower_bound(strikes.begin(), strikes.end(), timeS_ - slackS);
    target = (before - strikes.begin()) + count;
  }
  target = std::clamp<std::ptrdiff_t>(target, 0, static_cast<std::ptrdiff_t>(strikes.size()) - 1);
  seek(strikes[static_cast<std::size_t>(target)]);
}

void PlaybackController::stepMarkers(int count) {
  const auto& markers = model_->markers();
  if (markers.empty() || count == 0) return;
  const double slackS = 0.5 / std::max(model_->rateHz(), 1.0);
  if (count > 0) {
    for (const Marker& m : markers) {
      if (m.timeS > timeS_ + slackS) return seek(m.timeS);
    }
  } else {
    for (auto it = markers.rbegin(); it != markers.rend(); ++it) {
      if (it->timeS < timeS_ - slackS) return seek(it->timeS);
    }
  }
}

void PlaybackController::setViewRange(double startS, double endS) {
  if (endS < startS) std::swap(startS, endS);
  const double lo = model_->startS(), hi = model_->endS();
  if (hi - lo <= 0.0) return;
  startS = std::max(startS, lo);
  endS = std::min(endS, hi);
  if (endS - startS < kMinViewS) {
    const double mid = 0.5 * (startS + endS);
    startS = std::max(lo, mid - 0.5 * kMinViewS);
    endS = std::min(hi, startS + kMinViewS);
  }
  if (model_->isLive()) setFollowLive(false);
  setView(startS, endS, !(startS <= lo && endS >= hi));
  if (timeS_ < startS || timeS_ > endS) setTime(startS);
}

void PlaybackController::zoomBy(double factor) {
  const double width = std::max((viewEndS_ - viewStartS_) * factor, kMinViewS);
  const double anchor = std::clamp(timeS_, viewStartS_, viewEndS_);
  const double frac = viewEndS_ > viewStartS_ ? (anchor - viewStartS_) / (viewEndS_ - viewStartS_) : 0.5;
  setViewRange(anchor - frac * width, anchor + (1.0 - frac) * width);
}

void PlaybackController::resetView() {
  if (model_->isLive()) {
    zoomed_ = false;
    keepPlayheadInView();
    return;
  }
  setView(model_->startS(), model_->endS(), false);
}

void PlaybackController::jumpToLive() {
  if (!model_->isLive()) return;
  pause();
  zoomed_ = false;
  setFollowLive(true);
  setTime(model_->endS());
}

void PlaybackController::onTick() {
  const double hostS = static_cast<double>(pace_.nsecsElapsed()) * 1e-9;
  pace_.start();
  // A stalled event loop must not turn into a jump: advance at most a quarter second per tick.
  const double advanceS = std::min(hostS, 0.25) * speed_;
  const double next = timeS_ + advanceS;
  if (next >= model_->endS()) {
    if (model_->isLive()) {
      pause();
      setFollowLive(true);
      setTime(model_->endS());
    } else {
      setTime(model_->endS());
      pause();
    }
    return;
  }
  setTime(next);
}

void PlaybackController::onModelReset() {
  pause();
  zoomed_ = false;
  if (model_->isLive()) {
    setFollowLive(true);
    viewStartS_ = viewEndS_ = 0.0;
    setTime(model_->endS());
    keepPlayheadInView();
    return;
  }
  setFollowLive(false);
  // A long session's curves are a solid band when all of it is shown: start on its first part.
  if (model_->endS() - model_->startS() > kWholeViewMaxS) {
    setView(model_->startS(), model_->startS() + kLongSessionViewS, true);
  } else {
    setView(model_->startS(), model_->endS(), false);
  }
  timeS_ = model_->startS() - 1.0; // so that the next line emits
  setTime(model_->startS());
}

void PlaybackController::onPosesAppended() {
  if (followLive_) {
    setTime(model_->endS());
  } else {
    keepPlayheadInView();
  }
}

void PlaybackController::setTime(double timeS) {
  const double t = model_->hasPoses() ? std::clamp(timeS, model_->startS(), model_->endS()) : 0.0;
  const bool changed = t != timeS_;
  timeS_ = t;
  keepPlayheadInView();
  if (changed) emit timeChanged(timeS_);
}

void PlaybackController::setFollowLive(bool follow) {
  if (follow == followLive_) return;
  followLive_ = follow;
  emit followLiveChanged(followLive_);
}

void PlaybackController::setView(double startS, double endS, bool zoomed) {
  zoomed_ = zoomed;
  if (startS == viewStartS_ && endS == viewEndS_) return;
  viewStartS_ = startS;
  viewEndS_ = endS;
  emit viewRangeChanged(viewStartS_, viewEndS_);
}

void PlaybackController::keepPlayheadInView() {
  if (model_->isLive() && !zoomed_) {
    // A rolling window that ends at the newest sample, or pages back with the playhead.
    const double end = model_->endS();
    double start = end - liveWindowS_;
    if (timeS_ < start) start = timeS_ - kPageLeadFraction * liveWindowS_;
    setView(start, start + liveWindowS_, false);
    return;
  }
  if (!zoomed_ || (timeS_ >= viewStartS_ && timeS_ <= viewEndS_)) return;
  const double width = viewEndS_ - viewStartS_;
  double start = timeS_ < viewStartS_ ? timeS_ - (1.0 - kPageLeadFraction) * width : timeS_ - kPageLeadFraction * width;
  start = std::clamp(start, model_->startS(), std::max(model_->startS(), model_->endS() - width));
  setView(start, start + width, true);
}

} // namespace gt::ui
