// SPDX-License-Identifier: GPL-3.0-or-later
// gaittracker-cli orientation on a file with a known answer: a sensor standing tilted, then
// turning about the vertical at a constant rate.
#include "core/io/files.h"

#include "tests/support/cli_run.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>
#include <sys/stat.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

int run(const QStringList& args, QString* err = nullptr) {
  const gt::testing::CliRun r = gt::testing::runCli(args);
  if (err) *err = r.err;
  return r.exitCode;
}

// The sensor's Z axis is tilted 30 deg about its X axis (so gravity reads in y and z). It stands
// for 3 s, then turns about the world vertical at 0.5 rad/s for 4 s: in the sensor frame the
// rate is the world vertical, (0, sin 30, cos 30) * 0.5, and gravity does not change.
std::string turningSensor() {
  std::ostringstream s;
  s << "# rate_hz: 100\n# acc_unit: g\n# gyr_unit: deg/s\ntime_s,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  const double tilt = 30.0 * kPi / 180.0;
  for (int i = 0; i < 700; ++i) {
    const double t = i / 100.0;
    const double rateDegS = t >= 3.0 ? 0.5 * 180.0 / kPi : 0.0;
    s << t << "," << 0.0 << "," << std::sin(tilt) << "," << std::cos(tilt) << "," << 0.0 << ","
      << rateDegS * std::sin(tilt) << "," << rateDegS * std::cos(tilt) << "\n";
  }
  return s.str();
}

} // namespace

class TestCliOrientation : public QObject {
  Q_OBJECT
private slots:
  void turningSensor_givesGravityOnZ_andTheHeadingItTurned() {
    QTemporaryDir dir;
    const QString in = dir.filePath("imu.csv"), out = dir.filePath("q.csv");
    gt::io::writeFileOwnerOnly(in.toStdString(), turningSensor());
    QCOMPARE(run({"orientation", in, "--out", out}), 0);
    struct stat st {};
    QCOMPARE(::stat(out.toLocal8Bit().constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, 0600u);
    std::istringstream text(gt::io::readFile(out.toStdString()));
    std::string line;
    std::getline(text, line);
    QCOMPARE(QString::fromStdString(line), QString("time_s,qw,qx,qy,qz"));
    std::vector<Eigen::Quaterniond> q;
    std::vector<double> t;
    while (std::getline(text, line)) {
      double v[5];
      QCOMPARE(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4]), 5);
      t.push_back(v[0]);
      q.emplace_back(v[1], v[2], v[3], v[4]);
    }
    QCOMPARE(q.size(), std::size_t(700));
    QVERIFY(std::abs(t[699] - 6.99) < 1e-9);
    const Eigen::Vector3d gravitySensor(0.0, std::sin(kPi / 6), std::cos(kPi / 6));
    for (std::size_t i = 0; i < q.size(); ++i) {
      // The reference Z is against gravity throughout (rounding of the file's numbers only).
      QVERIFY2((q[i] * gravitySensor - Eigen::Vector3d::UnitZ()).norm() < 1e-4, qPrintable(QString::number(i)));
    }
    // From 2.99 s to 6.99 s the heading turned by 0.5 rad/s for 3.99 to 4.00 s, counter-clockwise:
    // the samples cannot say when between 2.99 and 3.00 the turn began (half a sample, 0.0025 rad).
    const Eigen::Quaterniond turned = q[699] * q[299].conjugate();
    const double yaw = 2.0 * std::atan2(turned.z(), turned.w());
    QVERIFY2(yaw > 0.5 * 3.99 - 1e-4 && yaw < 0.5 * 4.00 + 1e-4, qPrintable(QString::number(yaw, 'f', 5)));
  }

  void missingOut_isUsageError_badFile_isOneLineError() {
    QTemporaryDir dir;
    const QString in = dir.filePath("imu.csv");
    gt::io::writeFileOwnerOnly(in.toStdString(), "time_s,acc_x,acc_y,acc_z,gyr_x,gyr_y\n0,0,0,1,0,0\n");
    QCOMPARE(run({"orientation", in}), 2);
    QString err;
    QCOMPARE(run({"orientation", in, "--out", dir.filePath("q.csv")}, &err), 1);
    QVERIFY2(err.contains("imu.csv") && err.contains("gyr_z") && err.trimmed().count('\n') == 0, qPrintable(err));
    QVERIFY(!QFile::exists(dir.filePath("q.csv")));
  }
};

QTEST_GUILESS_MAIN(TestCliOrientation)
#include "test_cli_orientation.moc"
