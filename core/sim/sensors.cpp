// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/sim/sensors.h"

#include "core/sim/curves.h"

#include <algorithm>
#include <cmath>

namespace gt::sim {

namespace {

constexpr double kDeg = 0.017453292519943295;

Eigen::Quaterniond fromRotationVector(const Eigen::Vector3d& v) {
  const double a = v.norm();
  if (a < 1e-15) return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, v / a));
}

// Damped ringing after an impact, starting with zero value, slope and curvature.
double ring(double x, double frequencyHz, double decayS) {
  if (x <= 0.0) return 0.0;
  const double onset = 1.0 - std::exp(-x / 0.003);
  return onset * onset * onset * std::exp(-x / decayS) * std::sin(2.0 * 3.14159265358979323846 * frequencyHz * x);
}

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// A random wave of `rmsRad` per axis: eight sinusoids each, frequencies uniform in [lo, hi].
template <class Wave> Wave drawWave(Rng& rng, double rms, double loHz, double hiHz) {
  constexpr int kTerms = 8;
  Wave w{};
  for (auto& axis : w) {
    for (int k = 0; k < kTerms; ++k) {
      const double f = rng.uniform(loHz, hiHz);
      const double phase = rng.uniform(0.0, kTwoPi);
      axis.push_back({rms * std::sqrt(2.0 / kTerms), f, phase});
    }
  }
  return w;
}

template <class Wave> Eigen::Vector3d evaluate(const Wave& w, double t) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (const auto& s : w[static_cast<std::size_t>(i)])
      v[i] += s.amplitude * std::sin(kTwoPi * s.frequencyHz * t + s.phaseRad);
  return v;
}

} // namespace

SensorRig::SensorRig(const Scenario& sc, const Walker& walker, std::uint64_t seed)
    : walker_(walker), gravity_(0.0, 0.0, -sc.gravityMs2), soft_(sc.softTissue) {
  Rng rng = Rng::stream(seed, 0x5E115);
  for (Segment seg : kAllSegments) {
    SensorTruth& st = at(truth_, seg);
    st.segment = seg;
    st.nominal = at(sc.placement, seg);
    st.mounted = st.nominal;
    // Draws happen whether or not a feature is on, so that one feature never shifts another's.
    const Eigen::Quaterniond randomTurn = rng.rotation();
    const Eigen::Vector3d shiftDir = rng.unitVector();
    const Eigen::Vector3d rotAxis = rng.unitVector();
    if (sc.mounting.style == MountingSpec::Style::Random) st.mounted.sensorToSegment = randomTurn;
    if (sc.mounting.shiftM > 0.0) {
      // Along the skin: across the sensor's own z (out of the skin).
      const Eigen::Vector3d normal = st.nominal.sensorToSegment * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d along = (shiftDir - shiftDir.dot(normal) * normal).normalized();
      st.mounted.positionM += sc.mounting.shiftM * along;
    }
    if (sc.mounting.rotationDeg > 0.0) {
      st.mounted.sensorToSegment =
          Eigen::Quaterniond(Eigen::AngleAxisd(sc.mounting.rotationDeg * kDeg, rotAxis)) * st.mounted.sensorToSegment;
    }
    st.afterSlip = st.mounted;
    if (sc.slip.enabled && sc.slip.segment == seg) {
      st.slips = true;
      st.slipStartS = sc.slip.atS;
      st.slipEndS = sc.slip.atS + sc.slip.durationS;
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(sc.slip.rotationDeg * kDeg, Eigen::Vector3d::UnitZ()));
      st.afterSlip.positionM = turn * st.mounted.positionM - sc.slip.shiftM * Eigen::Vector3d::UnitZ();
      st.afterSlip.sensorToSegment = turn * st.mounted.sensorToSegment;
    }
  }
  // Soft tissue rings after each foot strike of its leg, with an amplitude and direction of its own.
  for (const GaitEvent& e : walker.events()) {
    if (e.type != EventType::FootStrike) continue;
    for (Segment seg : {thighOf(e.side), shankOf(e.side)}) {
      const double amp = (isThigh(seg) ? soft_.impactThighM : soft_.impactShankM) * rng.uniform(0.5, 1.5);
      Eigen::Vector3d dir = rng.unitVector();
      dir.z() *= 0.5; // wobbling mass moves mostly across the bone
      const double rotAmp = soft_.impactRotationDeg * kDeg * rng.uniform(0.5, 1.5);
      // The heel's impact also jolts the segment's distal end forward (positive about the
      // segment's x axis), as the shank rate of real recordings shows at foot strike.
      const Eigen::Vector3d rot = rotAmp * rng.unitVector() + soft_.impactPitchDeg * kDeg * Eigen::Vector3d::UnitX();
      at(impacts_, seg).push_back(Impact{e.timeS, amp * dir.normalized(), rot});
    }
  }
  // Wobble and the standing body's small motion: their own stream, so the draws above stay.
  Rng waves = Rng::stream(seed, 0x30BB1E);
  for (Segment seg : kAllSegments) {
    const double wobbleDeg = isThigh(seg) ? soft_.wobbleThighDeg : soft_.wobbleShankDeg;
    at(wobble_, seg) = drawWave<Wave>(waves, wobbleDeg * kDeg, soft_.wobbleLowHz, soft_.wobbleHighHz);
    at(restTurn_, seg) = drawWave<Wave>(waves, soft_.restTurnDeg * kDeg, soft_.restLowHz, soft_.restHighHz);
    at(restShift_, seg) = drawWave<Wave>(waves, soft_.restShiftM, soft_.restLowHz, soft_.restHighHz);
  }
}

