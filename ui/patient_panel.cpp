// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/patient_panel.h"

#include "ui/report/report.h"
#include "ui/session_model.h"

#include <QComboBox>
#include <QDate>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>

namespace gt::ui {

PatientPanel::PatientPanel(SessionModel* model, QWidget* parent)
    : QWidget(parent), model_(model), name_(new QLineEdit(this)), birthYear_(new QSpinBox(this)),
      clinician_(new QLineEdit(this)), notes_(new QPlainTextEdit(this)), age_(new QSpinBox(this)),
      sex_(new QComboBox(this)), heightCm_(new QDoubleSpinBox(this)), affected_(new QComboBox(this)),
      aid_(new QComboBox(this)), hipWidthCm_(new QDoubleSpinBox(this)), thighCm_(new QDoubleSpinBox(this)),
      shankCm_(new QDoubleSpinBox(this)),
      reanalyse_(new QPushButton(tr("Analyse &again with these measurements"), this)) {
  for (QDoubleSpinBox* box : {hipWidthCm_, thighCm_, shankCm_}) {
    box->setRange(0.0, 80.0);
    box->setDecimals(1);
    box->setSpecialValueText(tr("not measured"));
    box->setSuffix(tr(" cm"));
  }
  name_->setPlaceholderText(tr("not entered"));
  name_->setAccessibleName(tr("Patient name"));
  clinician_->setPlaceholderText(tr("not entered"));
  clinician_->setAccessibleName(tr("Clinician"));
  notes_->setPlaceholderText(tr("e.g. first visit, after knee replacement"));
  notes_->setAccessibleName(tr("Notes"));
  notes_->setTabChangesFocus(true);
  // Three lines: enough for a remark, small enough to leave the measurements in view.
  notes_->setFixedHeight(notes_->fontMetrics().lineSpacing() * 3 + 12);
  // 0 (the minimum) reads "not entered"; a year before 1900 is not a living patient's.
  birthYear_->setRange(1899, QDate::currentDate().year());
  birthYear_->setSpecialValueText(tr("not entered"));
  birthYear_->setValue(birthYear_->minimum());
  age_->setRange(0, 120);
  age_->setSpecialValueText(tr("not entered"));
  age_->setSuffix(tr(" years"));
  // Named for screen readers (and found so by the tests).
  age_->setAccessibleName(tr("Age"));
  birthYear_->setAccessibleName(tr("Birth year"));
  sex_->setAccessibleName(tr("Sex"));
  heightCm_->setAccessibleName(tr("Height"));
  affected_->setAccessibleName(tr("Affected side"));
  aid_->setAccessibleName(tr("Walking aid"));
  hipWidthCm_->setAccessibleName(tr("Hip width"));
  thighCm_->setAccessibleName(tr("Thigh length"));
  shankCm_->setAccessibleName(tr("Shank length"));
  reanalyse_->setObjectName(QStringLiteral("analyseAgain"));
  sex_->addItems({tr("not entered"), tr("female"), tr("male")});
  heightCm_->setRange(0.0, 250.0);
  heightCm_->setDecimals(0);
  heightCm_->setSpecialValueText(tr("not entered"));
  heightCm_->setSuffix(tr(" cm"));
  affected_->addItems({tr("not entered"), tr("neither"), tr("left"), tr("right")});
  aid_->setEditable(true);
  aid_->addItems({QString(), tr("none"), tr("cane"), tr("crutches"), tr("walking frame"), tr("orthosis")});
  aid_->lineEdit()->setPlaceholderText(tr("not entered"));

  auto* form = new QFormLayout(this);
  form->addRow(tr("&Name:"), name_);
  form->addRow(tr("&Birth year:"), birthYear_);
  form->addRow(tr("&Age:"), age_);
  form->addRow(tr("&Sex:"), sex_);
  form->addRow(tr("&Height:"), heightCm_);
  form->addRow(tr("A&ffected side:"), affected_);
  form->addRow(tr("&Walking aid:"), aid_);
  form->addRow(tr("&Clinician:"), clinician_);
  form->addRow(tr("N&otes:"), notes_);
  auto* hint = new QLabel(tr("With a birth year, the age is the session's year less it. The affected side turns "
                             "the parameters' left and right columns into affected and sound; the other details "
                             "go with the session."),
                          this);
  hint->setWordWrap(true);
  form->addRow(hint);
  form->addRow(new QLabel(tr("<b>Measurements</b> (optional; they replace the estimates)"), this));
  form->addRow(tr("Hip &width (joint centres):"), hipWidthCm_);
  form->addRow(tr("&Thigh length:"), thighCm_);
  form->addRow(tr("Shan&k length:"), shankCm_);
  form->addRow(reanalyse_);
  reanalyse_->setEnabled(false);
  connect(reanalyse_, &QPushButton::clicked, this, [this] {
    reanalyse_->setEnabled(false);
    emit reanalyseRequested();
  });

  connect(name_, &QLineEdit::textChanged, this, &PatientPanel::store);
  connect(birthYear_, &QSpinBox::valueChanged, this, &PatientPanel::store);
  connect(clinician_, &QLineEdit::textChanged, this, &PatientPanel::store);
  connect(notes_, &QPlainTextEdit::textChanged, this, &PatientPanel::store);
  connect(age_, &QSpinBox::valueChanged, this, &PatientPanel::store);
  connect(sex_, &QComboBox::currentIndexChanged, this, &PatientPanel::store);
  connect(heightCm_, &QDoubleSpinBox::valueChanged, this, &PatientPanel::store);
  connect(affected_, &QComboBox::currentIndexChanged, this, &PatientPanel::store);
  connect(aid_, &QComboBox::currentTextChanged, this, &PatientPanel::store);
  for (QDoubleSpinBox* box : {hipWidthCm_, thighCm_, shankCm_}) {
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] {
      store();
      reanalyse_->setEnabled(model_->mode() == SessionModel::Mode::File);
    });
  }
  connect(model_, &SessionModel::reset, this, &PatientPanel::load);
  connect(model_, &SessionModel::patientChanged, this, &PatientPanel::load);
  load();
}

