// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 11 item 2 on the shared real walks and the simulator: every step is found, or reported
// as not found with a reason (the analysis's "a step at ... gave no stride" warnings), and never
// merged into a double-length stride. The real walks are judged against their foot sensors (the
// product has none): the first and last steps of every 5 m walk, the slowest elderly walk, the
// walks with sticks and braces; the simulator's 0.2 m/s walk and a stumble against its truth.
#include "benchmarks/accuracy/compare.h"
#include "benchmarks/accuracy/foot_reference.h"
#include "core/gait/pipeline.h"
#include "core/io/files.h"
#include "core/io/json.h"
#include "core/io/recording_csv.h"
#include "core/sim/simulate.h"

#include "tests/support/real_walks.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace gt;
namespace fs = std::filesystem;

namespace {

struct Reference {
  std::string group;
  std::vector<GaitEvent> events;
};

Reference readReference(const fs::path& path) {
  Reference r;
  const io::json::Value root = io::json::parse(io::readFile(path.string()), path.string());
  for (const io::json::Member& m : root.members) {
    if (m.key == "group") r.group = m.value.text;
    if (m.key != "events") continue;
    for (const io::json::Value& e : m.value.items) {
      GaitEvent ev;
      for (const io::json::Member& f : e.members) {
        if (f.key == "side") ev.side = f.value.text == "left" ? Side::Left : Side::Right;
        if (f.key == "type") ev.type = f.value.text == "toe_off" ? EventType::ToeOff : EventType::FootStrike;
        if (f.key == "time_s") ev.timeS = f.value.number;
      }
      r.events.push_back(ev);
    }
  }
  return r;
}

// The median time between a foot's successive strikes in the reference.
double referenceCycleS(const std::vector<GaitEvent>& events) {
  std::vector<double> cycles;
  for (Side side : kBothSides) {
    double last = kNaN;
    for (const GaitEvent& e : events) {
      if (e.side != side || e.type != EventType::FootStrike) continue;
      if (std::isfinite(last)) cycles.push_back(e.timeS - last);
      last = e.timeS;
    }
  }
  return eval::median(cycles);
}

// A swing of a foot sensor: from the end of one foot-flat to the start of the next. Foot-flats
// shorter than 0.15 s are a pause within a swing (a stick being placed, a hesitation), not a
// stance. `step` when its peak rate is at least 35 % of the foot's median swing peak; smaller
// ones are shuffles or adjustments.
struct FootSwing {
  double startS = 0.0, endS = 0.0, peakRadS = 0.0;
  bool step = false;
};

std::vector<FootSwing> footSwings(const eval::FeetRecording& feet, const eval::FootTrack& track, Side side) {
  std::vector<eval::FootFlat> flats;
  for (std::size_t i = 0; i < track.flats.size(); ++i) {
    const eval::FootFlat& f = track.flats[i];
    if (i == 0 || i + 1 == track.flats.size() || f.endS - f.startS >= 0.15) flats.push_back(f);
  }
  std::vector<FootSwing> out;
  const auto& samples = feet.feet[side == Side::Left ? 0 : 1];
  for (std::size_t i = 0; i + 1 < flats.size(); ++i) {
    FootSwing s{flats[i].endS, flats[i + 1].startS, 0.0, false};
    for (std::size_t k = 0; k < feet.timeS.size(); ++k) {
      if (feet.timeS[k] > s.startS && feet.timeS[k] < s.endS)
        s.peakRadS = std::max(s.peakRadS, samples[k].gyrRadS.norm());
    }
    out.push_back(s);
  }
  std::vector<double> peaks;
  for (const FootSwing& s : out) peaks.push_back(s.peakRadS);
  const double typical = eval::median(peaks);
  for (FootSwing& s : out) s.step = s.peakRadS >= 0.35 * typical;
  return out;
}

// The analysis measured this foot's step when it found a toe off from shortly before the foot
// left the ground to before it landed, and a foot strike from after the foot left to just after
// its next foot-flat began (the heel lands 50-150 ms before the sole is flat).
bool stepFound(const AnalysisResult& r, Side side, const FootSwing& s) {
  const auto has = [&](EventType type, double lo, double hi) {
    return std::any_of(r.events.begin(), r.events.end(), [&](const GaitEvent& e) {
      return e.side == side && e.type == type && e.timeS >= lo && e.timeS <= hi;
    });
  };
  return has(EventType::ToeOff, s.startS - 0.1, s.endS - 0.1) &&
         has(EventType::FootStrike, s.startS + 0.1, s.endS + 0.15);
}

// The analysis reported a step of this leg between loS and hiS as giving no stride.
bool stepReported(const AnalysisResult& r, Side side, double loS, double hiS) {
  // A bout with no standing before it is not analysed, and the analysis says so with its reason
  // (issue 15: never analysed on a guessed calibration): its steps are reported, not missed.
  for (std::size_t i = 0; i < r.bouts.size() && i < r.walkingBouts.size(); ++i) {
    if (!r.bouts[i].analysed && r.walkingBouts[i].startS <= hiS && r.walkingBouts[i].endS >= loS) return true;
  }
  const std::string leg = side == Side::Left ? "left leg: a step at " : "right leg: a step at ";
  for (const std::string& w : r.warnings) {
    if (w.rfind(leg, 0) != 0) continue;
    const double t = std::atof(w.c_str() + leg.size());
    if (t >= loS - 0.05 && t <= hiS + 0.05) return true;
  }
  return false;
}

struct RealWalk {
  std::string name; // e.g. real-marpino-dev/walk06
  fs::path csv;
  Reference ref;
};

// The walks of both data sets with their reference events; empty when the data is absent.
std::vector<RealWalk> realWalks() {
  std::vector<RealWalk> out;
  for (const test::RealWalkFile& walk : test::realWalkFiles()) {
    const fs::path events = walk.dir / (walk.csv.stem().string() + ".events.json");
    if (!fs::exists(events)) continue;
    out.push_back({walk.name, walk.csv, readReference(events)});
    // Marzia's straight walks (walk01-walk11) are the 5 m walks of that set.
    if (walk.set == "real-marzia")
      out.back().ref.group = std::atoi(walk.csv.stem().string().c_str() + 4) <= 11 ? "straight" : "lap";
  }
  return out;
}

fs::path feetOf(const RealWalk& w) { return w.csv.parent_path() / (w.csv.stem().string() + ".feet.csv"); }

// The walk's reference strides (from its foot sensors) that the analysis measured: both strikes
// within a quarter cycle of an estimated stride of the same foot.
bool strideMatched(const AnalysisResult& r, const Stride& ref, double cycleS) {
  return std::any_of(r.strides.begin(), r.strides.end(), [&](const Stride& s) {
    return s.side == ref.side && std::abs(s.startS - ref.startS) <= 0.25 * cycleS &&
           std::abs(s.endS - ref.endS) <= 0.25 * cycleS;
  });
}

QString describe(const AnalysisResult& r) {
  QStringList lines;
  for (const std::string& w : r.warnings) lines << QString::fromStdString(w);
  return lines.join("; ");
}

} // namespace

