// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3 (Sec. 4.1.1) against known answers: pure gravity, constant rotations, biased rates.
#include "core/gait/math.h"
#include "core/gait/orientation.h"
#include "tests/gait/synthetic.h"

#include <QtTest>

#include <random>

using namespace gt;
using gt::test::Motion;

namespace {

struct RunResult {
  double maxTiltErrDeg = 0.0;
  double finalTiltErrDeg = 0.0;
  double finalAngleErrDeg = 0.0;
  Eigen::Vector3d finalBias = Eigen::Vector3d::Zero();
};

// Runs the filter over a motion, starting from its attitude at t = 0 (reset from gravity), and
// compares with the truth expressed in the filter's reference frame (heading as at the start).
RunResult run(const Motion& m, OrientationMethod method, double rateHz, double durationS,
              const Eigen::Vector3d& gyroBias = Eigen::Vector3d::Zero(), double skipS = 0.0) {
  OrientationParams p;
  p.method = method;
  OrientationFilter f(p, rateHz);
  const ImuSample s0 = test::idealSample(m, 0.0);
  f.reset(s0.accSensorMs2.cast<double>(), Eigen::Vector3d::Zero());
  // The reference frame is the world frame turned so that the headings agree at t = 0.
  const Eigen::Quaterniond refFromWorld = f.orientation() * m.sensorToWorld(0.0).conjugate();
  RunResult r;
  const auto n = static_cast<long>(std::lround(durationS * rateHz));
  for (long k = 1; k <= n; ++k) {
    const double t = static_cast<double>(k) / rateHz;
    const ImuSample s = test::idealSample(m, t);
    f.update(s.gyrSensorRadS.cast<double>() + gyroBias, s.accSensorMs2.cast<double>(), 1.0 / rateHz);
    const Eigen::Quaterniond truth = refFromWorld * m.sensorToWorld(t);
    const double tilt = test::tiltErrorDeg(f.orientation(), truth);
    if (t >= skipS) r.maxTiltErrDeg = std::max(r.maxTiltErrDeg, tilt);
    r.finalTiltErrDeg = tilt;
    r.finalAngleErrDeg = test::angleBetweenDeg(f.orientation(), truth);
  }
  r.finalBias = f.diagnostics().gyrBiasRadS;
  return r;
}

// A walking-like tumble: the sensor swings about a horizontal axis and rocks about another,
// on top of a slow heading change. Rates up to about 3 rad/s.
Motion swinging() {
  Motion m;
  m.sensorToWorld = [](double t) {
    const double swing = 0.6 * std::sin(2.0 * kPi * 0.9 * t);
    const double rock = 0.15 * std::sin(2.0 * kPi * 0.9 * t + 1.0);
    const Eigen::Quaterniond mount(Eigen::AngleAxisd(1.2, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
    return quatAboutZ(0.05 * t) * Eigen::Quaterniond(Eigen::AngleAxisd(swing, Eigen::Vector3d::UnitX())) *
           Eigen::Quaterniond(Eigen::AngleAxisd(rock, Eigen::Vector3d::UnitY())) * mount;
  };
  return m;
}

} // namespace

class TestOrientation : public QObject {
  Q_OBJECT
private slots:
  void rotationVector_smallAngleSeries_matchesSinCos() {
    // The series used below a quarter radian must agree with sin and cos to a few units in the
    // last place on both sides of the switch, in every direction.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (double angle : {1e-9, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.2499999, 0.25, 0.2500001, 0.3, 1.0, 3.0}) {
      for (int trial = 0; trial < 20; ++trial) {
        const Eigen::Vector3d axis = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
        const Eigen::Quaterniond q = quatFromRotationVector(angle * axis);
        const Eigen::Quaterniond expected(Eigen::AngleAxisd(angle, axis));
        QVERIFY2((q.coeffs() - expected.coeffs()).cwiseAbs().maxCoeff() < 4e-16,
                 qPrintable(QString("angle %1").arg(angle)));
      }
    }
  }

  void wrapAngle_equalsRemainder_everywhere() {
    // The shortcut for angles one turn off must give std::remainder's result bit for bit.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> any(-20.0, 20.0);
    std::vector<double> angles{kPi,
                               -kPi,
                               3.0 * kPi,
                               -3.0 * kPi,
                               std::nextafter(kPi, 4.0),
                               std::nextafter(-kPi, -4.0),
                               std::nextafter(3.0 * kPi, 0.0),
                               std::nextafter(-3.0 * kPi, 0.0),
                               2.0 * kPi,
                               0.0};
    for (int i = 0; i < 100000; ++i) angles.push_back(any(rng));
    for (double a : angles) {
      const double expected = a >= -kPi && a <= kPi ? a : std::remainder(a, 2.0 * kPi);
      QVERIFY2(wrapAngleRad(a) == expected, qPrintable(QString::number(a, 'g', 17))); // exact, not fuzzy
    }
  }

  void attitudeFromGravity_putsGravityOnZ_forAnyOrientation() {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<Eigen::Vector3d> ups = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                        Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    for (int i = 0; i < 200; ++i) ups.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
    for (const Eigen::Vector3d& up : ups) {
      const Eigen::Quaterniond q = attitudeFromGravity(9.81 * up);
      QVERIFY2((q * up - Eigen::Vector3d::UnitZ()).norm() < 1e-9, "gravity must map to +Z");
      QVERIFY(std::abs(q.norm() - 1.0) < 1e-12);
    }
  }

  void attitudeFromGravity_headingFollowsSensorX_whenXIsHorizontal() {
    // Sensor lying flat (Z up): the reference frame is the sensor frame itself.
    const Eigen::Quaterniond q = attitudeFromGravity(Eigen::Vector3d(0, 0, 9.81));
    QVERIFY(q.angularDistance(Eigen::Quaterniond::Identity()) < 1e-9);
    // X pointing up (the real recordings' mounting): Y's projection turned by -90 deg is X_ref.
    const Eigen::Quaterniond qUp = attitudeFromGravity(Eigen::Vector3d(9.81, 0, 0));
    const Eigen::Vector3d yRef = qUp * Eigen::Vector3d::UnitY();
    QVERIFY((yRef - Eigen::Vector3d::UnitY()).norm() < 1e-9);
  }

  void pureGravity_staysPut_bothMethods() {
    Motion still;
    const Eigen::Quaterniond mount(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()));
    still.sensorToWorld = [mount](double) { return mount; };
    for (OrientationMethod method : {OrientationMethod::PaperComplementary, OrientationMethod::InertialTilt}) {
      const RunResult r = run(still, method, 100.0, 60.0);
      // Only float rounding of the ideal samples (1e-7 relative) can move it.
      QVERIFY2(r.finalAngleErrDeg < 1e-3, qPrintable(QString::number(r.finalAngleErrDeg)));
    }
  }

