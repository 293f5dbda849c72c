// SPDX-License-Identifier: GPL-3.0-or-later
// A Qt Charts chart on the shared time axis, drawn from a cached picture with the playhead,
// the markers and a zoom selection painted over it: moving the playhead repaints one line, not
// the chart. Press and drag to scrub; Shift+drag to zoom to a range; Ctrl+wheel to zoom.
#pragma once

#include "ui/scrub_gesture.h"

#include <QChartView>
#include <QPixmap>

class QChart;
class QValueAxis;

namespace gt::ui {

class PlaybackController;
class SessionModel;

class ChartPane : public QChartView {
  Q_OBJECT
public:
  // `valueAxis` replaces the plain value axis (a category axis, say); the pane takes it.
  ChartPane(const QString& title, const SessionModel* model, PlaybackController* playback,
            QValueAxis* valueAxis = nullptr, QWidget* parent = nullptr);

  QValueAxis* timeAxis() const { return timeAxis_; }
  QValueAxis* valueAxis() const { return valueAxis_; }
  // The same left and right margins for every pane, so that their time axes line up.
  static int plotLeftMargin(const QFontMetrics& fm);
  static int plotRightMargin(const QFontMetrics& fm);
  QRectF plotRect() const;
  double timeAtX(double x) const;
  double xAtTime(double timeS) const;
  int repaintsOfChart() const { return chartRenders_; } // for the tests and the benchmark
  // The chart changed (its data, range or title): draw its picture again, now and once more
  // after Qt Charts has laid the change out (it does so in posted events of its own).
  void invalidate();
  // Drawn by the pane itself: with a fixed plot area, Qt Charts never lays a new title out.
  void setTitle(const QString& title);
  QString title() const { return title_; }

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  void placePlotArea();

  const SessionModel* model_;
  PlaybackController* playback_;
  QValueAxis* timeAxis_;
  QValueAxis* valueAxis_;
  QString title_;
  QPixmap cache_;
  bool cacheDirty_ = true;
  ScrubGesture gesture_;
  int chartRenders_ = 0;
  int lastPlayheadX_ = 0;
};

} // namespace gt::ui
