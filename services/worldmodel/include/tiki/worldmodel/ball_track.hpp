// The ball's track: a bank of two hypotheses. On the ground, a Kalman filter on [x, y, vx, vy]
// whose mean moves with model/'s two-phase ball (sliding after a kick, rolling later), with outlier
// rejection and kick detection; in the air, a flight filter (flight_filter.hpp) started from the
// fit of the detections after a kick (chip.hpp). Both are fused and scored on every detection by
// its likelihood; the flight, once the fit found it, is used until the ground explains the
// detections far better (a ball caught or deflected in the air) or it lands and hands over.
#pragma once

#include <optional>

#include "tiki/model/ball.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/worldmodel/chip.hpp"
#include "tiki/worldmodel/filter_settings.hpp"
#include "tiki/worldmodel/flight_filter.hpp"
#include "tiki/worldmodel/kalman.hpp"

namespace tiki::worldmodel {

using model::Vec2;

struct Kick {
  double t0;  // when it most likely happened
  Vec2 pos;   // where
};

class BallTrack {
 public:
  using KF = Kalman<4, 2>;
  bool initialised = false;
  double t_seen = -1e9;

  // A detection (seen, with its camera, for the flight's likelihood). nearest_robot: distance from
  // the ball's predicted position to the closest robot centre. Returns a kick when it shows one.
  std::optional<Kick> measure(const Observation& o, double nearest_robot, const model::BallParams& ball,
                              const FilterSettings& s);
  // The ball at t_to along the hypothesis in use (the filters are not changed).
  Flight at(double t_to, const model::BallParams& ball, const FilterSettings& s) const;
  bool flying() const { return flight_.has_value(); }
  // The ground filter's state.
  double t() const { return t_; }
  Vec2 pos() const { return {kf_.x(0), kf_.x(1)}; }
  Vec2 vel() const { return {kf_.x(2), kf_.x(3)}; }
  bool sliding() const { return sliding_; }
  // Holds the ball at a point (in a dribbler), at rest.
  void hold(Vec2 at, double t_now);
  // A chip found after the fact: its flight, filtered up to the newest detection.
  void start_flight(const FlightFilter& flight) { flight_ = flight, w_ground_ = w_flight_ = 0, flight_outliers_ = 0; }
  // The evidence says it does not fly (a later fit found no chip).
  void end_flight() { flight_.reset(); }

 private:
  void predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s);
  void reset(Vec2 p, Vec2 v, double sigma_p, double sigma_v, double t);
  void land();
  double ground_nis(Vec2 z, double sigma) const;

  KF kf_;
  double t_ = -1e9, t_kick_ = -1e9, t_kick0_ = -1e9;  // the kick's detection, and its likely moment
  bool sliding_ = false;     // after a kick, until the speed falls to switch_speed_; rolling otherwise
  double switch_speed_ = 0;  // m/s
  int outliers_ = 0, flight_outliers_ = 0;
  double last_innovation_ = 0;  // m, of the latest fused detection; where the filter expected it,
  Vec2 pos_before_last_;        // and the capture time of the detection before it
  double t_before_last_ = -1e9;
  std::optional<FlightFilter> flight_;
  double w_ground_ = 0, w_flight_ = 0;  // the hypotheses' fading sums of likelihoods since the flight began
};

}  // namespace tiki::worldmodel
