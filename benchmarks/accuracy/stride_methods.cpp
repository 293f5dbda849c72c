// SPDX-License-Identifier: GPL-3.0-or-later
#include "benchmarks/accuracy/stride_methods.h"
#include "benchmarks/accuracy/compare.h"
#include "core/gait/pipeline.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <string>

namespace gt::eval {

namespace {

std::string fmt(double v, int decimals = 1) { return tableCell(v, decimals); }

// The two walks whose left thigh and shank columns are swapped in the shared data (the
// plausibility table flags them; docs/accuracy.md): shown with and without them.
bool swappedWalk(const std::string& name) {
  return name == "real-marpino-dev/walk06" || name == "real-marpino-dev/walk08";
}

// One stride of the default analysis, with what every estimator makes of it.
struct Row {
  std::size_t walk = 0;
  Side side = Side::Left;
  double startS = kNaN;
  double refM = kNaN;
  double oursM = kNaN; // the shank's integration alone (SpatialParams::pendulumStrideWeight 0)
  // The double pendulum's sagittal geometry (below): stride = thighM * thighCoef + shankM * shankCoef.
  double thighCoef = kNaN, shankCoef = kNaN;
  double pendulumM = kNaN;      // with our own thigh and shank lengths
  bool turn = false;            // flagged kQualityTurn by the analysis
  std::vector<double> variantM; // the shank integration under other SpatialParams, per variant
};

// The segment's long axis (proximal to distal, unit) at time t, from the skeleton's joints.
Eigen::Vector3d axisAt(const AnalysisResult& est, Joint from, Joint to, double t) {
  if (est.poses.empty()) return Eigen::Vector3d::Constant(kNaN);
  const double idx = (t - est.t0S) * est.rateHz;
  const auto first = static_cast<double>(est.poses.front().index);
  const auto k =
      static_cast<std::size_t>(std::clamp(std::round(idx - first), 0.0, static_cast<double>(est.poses.size() - 1)));
  const Pose& p = est.poses[k];
  const Eigen::Vector3d v =
      (p.jointGlobalM[static_cast<std::size_t>(to)] - p.jointGlobalM[static_cast<std::size_t>(from)]).cast<double>();
  return v.norm() > 1e-6 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::Constant(kNaN);
}

Joint hipJ(Side s) { return s == Side::Left ? Joint::LeftHip : Joint::RightHip; }
Joint kneeJ(Side s) { return s == Side::Left ? Joint::LeftKnee : Joint::RightKnee; }
Joint ankleJ(Side s) { return s == Side::Left ? Joint::LeftAnkle : Joint::RightAnkle; }

// Aminian-style double pendulum (thigh and shank as rigid links from the hip), in the two-step
// form at the double supports: at the other foot's strike tc and at this foot's next strike t1
// both feet are on the ground, and each step is the ankles' horizontal distance along the
// walking direction e, the hip-to-ankle vectors l_t u_t + l_s u_s of the two legs taken apart.
// The feet's roll (the ankle leaving its footprint as the heel rises) is not in the model.
void pendulum(const AnalysisResult& est, const Stride& st, Row& row) {
  const Side s = st.side, o = st.side == Side::Left ? Side::Right : Side::Left;
  double tc = kNaN;
  for (const GaitEvent& e : est.events)
    if (e.side == o && e.type == EventType::FootStrike && e.timeS > st.startS && e.timeS < st.endS) {
      tc = e.timeS;
      break;
    }
  if (!std::isfinite(tc) || !std::isfinite(st.headingDeg)) return;
  const double h = st.headingDeg / 180.0 * M_PI;
  const Eigen::Vector3d e(-std::sin(h), std::cos(h), 0.0);
  auto thigh = [&](Side side, double t) { return axisAt(est, hipJ(side), kneeJ(side), t); };
  auto shank = [&](Side side, double t) { return axisAt(est, kneeJ(side), ankleJ(side), t); };
  row.thighCoef = e.dot(thigh(o, tc) - thigh(s, tc) + thigh(s, st.endS) - thigh(o, st.endS));
  row.shankCoef = e.dot(shank(o, tc) - shank(s, tc) + shank(s, st.endS) - shank(o, st.endS));
  row.pendulumM = est.limbs.thighM * row.thighCoef + est.limbs.shankM * row.shankCoef;
}

struct Variant {
  std::string name;
  PipelineParams params;
};

// A stride of `est` with the same side and start as `row` (the events do not depend on the
// spatial choices, but a stride may be missing).
double sameStrideM(const AnalysisResult& est, const Row& row) {
  for (const Stride& st : est.strides)
    if (st.side == row.side && std::abs(st.startS - row.startS) < 0.6 / est.rateHz) return st.strideLengthM;
  return kNaN;
}

struct Candidate {
  std::string label;
  std::vector<double> estM; // per row
};
struct Method {
  std::string name;
  std::vector<Candidate> candidates; // one: nothing to choose
};

double errPct(double est, double ref) { return 100.0 * (est - ref) / ref; }

struct Held {
  std::vector<double> errPct; // per row, the held-out candidate's signed error
  double trainingPct = 0, heldOutPct = 0;
  std::string chosenOnAll;
};

// Leave one subject out over the candidates: each subject's mean abs error weighted alike.
Held leaveOneSubjectOut(const Method& m, const std::vector<Row>& rows, const std::vector<RealSpatialWalk>& walks) {
  std::vector<std::string> subjects;
  for (const Row& r : rows)
    if (std::find(subjects.begin(), subjects.end(), walks[r.walk].subject) == subjects.end())
      subjects.push_back(walks[r.walk].subject);
  const std::size_t nc = m.candidates.size(), ns = subjects.size();
  std::vector<std::vector<double>> sum(nc, std::vector<double>(ns, 0.0));
  std::vector<double> count(ns, 0.0);
  std::vector<std::size_t> subjectOf(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    subjectOf[i] = static_cast<std::size_t>(std::find(subjects.begin(), subjects.end(), walks[rows[i].walk].subject) -
                                            subjects.begin());
    count[subjectOf[i]] += 1.0;
    for (std::size_t c = 0; c < nc; ++c)
      sum[c][subjectOf[i]] += std::abs(errPct(m.candidates[c].estM[i], rows[i].refM));
  }
  auto best = [&](std::size_t heldOut) {
    std::size_t arg = 0;
    double bestErr = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < nc; ++c) {
      double e = 0.0, n = 0.0;
      for (std::size_t s = 0; s < ns; ++s)
        if (s != heldOut) {
          e += sum[c][s] / count[s];
          n += 1.0;
        }
      if (e / n < bestErr) {
        bestErr = e / n;
        arg = c;
      }
    }
    return std::make_pair(arg, bestErr);
  };
  Held h;
  h.errPct.assign(rows.size(), kNaN);
  std::vector<std::size_t> chosen(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const auto [c, train] = best(nc == 1 ? ns : s);
    chosen[s] = c;
    h.trainingPct += train / static_cast<double>(ns);
    h.heldOutPct += sum[c][s] / count[s] / static_cast<double>(ns);
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    h.errPct[i] = errPct(m.candidates[chosen[subjectOf[i]]].estM[i], rows[i].refM);
  h.chosenOnAll = nc == 1 ? "-" : m.candidates[best(ns).first].label;
  if (nc > 1) {
    std::map<std::size_t, int> folds;
    for (std::size_t c : chosen) ++folds[c];
    h.chosenOnAll += " (folds:";
    for (const auto& [c, k] : folds) h.chosenOnAll += " " + m.candidates[c].label + " x" + std::to_string(k);
    h.chosenOnAll += ")";
  }
  return h;
}

double meanAbsOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += std::abs(x);
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

std::vector<std::string> groupsOf(const std::vector<RealSpatialWalk>& walks) {
  std::vector<std::string> g;
  for (const RealSpatialWalk& w : walks)
    if (std::find(g.begin(), g.end(), w.group) == g.end()) g.push_back(w.group);
  g.push_back("all");
  g.push_back("all but walk06, walk08");
  return g;
}

bool inGroup(const RealSpatialWalk& w, const std::string& g) {
  if (g == "all") return true;
  if (g == "all but walk06, walk08") return !swappedWalk(w.name);
  return w.group == g;
}

// The strides of every walk under the default and the variants, with the pendulum's geometry.
std::vector<Row> collectRows(const std::vector<RealSpatialWalk>& walks, const PipelineParams& base,
                             const std::vector<Variant>& variants, std::vector<double>& legM,
                             std::vector<std::vector<double>>& variantLegM) {
  std::vector<Row> rows;
  legM.assign(walks.size(), kNaN);
  variantLegM.assign(variants.size(), std::vector<double>(walks.size(), kNaN));
  for (std::size_t w = 0; w < walks.size(); ++w) {
    AnalysisResult est;
    try {
      est = analyze(walks[w].recording, base);
    } catch (...) {
      continue; // refused: printed by the default table already
    }
    legM[w] = est.limbs.thighM + est.limbs.shankM;
    std::vector<AnalysisResult> other;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      try {
        other.push_back(analyze(walks[w].recording, variants[v].params));
        // Only a leg length estimated from this walk says anything about the variant.
        if (other.back().limbs.source == ValueSource::Estimated)
          variantLegM[v][w] = other.back().limbs.thighM + other.back().limbs.shankM;
      } catch (...) {
        other.emplace_back();
      }
    }
    for (const Stride& st : est.strides) {
      if (!std::isfinite(st.strideLengthM)) continue;
      Row r;
      r.walk = w;
      r.side = st.side;
      r.startS = st.startS;
      r.oursM = st.strideLengthM;
      r.turn = (st.quality & kQualityTurn) != 0;
      r.refM =
          referenceStrideLengthM(walks[w].reference.feet[static_cast<std::size_t>(index(st.side))], st.startS, st.endS);
      if (!std::isfinite(r.refM) || r.refM < 0.2) continue; // as real_spatial.cpp scores
      pendulum(est, st, r);
      bool complete = std::isfinite(r.pendulumM);
      for (const AnalysisResult& o : other) {
        r.variantM.push_back(o.rateHz > 0 ? sameStrideM(o, r) : kNaN);
        complete = complete && std::isfinite(r.variantM.back());
      }
      // Every method is scored on the same strides.
      if (complete) rows.push_back(std::move(r));
    }
  }
  return rows;
}

// Per walk: the pendulum scaled to the walk's own shank-integrated strides (median ratio), a
// constant each walk takes from its own data.
std::vector<double> walkScaledPendulum(const std::vector<Row>& rows, bool perSide = false) {
  std::map<std::size_t, std::vector<double>> ratios;
  auto key = [perSide](const Row& r) { return 2 * r.walk + (perSide ? static_cast<std::size_t>(index(r.side)) : 0); };
  for (const Row& r : rows)
    if (std::abs(r.pendulumM) > 0.05) ratios[key(r)].push_back(r.oursM / r.pendulumM);
  std::vector<double> out;
  for (const Row& r : rows) out.push_back(median(ratios[key(r)]) * r.pendulumM);
  return out;
}

// The same where it can be trusted: straight strides (no turn flag) of walks whose ratio of our
// strides to the pendulum is within 0.8-1.5 (the feet's roll adds 4-13 % on every walk whose
// segment geometry holds; the two walks with swapped sensors and the corridor walk, whose
// Eq. 16 fit fails too, are at 2.2-2.6); ours elsewhere.
std::vector<double> guardedScaledPendulum(const std::vector<Row>& rows, const std::vector<double>& scaled) {
  std::vector<double> out;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double ratio = scaled[i] / rows[i].pendulumM;
    const bool trusted = !rows[i].turn && ratio >= 0.8 && ratio <= 1.5;
    out.push_back(trusted ? scaled[i] : rows[i].oursM);
  }
  return out;
}