double SensorRig::walkingEnvelope(double t) const {
  constexpr double kEaseS = 0.3;
  double e = 0.0;
  for (const WalkingBout& b : walker_.bouts())
    e = std::max(e, smoothStep((t - b.moveS) / kEaseS) * smoothStep((b.settledS - t) / kEaseS));
  return e;
}

SensorPlacement SensorRig::placementAt(Segment s, double t) const {
  const SensorTruth& st = at(truth_, s);
  if (!st.slips || t <= st.slipStartS) return st.mounted;
  if (t >= st.slipEndS) return st.afterSlip;
  const double x = smoothStep((t - st.slipStartS) / (st.slipEndS - st.slipStartS));
  SensorPlacement p;
  p.positionM = (1.0 - x) * st.mounted.positionM + x * st.afterSlip.positionM;
  p.sensorToSegment = st.mounted.sensorToSegment.slerp(x, st.afterSlip.sensorToSegment);
  return p;
}

SensorPose SensorRig::pose(Segment seg, const BodyState& body) const {
  SensorPlacement p = placementAt(seg, body.timeS);
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot = Eigen::Vector3d::Zero();
  if (soft_.enabled) {
    const double knee = at(body.kneeFlexionRad, sideOf(seg));
    const bool thigh = isThigh(seg);
    // Skin and muscle slide along and twist about the bone as the knee bends.
    shift.z() += (thigh ? soft_.thighShiftPerRadM : soft_.shankShiftPerRadM) * knee;
    rot.z() += (thigh ? soft_.thighTwistPerRad : soft_.shankTwistPerRad) * knee;
    const double f = thigh ? soft_.thighFrequencyHz : soft_.shankFrequencyHz;
    const auto& list = at(impacts_, seg);
    auto it = std::lower_bound(list.begin(), list.end(), body.timeS - 10.0 * soft_.decayS,
                               [](const Impact& a, double v) { return a.timeS < v; });
    for (; it != list.end() && it->timeS < body.timeS; ++it) {
      const double r = ring(body.timeS - it->timeS, f, soft_.decayS);
      shift += r * it->shiftM;
      rot += r * it->rotation;
    }
    rot += walkingEnvelope(body.timeS) * evaluate(at(wobble_, seg), body.timeS);
    rot += evaluate(at(restTurn_, seg), body.timeS);
    shift += evaluate(at(restShift_, seg), body.timeS);
  }
  const Eigen::Quaterniond q = at(body.segment, seg) * fromRotationVector(rot);
  SensorPose out;
  out.positionM = body.segmentOriginM(seg) + at(body.segment, seg) * (p.positionM + shift);
  out.orientation = (q * p.sensorToSegment).normalized();
  return out;
}

