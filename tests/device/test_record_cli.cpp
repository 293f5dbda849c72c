// SPDX-License-Identifier: GPL-3.0-or-later
// `gaittracker-cli record` as a separate process on the emulator's pseudo-terminal: a clean run,
// and a run killed with SIGKILL whose session must reopen intact. Real-time pacing: the 200 ms
// bound is about time.
#include "app/kit-emulator/emulator.h"
#include "core/io/session/session.h"
#include "tests/support/emulator_thread.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <csignal>
#include <thread>

using namespace gt;

namespace {

Recording steadyRecording(double seconds) {
  Recording r;
  r.rateHz = 100.0;
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(seconds * r.rateHz); ++k) {
    Frame f;
    f.index = k;
    for (auto& s : f.imu) {
      s.accSensorMs2 = Eigen::Vector3f(0.0f, 0.0f, 9.81f);
      s.gyrSensorRadS = Eigen::Vector3f(static_cast<float>(std::sin(0.05 * static_cast<double>(k))), 0.0f, 0.0f);
    }
    r.frames.push_back(f);
  }
  return r;
}

using gt::testing::EmulatorThread;

const QString kCli = QStringLiteral(GT_BINARY_DIR "/app/cli/gaittracker-cli");

} // namespace

class TestRecordCli : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

private slots:
  void record_forNSeconds_writesAClosedSession() {
    emu::Options o;
    o.speed = 10.0;
    o.linkPath = dir_.filePath("kit-a").toStdString();
    EmulatorThread emu(steadyRecording(30.0), o);
    const QString out = dir_.filePath("a.gts");
    QProcess p;
    p.start(kCli, {"record", "--port", QString::fromStdString(o.linkPath), "--protocol", "kit", "--out", out,
                   "--seconds", "5", "--patient", "P-9"});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 0);
    QVERIFY(p.readAllStandardOutput().contains("recorded"));
    const io::session::SessionContents c = io::session::readSession(out.toStdString());
    QVERIFY(!c.interrupted);
    QCOMPARE(c.info.patientId, std::string("P-9"));
    // At least the five seconds asked for, and not much more than one statistics tick beyond.
    QVERIFY(c.sampleRows >= 500);
    QVERIFY(c.sampleRows < 500 + 100 * 10 / 5);

    // analyze takes the session as it takes a CSV, and keeps its result in the session.
    QProcess a;
    a.start(kCli, {"analyze", out, "--json", dir_.filePath("a.json")});
    QVERIFY(a.waitForFinished(30000));
    QVERIFY2(a.exitCode() == 0, a.readAllStandardError().constData());
    QVERIFY(a.readAllStandardOutput().contains("warnings")); // no standing period, no walk
    QVERIFY(io::session::readSession(out.toStdString()).analysisJson.has_value());
  }

  void record_badUsage_saysWhy() {
    QProcess p;
    p.start(kCli, {"record", "--port", "/nonexistent/tty", "--out", dir_.filePath("b.gts")});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 1);
    QVERIFY(p.readAllStandardError().contains("/nonexistent/tty does not exist"));
    p.start(kCli, {"record", "--port", "/dev/null"});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 2);
  }

  void killedRecorder_reopensIntactLosingAtMost200ms() {
    emu::Options o;
    o.speed = 1.0;
    o.linkPath = dir_.filePath("kit-k").toStdString();
    EmulatorThread emu(steadyRecording(60.0), o);
    const QString out = dir_.filePath("killed.gts");
    QProcess p;
    p.start(kCli, {"record", "--port", QString::fromStdString(o.linkPath), "--protocol", "kit", "--out", out});
    QVERIFY(p.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(emu.emulator.counters().samplesSent.load() > 250, 10000);
    // Not on a commit boundary: an odd moment.
    QTest::qWait(137);
    const std::int64_t sentAtKill = emu.emulator.counters().samplesSent.load();
    ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
    QVERIFY(p.waitForFinished(5000));
    QCOMPARE(p.exitStatus(), QProcess::CrashExit);

    const std::string path = out.toStdString();
    QCOMPARE(io::session::findInterruptedSessions(dir_.path().toStdString()), std::vector<std::string>{path});
    const io::session::SessionContents c = io::session::readSession(path);
    QVERIFY(c.interrupted);
    qInfo("saved %lld samples of the %lld sent before the kill", static_cast<long long>(c.sampleRows),
          static_cast<long long>(sentAtKill));
    // 200 ms at 100 Hz: 20 samples.
    QVERIFY2(c.sampleRows >= sentAtKill - 20,
             qPrintable(QString("saved %1, sent %2 before the kill").arg(c.sampleRows).arg(sentAtKill)));
    // The next recording in the folder finds the interrupted one and closes it intact.
    QProcess next;
    next.start(kCli, {"record", "--port", QString::fromStdString(o.linkPath), "--protocol", "kit", "--out",
                      dir_.filePath("next.gts"), "--seconds", "1"});
    QVERIFY(next.waitForFinished(30000));
    QVERIFY(next.readAllStandardOutput().contains("recovered the interrupted session " + out.toUtf8()));
    const Recording r = io::session::loadSessionRecording(path);
    QCOMPARE(static_cast<std::int64_t>(r.frames.size()), c.sampleRows);
    QCOMPARE(r.frames.back().index, c.sampleRows - 1); // contiguous: nothing in the middle lost
    QVERIFY(!io::session::readSession(path).interrupted);
  }
};

QTEST_GUILESS_MAIN(TestRecordCli)
#include "test_record_cli.moc"