std::vector<Method> methodsOf(const std::vector<Row>& rows, const std::vector<Variant>& variants) {
  const std::size_t n = rows.size();
  auto column = [&](auto f) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = f(rows[i]);
    return v;
  };
  std::vector<Method> ms;
  ms.push_back({"(c) ours (default)", {{"-", column([](const Row& r) { return r.variantM[0]; })}}});
  ms.push_back({"(c) ours, the shank's integration alone (pendulum weight 0)",
                {{"-", column([](const Row& r) { return r.oursM; })}}});
  ms.push_back(
      {"(a) double pendulum, our thigh and shank lengths", {{"-", column([](const Row& r) { return r.pendulumM; })}}});
  Method gain{"(a) double pendulum x gain k (LOSO, k 0.80-1.60)", {}};
  for (int k = 80; k <= 160; k += 1) {
    const double g = k / 100.0;
    gain.candidates.push_back({"k " + fmt(g, 2), column([g](const Row& r) { return g * r.pendulumM; })});
  }
  ms.push_back(gain);
  const std::vector<double> scaled = walkScaledPendulum(rows);
  ms.push_back({"(a) double pendulum scaled per walk to our strides (median ratio)", {{"-", scaled}}});
  // Variants: 0 the default as configured, 1 the lever arm from the data, then the fixed heights,
  // the Salarian-style integration and the product's pendulum weights.
  ms.push_back({"(b) shank ZUPT, omega x r, r from the data (ridge 1e-3)",
                {{"-", column([](const Row& r) { return r.variantM[1]; })}}});
  Method fixed{"(b) shank ZUPT, omega x r, r fixed up the shank axis (LOSO height)", {}};
  std::size_t vi = 2;
  for (; variants[vi].name.rfind("r ", 0) == 0; ++vi)
    fixed.candidates.push_back({variants[vi].name, column([vi](const Row& r) { return r.variantM[vi]; })});
  ms.push_back(fixed);
  ms.push_back({"(b) Salarian-style: sensor still at one mid-stance instant, linear drift, no omega x r",
                {{"-", column([vi](const Row& r) { return r.variantM[vi]; })}}});
  Method shrink{"(d) product: spatial.pendulum_stride_weight (LOSO weight)",
                {{"weight 0", column([](const Row& r) { return r.oursM; })}}};
  for (++vi; vi < variants.size(); ++vi)
    shrink.candidates.push_back({variants[vi].name, column([vi](const Row& r) { return r.variantM[vi]; })});
  ms.push_back(shrink);
  Method blend{"fusion: w ours + (1 - w) k pendulum (LOSO w, k)", {}};
  for (int w = 0; w <= 10; ++w)
    for (int k = 90; k <= 140; k += 2) {
      const double a = w / 10.0, g = k / 100.0;
      blend.candidates.push_back({"w " + fmt(a, 1) + ", k " + fmt(g, 2),
                                  column([a, g](const Row& r) { return a * r.oursM + (1 - a) * g * r.pendulumM; })});
    }
  ms.push_back(blend);
  Method blendScaled{"fusion: w ours + (1 - w) walk-scaled pendulum (LOSO w)", {}};
  for (int w = 0; w <= 10; ++w) {
    const double a = w / 10.0;
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = a * rows[i].oursM + (1 - a) * scaled[i];
    blendScaled.candidates.push_back({"w " + fmt(a, 1), v});
  }
  ms.push_back(blendScaled);
  const std::vector<double> guarded = guardedScaledPendulum(rows, scaled);
  ms.push_back(
      {"(a) walk-scaled pendulum on straight strides of walks with a 0.8-1.5 ratio, else ours", {{"-", guarded}}});
  Method blendGuarded{"fusion: w ours + (1 - w) the guarded walk-scaled pendulum (LOSO w)", {}};
  for (int w = 0; w <= 10; ++w) {
    const double a = w / 10.0;
    std::vector<double> est(n);
    for (std::size_t i = 0; i < n; ++i) est[i] = a * rows[i].oursM + (1 - a) * guarded[i];
    blendGuarded.candidates.push_back({"w " + fmt(a, 1), est});
  }
  ms.push_back(blendGuarded);
  ms.push_back(
      {"(a) the same, scaled per walk and side", {{"-", guardedScaledPendulum(rows, walkScaledPendulum(rows, true))}}});
  Method agree{"fusion: ours where within tau of the walk-scaled pendulum, else it (LOSO tau)", {}};
  for (double tau : {2.0, 4.0, 6.0, 8.0, 10.0, 15.0, 20.0, 1e3}) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
      v[i] = std::abs(rows[i].oursM - scaled[i]) <= tau / 100.0 * scaled[i] ? rows[i].oursM : scaled[i];
    agree.candidates.push_back({"tau " + fmt(tau, 0) + " %", v});
  }
  ms.push_back(agree);
  return ms;
}