std::array<ExactImu, kSegmentCount> SensorRig::exact(double t) const {
  const double h = kStepS;
  std::array<std::array<SensorPose, 7>, kSegmentCount> poses{};
  for (int m = -3; m <= 3; ++m) {
    const BodyState b = walker_.state(t + m * h);
    for (Segment seg : kAllSegments) at(poses, seg)[static_cast<std::size_t>(m + 3)] = pose(seg, b);
  }
  std::array<ExactImu, kSegmentCount> out{};
  for (Segment seg : kAllSegments) {
    const auto& p = at(poses, seg);
    const auto pos = [&](int m) { return p[static_cast<std::size_t>(m + 3)].positionM; };
    const Eigen::Quaterniond& q0 = p[3].orientation;
    const auto quat = [&](int m) {
      Eigen::Vector4d v = p[static_cast<std::size_t>(m + 3)].orientation.coeffs();
      if (v.dot(q0.coeffs()) < 0.0) v = -v; // q and -q are one rotation: stay on one branch
      return v;
    };
    // Sixth-order central differences.
    const Eigen::Vector3d acc =
        (2 * pos(-3) - 27 * pos(-2) + 270 * pos(-1) - 490 * pos(0) + 270 * pos(1) - 27 * pos(2) + 2 * pos(3)) /
        (180.0 * h * h);
    const Eigen::Vector4d qd =
        (-quat(-3) + 9 * quat(-2) - 45 * quat(-1) + 45 * quat(1) - 9 * quat(2) + quat(3)) / (60.0 * h);
    Eigen::Quaterniond dq;
    dq.coeffs() = qd;
    // dq/dt = 1/2 q (0, omega_body): omega_body = 2 q* dq/dt.
    const Eigen::Quaterniond w = q0.conjugate() * dq;
    ExactImu& e = at(out, seg);
    e.gyrSensorRadS = 2.0 * w.vec();
    e.accSensorMs2 = q0.conjugate() * (acc - gravity_);
  }
  return out;
}

SensorBandwidth::SensorBandwidth(const ImuErrorSpec& spec, double rateHz)
    : on_(spec.enabled && spec.accBandwidthHz > 0.0 && spec.gyrBandwidthHz > 0.0),
      maxStepS_(1.0 / (rateHz * std::max(spec.filterOversampling, 1))) {
  for (Eigen::Index i = 0; i < kChannels; ++i)
    omega_[i] = kTwoPi * (i % 6 < 3 ? spec.accBandwidthHz : spec.gyrBandwidthHz);
}

SensorBandwidth::Channels SensorBandwidth::pack(const std::array<ExactImu, kSegmentCount>& e) {
  Channels c;
  for (std::size_t i = 0; i < e.size(); ++i) {
    c.segment<3>(static_cast<Eigen::Index>(6 * i)) = e[i].accSensorMs2;
    c.segment<3>(static_cast<Eigen::Index>(6 * i + 3)) = e[i].gyrSensorRadS;
  }
  return c;
}

std::array<ExactImu, kSegmentCount> SensorBandwidth::advance(const SensorRig& rig, double t) {
  if (!on_) return rig.exact(t);
  if (!started_) {
    started_ = true;
    lastS_ = t;
    u_ = pack(rig.exact(t));
    y_ = u_;
    dy_.setZero();
  }
  // y'' + sqrt(2) w y' + w^2 y = w^2 u (Butterworth), trapezoidal steps with u linear in between.
  const Channels zeta2w = std::sqrt(2.0) * omega_, w2 = omega_.cwiseProduct(omega_);
  const int steps = std::max(1, static_cast<int>(std::ceil((t - lastS_) / maxStepS_ - 1e-9)));
  const double h = (t - lastS_) / steps;
  for (int k = 1; k <= steps && h > 0.0; ++k) {
    const Channels u1 = pack(rig.exact(lastS_ + k * h));
    // State (y, v = y'): x' = A x + b u. (I - h/2 A) x1 = (I + h/2 A) x0 + h/2 b (u0 + u1).
    const double a = 0.5 * h;
    const Channels ry = y_ + a * dy_;
    const Channels rv = dy_ + a * (-w2.cwiseProduct(y_) - zeta2w.cwiseProduct(dy_) + w2.cwiseProduct(u_ + u1));
    // Solve [1, -a; a w2, 1 + a zeta2w] [y1; v1] = [ry; rv], channel by channel.
    const Channels diag = Channels::Ones() + a * zeta2w;
    const Channels det = diag + a * a * w2;
    const Channels y1 = (diag.cwiseProduct(ry) + a * rv).cwiseQuotient(det);
    dy_ = (rv - a * w2.cwiseProduct(ry)).cwiseQuotient(det);
    y_ = y1;
    u_ = u1;
  }
  lastS_ = t;
  std::array<ExactImu, kSegmentCount> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].accSensorMs2 = y_.segment<3>(static_cast<Eigen::Index>(6 * i));
    out[i].gyrSensorRadS = y_.segment<3>(static_cast<Eigen::Index>(6 * i + 3));
  }
  return out;
}

