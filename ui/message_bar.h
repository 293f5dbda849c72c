// SPDX-License-Identifier: GPL-3.0-or-later
// Errors and notices in plain words across the top of the window: shown once, never modal, so
// that nothing waits on a dialog, and dismissed with a click or Escape.
#pragma once

#include <QFrame>

class QLabel;
class QToolButton;

namespace gt::ui {

class MessageBar : public QFrame {
  Q_OBJECT
public:
  enum class Kind { Error, Notice };
  explicit MessageBar(QWidget* parent = nullptr);
  void show(Kind kind, const QString& message);
  QString text() const;
  Kind kind() const { return kind_; }

protected:
  void keyPressEvent(QKeyEvent* event) override;

private:
  QLabel* label_;
  QToolButton* close_;
  Kind kind_ = Kind::Notice;
};

} // namespace gt::ui
