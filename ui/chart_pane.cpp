// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/chart_pane.h"

#include "ui/playback_controller.h"
#include "ui/session_model.h"

#include <QChart>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QPainter>
#include <QTimer>
#include <QValueAxis>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace gt::ui {

namespace {
constexpr double kWheelZoomIn = 0.8;
}

ChartPane::ChartPane(const QString& title, const SessionModel* model, PlaybackController* playback,
                     QValueAxis* valueAxis, QWidget* parent)
    : QChartView(parent), model_(model), playback_(playback), timeAxis_(new QValueAxis),
      valueAxis_(valueAxis ? valueAxis : new QValueAxis) {
  auto* c = new QChart;
  c->setAnimationOptions(QChart::NoAnimation);
  c->legend()->hide();
  c->setBackgroundRoundness(0);
  c->setMargins(QMargins(0, 0, 0, 0));
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.85);
  setFont(small);
  title_ = title;
  timeAxis_->setLabelsFont(small);
  valueAxis_->setLabelsFont(small);
  timeAxis_->setLabelFormat(QStringLiteral("%.0f"));
  valueAxis_->setLabelFormat(QStringLiteral("%.0f"));
  timeAxis_->setTickType(QValueAxis::TicksDynamic);
  // The plot area is placed by hand (placePlotArea), with room for the labels: never elide them.
  timeAxis_->setTruncateLabels(false);
  valueAxis_->setTruncateLabels(false);
  c->addAxis(timeAxis_, Qt::AlignBottom);
  c->addAxis(valueAxis_, Qt::AlignLeft);
  setChart(c);
  setRenderHint(QPainter::Antialiasing, true);
  setRubberBand(QChartView::NoRubberBand);
  setFocusPolicy(Qt::ClickFocus);
  setMouseTracking(false);
  // Only a change of the chart itself invalidates the cached picture.
  connect(scene(), &QGraphicsScene::changed, this, [this] {
    cacheDirty_ = true;
    viewport()->update();
  });
  // Only the strips under the old and the new playhead need painting again.
  connect(playback_, &PlaybackController::timeChanged, this, [this](double t) {
    const QRectF r = plotRect();
    const int x = static_cast<int>(std::lround(xAtTime(t)));
    const int top = static_cast<int>(r.top()) - 1, height = static_cast<int>(r.height()) + 2;
    viewport()->update(QRect(lastPlayheadX_ - 3, top, 6, height));
    viewport()->update(QRect(x - 3, top, 6, height));
    lastPlayheadX_ = x;
  });
  connect(model_, &SessionModel::markersChanged, this, [this] { viewport()->update(); });
}

void ChartPane::invalidate() {
  cacheDirty_ = true;
  viewport()->update();
  QTimer::singleShot(0, this, [this] {
    cacheDirty_ = true;
    viewport()->update();
  });
}

void ChartPane::setTitle(const QString& title) {
  title_ = title;
  invalidate();
}

int ChartPane::plotLeftMargin(const QFontMetrics& fm) { return fm.horizontalAdvance(QStringLiteral("-0000")) + 8; }
int ChartPane::plotRightMargin(const QFontMetrics& fm) { return fm.horizontalAdvance(QStringLiteral("00")); }

QRectF ChartPane::plotRect() const { return chart()->plotArea(); }

double ChartPane::timeAtX(double x) const {
  const QRectF r = plotRect();
  if (r.width() <= 0) return timeAxis_->min();
  const double f = std::clamp((x - r.left()) / r.width(), 0.0, 1.0);
  return timeAxis_->min() + f * (timeAxis_->max() - timeAxis_->min());
}

double ChartPane::xAtTime(double timeS) const {
  const QRectF r = plotRect();
  const double span = timeAxis_->max() - timeAxis_->min();
  if (span <= 0) return r.left();
  return r.left() + (timeS - timeAxis_->min()) / span * r.width();
}