class TestEventsReal : public QObject {
  Q_OBJECT
  // Every stride of a walk's foot sensors (real steps only) measured, or reported as giving no
  // stride; no measured stride spans two of its steps. `present` false when the walk is absent;
  // `strides` and `found` the foot sensors' strides and those measured.
  void strides_foundOrReported(const std::string& name, bool& present, int& strides, int& found) {
    const auto walks = realWalks();
    const auto it = std::find_if(walks.begin(), walks.end(), [&](const RealWalk& w) { return w.name == name; });
    present = it != walks.end() && fs::exists(feetOf(*it));
    if (!present) return;
    const eval::FeetRecording feet = eval::readFeetCsv(feetOf(*it).string());
    const eval::FootReference foot = eval::footReference(feet);
    const AnalysisResult r = analyze(io::readRecordingCsv(it->csv.string()), PipelineParams{});
    strides = 0;
    found = 0;
    int reported = 0, unjudged = 0;
    for (Side side : kBothSides) {
      std::vector<FootSwing> real;
      for (const FootSwing& s : footSwings(feet, foot.feet[side == Side::Left ? 0 : 1], side))
        if (s.step) real.push_back(s);
      for (std::size_t i = 0; i + 1 < real.size(); ++i) {
        ++strides;
        // The foot sensors' stride: from the landing ending one step to the landing ending the next.
        const bool isFound = std::any_of(r.strides.begin(), r.strides.end(), [&](const Stride& s) {
          return s.side == side && s.startS >= real[i].startS + 0.1 && s.startS <= real[i].endS + 0.15 &&
                 s.endS >= real[i + 1].startS + 0.1 && s.endS <= real[i + 1].endS + 0.15;
        });
        const bool isReported = !isFound && (stepReported(r, side, real[i].startS - 0.3, real[i].endS + 0.3) ||
                                             stepReported(r, side, real[i + 1].startS - 0.3, real[i + 1].endS + 0.3));
        found += isFound ? 1 : 0;
        reported += isReported ? 1 : 0;
        if (!isFound && !isReported) {
          ++unjudged;
          qWarning("%s: %s stride %.2f-%.2f s neither found nor reported", name.c_str(),
                   side == Side::Left ? "left" : "right", real[i].endS, real[i + 1].endS);
        }
      }
      // Never merged: no measured stride holds a whole step of the foot sensors inside it.
      for (const Stride& s : r.strides) {
        if (s.side != side) continue;
        for (const FootSwing& sw : real) {
          QVERIFY2(!(sw.startS > s.startS + 0.15 && sw.endS < s.endS - 0.3),
                   qPrintable(QString("%1: stride %2-%3 s spans the foot's step %4-%5 s")
                                  .arg(QString::fromStdString(name))
                                  .arg(s.startS)
                                  .arg(s.endS)
                                  .arg(sw.startS)
                                  .arg(sw.endS)));
        }
      }
    }
    qInfo("%s: %d foot-sensor strides, %d found, %d reported as giving no stride, %d neither", name.c_str(), strides,
          found, reported, unjudged);
    QVERIFY(strides >= 6);
    QVERIFY2(unjudged == 0, qPrintable(describe(r)));
  }

private slots:
  // Young, elderly and Marzia's walks (their switches are reliable): no stride longer than 1.6
  // reference cycles. A stride with a strike missed in the middle is two cycles long; these walks'
  // own strides vary by far less than 60 % (the slowest elderly walk included).
  void realWalks_noStrideMerged() {
    int walks = 0;
    for (const test::RealWalkFile& walk : test::realWalkFiles()) {
      const fs::path events = walk.dir / (walk.csv.stem().string() + ".events.json");
      if (!fs::exists(events)) continue;
      const Reference ref = readReference(events);
      if (walk.set == "real-marpino-dev" && ref.group != "young" && ref.group != "elderly") continue;
      const double cycleS = referenceCycleS(ref.events);
      if (!std::isfinite(cycleS)) continue;
      AnalysisResult r;
      try {
        r = analyze(io::readRecordingCsv(walk.csv.string()), PipelineParams{});
      } catch (const AnalysisError&) {
        continue; // a refused walk (too short a standing start) merges nothing
      }
      ++walks;
      double lastS = -1e300;
      for (const GaitEvent& e : ref.events) lastS = std::max(lastS, e.timeS);
      for (const Stride& s : r.strides) {
        // Judged where the switches judge: a stride ending after their last event may span the
        // stop before a final adjusting step (marpino-dev walk08: 1.7 s of stance), which is
        // a stop, not a merge; the stride builder does not split it (reported in issue 11).
        if (s.endS > lastS + 0.25 * cycleS) continue;
        QVERIFY2(s.endS - s.startS <= 1.6 * cycleS, qPrintable(QString("%1: stride %2-%3 s against a cycle of %4 s")
                                                                   .arg(QString::fromStdString(walk.name))
                                                                   .arg(s.startS)
                                                                   .arg(s.endS)
                                                                   .arg(cycleS)));
      }
    }
    if (walks == 0) QSKIP("no real walks at ../shared/data (real-marzia, real-marpino-dev): nothing to judge");
    QVERIFY(walks >= 10);
  }

