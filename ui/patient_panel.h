// SPDX-License-Identifier: GPL-3.0-or-later
// The patient's details: name, age or birth year, sex, height, affected side, walking aid, the
// clinician and notes (norms and symmetry need some; all go into the session file recorded next).
// Filled from the recording's metadata when it has them; edits apply at once.
#pragma once

#include <QWidget>

#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPlainTextEdit;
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
  std::string sessionDate() const; // the session's `date` meta; empty when it has none
  int shownAgeYears() const;       // as report::ageAtSessionYears derives it

  SessionModel* model_;
  QLineEdit* name_;
  QSpinBox* birthYear_;
  QLineEdit* clinician_;
  QPlainTextEdit* notes_;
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
