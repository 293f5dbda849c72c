// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/patient.h"

#include <QString>

namespace gt::ui {

std::optional<Side> PatientDetails::affectedSide() const {
  if (affected == AffectedSide::Left) return Side::Left;
  if (affected == AffectedSide::Right) return Side::Right;
  return std::nullopt;
}

SubjectInfo subjectInfo(const PatientDetails& patient) {
  SubjectInfo s;
  if (patient.heightM > 0.0) s.heightM = patient.heightM;
  if (patient.hipWidthM > 0.0) s.hipWidthM = patient.hipWidthM;
  if (patient.thighLengthM > 0.0) s.thighLengthM = patient.thighLengthM;
  if (patient.shankLengthM > 0.0) s.shankLengthM = patient.shankLengthM;
  return s;
}

PatientDetails patientFromMetadata(const std::map<std::string, std::string>& metadata) {
  PatientDetails p;
  auto value = [&](const char* key) -> QString {
    const auto it = metadata.find(key);
    return it == metadata.end() ? QString() : QString::fromStdString(it->second).trimmed().toLower();
  };
  bool ok = false;
  const int age = value("age_years").toInt(&ok);
  if (ok && age > 0 && age < 130) p.ageYears = age;
  const double height = value("height_m").toDouble(&ok);
  if (ok && height > 0.5 && height < 2.5) p.heightM = height;
  const QString sex = value("sex");
  if (sex == QLatin1String("female")) p.sex = Sex::Female;
  if (sex == QLatin1String("male")) p.sex = Sex::Male;
  const QString side = value("affected_side");
  if (side == QLatin1String("left")) p.affected = AffectedSide::Left;
  if (side == QLatin1String("right")) p.affected = AffectedSide::Right;
  if (side == QLatin1String("neither") || side == QLatin1String("none")) p.affected = AffectedSide::Neither;
  const auto aid = metadata.find("walking_aid");
  if (aid != metadata.end()) p.walkingAid = QString::fromStdString(aid->second).trimmed();
  return p;
}

} // namespace gt::ui