  // Every 5 m walk (young, elderly, Marzia's straight walks), from standing to standing: the first
  // and the last step of each foot, as its foot sensor sees them, measured (toe off and foot
  // strike found) or reported as giving no stride, with the reason.
  void fiveMetreWalks_firstAndLastSteps_foundOrReported() {
    int steps = 0, found = 0, reported = 0;
    for (const RealWalk& w : realWalks()) {
      if (w.ref.group != "young" && w.ref.group != "elderly" && w.ref.group != "straight") continue;
      if (!fs::exists(feetOf(w))) continue;
      const eval::FeetRecording feet = eval::readFeetCsv(feetOf(w).string());
      const eval::FootReference foot = eval::footReference(feet);
      AnalysisResult r;
      try {
        r = analyze(io::readRecordingCsv(w.csv.string()), PipelineParams{});
      } catch (const AnalysisError& e) {
        QFAIL(qPrintable(QString::fromStdString(w.name + ": analysis refused: " + e.message)));
      }
      for (Side side : kBothSides) {
        std::vector<FootSwing> real;
        for (const FootSwing& s : footSwings(feet, foot.feet[side == Side::Left ? 0 : 1], side))
          if (s.step) real.push_back(s);
        if (real.empty()) continue;
        for (const FootSwing* s : {&real.front(), &real.back()}) {
          ++steps;
          const bool isFound = stepFound(r, side, *s);
          const bool isReported = !isFound && stepReported(r, side, s->startS - 0.3, s->endS + 0.3);
          found += isFound ? 1 : 0;
          reported += isReported ? 1 : 0;
          QVERIFY2(isFound || isReported,
                   qPrintable(QString("%1: %2 foot's step %3-%4 s neither found nor reported (%5)")
                                  .arg(QString::fromStdString(w.name))
                                  .arg(side == Side::Left ? "left" : "right")
                                  .arg(s->startS)
                                  .arg(s->endS)
                                  .arg(describe(r))));
          if (s == &real.back()) break;
        }
      }
    }
    if (steps == 0) QSKIP("no real walks with foot sensors at ../shared/data: nothing to judge");
    qInfo("first and last steps: %d, found %d, reported as giving no stride %d", steps, found, reported);
    QVERIFY(steps >= 40); // 14 + 8 walks, two feet, first and last
  }

