// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/message_bar.h"

#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QToolButton>

namespace gt::ui {

MessageBar::MessageBar(QWidget* parent) : QFrame(parent), label_(new QLabel(this)), close_(new QToolButton(this)) {
  setFrameShape(QFrame::StyledPanel);
  setAutoFillBackground(true);
  label_->setWordWrap(true);
  label_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
  close_->setText(tr("Dismiss"));
  close_->setToolTip(tr("Hide this message (Escape)"));
  connect(close_, &QToolButton::clicked, this, &QWidget::hide);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  layout->addWidget(label_, 1);
  layout->addWidget(close_);
  setFocusPolicy(Qt::StrongFocus);
  hide();
}

void MessageBar::show(Kind kind, const QString& message) {
  kind_ = kind;
  QPalette p = palette();
  p.setColor(QPalette::Window, kind == Kind::Error ? QColor(0xFB, 0xE3, 0xD6) : QColor(0xE1, 0xEE, 0xF7));
  p.setColor(QPalette::WindowText, QColor(0x20, 0x20, 0x20));
  setPalette(p);
  label_->setText(message);
  setAccessibleDescription(message);
  QFrame::show();
}

QString MessageBar::text() const { return isVisible() ? label_->text() : QString(); }

void MessageBar::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape) {
    hide();
    return;
  }
  QFrame::keyPressEvent(event);
}

} // namespace gt::ui
