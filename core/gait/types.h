// SPDX-License-Identifier: GPL-3.0-or-later
// The recording as the algorithms see it: four synchronised IMU streams on one uniform time grid.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gt {

// The four instrumented segments. The order is fixed: arrays indexed by segment use it.
enum class Segment : int { LeftThigh = 0, RightThigh = 1, LeftShank = 2, RightShank = 3 };
inline constexpr int kSegmentCount = 4;
inline constexpr std::array<Segment, kSegmentCount> kAllSegments = {Segment::LeftThigh, Segment::RightThigh,
                                                                    Segment::LeftShank, Segment::RightShank};

enum class Side : int { Left = 0, Right = 1 };
inline constexpr std::array<Side, 2> kBothSides = {Side::Left, Side::Right};

constexpr int index(Segment s) { return static_cast<int>(s); }
constexpr int index(Side s) { return static_cast<int>(s); }
constexpr Side sideOf(Segment s) {
  return (s == Segment::LeftThigh || s == Segment::LeftShank) ? Side::Left : Side::Right;
}
constexpr bool isThigh(Segment s) { return s == Segment::LeftThigh || s == Segment::RightThigh; }
constexpr Segment thighOf(Side s) { return s == Side::Left ? Segment::LeftThigh : Segment::RightThigh; }
constexpr Segment shankOf(Side s) { return s == Side::Left ? Segment::LeftShank : Segment::RightShank; }
constexpr Side otherSide(Side s) { return s == Side::Left ? Side::Right : Side::Left; }

// Arrays indexed by side or by segment. Only a Side (or a Segment) indexes them, so the
// left/right or thigh/shank mix-up of a bare 0/1/2/3 cannot be written. `values` is public for
// aggregate initialisation (in index order) and for code that must hand a plain array on.
template <class T> struct PerSide {
  std::array<T, 2> values{};
  constexpr T& operator[](Side s) { return values[static_cast<std::size_t>(s)]; }
  constexpr const T& operator[](Side s) const { return values[static_cast<std::size_t>(s)]; }
  constexpr T& left() { return values[0]; }
  constexpr const T& left() const { return values[0]; }
  constexpr T& right() { return values[1]; }
  constexpr const T& right() const { return values[1]; }
  static constexpr PerSide filled(const T& v) { return PerSide{{v, v}}; }
  constexpr auto begin() { return values.begin(); }
  constexpr auto end() { return values.end(); }
  constexpr auto begin() const { return values.begin(); }
  constexpr auto end() const { return values.end(); }
};

template <class T> struct PerSegment {
  std::array<T, kSegmentCount> values{};
  constexpr T& operator[](Segment s) { return values[static_cast<std::size_t>(s)]; }
  constexpr const T& operator[](Segment s) const { return values[static_cast<std::size_t>(s)]; }
  static constexpr PerSegment filled(const T& v) { return PerSegment{{v, v, v, v}}; }
  constexpr auto begin() { return values.begin(); }
  constexpr auto end() { return values.end(); }
  constexpr auto begin() const { return values.begin(); }
  constexpr auto end() const { return values.end(); }
};

// A plain array in Segment / Side order (file formats, result types), read through its type: a
// Side cannot index a four-element array, nor a Segment a two-element one.
template <class T> constexpr T& at(std::array<T, kSegmentCount>& a, Segment s) {
  return a[static_cast<std::size_t>(s)];
}
template <class T> constexpr const T& at(const std::array<T, kSegmentCount>& a, Segment s) {
  return a[static_cast<std::size_t>(s)];
}
template <class T> constexpr T& at(std::array<T, 2>& a, Side s) { return a[static_cast<std::size_t>(s)]; }
template <class T> constexpr const T& at(const std::array<T, 2>& a, Side s) { return a[static_cast<std::size_t>(s)]; }

// Names used in every file format: left_thigh, right_thigh, left_shank, right_shank.
std::string_view segmentName(Segment s);
std::string_view sideName(Side s);
std::optional<Segment> segmentFromName(std::string_view name);

// One sensor's reading at one instant, in the sensor's own right-handed frame.
// Stored as float: the raw data are 16-bit, and an hour of four sensors must fit in memory twice over.
struct ImuSample {
  Eigen::Vector3f accSensorMs2 = Eigen::Vector3f::Zero();  // specific force, gravity included
  Eigen::Vector3f gyrSensorRadS = Eigen::Vector3f::Zero(); // angular rate
};

// All four sensors at one grid instant. `index` counts samples on the recording's uniform grid
// (time = t0S + index / rateHz); consecutive frames differ by one unless samples were dropped.
struct Frame {
  std::int64_t index = 0;
  std::array<ImuSample, kSegmentCount> imu{};
  const ImuSample& imuOf(Segment s) const { return at(imu, s); }
  ImuSample& imuOf(Segment s) { return at(imu, s); }
};

// Samples missing from the grid. They are never filled in: the analysis bridges or splits here.
struct Gap {
  std::int64_t firstMissingIndex = 0;
  std::int64_t missingCount = 0;
};

// What is known about a sensor's measuring range, so that saturation can be recognised.
struct SensorRange {
  double accFullScaleMs2 = 0.0;  // 0 when unknown
  double gyrFullScaleRadS = 0.0; // 0 when unknown
};

struct Recording {
  double rateHz = 100.0;
  double t0S = 0.0;          // device time of grid index 0
  std::vector<Frame> frames; // strictly increasing index
  std::array<SensorRange, kSegmentCount> ranges{};
  std::map<std::string, std::string> metadata; // free-form `# key: value` lines of the source
  std::vector<std::string> warnings;           // what the reader or resampler had to say
  // Grid index of the first frame after each restart of the device's sample counter, in order:
  // the device's time base was lost there, so the samples on either side are not one stream
  // (the analysis splits bouts and calibrates again there).
  std::vector<std::int64_t> counterRestartIndices;

  double timeS(std::size_t k) const { return t0S + static_cast<double>(frames[k].index) / rateHz; }
  double timeOfIndexS(std::int64_t gridIndex) const { return t0S + static_cast<double>(gridIndex) / rateHz; }
  double durationS() const { return frames.empty() ? 0.0 : timeS(frames.size() - 1) - timeS(0); }
  std::vector<Gap> gaps() const;
};

} // namespace gt