  // The slowest elderly walk (real-marpino-dev walk06, 5 m in 8.7 s, the left foot dragged): every
  // stride of its foot sensors (from one step's landing to the next's, real steps only) measured
  // or reported; and all but one measured. Its closing steps into standing swing the shanks below
  // the regular share of the walk's strides (35 %; the left one 1.77 of 5.45 rad/s): they are
  // measured as each leg's last swing (EventParams::endSwingPeakFraction), which gave 10 of 11
  // where the regular share alone gave 9 and reported 2 (issue 11).
  void slowestElderlyWalk_everyStride_foundOrReported() {
    bool present = false;
    int strides = 0, found = 0;
    strides_foundOrReported("real-marpino-dev/walk06", present, strides, found);
    if (!present) QSKIP("real-marpino-dev/walk06 is not at ../shared/data: nothing to judge");
    QVERIFY2(found >= strides - 1, qPrintable(QString("%1 of %2 strides measured").arg(found).arg(strides)));
  }

  // The walks with sticks and leg braces (walk01, walk02; their switches are unreliable): the
  // strides are counted against the foot sensors', and none of them merged into one that spans
  // two of the foot sensors' steps.
  void sticksAndBraces_strides_countedByFootSensors() {
    for (const char* name : {"real-marpino-dev/walk01", "real-marpino-dev/walk02"}) {
      bool present = false;
      int strides = 0, found = 0;
      strides_foundOrReported(name, present, strides, found);
      if (QTest::currentTestFailed()) return;
      if (!present) QSKIP(qPrintable(QString("%1 is not at ../shared/data: nothing to judge").arg(name)));
    }
  }