void printTable(const std::vector<Method>& methods, const std::vector<Row>& rows,
                const std::vector<RealSpatialWalk>& walks, std::ostream& out) {
  const std::vector<std::string> groups = groupsOf(walks);
  out << "\n| method | chosen on all (the folds' choices) | training (%, subject mean) | held out (%, subject mean) |";
  for (const std::string& g : groups) {
    std::size_t n = 0;
    for (const Row& r : rows) n += inGroup(walks[r.walk], g) ? 1 : 0;
    out << " " << g << " (" << n << ") |";
  }
  out << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < groups.size(); ++i) out << "---|";
  out << "\n";
  for (const Method& m : methods) {
    const Held h = leaveOneSubjectOut(m, rows, walks);
    out << "| " << m.name << " | " << h.chosenOnAll << " | " << fmt(h.trainingPct) << " | " << fmt(h.heldOutPct)
        << " |";
    for (const std::string& g : groups) {
      std::vector<double> e;
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (inGroup(walks[rows[i].walk], g)) e.push_back(h.errPct[i]);
      out << " " << fmt(meanAbsOf(e)) << " / " << fmt(mean(e)) << " |";
    }
    out << "\n";
  }
}

// Per group: our thigh + shank (Eq. 16 with the feet's measured roll) against the leg length
// that makes the pendulum (no roll) reproduce our strides and the reference's, per walk by least
// squares at our thigh/shank ratio, then the group's median.
void printLegLengths(const std::vector<Row>& rows, const std::vector<RealSpatialWalk>& walks,
                     const std::vector<double>& legM, std::ostream& out) {
  struct Sums {
    double cc = 0, cRef = 0, cOurs = 0;
  };
  std::map<std::size_t, Sums> perWalk;
  for (const Row& r : rows) {
    const double leg = r.pendulumM > 0 ? legM[r.walk] : kNaN;
    if (!std::isfinite(leg)) continue;
    // c: the pendulum's stride per metre of leg at this walk's thigh/shank split.
    const double c = r.pendulumM / leg;
    Sums& s = perWalk[r.walk];
    s.cc += c * c;
    s.cRef += c * r.refM;
    s.cOurs += c * r.oursM;
  }
  out << "\n| group | walks | thigh + shank, ours (m, median) | pendulum fed our strides (m) | pendulum fed the "
         "reference strides (m) | reference minus ours (m) | Marzia-style spread: walks within 1 cm of median |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const std::string& g : groupsOf(walks)) {
    std::vector<double> ours, fedOurs, fedRef, diff;
    for (const auto& [w, s] : perWalk) {
      if (!inGroup(walks[w], g) || s.cc <= 0) continue;
      ours.push_back(legM[w]);
      fedOurs.push_back(s.cOurs / s.cc);
      fedRef.push_back(s.cRef / s.cc);
      diff.push_back(s.cRef / s.cc - legM[w]);
    }
    const double med = median(fedRef);
    int within = 0;
    for (double x : fedRef) within += std::abs(x - med) <= 0.01 ? 1 : 0;
    out << "| " << g << " | " << ours.size() << " | " << fmt(median(ours), 3) << " | " << fmt(median(fedOurs), 3)
        << " | " << fmt(med, 3) << " | " << fmt(median(diff), 3) << " | " << within << " of " << fedRef.size()
        << " |\n";
  }
}

} // namespace

