// What the world model tracks: robots (a Kalman filter each on x, y and orientation) and the ball
// (a filter that moves its prediction with model/'s two-phase ball: sliding after a kick, rolling
// later), with outlier and id-swap rejection, kick detection and the ball held at a dribbler.
#pragma once

#include <cstdint>
#include <optional>

#include "tiki/model/ball.hpp"
#include "tiki/model/ball_chip.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/worldmodel/kalman.hpp"

namespace tiki::worldmodel {

using model::Vec2;

struct FilterSettings {
  double robot_sigma_pos = 0.003;     // m, vision noise of a robot's position
  double robot_sigma_angle = 0.02;    // rad
  double robot_accel_noise = 6.0;     // m/s^2, how hard robots may change speed unannounced
  double robot_angular_noise = 40.0;  // rad/s^2
  double ball_sigma_pos = 0.003;      // m
  double ball_accel_noise = 1.0;      // m/s^2 beyond the model's deceleration
  double gate_sigma = 5.0;            // innovations beyond this many sigma are outliers ...
  double gate_min = 0.05;             // ... and beyond this many metres
  int outliers_to_reset = 4;          // this many outliers in a row: an id swap or a teleport; reset
  double kick_speed_jump = 1.0;       // m/s: a ball this much faster than predicted near a robot is kicked
  double kick_robot_distance = 0.3;   // m from a robot's centre
  double kick_refractory = 0.2;       // s after a kick in which no new kick is seen (a chip rising
                                      // seems to speed up through the camera)
};

struct RobotTrack {
  Kalman1D x, y, th{0, 0, 1, 0, 1, true};
  double t = -1e9;          // the filter's time (capture time of its last step)
  double t_seen = -1e9;     // last accepted measurement
  int outliers = 0;
  bool initialised = false;

  // Takes one camera measurement at time t; false when it was rejected as an outlier.
  bool measure(Vec2 pos, double orientation, double t_meas, const FilterSettings& s);
  void predict_to(double t_to, const FilterSettings& s);
  Vec2 pos_at(double t_to) const { return {x.position_at(t_to - t), y.position_at(t_to - t)}; }
  double orientation_at(double t_to) const { return th.position_at(t_to - t); }
  Vec2 vel() const { return {x.v, y.v}; }
};

struct Kick {
  double t;        // capture time the kick was seen at
  double speed;    // m/s right after it
  Vec2 pos;        // where
};

struct BallTrack {
  Kalman1D x, y;
  double t = -1e9, t_seen = -1e9, t_kick = -1e9;
  bool sliding = false;     // after a kick, until the speed falls to switch_speed; rolling otherwise
  double switch_speed = 0;  // m/s
  int outliers = 0;
  bool initialised = false;

  // nearest_robot: distance from the ball's predicted position to the closest robot centre.
  // Returns a kick when the measurement shows one.
  std::optional<Kick> measure(Vec2 pos, double t_meas, double nearest_robot,
                              const model::BallParams& ball, const FilterSettings& s);
  void predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s);
  // Position and velocity t_to ahead along the two-phase model (the filter is not changed).
  Vec2 pos_at(double t_to, const model::BallParams& ball) const;
  Vec2 vel_at(double t_to, const model::BallParams& ball) const;
  Vec2 pos() const { return {x.p, y.p}; }
  Vec2 vel() const { return {x.v, y.v}; }
  // Holds the ball at a point (in a dribbler), at rest.
  void hold(Vec2 at, double t_now);

  // A chip detected after the fact: from t0 the ball flies as the model says until it rolls.
  void start_flight(const model::ChipBall& chip, double t0) {
    flight = chip;
    t_flight0 = t0;
  }
  bool flying_at(double t_at) const { return flight && t_at - t_flight0 < flight->t_roll; }
  double height_at(double t_at) const { return flying_at(t_at) ? flight->height(t_at - t_flight0) : 0.0; }
  std::optional<model::ChipBall> flight;
  double t_flight0 = 0;
};

}  // namespace tiki::worldmodel