  // The simulator's 0.2 m/s walk and its very slow walk after a stroke: every true stride found
  // (both strikes within a quarter cycle) or, for the last step into standing, reported; no false
  // one.
  void verySlowSimulated_everyStride_data() {
    QTest::addColumn<QString>("scenario");
    QTest::newRow("0.2 m/s") << "normal-very-slow";
    QTest::newRow("stroke, very slow") << "stroke-very-slow";
  }
  void verySlowSimulated_everyStride() {
    QFETCH(QString, scenario);
    const sim::Scenario sc = sim::scenario(scenario.toStdString());
    const sim::Simulation run = sim::simulate(sc, 7);
    PipelineParams p;
    p.subject.hipWidthM = sc.body.hipWidthM;
    const AnalysisResult est = analyze(run.recording, p);
    const eval::Comparison c = eval::compare(run.truth, est);
    QVERIFY(c.truthStrides > 0);
    // At 0.2 m/s the last step into standing (one leg swinging alone, its shank rate low) can
    // fall outside the analysis's walking bout (seed 7: the bout ends at 30.9 s, that swing peaks
    // after 31 s): then it must be reported.
    for (const Stride& t : run.truth.strides) {
      if (strideMatched(est, t, t.cycleTimeS)) continue;
      QVERIFY2(stepReported(est, t.side, t.toeOffS - 0.3, t.endS + 0.3),
               qPrintable(QString("true stride %1-%2 s neither found nor reported (%3)")
                              .arg(t.startS)
                              .arg(t.endS)
                              .arg(describe(est))));
    }
    QVERIFY(c.matchedStrides >= c.truthStrides - 1);
    QCOMPARE(c.estimateStrides, c.matchedStrides);
  }

  // A stumble on the simulator: in the middle of a 0.5 m/s walk, one swing of the right shank is
  // cut to a fifth of its rate (the foot catches, the swing is aborted and the leg lands where it
  // stood). The strides around it are found or reported, never merged into one of two cycles.
  void simulatedStumble_neverMerged() {
    const sim::Scenario sc = sim::scenario("normal-slow");
    sim::Simulation run = sim::simulate(sc, 11);
    PipelineParams p;
    p.subject.hipWidthM = sc.body.hipWidthM;
    // The right foot's fourth true stride: its swing (toe off to foot strike).
    std::vector<Stride> right;
    for (const Stride& s : run.truth.strides)
      if (s.side == Side::Right) right.push_back(s);
    QVERIFY(right.size() >= 8);
    const Stride hit = right[3];
    Recording& rec = run.recording;
    for (Frame& f : rec.frames) {
      const double t = static_cast<double>(f.index) / rec.rateHz + rec.t0S;
      if (t < hit.toeOffS || t > hit.endS) continue;
      f.imuOf(Segment::RightShank).gyrSensorRadS *= 0.2f;
    }
    const AnalysisResult est = analyze(rec, p);
    const double cycleS = hit.cycleTimeS;
    for (const Stride& s : est.strides) {
      QVERIFY2(s.endS - s.startS <= 1.6 * cycleS,
               qPrintable(QString("stride %1-%2 s merged over the stumble").arg(s.startS).arg(s.endS)));
    }
    // The stride that ends with the aborted swing cannot be measured: it is missing, with a reason.
    QVERIFY(!strideMatched(est, hit, cycleS));
    QVERIFY2(stepReported(est, Side::Right, hit.toeOffS - 0.3, hit.endS + 0.3), qPrintable(describe(est)));
    // The other strides of the walk are found.
    int matched = 0;
    for (const Stride& t : run.truth.strides) matched += strideMatched(est, t, t.cycleTimeS) ? 1 : 0;
    QVERIFY2(matched >= static_cast<int>(run.truth.strides.size()) - 3,
             qPrintable(QString("%1 of %2 true strides found").arg(matched).arg(run.truth.strides.size())));
  }
};

QTEST_APPLESS_MAIN(TestEventsReal)
#include "test_events_real.moc"