void ChartPane::placePlotArea() {
  const QFontMetrics fm(timeAxis_->labelsFont());
  const int top = title_.isEmpty() ? fm.height() / 2 : fm.height() + 8;
  const int bottom = fm.height() + 6;
  const int left = plotLeftMargin(fm), right = plotRightMargin(fm);
  const QSizeF s = viewport()->size();
  chart()->setPlotArea(
      QRectF(left, top, std::max(10.0, s.width() - left - right), std::max(10.0, s.height() - top - bottom)));
}

void ChartPane::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  placePlotArea();
  cacheDirty_ = true;
}

void ChartPane::paintEvent(QPaintEvent*) {
  const qreal dpr = devicePixelRatioF();
  const QSize px = viewport()->size() * dpr;
  if (cacheDirty_ || cache_.size() != px) {
    cache_ = QPixmap(px);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(palette().color(QPalette::Base));
    QPainter cp(&cache_);
    cp.setRenderHint(QPainter::Antialiasing, true);
    render(&cp, QRectF(QPointF(0, 0), viewport()->size()), viewport()->rect());
    cp.setFont(font());
    cp.setPen(palette().color(QPalette::Text));
    cp.drawText(QRectF(plotRect().left(), 1, plotRect().width(), fontMetrics().height() + 4),
                Qt::AlignHCenter | Qt::AlignVCenter,
                fontMetrics().elidedText(title_, Qt::ElideRight, static_cast<int>(plotRect().width())));
    cacheDirty_ = false;
    ++chartRenders_;
  }
  QPainter p(viewport());
  p.drawPixmap(0, 0, cache_);
  const QRectF r = plotRect();
  p.setClipRect(r.adjusted(-1, 0, 1, 0));
  // Markers: dashed, behind the playhead.
  QPen markerPen(palette().color(QPalette::Text), 1, Qt::DashLine);
  markerPen.setCosmetic(true);
  p.setPen(markerPen);
  for (const Marker& m : model_->markers()) {
    if (m.timeS < timeAxis_->min() || m.timeS > timeAxis_->max()) continue;
    const double x = xAtTime(m.timeS);
    p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
  }
  if (gesture_.selecting()) {
    const double a = xAtTime(gesture_.selectionStartS()), b = xAtTime(gesture_.selectionEndS());
    QColor fill = palette().color(QPalette::Highlight);
    fill.setAlpha(60);
    p.fillRect(QRectF(a, r.top(), b - a, r.height()), fill);
  }
  if (model_->hasPoses()) {
    const double t = playback_->timeS();
    if (t >= timeAxis_->min() && t <= timeAxis_->max()) {
      const double x = xAtTime(t);
      QPen pen(palette().color(QPalette::Text), 2);
      p.setPen(pen);
      p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    }
  }
}

void ChartPane::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !model_->hasPoses()) return QChartView::mousePressEvent(event);
  gesture_.press(*playback_, timeAtX(event->position().x()), event->modifiers() & Qt::ShiftModifier);
  event->accept();
}

void ChartPane::mouseMoveEvent(QMouseEvent* event) {
  if (gesture_.move(*playback_, timeAtX(event->position().x()))) viewport()->update();
  event->accept();
}

void ChartPane::mouseReleaseEvent(QMouseEvent* event) {
  const bool wasSelecting = gesture_.selecting();
  gesture_.release(*playback_);
  if (wasSelecting) viewport()->update();
  event->accept();
}

void ChartPane::wheelEvent(QWheelEvent* event) {
  if (!(event->modifiers() & Qt::ControlModifier)) return event->ignore(); // let a scroll area scroll
  playback_->zoomBy(event->angleDelta().y() > 0 ? kWheelZoomIn : 1.0 / kWheelZoomIn);
  event->accept();
}

void ChartPane::keyPressEvent(QKeyEvent* event) {
  // The window's shortcuts handle keys; the graphics view would scroll the scene otherwise.
  event->ignore();
}

} // namespace gt::ui