void printStrideMethods(const std::vector<RealSpatialWalk>& walks, const PipelineParams& base, std::ostream& out) {
  // The shank's integration alone (every stride length before SpatialParams::pendulumStrideWeight)
  // is what the variants change and the emulated fusions start from; the default as configured
  // is the first variant.
  PipelineParams integration = base;
  integration.spatial.pendulumStrideWeight = 0.0;
  std::vector<Variant> variants{{"default", base}};
  {
    PipelineParams p = integration;
    p.spatial.leverArmRidge = 1e-3;
    variants.push_back({"r from the data", p});
  }
  for (double h : {0.15, 0.18, 0.21, 0.24, 0.27, 0.30}) {
    PipelineParams p = integration;
    p.spatial.leverArmRidge = 1e3;
    p.spatial.leverArmPriorHeightM = h;
    variants.push_back({"r " + fmt(h, 2) + " m", p});
  }
  {
    PipelineParams p = integration;
    p.spatial.zeroVelocity = ZeroVelocityModel::PaperStill;
    variants.push_back({"sensor still", p});
  }
  for (int l = 1; l <= 10; ++l) {
    PipelineParams p = integration;
    p.spatial.pendulumStrideWeight = l / 10.0;
    variants.push_back({"weight " + fmt(l / 10.0, 1), p});
  }
  std::vector<double> legM;
  std::vector<std::vector<double>> variantLegM;
  const std::vector<Row> rows = collectRows(walks, integration, variants, legM, variantLegM);
  out << "\n### Stride-length estimators against the foot reference, leaving one subject out\n\n"
      << rows.size()
      << " strides that every method measured (reference >= 0.2 m). Each cell: held-out mean abs error / "
         "bias per stride (%). A constant a method needs is chosen on the other subjects (each subject weighted "
         "alike); training is the chosen candidate's error on the training subjects, averaged over the folds.\n";
  printTable(methodsOf(rows, variants), rows, walks, out);
  out << "\n### Leg length: ours against what the double pendulum implies\n";
  printLegLengths(rows, walks, legM, out);
  // The lever arm and the ankle model move the Eq. 16 lengths: the feet's roll in the rows'
  // known term is the integrated ankle's motion around the double supports.
  out << "\nThigh + shank (m, median over the walks whose lengths were estimated, not population) under each "
         "shank integration:\n\n| integration |";
  const std::vector<std::string> groups = groupsOf(walks);
  for (const std::string& g : groups) out << " " << g << " |";
  out << " stride err mean abs, all (%) |\n|---|";
  for (std::size_t i = 0; i <= groups.size(); ++i) out << "---|";
  out << "\n";
  for (std::size_t v = 0; v < variants.size(); ++v) {
    if (variants[v].name.rfind("weight", 0) == 0) continue; // the stride mix does not touch the lengths
    std::vector<double> err;
    for (const Row& r : rows) err.push_back(errPct(r.variantM[v], r.refM));
    out << "| " << variants[v].name << " |";
    for (const std::string& g : groups) {
      std::vector<double> l;
      for (std::size_t w = 0; w < walks.size(); ++w)
        if (inGroup(walks[w], g) && std::isfinite(variantLegM[v][w])) l.push_back(variantLegM[v][w]);
      out << " " << fmt(median(l), 3) << " (" << l.size() << ") |";
    }
    out << " " << fmt(meanAbsOf(err)) << " |\n";
  }
}

} // namespace gt::eval
