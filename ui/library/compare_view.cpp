// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/library/compare_view.h"
#include "ui/report/drawing.h"
#include "ui/report/plots.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace gt::ui {

ComparePane::ComparePane(QWidget* parent) : QWidget(parent) { setMinimumSize(320, 480); }

void ComparePane::setSession(const QString& title, std::shared_ptr<const AnalysisResult> analysis) {
  title_ = title;
  analysis_ = std::move(analysis);
  cycles_ = analysis_ ? clinical::cycleSummary(*analysis_) : std::array<clinical::SideCycles, 2>{};
  stride_ = analysis_ ? clinical::representativeStride(*analysis_, Side::Left) : nullptr;
  update();
}

void ComparePane::setCyclePercent(int percent) {
  percent_ = std::clamp(percent, 0, 100);
  update();
}

double ComparePane::cursorTimeS() const {
  if (!stride_) return kNaN;
  return stride_->startS + percent_ / 100.0 * (stride_->endS - stride_->startS);
}

void ComparePane::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), Qt::white);
  const report::Fonts fonts;
  p.setFont(fonts.bold);
  p.setPen(report::kInk);
  const QRectF all = QRectF(rect()).adjusted(6, 4, -6, -4);
  p.drawText(QRectF(all.left(), all.top(), all.width(), 16), Qt::AlignLeft, title_);
  if (!analysis_) return;
  const double top = all.top() + 20, skeletonH = 0.3 * all.height();
  const double plotH = (all.height() - 20 - skeletonH) / clinical::kCycleAngleCount;
  for (clinical::CycleAngle a : clinical::kAllCycleAngles) {
    const QRectF area(all.left(), top + static_cast<int>(a) * plotH, all.width(), plotH);
    report::drawCyclePlot(p, fonts, area, a, cycles_, a == clinical::CycleAngle::KneeFlexion);
    // The cursor, at the same percentage in every plot of both panes.
    const double x = area.left() + 30.0 + (area.width() - 36.0) * percent_ / 100.0;
    p.setPen(QPen(report::kInk, 1.0));
    p.drawLine(QPointF(x, area.top() + 14.0), QPointF(x, area.bottom() - 22.0));
  }
  const double t = cursorTimeS();
  const Pose* pose = std::isfinite(t) ? clinical::poseAt(*analysis_, t) : nullptr;
  if (!pose) return;
  const double skTop = top + clinical::kCycleAngleCount * plotH;
  const double legM = (std::isfinite(analysis_->limbs.thighM) ? analysis_->limbs.thighM : 0.45) +
                      (std::isfinite(analysis_->limbs.shankM) ? analysis_->limbs.shankM : 0.43);
  report::drawSkeleton(p, QRectF(all.left(), skTop, all.width() / 2 - 4, skeletonH - 4),
                       QRectF(all.left() + all.width() / 2 + 4, skTop, all.width() / 2 - 4, skeletonH - 4), *pose,
                       stride_->headingDeg, legM);
}

CompareView::CompareView(QWidget* parent) : QWidget(parent) {
  auto* panes = new QHBoxLayout;
  for (auto& pane : panes_) {
    pane = new ComparePane(this);
    panes->addWidget(pane, 1);
  }
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, 100);
  label_ = new QLabel(this);
  // As wide as its widest reading, so that the slider does not jump as the figure grows.
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance(tr("%1 %").arg(100)));
  label_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(new QLabel(tr("Gait cycle"), this));
  bottom->addWidget(slider_, 1);
  bottom->addWidget(label_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(panes, 1);
  layout->addLayout(bottom);
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    for (ComparePane* pane : panes_) pane->setCyclePercent(v);
    label_->setText(tr("%1 %").arg(v));
    emit cyclePercentChanged(v);
  });
  label_->setText(tr("0 %"));
}

void CompareView::setSessions(const QString& leftTitle, std::shared_ptr<const AnalysisResult> left,
                              const QString& rightTitle, std::shared_ptr<const AnalysisResult> right) {
  panes_[0]->setSession(leftTitle, std::move(left));
  panes_[1]->setSession(rightTitle, std::move(right));
}

void CompareView::setCyclePercent(int percent) { slider_->setValue(percent); }

} // namespace gt::ui