void PatientPanel::load() {
  const PatientDetails& p = model_->patient();
  const QSignalBlocker b9(name_), b10(birthYear_), b11(clinician_), b12(notes_);
  if (name_->text() != p.name) name_->setText(p.name);
  birthYear_->setValue(p.birthYear > 0 ? p.birthYear : birthYear_->minimum());
  if (clinician_->text() != p.clinician) clinician_->setText(p.clinician);
  if (notes_->toPlainText() != p.notes) notes_->setPlainText(p.notes);
  const QSignalBlocker b1(age_), b2(sex_), b3(heightCm_), b4(affected_), b5(aid_);
  // With a birth year the age is derived, as the report prints it (one fact, never two that
  // disagree); without one it is typed.
  age_->setValue(shownAgeYears());
  age_->setEnabled(p.birthYear == 0);
  age_->setToolTip(p.birthYear == 0 ? QString()
                                    : tr("From the birth year: the age reached in the session's year (%1).")
                                          .arg(report::sessionYear(sessionDate(), QDate::currentDate().year())));
  sex_->setCurrentIndex(static_cast<int>(p.sex));
  heightCm_->setValue(p.heightM * 100.0);
  affected_->setCurrentIndex(static_cast<int>(p.affected));
  aid_->setCurrentText(p.walkingAid);
  const QSignalBlocker b6(hipWidthCm_), b7(thighCm_), b8(shankCm_);
  hipWidthCm_->setValue(p.hipWidthM * 100.0);
  thighCm_->setValue(p.thighLengthM * 100.0);
  shankCm_->setValue(p.shankLengthM * 100.0);
}

std::string PatientPanel::sessionDate() const {
  // Empty for a live view and an undated recording: this year.
  const auto it = model_->metadata().find("date");
  return it == model_->metadata().end() ? std::string() : it->second;
}

int PatientPanel::shownAgeYears() const {
  const PatientDetails& p = model_->patient();
  return report::ageAtSessionYears(p.birthYear, p.ageYears, sessionDate(), QDate::currentDate().year());
}

void PatientPanel::store() {
  PatientDetails p;
  // Untrimmed while typed (load() would otherwise take a trailing space back); trimmed where stored.
  p.name = name_->text();
  p.birthYear = birthYear_->value() > birthYear_->minimum() ? birthYear_->value() : 0;
  p.clinician = clinician_->text();
  p.notes = notes_->toPlainText();
  p.ageYears = p.birthYear > 0 ? 0 : age_->value(); // derived from the birth year, not stored twice
  p.sex = static_cast<Sex>(sex_->currentIndex());
  p.heightM = heightCm_->value() / 100.0;
  p.affected = static_cast<AffectedSide>(affected_->currentIndex());
  p.walkingAid = aid_->currentText().trimmed();
  p.hipWidthM = hipWidthCm_->value() / 100.0;
  p.thighLengthM = thighCm_->value() / 100.0;
  p.shankLengthM = shankCm_->value() / 100.0;
  model_->setPatient(p);
}

} // namespace gt::ui