  void constantRotationAboutVertical_integratesHeadingExactly() {
    Motion spin;
    spin.sensorToWorld = [](double t) { return quatAboutZ(0.5 * t); };
    for (OrientationMethod method : {OrientationMethod::PaperComplementary, OrientationMethod::InertialTilt}) {
      const RunResult r = run(spin, method, 100.0, 20.0);
      // Eq. 3 is a first-order integrator: its error per step is O((w dt)^2 / 8), about 0.01 deg
      // over 1000 steps here; the exact exponential step of ours is at rounding level.
      const double bound = method == OrientationMethod::PaperComplementary ? 0.05 : 1e-3;
      QVERIFY2(r.finalAngleErrDeg < bound, qPrintable(QString::number(r.finalAngleErrDeg)));
    }
  }

  void constantTumble_tracksTiltWithinHalfDegree() {
    Motion tumble;
    tumble.sensorToWorld = [](double t) {
      return Eigen::Quaterniond(Eigen::AngleAxisd(1.0 * t, Eigen::Vector3d::UnitX()));
    };
    for (OrientationMethod method : {OrientationMethod::PaperComplementary, OrientationMethod::InertialTilt}) {
      const RunResult r = run(tumble, method, 100.0, 30.0);
      QVERIFY2(r.maxTiltErrDeg < 0.5, qPrintable(QString::number(r.maxTiltErrDeg)));
    }
  }

  void swinging_oursTracksAtAnyRate_paperLagsHalfASample() {
    const Motion m = swinging();
    for (double rateHz : {50.0, 100.0, 1000.0}) {
      const RunResult ours = run(m, OrientationMethod::InertialTilt, rateHz, 30.0);
      // Trapezoidal integration leaves O(dt^2) error: 0.07 deg at 50 Hz for rates of 3 rad/s.
      QVERIFY2(ours.maxTiltErrDeg < 0.2, qPrintable(QString::number(ours.maxTiltErrDeg)));
    }
    // Eq. 3 integrates each step at the newest rate; on a 0.9 Hz swing that lags by half a
    // sample, degrees of tilt at 50 Hz that the slow accelerometer correction cannot remove.
    const RunResult paper50 = run(m, OrientationMethod::PaperComplementary, 50.0, 30.0);
    const RunResult paper1000 = run(m, OrientationMethod::PaperComplementary, 1000.0, 30.0);
    QVERIFY2(paper50.maxTiltErrDeg > 1.0, qPrintable(QString::number(paper50.maxTiltErrDeg)));
    QVERIFY2(paper1000.maxTiltErrDeg < 0.3, qPrintable(QString::number(paper1000.maxTiltErrDeg)));
  }

  void horizontalBias_isLearnedInMotion_byOursNotByThePaper() {
    // 0.5 deg/s left after calibration (the MPU-9250's offset drifts by that much with temperature).
    const Eigen::Vector3d bias(0.0087, -0.0050, 0.0);
    const Motion m = swinging();
    const RunResult ours = run(m, OrientationMethod::InertialTilt, 100.0, 600.0, bias, 300.0);
    const RunResult paper = run(m, OrientationMethod::PaperComplementary, 100.0, 600.0, bias, 300.0);
    QVERIFY2(ours.maxTiltErrDeg < 0.5, qPrintable(QString::number(ours.maxTiltErrDeg)));
    QVERIFY2(ours.maxTiltErrDeg < paper.maxTiltErrDeg,
             qPrintable(QString("%1 vs %2").arg(ours.maxTiltErrDeg).arg(paper.maxTiltErrDeg)));
  }

  void biasAtRest_isLearnedOnAllAxes() {
    Motion still;
    still.sensorToWorld = [](double) { return Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())); };
    const Eigen::Vector3d bias(0.01, -0.02, 0.015);
    const RunResult r = run(still, OrientationMethod::InertialTilt, 100.0, 30.0, bias);
    // Rest is recognised after 1.5 s and the offset learned with a 2 s time constant: after 30 s
    // the estimate is within a percent.
    QVERIFY2((r.finalBias - bias).norm() < 0.01 * bias.norm(),
             qPrintable(QString::number((r.finalBias - bias).norm())));
  }
};

QTEST_APPLESS_MAIN(TestOrientation)
#include "test_orientation.moc"