ImuErrorModel::ImuErrorModel(const ImuErrorSpec& spec, double rateHz, Rng& draws) : spec_(spec) {
  const auto draw = [&](Axis3& a, double offsetMax0, double offsetMax1, double offsetMax2, double thermalMax) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        a.gain(i, j) = (i == j ? 1.0 + draws.symmetric(spec.scaleErrorMax) : draws.symmetric(spec.crossAxisMax));
    }
    // One draw per statement: the order of evaluation of function arguments is unspecified.
    a.offset.x() = draws.symmetric(offsetMax0);
    a.offset.y() = draws.symmetric(offsetMax1);
    a.offset.z() = draws.symmetric(offsetMax2);
    for (int i = 0; i < 3; ++i) a.thermal[i] = draws.symmetric(thermalMax);
  };
  draw(acc_, spec.accOffsetMaxMs2.x(), spec.accOffsetMaxMs2.y(), spec.accOffsetMaxMs2.z(), spec.accThermalMaxMs2);
  draw(gyr_, spec.gyrOffsetMaxRadS, spec.gyrOffsetMaxRadS, spec.gyrOffsetMaxRadS, spec.gyrThermalMaxRadS);
  // White noise over the band up to the Nyquist frequency.
  acc_.noiseSd = spec.accNoiseDensity * std::sqrt(0.5 * rateHz);
  gyr_.noiseSd = spec.gyrNoiseDensity * std::sqrt(0.5 * rateHz);
  acc_.walkSd = spec.accBiasWalk;
  gyr_.walkSd = spec.gyrBiasWalk;
  acc_.fullScale = spec.accFullScaleMs2;
  gyr_.fullScale = spec.gyrFullScaleRadS;
}

Eigen::Vector3f ImuErrorModel::measure(Axis3& a, const Eigen::Vector3d& truth, double t, double dt, Rng& noise) const {
  const double sq = std::sqrt(std::max(dt, 0.0));
  for (int i = 0; i < 3; ++i) a.walk[i] += a.walkSd * sq * noise.normal();
  const double warm = 1.0 - std::exp(-std::max(t, 0.0) / spec_.thermalTauS);
  Eigen::Vector3d v = a.gain * truth + a.offset + warm * a.thermal + a.walk;
  const double lsb = a.fullScale / std::ldexp(1.0, spec_.bits - 1);
  const double top = std::ldexp(1.0, spec_.bits - 1);
  Eigen::Vector3f out;
  for (int i = 0; i < 3; ++i) {
    const double counts = std::clamp(std::nearbyint((v[i] + a.noiseSd * noise.normal()) / lsb), -top, top - 1.0);
    out[i] = static_cast<float>(counts * lsb);
  }
  return out;
}

ImuSample ImuErrorModel::apply(const ExactImu& exact, double t, double dt, Rng& noise) {
  ImuSample s;
  if (!spec_.enabled) {
    s.accSensorMs2 = exact.accSensorMs2.cast<float>();
    s.gyrSensorRadS = exact.gyrSensorRadS.cast<float>();
    return s;
  }
  s.accSensorMs2 = measure(acc_, exact.accSensorMs2, t, dt, noise);
  s.gyrSensorRadS = measure(gyr_, exact.gyrSensorRadS, t, dt, noise);
  return s;
}

} // namespace gt::sim
