// The ball's decelerations measured on the venue's carpet, for when the vision sends no ball model:
// windows of one free motion and phase are fitted with a constant deceleration, and the median of
// the recent accepted fits replaces the nominal value once there are enough of them.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "tiki/model/ball.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::worldmodel {

class BallEstimator {
 public:
  explicit BallEstimator(const model::BallParams& nominal);
  // One ground detection of a ball moving freely (the caller has checked: not near a robot or
  // wall, not in the air). segment: changes whenever the ball's motion was disturbed (kick, touch,
  // placed): detections of different segments are never fitted together. sliding: the caller's
  // filter says the ball is in its sliding phase after a kick (else rolling). Detections may repeat
  // an instant (several cameras) and arrive slightly out of time order. True when a window was
  // fitted and accepted: only then can the estimate change.
  bool add(double t, model::Vec2 pos, std::uint64_t segment, bool sliding);
  // nominal with acc_roll and acc_slide replaced by their estimates once each has enough evidence
  // (each independently); the other fields are nominal's.
  model::BallParams estimate() const;
  int roll_fits() const;  // windows fitted and accepted so far, per phase
  int slide_fits() const;

 private:
  struct Detection {
    double t;
    model::Vec2 pos;
  };
  struct Phase {
    std::deque<double> recent;  // the latest accepted decelerations, m/s^2
    int fits = 0;
    double value(double nominal) const;
  };
  bool close_window();
  std::optional<double> fit() const;

  model::BallParams nominal_;
  std::vector<Detection> window_;  // the current segment and phase, not yet fitted
  double t_min_ = 0, t_max_ = 0;
  std::uint64_t segment_ = 0;
  bool sliding_ = false;
  Phase roll_, slide_;
};

}  // namespace tiki::worldmodel
