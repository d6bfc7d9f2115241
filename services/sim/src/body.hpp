// A robot's body as the ball meets it, seen from above in the robot's frame (+x ahead): a circle
// of the spec's radius cut by the hull's flat front, and the dribbler bar at the spec's
// center_to_dribbler, as wide as the spec says. A bar set back from the front sits in a mouth
// (a notch as wide as the bar), so a ball comes in past the front to touch it, as on the
// ER-Force simulator's robot and most real ones.
#pragma once

#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

class Body {
 public:
  Body(const model::RobotParams& spec, const SimRobotParams& sim);

  // Where a ball whose centre lies at p (robot frame) meets the body.
  struct Contact {
    model::Vec2 normal;  // unit, from the body towards the ball's centre
    double gap = 0;      // m between the ball's surface and the body (< 0: overlapping)
    bool round = false;  // on the round part (else the front, the mouth or the bar)
    double bar_gap = 0;  // m between the ball's surface and the bar
  };
  Contact touch(model::Vec2 p, double ball_radius) const;

  // m off the bar's middle a ball held against the bar may sit (clear of the mouth's sides).
  double held_half_width(double ball_radius) const;

 private:
  double radius_, front_, front_half_, bar_, bar_half_;
  bool mouth_;  // the bar lies behind the front
};

}  // namespace tiki::sim
