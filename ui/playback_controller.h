// SPDX-License-Identifier: GPL-3.0-or-later
// The one playhead. Its time is device time in seconds (the recording's own clock); every view
// follows timeChanged and none keeps its own idea of time. The host clock only paces playback:
// it says how much device time to advance per tick at the chosen speed.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <vector>

namespace gt::ui {

class SessionModel;

class PlaybackController : public QObject {
  Q_OBJECT
public:
  explicit PlaybackController(const SessionModel* model, QObject* parent = nullptr);

  static constexpr double kMinSpeed = 0.1;
  static constexpr double kMaxSpeed = 4.0;
  static const std::vector<double>& speedSteps(); // what faster() and slower() go through

  double timeS() const { return timeS_; }
  bool isPlaying() const { return playing_; }
  double speed() const { return speed_; }
  double viewStartS() const { return viewStartS_; }
  double viewEndS() const { return viewEndS_; }
  bool isZoomed() const { return zoomed_; }
  // Live: the playhead sits on the newest sample until the user moves it.
  bool followsLive() const { return followLive_; }
  double liveWindowS() const { return liveWindowS_; }
  void setLiveWindowS(double windowS);

public slots:
  void seek(double timeS);
  void play();
  void pause();
  void togglePlay();
  void setSpeed(double speed);
  void faster();
  void slower();
  void stepSamples(int count);
  void stepStrides(int count); // to the next or previous foot strike of either foot
  void stepMarkers(int count);
  void setViewRange(double startS, double endS);
  void zoomBy(double factor); // about the playhead; factor < 1 zooms in
  void resetView();
  void jumpToLive();

signals:
  void timeChanged(double timeS);
  void playingChanged(bool playing);
  void speedChanged(double speed);
  void viewRangeChanged(double startS, double endS);
  void followLiveChanged(bool follows);

private:
  void onTick();
  void onModelReset();
  void onPosesAppended();
  void setTime(double timeS);
  void setFollowLive(bool follow);
  void setView(double startS, double endS, bool zoomed);
  void keepPlayheadInView();

  const SessionModel* model_;
  QTimer tick_;
  QElapsedTimer pace_;
  double timeS_ = 0.0;
  double speed_ = 1.0;
  bool playing_ = false;
  bool followLive_ = false;
  bool zoomed_ = false;
  double viewStartS_ = 0.0;
  double viewEndS_ = 0.0;
  double liveWindowS_ = 10.0;
};

} // namespace gt::ui
