// Keeping off what a robot must not enter on its way: a circle around the ball and the defense
// areas (theirs always, with the rules' margin; ours for all but the keeper). Re-planned every
// frame: the robot heads for the next waypoint, which slides along a circle's tangent or to a
// rectangle's corner, so the straight legs never cut into either.
#pragma once

#include "tiki/model/field.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::skills {

struct Keepout {
  model::Field field;
  model::Vec2 ball;
  double ball_radius = 0;    // m, robot centre to ball centre; 0: the ball may be touched
  double robot_radius = 0.09;
  double their_margin = 0.2; // m between the robot's body and their defense area
  bool our_area = true;      // false for the keeper
  double lookahead = 0.3;    // m a waypoint lies past a tangent point (no braking there)
};

// The nearest point to t that the robot may stand on (outside the areas and the circle, on the
// floor).
model::Vec2 legal_target(model::Vec2 t, const Keepout& k);
// Where to head for now, from p towards t (t itself when the way is clear).
model::Vec2 next_waypoint(model::Vec2 p, model::Vec2 t, const Keepout& k);
// The most speed a robot heading from p for the waypoint `way` may have there and still turn
// onto the next leg (towards t) within the room left beside an area's corner, turning with
// `accel` (m/s^2); unlimited when `way` is t.
double turn_speed(model::Vec2 p, model::Vec2 way, model::Vec2 t, const Keepout& k, double accel);
// Velocity v of a robot at p limited towards each area it must stay out of to what it can still
// brake with `brake` (m/s^2) over the gap: however its waypoints change, it stops at an area's
// edge rather than run into it (an area farther than its target t is left alone: it stops at t
// first). Along an area it moves freely; inside one's keep-off (tracking error) it goes no deeper.
model::Vec2 area_limit(model::Vec2 p, model::Vec2 v, model::Vec2 t, const Keepout& k, double brake);
// The areas the robot centre must stay out of, grown by its radius (and margin).
model::RectT<double> our_area_for_centre(const Keepout& k);
model::RectT<double> their_area_for_centre(const Keepout& k);

}  // namespace tiki::skills
