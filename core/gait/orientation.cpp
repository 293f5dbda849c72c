// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/gait/orientation.h"
#include "core/gait/cleaning.h"

#include <algorithm>
#include <cmath>

namespace gt {

namespace {
// The reference rate at which the paper's per-sample weight gamma (Eq. 4) is meant: 100 Hz.
constexpr double kPaperRateHz = 100.0;
const Eigen::Vector3d kUp = Eigen::Vector3d::UnitZ();

} // namespace

Eigen::Quaterniond attitudeFromGravity(const Eigen::Vector3d& accSensorMs2) {
  const Eigen::Vector3d up = accSensorMs2.norm() > 1e-9 ? accSensorMs2.normalized() : kUp;
  // Tilt: the smallest rotation taking the sensor's "up" to the reference Z.
  const Eigen::Quaterniond tilt = quatFromTwoVectors(up, kUp);
  // Heading: the horizontal projection of the sensor's X axis becomes the reference X, unless X
  // is within 30 deg of vertical; then Y's projection, turned by -90 deg, plays that part.
  const bool useX = std::abs(up.x()) < std::cos(30.0 / kDegPerRad);
  const Eigen::Vector3d axisRef = tilt * (useX ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  double headingRad = std::atan2(axisRef.y(), axisRef.x());
  if (!useX) headingRad -= 0.5 * kPi;
  return (quatAboutZ(-headingRad) * tilt).normalized();
}

OrientationFilter::OrientationFilter(const OrientationParams& params, double rateHz) : p_(params), rateHz_(rateHz) {
  reset(Eigen::Vector3d(0, 0, kGravityMs2), Eigen::Vector3d::Zero());
}

void OrientationFilter::reset(const Eigen::Vector3d& gravitySensorMs2, const Eigen::Vector3d& gyrBiasRadS) {
  q_ = attitudeFromGravity(gravitySensorMs2);
  qGyr_ = q_;
  qTilt_ = Eigen::Quaterniond::Identity();
  bias_ = gyrBiasRadS;
  biasStanding_ = gyrBiasRadS;
  haveLast_ = false;
  gamma_ = 0.0;
  // The inertial-frame low-pass starts settled on gravity, as the standing period measured it.
  const double cutoffHz = std::sqrt(2.0) / (2.0 * kPi * std::max(p_.tiltTauS, 1e-3));
  const Eigen::Vector3d gravityRef = q_ * gravitySensorMs2;
  const double fastCutoffHz = std::sqrt(2.0) / (2.0 * kPi * std::max(p_.turnTiltTauS, 1e-3));
  for (std::size_t i = 0; i < 3; ++i) {
    accInertialLp_[i] = Biquad::butterworthLowPass(cutoffHz, rateHz_);
    accInertialLp_[i].settle(gravityRef[static_cast<Eigen::Index>(i)]);
    accInertialFastLp_[i] = Biquad::butterworthLowPass(fastCutoffHz, rateHz_);
    accInertialFastLp_[i].settle(gravityRef[static_cast<Eigen::Index>(i)]);
  }
  yawRateLpRadS_ = 0.0;
  sinceTurnS_ = 1e9;
  fastShare_ = 0.0;
  accSensorLp_ = gravitySensorMs2;
  restS_ = 0.0;
  atRest_ = false;
}

void OrientationFilter::update(const Eigen::Vector3d& gyrSensorRadS, const Eigen::Vector3d& accSensorMs2, double dtS) {
  // A sample is the rate at its instant, so the step from the previous sample is integrated at
  // the mean of the two (trapezoidal rule): the rectangle rule lags by half a sample, which is
  // 2 deg of tilt at 50 Hz on a swinging shank. Across a gap the same mean is the least-biased guess.
  // The paper's Eq. 3 uses the current sample alone; it is kept as written.
  const bool trapezoid = haveLast_ && p_.method != OrientationMethod::PaperComplementary;
  const Eigen::Vector3d gyrForStep = trapezoid ? Eigen::Vector3d(0.5 * (gyrSensorRadS + lastGyr_)) : gyrSensorRadS;
  lastGyr_ = gyrSensorRadS;
  haveLast_ = true;
  if (p_.method == OrientationMethod::PaperComplementary) {
    updatePaper(gyrForStep - bias_, accSensorMs2, dtS);
  } else {
    updateInertialTilt(gyrForStep - bias_, accSensorMs2, dtS);
    updateRest(gyrSensorRadS, accSensorMs2, dtS);
  }
}

void OrientationFilter::updatePaper(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc, double dtS) {
  // Eq. 3: q_w(t) = q(t-1) + 0.5 q(t-1) (x) w(t) dt.
  const Eigen::Quaterniond omega(0.0, gyr.x(), gyr.y(), gyr.z());
  Eigen::Quaterniond qW = q_;
  qW.coeffs() += 0.5 * dtS * (q_ * omega).coeffs();
  qW.normalize();
  // Accelerometer update: Madgwick's gradient descent on f(q) = (gravity direction predicted in
  // the sensor frame) - (measured direction), started from q_w so that the heading stays.
  Eigen::Quaterniond qA = qW;
  const double accNorm = acc.norm();
  if (accNorm > 1e-6) {
    const Eigen::Vector3d a = acc / accNorm;
    for (int it = 0; it < p_.paperGradientIterations; ++it) {
      const double w = qA.w(), x = qA.x(), y = qA.y(), z = qA.z();
      const Eigen::Vector3d f(2.0 * (x * z - w * y) - a.x(), 2.0 * (y * z + w * x) - a.y(),
                              1.0 - 2.0 * (x * x + y * y) - a.z());
      Eigen::Matrix<double, 3, 4> jac;
      jac << -2.0 * y, 2.0 * z, -2.0 * w, 2.0 * x, //
          2.0 * x, 2.0 * w, 2.0 * z, 2.0 * y,      //
          0.0, -4.0 * x, -4.0 * y, 0.0;
      const Eigen::Vector4d grad = jac.transpose() * f; // (w, x, y, z) order
      const double gradNorm = grad.norm();
      if (gradNorm < 1e-12) break;
      // The step size follows the error: |f| is about the tilt error (rad), and a quaternion
      // moves by half the angle it rotates through.
      const double mu = 0.5 * f.norm();
      Eigen::Quaterniond next(w - mu * grad(0) / gradNorm, x - mu * grad(1) / gradNorm, y - mu * grad(2) / gradNorm,
                              z - mu * grad(3) / gradNorm);
      qA = next.normalized();
    }
  }
  // Eq. 5: eta weighs the accelerometer up when the sensor is (nearly) still.
  const double rate = gyr.norm();
  const double c = p_.stillRateRadS;
  const double eta = rate < c ? std::exp(p_.stillWeightK * (c - rate) / c) : 1.0;
  // Eq. 4, with gamma meant per sample at the paper's 100 Hz and converted for other rates so
  // that the filter's time constant does not depend on the sampling rate.
  const double gamma100 = p_.paperBetaAccRadS * eta / (p_.paperBetaGyrRadS + p_.paperBetaAccRadS * eta);
  gamma_ = 1.0 - std::pow(1.0 - gamma100, dtS * kPaperRateHz);
  if (qA.coeffs().dot(qW.coeffs()) < 0.0) qA.coeffs() = -qA.coeffs(); // same hemisphere before blending
  Eigen::Quaterniond blended;
  blended.coeffs() = gamma_ * qA.coeffs() + (1.0 - gamma_) * qW.coeffs();
  q_ = blended.normalized();
}

void OrientationFilter::updateInertialTilt(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc, double dtS) {
  // Strapdown integration of the bias-corrected rate (exact for a constant rate over the step).
  qGyr_ = (qGyr_ * quatFromRotationVector(gyr * dtS)).normalized();
  // The accelerometer in the gyro-integrated frame, low-passed there: over a few strides the
  // linear acceleration averages out (velocity is bounded), gravity does not.
  const Eigen::Vector3d accI = qGyr_ * acc;
  Eigen::Vector3d accILp;
  for (int i = 0; i < 3; ++i) accILp[i] = accInertialLp_[static_cast<std::size_t>(i)].step(accI[i]);
  if (p_.turnRateRadS > 0.0) {
    Eigen::Vector3d accIFast;
    for (int i = 0; i < 3; ++i) accIFast[i] = accInertialFastLp_[static_cast<std::size_t>(i)].step(accI[i]);
    // The heading's rate: the rate about the (near-vertical) z of the gyro frame, smoothed over
    // a step so that a swinging leg's brief twists do not count as a turn.
    yawRateLpRadS_ += std::min(1.0, dtS / 0.5) * ((qGyr_ * gyr).z() - yawRateLpRadS_);
    sinceTurnS_ = std::abs(yawRateLpRadS_) > p_.turnRateRadS ? 0.0 : sinceTurnS_ + dtS;
    if (sinceTurnS_ < p_.turnRecoveryS) {
      fastShare_ = std::min(1.0, fastShare_ + dtS / 0.3); // eased in: the two differ a little
    } else if (fastShare_ > 0.0) {
      // Recovered: the slow low-pass restarts from where the blend stands, so nothing jumps.
      const Eigen::Vector3d blended = (1.0 - fastShare_) * accILp + fastShare_ * accIFast;
      for (int i = 0; i < 3; ++i) accInertialLp_[static_cast<std::size_t>(i)].settle(blended[i]);
      accILp = blended;
      fastShare_ = 0.0;
    }
    if (fastShare_ > 0.0) accILp = (1.0 - fastShare_) * accILp + fastShare_ * accIFast;
  }
  const Eigen::Vector3d accE = qTilt_ * accILp;
  const double accNorm = accE.norm();
  if (accNorm > 1e-6) {
    // Bring the filtered gravity n to vertical. The low-pass sets the time constant, so the
    // correction is applied whole (it is tiny per sample). The rotation taking n to Z about
    // n x Z, in closed form: (c, n_y / 2c, -n_x / 2c, 0) with c = cos(angle / 2).
    const Eigen::Vector3d n = accE / accNorm;
    const double c = std::sqrt(std::max(1e-12, 0.5 * (1.0 + n.z())));
    const Eigen::Quaterniond correction(c, n.y() / (2.0 * c), -n.x() / (2.0 * c), 0.0);
    qTilt_ = correction * qTilt_;
    // Products of tilts carry a second-order turn about Z; the heading is the gyroscope's alone.
    qTilt_.z() = 0.0;
    qTilt_.normalize();
    if (p_.estimateBiasInMotion && !atRest_) {
      // A residual gyroscope bias makes the frame drift; the correction undoes that drift. Its
      // rate, seen in the sensor frame, estimates the bias (the vertical part is unobservable).
      const Eigen::Vector3d correctionE = 2.0 * correction.vec(); // small angle
      const Eigen::Quaterniond sensorToE = qTilt_ * qGyr_;
      const Eigen::Vector3d biasError = -(sensorToE.conjugate() * correctionE) / dtS;
      bias_ += biasError * (dtS / p_.biasTauS);
      const Eigen::Vector3d change = bias_ - biasStanding_;
      const double changeNorm = change.norm();
      if (changeNorm > p_.maxBiasChangeRadS) bias_ = biasStanding_ + change * (p_.maxBiasChangeRadS / changeNorm);
    }
  }
  q_ = (qTilt_ * qGyr_).normalized();
}

void OrientationFilter::updateRest(const Eigen::Vector3d& gyrRaw, const Eigen::Vector3d& acc, double dtS) {
  // Rest: rates small and specific force steady for a while. Then the mean rate is the offset.
  const double alpha = std::min(1.0, dtS / 0.2);
  accSensorLp_ += alpha * (acc - accSensorLp_);
  const bool quiet = (gyrRaw - bias_).norm() < p_.restGyrRadS && (acc - accSensorLp_).norm() < p_.restAccMs2;
  restS_ = quiet ? restS_ + dtS : 0.0;
  atRest_ = restS_ >= p_.restMinS;
  if (atRest_) {
    bias_ += (gyrRaw - bias_) * std::min(1.0, dtS / p_.restBiasTauS);
    biasStanding_ = bias_; // a bias measured at rest is as good as the standing one
  }
}

OrientationDiagnostics OrientationFilter::diagnostics() const {
  OrientationDiagnostics d;
  d.gyrBiasRadS = bias_;
  d.atRest = atRest_;
  d.accWeight = gamma_;
  return d;
}

OrientationSeries estimateOrientation(const std::vector<ImuSample>& samples, const std::vector<std::int64_t>& index,
                                      double rateHz, const OrientationParams& params, double minStillS) {
  OrientationSeries out;
  if (samples.empty()) return out;
  // Reuse the four-sensor standing detector with this sensor in every slot.
  CleaningParams cleaning;
  cleaning.minStandingS = minStillS;
  StandingDetector detector(cleaning, rateHz);
  std::optional<StandingCalibration> cal;
  for (std::size_t k = 0; k < samples.size() && !cal; ++k) {
    Frame f;
    f.index = index.empty() ? static_cast<std::int64_t>(k) : index[k];
    f.imu.fill(samples[k]);
    cal = detector.push(f, k);
  }
  if (!cal) cal = detector.finish();
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero(), bias = Eigen::Vector3d::Zero();
  if (cal && cal->durationS >= minStillS) {
    out.foundStill = true;
    out.stillStartS = static_cast<double>(cal->beginFrame) / rateHz;
    out.stillEndS = static_cast<double>(cal->endFrame) / rateHz;
    gravity = cal->gravitySensorMs2[0];
    bias = cal->gyrBiasRadS[0];
  } else {
    const std::size_t n = std::min(samples.size(), static_cast<std::size_t>(std::max(1.0, rateHz)));
    for (std::size_t k = 0; k < n; ++k) gravity += samples[k].accSensorMs2.cast<double>();
    gravity /= static_cast<double>(n);
  }
  OrientationFilter filter(params, rateHz);
  filter.reset(gravity, bias);
  out.sensorToRef.reserve(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double steps = (k == 0 || index.empty()) ? 1.0 : static_cast<double>(index[k] - index[k - 1]);
    filter.update(samples[k].gyrSensorRadS.cast<double>(), samples[k].accSensorMs2.cast<double>(), steps / rateHz);
    out.sensorToRef.push_back(filter.orientation());
  }
  return out;
}

} // namespace gt
