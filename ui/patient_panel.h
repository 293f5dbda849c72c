// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's details that norms and symmetry need: age, sex, height, affected side and
// walking aid. Filled from the recording's metadata when it has them; edits apply at once.
#pragma once

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QPushButton;
class QSpinBox;

namespace gt::ui {

class SessionModel;

class PatientPanel : public QWidget {
  Q_OBJECT
public:
  explicit PatientPanel(SessionModel* model, QWidget* parent = nullptr);

signals:
  // The leg measurements changed: the recording should be analysed again with them.
  void reanalyseRequested();

private:
  void load();
  void store();

  SessionModel* model_;
  QSpinBox* age_;
  QComboBox* sex_;
  QDoubleSpinBox* heightCm_;
  QComboBox* affected_;
  QComboBox* aid_;
  QDoubleSpinBox* hipWidthCm_;
  QDoubleSpinBox* thighCm_;
  QDoubleSpinBox* shankCm_;
  QPushButton* reanalyse_;
};

} // namespace gt::ui
