// How much later than its stamps the world is, measured on line from our own robots. A robot of
// ours that stood still and is sent off (the first set point faster than kRestSpeed after kRestS of
// rest set points and detections) moves along the path its set points give it from the moment they take
// effect (issue time plus the configured command latency), by the filters' own model of a robot
// following a set point (robot_track.hpp). Its first detections, fitted to that path shifted in
// time, say how much later the camera saw the motion than the stamps and the configuration expect:
// the vision's t_capture claiming frames fresher than they are, plus whatever of the command's
// latency the configuration leaves out. Each camera's detections are fitted on their own (cameras
// disagree by their calibration's error). The median of the last kKept starts is the estimate; the
// world model subtracts it from every capture time (world_builder.hpp).
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "tiki/model/robot.hpp"
#include "tiki/worldmodel/filter_settings.hpp"
#include "tiki/worldmodel/robot_track.hpp"

namespace tiki::worldmodel {

class LatencyEstimator {
 public:
  // A detection of our robot id by a camera (its capture time as stamped); controls: the robot's
  // set points by effect time, as the world model keeps them.
  void add(std::uint32_t camera, std::size_t id, const RobotDetection& d, std::span<const Control> controls,
           const model::RobotParams& limits, const FilterSettings& s);
  // A frame stamped t_capture arrived at t_received (both on our clock).
  void arrived(double t_capture, double t_received);

  // s the vision's stamps claim frames fresher than the motion of our robots says (0 before
  // kMinStarts starts were measured; never so negative that a frame would arrive before its capture).
  double stamp_error() const;
  // s from capture to arrival here, stamps corrected (a fading mean over the frames).
  double vision_delay() const { return stamped_age_ + stamp_error(); }
  // s from a command's issue to its effect seen arriving here (configured command latency added).
  double loop_delay(const FilterSettings& s) const { return s.command_latency_s + vision_delay(); }
  std::uint64_t starts() const { return starts_; }      // starts fitted
  std::uint64_t rejected() const { return rejected_; }  // starts the path did not fit (a bump, a turn)

  static constexpr double kRestS = 0.3;         // s of rest before a start
  static constexpr double kRestSpeed = 0.05;    // m/s: a set point this slow is rest
  static constexpr double kRestSpread = 0.008;  // m: rest detections stay this close to their mean
  static constexpr double kFitDistance = 0.15;  // m from rest: detections fitted up to here
  static constexpr double kWatchS = 0.6;        // s after the start at most
  static constexpr double kMinLag = -0.05, kMaxLag = 0.2;  // s: the lags searched
  static constexpr double kLagStep = 0.0005;    // s
  static constexpr double kMaxRms = 0.01;       // m: a worse fit is not a start we can read
  static constexpr int kMinMoving = 3;          // detections past 1 cm from rest in a fit
  static constexpr std::size_t kKept = 25;      // starts in the median
  static constexpr std::size_t kMinStarts = 3;  // starts before the estimate is used
  static constexpr double kAgeTau = 50;         // frames: the stamped age's fading mean

 private:
  struct Watch {
    std::deque<RobotDetection> recent;  // the last kRestS and a little more, while not watching
    bool watching = false;
    double t_start = 0;   // effect time of the set point that sent the robot off
    double t_checked = -1e9;  // starts up to here were looked at
    Vec2 rest;
    double heading = 0;
    std::vector<RobotDetection> seen;  // since the start
  };
  void look_for_start(Watch& w, std::span<const Control> controls, const FilterSettings& s);
  void fit(const Watch& w, std::span<const Control> controls, const model::RobotParams& limits,
           const FilterSettings& s);

  std::map<std::pair<std::uint32_t, std::size_t>, Watch> watches_;  // by camera and robot
  std::deque<double> lags_;
  double median_ = 0;  // of lags_, kept as they change
  std::uint64_t starts_ = 0, rejected_ = 0;
  double stamped_age_ = 0;
  bool aged_ = false;
};

}  // namespace tiki::worldmodel
