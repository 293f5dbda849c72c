// SPDX-License-Identifier: GPL-3.0-or-later
// gaittracker-cli simulate as a user meets it: the scenario list, the three owner-only files
// that read back with the project's own readers and agree with each other, usage errors.
#include "core/io/analysis_json.h"
#include "core/io/files.h"
#include "core/io/kinematics_csv.h"
#include "core/io/recording_csv.h"

#include "tests/support/cli_run.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

namespace {

using Run = gt::testing::CliRun;

Run run(const QStringList& args) { return gt::testing::runCli(args, 120000); }

mode_t modeOf(const QString& path) {
  struct stat st {};
  return ::stat(path.toLocal8Bit().constData(), &st) == 0 ? (st.st_mode & 07777) : 0;
}

} // namespace

class TestCliSimulate : public QObject {
  Q_OBJECT
private slots:
  void list_namesEveryScenarioOnALine() {
    const Run r = run({"simulate", "--list"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.size() >= 15);
    QVERIFY(r.out.contains("\nsix-minute-walk  "));
    QVERIFY(r.out.contains("\nhemiplegic-corridor  "));
    for (const QString& l : lines) QVERIFY2(l.split("  ").size() >= 2, qPrintable(l));
  }

  void scenario_writesRecordingAndTruthThatAgree() {
    QTemporaryDir dir;
    const QString out = dir.filePath("sim");
    const Run r = run({"simulate", "--scenario", "normal-straight", "--seed", "3", "--out", out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    for (const char* f : {"recording.csv", "truth.json", "truth-kinematics.csv"}) {
      QCOMPARE(modeOf(out + "/" + f), mode_t(0600));
    }
    const gt::Recording rec = gt::io::readRecordingCsv((out + "/recording.csv").toStdString());
    gt::io::Provenance provenance;
    const gt::AnalysisResult truth =
        gt::io::parseAnalysisJson(gt::io::readFile((out + "/truth.json").toStdString()), "truth.json", &provenance);
    const std::vector<gt::Pose> poses =
        gt::io::parseKinematicsCsv(gt::io::readFile((out + "/truth-kinematics.csv").toStdString()), truth.rateHz,
                                   truth.t0S, "truth-kinematics.csv");
    QCOMPARE(rec.rateHz, 100.0);
    QVERIFY(rec.durationS() > 20.0);
    // One pose per recorded frame, on the same grid.
    QCOMPARE(poses.size(), rec.frames.size());
    QCOMPARE(poses.back().index, rec.frames.back().index);
    QVERIFY(truth.strides.size() >= 20);
    QCOMPARE(truth.limbs.source, gt::ValueSource::Entered);
    QVERIFY(provenance.input.find("normal-straight") != std::string::npos);
    // The same seed writes the same walk.
    const QString again = dir.filePath("again");
    QCOMPARE(run({"simulate", "--scenario", "normal-straight", "--seed", "3", "--out", again}).exitCode, 0);
    QCOMPARE(gt::io::readFile((again + "/recording.csv").toStdString()),
             gt::io::readFile((out + "/recording.csv").toStdString()));
  }

  void digits_roundToSignificantDigits() {
    QTemporaryDir dir;
    const Run r = run({"simulate", "--scenario", "normal-slow", "--out", dir.path(), "--digits", "4"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const std::string text = gt::io::readFile((dir.path() + "/recording.csv").toStdString());
    const std::size_t row = text.find("\n1,"); // t = 1 s: standing, every value rounded
    QVERIFY(row != std::string::npos);
    const std::string line = text.substr(row + 1, text.find('\n', row + 1) - row - 1);
    for (const QString& field : QString::fromStdString(line).split(',')) {
      QString digits = field;
      digits.remove('-').remove('.').remove(QRegularExpression("e.*$"));
      while (digits.startsWith('0')) digits.remove(0, 1);
      QVERIFY2(digits.size() <= 4, qPrintable(field));
    }
  }

  void badUsage_exit2_unwritable_exit1() {
    QTemporaryDir dir;
    QCOMPARE(run({"simulate"}).exitCode, 2);
    QCOMPARE(run({"simulate", "--scenario", "normal-straight"}).exitCode, 2);
    const Run unknown = run({"simulate", "--scenario", "moonwalk", "--out", dir.path()});
    QCOMPARE(unknown.exitCode, 2);
    QVERIFY(unknown.err.contains("unknown scenario 'moonwalk'"));
    QCOMPARE(run({"simulate", "--scenario", "ideal", "--out", dir.path(), "--seed", "x"}).exitCode, 2);
    QCOMPARE(run({"simulate", "--scenario", "ideal", "--out", dir.path(), "--rate", "20"}).exitCode, 2);
    QCOMPARE(run({"simulate", "--list", "extra"}).exitCode, 2);
    QFile blocker(dir.filePath("file"));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const Run blocked = run({"simulate", "--scenario", "ideal", "--out", dir.filePath("file/sub")});
    QCOMPARE(blocked.exitCode, 1);
    QCOMPARE(blocked.err.count('\n'), 1);
  }
};

QTEST_APPLESS_MAIN(TestCliSimulate)
#include "test_cli_simulate.moc"
