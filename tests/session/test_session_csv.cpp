// SPDX-License-Identifier: GPL-3.0-or-later
// The recording CSV as an import and export format of sessions, and opening either by content.
#include "core/io/errors.h"
#include "core/io/files.h"
#include "core/io/recording_csv.h"
#include "core/io/session/session.h"
#include "core/io/session/session_csv.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <sstream>

#include <sys/stat.h>

using namespace gt;
using namespace gt::io;

namespace {

Recording recording() {
  Recording r;
  r.rateHz = 200.0;
  r.t0S = 12.5;
  for (std::int64_t k = 0; k < 400; ++k) {
    if (k >= 100 && k < 110) continue; // a gap, to be kept
    Frame f;
    f.index = k;
    for (std::size_t s = 0; s < 4; ++s) {
      f.imu[s].accSensorMs2 = Eigen::Vector3f(std::sin(0.01f * k), 9.81f, 0.1f * static_cast<float>(s));
      f.imu[s].gyrSensorRadS = Eigen::Vector3f(0.3f * std::cos(0.02f * k), -0.25f, 0.125f);
    }
    r.frames.push_back(f);
  }
  return r;
}

void compareRecordings(const Recording& a, const Recording& b) {
  QCOMPARE(a.rateHz, b.rateHz);
  QVERIFY(std::abs(a.t0S - b.t0S) < 1e-9);
  QCOMPARE(a.frames.size(), b.frames.size());
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    QCOMPARE(a.frames[k].index, b.frames[k].index);
    for (std::size_t s = 0; s < 4; ++s) {
      QCOMPARE(a.frames[k].imu[s].accSensorMs2, b.frames[k].imu[s].accSensorMs2);
      QCOMPARE(a.frames[k].imu[s].gyrSensorRadS, b.frames[k].imu[s].gyrSensorRadS);
    }
  }
}

} // namespace

class TestSessionCsv : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* n) const { return dir_.filePath(n).toStdString(); }

private slots:
  void importThenExport_keepsEverySampleAndTheGap() {
    const std::string csv = path("in.csv");
    std::ostringstream text;
    writeRecordingCsv(recording(), text);
    writeFileOwnerOnly(csv, text.str());
    const Recording fromCsv = readRecordingCsv(csv);

    session::SessionInfo info;
    info.patientId = "P-3";
    session::importRecordingCsv(csv, path("imported.gts"), info);
    const Recording fromSession = session::loadSessionRecording(path("imported.gts"));
    compareRecordings(fromSession, fromCsv);
    QCOMPARE(fromSession.gaps().size(), std::size_t{1});

    session::exportRecordingCsv(path("imported.gts"), path("out.csv"));
    struct stat st {};
    ::stat(path("out.csv").c_str(), &st);
    QCOMPARE(st.st_mode & 0777, mode_t{0600});
    compareRecordings(readRecordingCsv(path("out.csv")), fromCsv);
  }

  void eitherFormat_isOpenedByContentNotByName() {
    const std::string csv = path("looks-like-a-session.gts");
    std::ostringstream text;
    writeRecordingCsv(recording(), text);
    writeFileOwnerOnly(csv, text.str());
    QCOMPARE(session::loadRecordingAnyFormat(csv).frames.size(), recording().frames.size());
    session::SessionInfo info;
    info.patientId = "P-4";
    session::importRecordingCsv(csv, path("named.csv"), info);
    QCOMPARE(session::loadRecordingAnyFormat(path("named.csv")).frames.size(), recording().frames.size());
  }

  // Issue 15: the measurements a recording keeps are what every program analyses it with; an
  // option given replaces its own; a value out of the options' range or not a number is ignored.
  void subjectFromMetadata_measurementsKeptWithTheRecording() {
    const std::map<std::string, std::string> meta = {
        {"thigh_length_m", "0.44"}, {"shank_length_m", "0.415"}, {"hip_width_m", "0.2"}, {"height_m", "1.64"}};
    SubjectInfo s = session::subjectFromMetadata(meta);
    QCOMPARE(s.thighLengthM, 0.44);
    QCOMPARE(s.shankLengthM, 0.415);
    QCOMPARE(s.hipWidthM, 0.2);
    QVERIFY(std::isnan(s.standingKneeFlexionDeg));
    SubjectInfo given;
    given.thighLengthM = 0.5;
    given.standingKneeFlexionDeg = 4.0;
    s = session::subjectFromMetadata(meta, given);
    QCOMPARE(s.thighLengthM, 0.5);
    QCOMPARE(s.shankLengthM, 0.415);
    QCOMPARE(s.standingKneeFlexionDeg, 4.0);
    s = session::subjectFromMetadata({{"thigh_length_m", "44"}, {"shank_length_m", "0.4 m"}, {"hip_width_m", ""}});
    QVERIFY(std::isnan(s.thighLengthM)); // centimetres by mistake: beyond 1 m
    QVERIFY(std::isnan(s.shankLengthM));
    QVERIFY(std::isnan(s.hipWidthM));
  }

  // They may be changed after recording (the app's "Analyse again with these measurements"), and
  // the session's recording then carries them; the patient's other details may not.
  void measurements_changedAfterRecording_reachTheRecording() {
    const std::string csv = path("walk.csv");
    std::ostringstream text;
    writeRecordingCsv(recording(), text);
    writeFileOwnerOnly(csv, text.str());
    session::SessionInfo info;
    info.patientId = "P-6";
    const std::string gts = path("measured.gts");
    session::importRecordingCsv(csv, gts, info);
    session::setEditableMeta(gts, "thigh_length_m", "0.44");
    session::setEditableMeta(gts, "hip_width_m", "0.2");
    session::setEditableMeta(gts, "hip_width_m", ""); // not measured after all
    const Recording r = session::loadRecordingAnyFormat(gts);
    QCOMPARE(r.metadata.at("thigh_length_m"), std::string("0.44"));
    QCOMPARE(r.metadata.count("hip_width_m"), std::size_t(0));
    QCOMPARE(session::subjectFromMetadata(r.metadata).thighLengthM, 0.44);
    QVERIFY_THROWS_EXCEPTION(session::SessionError, session::setEditableMeta(gts, "birth_year", "1957"));
  }

  void badCsv_failsOnImportWithoutLeavingASession() {
    writeFileOwnerOnly(path("bad.csv"), "time_s,left_thigh_acc_x\n0,abc\n");
    session::SessionInfo info;
    info.patientId = "P-5";
    QVERIFY_THROWS_EXCEPTION(ParseError, session::importRecordingCsv(path("bad.csv"), path("bad.gts"), info));
    QVERIFY(!QFile::exists(dir_.filePath("bad.gts")));
  }
};

QTEST_GUILESS_MAIN(TestSessionCsv)
#include "test_session_csv.moc"
