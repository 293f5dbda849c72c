// SPDX-License-Identifier: GPL-3.0-or-later
// The gait parameters: left and right (or affected and sound) mean +- SD with the number of
// strides, symmetry (Eq. 17), and the normal range with its source; values outside the range
// are marked in words as well as in colour. Below, what the analysis warned about.
#pragma once

#include <QWidget>

class QLabel;
class QTableWidget;

namespace gt::ui {

class SessionModel;

class ParameterPanel : public QWidget {
  Q_OBJECT
public:
  explicit ParameterPanel(SessionModel* model, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  int contentWidth() const; // wide enough to show every column without scrolling

private:
  void rebuild();

  SessionModel* model_;
  QTableWidget* table_;
  QLabel* notes_;
};

} // namespace gt::ui
