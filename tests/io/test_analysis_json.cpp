// SPDX-License-Identifier: GPL-3.0-or-later
// The analysis JSON: an exact round trip of every field, NaN as null, and hostile text as a
// ParseError with line and column, never a crash.
#include "core/io/analysis_json.h"
#include "core/io/errors.h"

#include <QtTest>

#include <cmath>
#include <limits>
#include <sstream>

namespace {

bool same(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

#define CHECK_SAME(a, b)                                                                                               \
  QVERIFY2(same((a), (b)), qPrintable(QString(#a " %1 != %2").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17)))

// Values that a rounding writer would not give back: thirds, neighbours of round numbers, the
// extremes of the double range, negative zero.
double awkward(int i) {
  switch (i % 7) {
  case 0: return 1.0 / 3.0 + i;
  case 1: return std::nextafter(0.1 * i, 1e9);
  case 2: return -2.0 / 7.0 * i;
  case 3: return 6.02214076e23 * i;
  case 4: return std::numeric_limits<double>::denorm_min() * (i + 1);
  case 5: return -0.0;
  default: return std::numeric_limits<double>::max() / (i + 1);
  }
}

gt::Stat stat(int i) { return gt::Stat{awkward(i), awkward(i + 1), i % 3 == 0 ? gt::kNaN : awkward(i + 2), i}; }

gt::AnalysisResult fullResult() {
  gt::AnalysisResult r;
  r.rateHz = 128.0;
  r.t0S = 1700000000.123456;
  r.standing = {0.5, awkward(1)};
  r.walkingBouts = {{6.0, 30.25}, {40.0 / 3.0, gt::kNaN}};
  r.bouts = {gt::BoutDetail{gt::BoutEnd::Gap, true, gt::Calibration{true, {0.5, awkward(2)}, 5.07}, awkward(5)},
             gt::BoutDetail{gt::BoutEnd::CounterRestart, false, gt::Calibration{}, gt::kNaN}};
  r.distanceNotMeasured = {{30.25, 40.0 / 3.0 + 20.0}};
  r.limbs.thighM = 0.4321987654321;
  r.limbs.shankM = awkward(8);
  r.limbs.thighSdM = gt::kNaN;
  r.limbs.shankSdM = 1e-300;
  r.limbs.source = gt::ValueSource::Provisional;
  r.limbs.stridesUsed = 17;
  r.limbs.convergence = {{6, 0.41, gt::kNaN}, {12, awkward(3), awkward(4)}};
  r.hipWidthM = gt::kNaN;
  r.hipWidthSource = gt::ValueSource::Entered;
  r.standingKneeFlexionDeg = -3.5;
  r.standingKneeSource = gt::ValueSource::Estimated;
  r.events = {{gt::Side::Left, gt::EventType::FootStrike, 6.01, 1.0 / 3.0},
              {gt::Side::Right, gt::EventType::ToeOff, awkward(9), 0.0},
              {gt::Side::Right, gt::EventType::FootStrike, gt::kNaN, gt::kNaN}};
  for (int k = 0; k < 3; ++k) {
    gt::Stride s;
    s.side = k == 1 ? gt::Side::Right : gt::Side::Left;
    double* fields[] = {&s.startS,
                        &s.endS,
                        &s.toeOffS,
                        &s.cycleTimeS,
                        &s.stanceTimeS,
                        &s.swingTimeS,
                        &s.swingRatio,
                        &s.doubleSupportS,
                        &s.strideLengthM,
                        &s.stepLengthM,
                        &s.stepWidthM,
                        &s.kneeRomDeg,
                        &s.kneeAtFootStrikeDeg,
                        &s.kneePeakSwingDeg,
                        &s.speedMS,
                        &s.headingDeg};
    int i = 0;
    for (double* f : fields) *f = (i++ + k) % 5 == 4 ? gt::kNaN : awkward(10 * k + i);
    s.quality = k == 0 ? 0u : k == 1 ? gt::kAllQualityFlags : (gt::kQualityTurn | gt::kQualityGaitStartStop);
    s.footStrikeConfidence = k == 0 ? 1.0 / 7.0 : k == 1 ? 0.0 : gt::kNaN; // rated, zero, not rated
    s.toeOffConfidence = k == 2 ? 0.5 : gt::kNaN;
    r.strides.push_back(s);
  }
  int i = 0;
  for (gt::SideSummary& side : r.summary) {
    for (gt::Stat* st : {&side.cycleTimeS, &side.stanceTimeS, &side.swingTimeS, &side.swingRatio, &side.doubleSupportS,
                         &side.strideLengthM, &side.stepLengthM, &side.stepWidthM, &side.kneeRomDeg,
                         &side.kneeAtFootStrikeDeg, &side.kneePeakSwingDeg, &side.speedMS}) {
      *st = stat(i++);
    }
  }
  r.symmetry = {awkward(2), gt::kNaN, 12.5};
  r.distanceM = 123.456789;
  r.walkingSpeedMS = awkward(5);
  r.cadenceStepsMin = gt::kNaN;
  r.turns = {{12.0, 179.9, 1.5}, {20.0, -90.0, gt::kNaN}};
  r.warnings = {"gap of 9 samples (0.090 s) at 5.100 s", "quotes \" and \\ back\nslash, tab\t, bell \x07",
                "UTF-8: Gehgeschwindigkeit \xC3\xBC \xE2\x86\x92 \xF0\x9F\x9A\xB6", ""};
  r.qualityNotes = {{gt::kQualityTimeMismatch, "walking time 3605.0 s but the strides last 48.1 s"},
                    {gt::kQualitySwappedSensors, "the left shank swings less than the left thigh"}};
  r.quality = gt::kQualityTimeMismatch | gt::kQualitySwappedSensors;
  r.reassignedSensors = {{gt::Side::Right, 0.5714285714285714}};
  return r;
}

gt::io::Provenance fullProvenance() {
  return {"gaittracker 0.1.0", "/data/walk \"01\".csv", {{"events.tau", "0.6666"}, {"subject.hip_width_m", "nan"}}};
}

std::string written(const gt::AnalysisResult& r, const gt::io::Provenance& p = fullProvenance()) {
  std::ostringstream out;
  gt::io::writeAnalysisJson(r, p, out);
  return out.str();
}

void compareStats(const gt::Stat& a, const gt::Stat& b) {
  CHECK_SAME(a.mean, b.mean);
  CHECK_SAME(a.sd, b.sd);
  CHECK_SAME(a.cv, b.cv);
  QCOMPARE(a.n, b.n);
}

gt::io::ParseError parseError(const std::string& text) {
  try {
    gt::io::parseAnalysisJson(text, "bad.json");
  } catch (const gt::io::ParseError& e) {
    return e;
  }
  return gt::io::ParseError("", 0, 0, "no error");
}

// Line and column of the first occurrence of `needle`, counted by the test.
std::pair<std::size_t, std::size_t> where(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  const std::size_t lineStart = text.rfind('\n', at);
  const auto line =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
  return {line, lineStart == std::string::npos ? at + 1 : at - lineStart};
}

} // namespace

class TestAnalysisJson : public QObject {
  Q_OBJECT
private slots:
  void roundTrip_ofEveryField_isExact() {
    const gt::AnalysisResult a = fullResult();
    const std::string text = written(a);
    gt::io::Provenance p;
    const gt::AnalysisResult b = gt::io::parseAnalysisJson(text, "round.json", &p);

    QCOMPARE(b.schemaVersion, 1);
    QCOMPARE(p.programVersion, fullProvenance().programVersion);
    QCOMPARE(p.input, fullProvenance().input);
    QCOMPARE(p.parameters, fullProvenance().parameters);
    CHECK_SAME(b.rateHz, a.rateHz);
    CHECK_SAME(b.t0S, a.t0S);
    CHECK_SAME(b.standing.startS, a.standing.startS);
    CHECK_SAME(b.standing.endS, a.standing.endS);
    QCOMPARE(b.walkingBouts.size(), a.walkingBouts.size());
    for (std::size_t i = 0; i < a.walkingBouts.size(); ++i) {
      CHECK_SAME(b.walkingBouts[i].startS, a.walkingBouts[i].startS);
      CHECK_SAME(b.walkingBouts[i].endS, a.walkingBouts[i].endS);
    }
    QCOMPARE(b.bouts.size(), a.bouts.size());
    for (std::size_t i = 0; i < a.bouts.size(); ++i) {
      QVERIFY(b.bouts[i].endsAt == a.bouts[i].endsAt);
      QCOMPARE(b.bouts[i].analysed, a.bouts[i].analysed);
      CHECK_SAME(b.bouts[i].distanceM, a.bouts[i].distanceM);
      QCOMPARE(b.bouts[i].calibration.found, a.bouts[i].calibration.found);
      CHECK_SAME(b.bouts[i].calibration.standing.startS, a.bouts[i].calibration.standing.startS);
      CHECK_SAME(b.bouts[i].calibration.standing.endS, a.bouts[i].calibration.standing.endS);
      CHECK_SAME(b.bouts[i].calibration.durationS, a.bouts[i].calibration.durationS);
    }
    QCOMPARE(b.distanceNotMeasured.size(), a.distanceNotMeasured.size());
    CHECK_SAME(b.distanceNotMeasured[0].startS, a.distanceNotMeasured[0].startS);
    CHECK_SAME(b.distanceNotMeasured[0].endS, a.distanceNotMeasured[0].endS);
    CHECK_SAME(b.limbs.thighM, a.limbs.thighM);
    CHECK_SAME(b.limbs.shankM, a.limbs.shankM);
    CHECK_SAME(b.limbs.thighSdM, a.limbs.thighSdM);
    CHECK_SAME(b.limbs.shankSdM, a.limbs.shankSdM);
    QCOMPARE(b.limbs.source, a.limbs.source);
    QCOMPARE(b.limbs.stridesUsed, a.limbs.stridesUsed);
    QCOMPARE(b.limbs.convergence.size(), a.limbs.convergence.size());
    for (std::size_t i = 0; i < a.limbs.convergence.size(); ++i) {
      QCOMPARE(b.limbs.convergence[i].strides, a.limbs.convergence[i].strides);
      CHECK_SAME(b.limbs.convergence[i].thighM, a.limbs.convergence[i].thighM);
      CHECK_SAME(b.limbs.convergence[i].shankM, a.limbs.convergence[i].shankM);
    }
    CHECK_SAME(b.hipWidthM, a.hipWidthM);
    QCOMPARE(b.hipWidthSource, a.hipWidthSource);
    CHECK_SAME(b.standingKneeFlexionDeg, a.standingKneeFlexionDeg);
    QCOMPARE(b.standingKneeSource, a.standingKneeSource);
    QCOMPARE(b.events.size(), a.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
      QCOMPARE(b.events[i].side, a.events[i].side);
      QCOMPARE(b.events[i].type, a.events[i].type);
      CHECK_SAME(b.events[i].timeS, a.events[i].timeS);
      CHECK_SAME(b.events[i].confidence, a.events[i].confidence);
    }
    QCOMPARE(b.strides.size(), a.strides.size());
    for (std::size_t i = 0; i < a.strides.size(); ++i) {
      const gt::Stride &x = a.strides[i], &y = b.strides[i];
      QCOMPARE(y.side, x.side);
      CHECK_SAME(y.startS, x.startS);
      CHECK_SAME(y.endS, x.endS);
      CHECK_SAME(y.toeOffS, x.toeOffS);
      CHECK_SAME(y.cycleTimeS, x.cycleTimeS);
      CHECK_SAME(y.stanceTimeS, x.stanceTimeS);
      CHECK_SAME(y.swingTimeS, x.swingTimeS);
      CHECK_SAME(y.swingRatio, x.swingRatio);
      CHECK_SAME(y.doubleSupportS, x.doubleSupportS);
      CHECK_SAME(y.strideLengthM, x.strideLengthM);
      CHECK_SAME(y.stepLengthM, x.stepLengthM);
      CHECK_SAME(y.stepWidthM, x.stepWidthM);
      CHECK_SAME(y.kneeRomDeg, x.kneeRomDeg);
      CHECK_SAME(y.kneeAtFootStrikeDeg, x.kneeAtFootStrikeDeg);
      CHECK_SAME(y.kneePeakSwingDeg, x.kneePeakSwingDeg);
      CHECK_SAME(y.speedMS, x.speedMS);
      CHECK_SAME(y.headingDeg, x.headingDeg);
      CHECK_SAME(y.footStrikeConfidence, x.footStrikeConfidence);
      CHECK_SAME(y.toeOffConfidence, x.toeOffConfidence);
      QCOMPARE(y.quality, x.quality);
    }
    for (std::size_t s = 0; s < 2; ++s) {
      const gt::SideSummary &x = a.summary[s], &y = b.summary[s];
      compareStats(y.cycleTimeS, x.cycleTimeS);
      compareStats(y.stanceTimeS, x.stanceTimeS);
      compareStats(y.swingTimeS, x.swingTimeS);
      compareStats(y.swingRatio, x.swingRatio);
      compareStats(y.doubleSupportS, x.doubleSupportS);
      compareStats(y.strideLengthM, x.strideLengthM);
      compareStats(y.stepLengthM, x.stepLengthM);
      compareStats(y.stepWidthM, x.stepWidthM);
      compareStats(y.kneeRomDeg, x.kneeRomDeg);
      compareStats(y.kneeAtFootStrikeDeg, x.kneeAtFootStrikeDeg);
      compareStats(y.kneePeakSwingDeg, x.kneePeakSwingDeg);
      compareStats(y.speedMS, x.speedMS);
    }
    CHECK_SAME(b.symmetry.stepLengthPct, a.symmetry.stepLengthPct);
    CHECK_SAME(b.symmetry.swingTimePct, a.symmetry.swingTimePct);
    CHECK_SAME(b.symmetry.stanceTimePct, a.symmetry.stanceTimePct);
    CHECK_SAME(b.distanceM, a.distanceM);
    CHECK_SAME(b.walkingSpeedMS, a.walkingSpeedMS);
    CHECK_SAME(b.cadenceStepsMin, a.cadenceStepsMin);
    QCOMPARE(b.turns.size(), a.turns.size());
    for (std::size_t i = 0; i < a.turns.size(); ++i) {
      CHECK_SAME(b.turns[i].timeS, a.turns[i].timeS);
      CHECK_SAME(b.turns[i].angleDeg, a.turns[i].angleDeg);
      CHECK_SAME(b.turns[i].durationS, a.turns[i].durationS);
    }
    QCOMPARE(b.warnings, a.warnings);
    QCOMPARE(b.quality, a.quality);
    QCOMPARE(b.qualityNotes.size(), a.qualityNotes.size());
    for (std::size_t i = 0; i < a.qualityNotes.size(); ++i) {
      QCOMPARE(b.qualityNotes[i].flag, a.qualityNotes[i].flag);
      QCOMPARE(b.qualityNotes[i].cause, a.qualityNotes[i].cause);
    }
    QCOMPARE(b.reassignedSensors.size(), a.reassignedSensors.size());
    for (std::size_t i = 0; i < a.reassignedSensors.size(); ++i) {
      QCOMPARE(b.reassignedSensors[i].side, a.reassignedSensors[i].side);
      CHECK_SAME(b.reassignedSensors[i].shankToThighSwing, a.reassignedSensors[i].shankToThighSwing);
    }
    QVERIFY(b.poses.empty());
  }
  // The legs stage 0 swapped back: written only when there are some (an analysis without the
  // key swapped none), and a swap the reader does not know is refused.
  void reassignedSensors_writtenOnlyWhenSomeAndChecked() {
    gt::AnalysisResult none = fullResult();
    none.reassignedSensors.clear();
    QVERIFY(written(none).find("reassigned_sensors") == std::string::npos);
    QVERIFY(gt::io::parseAnalysisJson(written(none), "none.json", nullptr).reassignedSensors.empty());
    const std::string text = written(fullResult());
    QVERIFY(text.find("\"side\": \"right\",\n      \"swapped\": \"thigh_shank\"") != std::string::npos);
    std::string bad = text;
    bad.replace(bad.find("\"thigh_shank\""), 13, "\"left_right\"");
    const gt::io::ParseError e = parseError(bad);
    QVERIFY2(e.message.find("'swapped' must be") != std::string::npos, e.what());
  }
  void names_followTheSchema() {
    const std::string text = written(fullResult());
    for (const char* expected :
         {"\"schema_version\": 1", "\"cadence_steps_min\": null", "\"hip_width_source\": \"entered\"",
          "\"quality\": [\n        \"turn\",\n        \"gait_start_stop\"\n      ]", "\"type\": \"toe_off\"",
          "\"limb_lengths_m\": {", "\"symmetry_percent\": {", "\"events.tau\": \"0.6666\"", "\"speed_m_s\": {"}) {
      QVERIFY2(text.find(expected) != std::string::npos, expected);
    }
  }
  void invalidUtf8InAString_isWrittenAsReplacementCharacter() {
    gt::AnalysisResult r;
    r.warnings = {"Latin-1 file name: caf\xE9.csv"};
    const gt::AnalysisResult back = gt::io::parseAnalysisJson(written(r), "x");
    QCOMPARE(back.warnings[0], std::string("Latin-1 file name: caf\xEF\xBF\xBD.csv"));
  }

  // ---- hostile and broken text ----
  void deepNesting_isRefused() {
    const std::string deep(100000, '[');
    const gt::io::ParseError e = parseError(deep);
    QCOMPARE(e.line, std::size_t(1));
    QCOMPARE(e.column, std::size_t(65));
    QVERIFY2(e.message.find("nesting deeper than 64") != std::string::npos, e.what());
    QCOMPARE(parseError(std::string(64, '[') + std::string(64, ']')).message,
             std::string("the document must be an object, not an array"));
  }
  void truncatedText_isAParseErrorAtItsEnd() {
    const std::string text = written(fullResult());
    for (std::size_t cut : {std::size_t(0), std::size_t(1), text.size() / 3, text.size() / 2, text.size() - 3}) {
      const std::string part = text.substr(0, cut);
      const gt::io::ParseError e = parseError(part);
      QVERIFY2(e.file == "bad.json", e.what());
      // Every cut leaves the text unfinished: the error is at the last line.
      QCOMPARE(e.line, static_cast<std::size_t>(std::count(part.begin(), part.end(), '\n')) + 1);
    }
  }
  void badEscapes_areErrorsAtTheEscape() {
    struct Case {
      const char* text;
      std::size_t column;
      const char* message;
    };
    for (const Case& c :
         {Case{"{\"a\": \"x\\qy\"}", 9, "invalid escape '\\q'"},
          Case{"{\"a\": \"\\u12G4\"}", 12, "four hexadecimal digits"},
          Case{"{\"a\": \"\\ud800x\"}", 8, "without its low half"},
          Case{"{\"a\": \"\\udc00\"}", 8, "lone low surrogate"},
          Case{"{\"a\": \"tab\there\"}", 11, "control character"}, Case{"{\"a\": \"\xC3\x28\"}", 8, "invalid UTF-8"},
          Case{"{\"a\": \"\xED\xA0\x80\"}", 8, "invalid UTF-8"}, Case{"{\"a\": \"open", 7, "not closed"}}) {
      const gt::io::ParseError e = parseError(c.text);
      QVERIFY2(e.message.find(c.message) != std::string::npos, e.what());
      QCOMPARE(e.line, std::size_t(1));
      QCOMPARE(e.column, c.column);
    }
  }
  void badSyntax_isErrorWithPosition() {
    struct Case {
      const char* text;
      std::size_t line, column;
      const char* message;
    };
    for (const Case& c :
         {Case{"", 1, 1, "empty"}, Case{"{\"a\": 01}", 1, 8, "',' or '}'"},
          Case{"{\"a\": 1.}", 1, 7, "no digit after '.'"}, Case{"{\"a\": -}", 1, 7, "invalid number"},
          Case{"{\"a\": 1e}", 1, 7, "exponent"}, Case{"{\"a\": 1e999}", 1, 7, "out of range"},
          Case{"[1, 2,]", 1, 7, "a value was expected"}, Case{"{\"a\": 1,\n}", 2, 1, "key"},
          Case{"{\"a\": 1, \"a\": 2}", 1, 10, "'a' is repeated"}, Case{"{} {}", 1, 4, "after the JSON value"},
          Case{"{\"a\": nul}", 1, 7, "a value was expected"}, Case{"{\"a\" 1}", 1, 6, "':'"}}) {
      const gt::io::ParseError e = parseError(c.text);
      QVERIFY2(e.message.find(c.message) != std::string::npos, e.what());
      QCOMPARE(e.line, c.line);
      QCOMPARE(e.column, c.column);
    }
  }
  void wrongTypesAndMissingKeys_nameTheKeyAndItsPlace() {
    const std::string text = written(fullResult());
    std::string typed = text;
    const std::string distance = "\"distance_m\": 123.456789";
    typed.replace(typed.find(distance), distance.size(), "\"distance_m\": \"far\"");
    const gt::io::ParseError e1 = parseError(typed);
    QVERIFY2(e1.message.find("'distance_m' must be a number or null, not a string") != std::string::npos, e1.what());
    const auto [line1, column1] = where(typed, "\"far\"");
    QCOMPARE(e1.line, line1);
    QCOMPARE(e1.column, column1);

    std::string missing = text;
    missing.replace(missing.find("\"cadence_steps_min\""), 5, "\"cad_");
    const gt::io::ParseError e2 = parseError(missing);
    QVERIFY2(e2.message.find("lacks the key 'cadence_steps_min'") != std::string::npos, e2.what());
    QCOMPARE(e2.line, std::size_t(1));
    QCOMPARE(e2.column, std::size_t(1));

    std::string flag = text;
    flag.replace(flag.find("\"irregular_timing\""), 18, "\"irregular_timin\"");
    QVERIFY(parseError(flag).message.find("unknown quality flag") != std::string::npos);

    std::string count = text;
    const std::string n = "\"n\": 3";
    count.replace(count.find(n), n.size(), "\"n\": 2.5");
    QVERIFY(parseError(count).message.find("'n' must be a whole number") != std::string::npos);
  }
  // events[].confidence (issue 11): a file written before it existed reads as not rated; one
  // outside 0..1 is refused with its place.
  void eventConfidence_isOptionalAndChecked() {
    const std::string text = written(fullResult());
    const std::string third = "\"confidence\": 0.3333333333333333";
    QVERIFY2(text.find(third) != std::string::npos, "the confidence is written with every digit");
    std::string old = text;
    const std::size_t at = old.find(third), comma = old.rfind(',', at);
    old.erase(comma, at + third.size() - comma); // the key and the comma before it
    const gt::AnalysisResult b = gt::io::parseAnalysisJson(old, "old.json", nullptr);
    QVERIFY(std::isnan(b.events.front().confidence));
    std::string bad = text;
    bad.replace(bad.find(third), third.size(), "\"confidence\": 1.5");
    const gt::io::ParseError e = parseError(bad);
    QVERIFY2(e.message.find("'confidence' must be from 0 to 1") != std::string::npos, e.what());
    QCOMPARE(e.line, where(bad, "1.5").first);
  }
  // strides[]' foot_strike_confidence and toe_off_confidence likewise: absent in older files
  // (not rated), checked to 0..1.
  void strideEventConfidence_isOptionalAndChecked() {
    const std::string text = written(fullResult());
    const std::string seventh = "\"foot_strike_confidence\": 0.14285714285714285";
    QVERIFY2(text.find(seventh) != std::string::npos, "the stride's confidence is written with every digit");
    std::string old = text;
    for (const char* key : {"\"foot_strike_confidence\"", "\"toe_off_confidence\""}) {
      for (std::size_t at = old.find(key); at != std::string::npos; at = old.find(key)) {
        const std::size_t comma = old.rfind(',', at), end = old.find_first_of(",}", at);
        old.erase(comma, end - comma); // the key, its value and the comma before it
      }
    }
    const gt::AnalysisResult b = gt::io::parseAnalysisJson(old, "old.json", nullptr);
    QCOMPARE(b.strides.size(), std::size_t(3));
    for (const gt::Stride& s : b.strides) QVERIFY(std::isnan(s.footStrikeConfidence) && std::isnan(s.toeOffConfidence));
    std::string bad = text;
    bad.replace(bad.find(seventh), seventh.size(), "\"foot_strike_confidence\": -0.5");
    const gt::io::ParseError e = parseError(bad);
    QVERIFY2(e.message.find("'foot_strike_confidence' must be from 0 to 1") != std::string::npos, e.what());
    QCOMPARE(e.line, where(bad, "\"foot_strike_confidence\": -0.5").first);
    std::string badToeOff = text;
    const std::string half = "\"toe_off_confidence\": 0.5";
    QVERIFY(badToeOff.find(half) != std::string::npos);
    badToeOff.replace(badToeOff.find(half), half.size(), "\"toe_off_confidence\": 2");
    QVERIFY(parseError(badToeOff).message.find("'toe_off_confidence' must be from 0 to 1") != std::string::npos);
  }
  // Bouts' calibration and end (issues 14, 15): a file written before them holds bare intervals
  // and no distance_not_measured, and reads with the intervals alone; a wrong end is refused.
  void boutDetails_areOptional_andChecked() {
    gt::AnalysisResult r = fullResult();
    r.bouts.clear();
    std::string old = written(r);
    const std::string none = "\"distance_not_measured\": [";
    const std::size_t at = old.find(none), end = old.find(']', at);
    old.erase(at, end + 2 - at); // the key, its array and the comma after it
    const gt::AnalysisResult b = gt::io::parseAnalysisJson(old, "old.json", nullptr);
    QCOMPARE(b.walkingBouts.size(), r.walkingBouts.size());
    QVERIFY(b.bouts.empty());
    QVERIFY(b.distanceNotMeasured.empty());
    std::string bad = written(fullResult());
    bad.replace(bad.find("\"ends_at\": \"gap\""), 16, "\"ends_at\": \"gas\"");
    QVERIFY(parseError(bad).message.find("'ends_at' must be") != std::string::npos);
  }
  // Analyses stored before the plausibility checks lack the walk's quality: they read as
  // unchecked; an unknown flag there is refused like one on a stride.
  void walkQuality_isOptionalAndChecked() {
    const std::string text = written(fullResult());
    const std::size_t at = text.find("\"quality\": [\n    {");
    QVERIFY2(at != std::string::npos, "the walk's quality is written");
    std::string old = text;
    const std::size_t comma = old.rfind(',', at), close = old.find("\n  ]", at);
    old.erase(comma, close + 4 - comma);
    const gt::AnalysisResult b = gt::io::parseAnalysisJson(old, "old.json", nullptr);
    QCOMPARE(b.quality, 0u);
    QVERIFY(b.qualityNotes.empty());
    std::string bad = text;
    const std::string flag = "\"flag\": \"time_mismatch\"";
    bad.replace(bad.find(flag), flag.size(), "\"flag\": \"clock_wrong\"");
    const gt::io::ParseError e = parseError(bad);
    QVERIFY2(e.message.find("unknown quality flag") != std::string::npos, e.what());
  }
  void newerSchema_isRefused() {
    std::string text = written(fullResult());
    text.replace(text.find("\"schema_version\": 1"), 19, "\"schema_version\": 2");
    QVERIFY(parseError(text).message.find("newer than this program reads") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestAnalysisJson)
#include "test_analysis_json.moc"
