// The shot search and the running points as pure maps over independent items, as dpps_steps.hpp
// does for the pass search: a ray's margin, a grid point's score. The CPU path (shot_search.cpp,
// running_points.cpp) runs these item functions in host loops, the CUDA backend one thread per item;
// the rest (the widest safe run, each zone's best) is host code shared by both (shot_run_host.hpp).
//
// C++17 and model/ only (nvcc compiles it); physics only through model/'s functions, scoring
// through scoring_hd.hpp.
#pragma once

#include <cmath>

#include "../dpps_constants.hpp"
#include "../scoring_hd.hpp"
#include "tiki/model/robot_motion.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search::shot_run {

using model::Vec2;

using dpps::kNever;

struct Opponent {
  Vec2 pos, vel;  // m, m/s
  bool keeper;    // may enter the defense areas; not a guard of the shot's lanes
};

struct OppPositions {
  const Opponent* o;
  TIKI_HD Vec2 operator()(int i) const { return o[i].pos; }
};

TIKI_HD inline model::Interceptor interceptor(const model::RobotParams& params, const Opponent& o) {
  model::Interceptor r;
  r.params = params;
  r.pos = o.pos;
  r.vel = o.vel;
  r.keeper = o.keeper;
  return r;
}

// ---- shot search: an item per ray ----

// Everything a shot search reads; opps in host or device memory, as the runner needs.
struct ShotScene {
  Vec2 origin;
  double kick_speed;  // m/s, flat
  model::BallParams ball;
  model::RobotParams their;
  model::Field field;
  int rays;   // across the whole mouth, at least 1
  int first;  // the items are rays first .. first + count - 1 (a shard's block)
  int count;
  const Opponent* opps;
  int n_opps;
};

// Ray i's end on their goal line: rays end a ball radius inside the posts, so a ball on them is in.
TIKI_HD inline Vec2 shot_target(const ShotScene& sc, int i) {
  const double x = sc.field.half_length();
  const double half = 0.5 * sc.field.goal_width - sc.ball.radius;
  const double y = sc.rays > 1 ? -half + 2 * half * i / (sc.rays - 1) : 0.0;
  return {x, y};
}

// Item i, ray first + i: first opponent minus the ball over the line (s); -kNever when the ball
// stops short, kNever when nobody gets there.
TIKI_HD inline double shot_ray_item(const ShotScene& sc, int i) {
  const Vec2 d = shot_target(sc, sc.first + i) - sc.origin;
  const model::FlatBall ball = model::FlatBall::kick(sc.ball, sc.origin, sc.kick_speed, d.angle());
  // The whole ball over the line: its centre a radius beyond it.
  const double t_goal = ball.time_at_distance(d.norm() + sc.ball.radius);
  if (t_goal >= kNever) return -kNever;
  model::SbipLimitsT<double> lim;
  lim.field = sc.field;
  lim.respect_field = false;  // the search ends at the goal line anyway
  lim.t_max = t_goal;
  double first = kNever;
  for (int k = 0; k < sc.n_opps; ++k) {
    const auto res = model::sbip(ball, sc.ball, interceptor(sc.their, sc.opps[k]), lim);
    if (res.found) first = model::min_of(first, res.t);
  }
  return first >= kNever ? kNever : first - t_goal;
}

// ---- running points: an item per grid point of every zone ----

struct RunWeights {  // as tiki::gpu_search::RunWeights
  double goal_distance, ball_distance, shot_angle, guard_time, pass_danger;
};

struct ZoneGrid {
  Vec2 min;    // m, the first grid point
  int nx, ny;  // x fastest
  int first;   // the zone's first item among all zones' points
};

struct RunScene {
  Vec2 ball;
  model::BallParams ball_params;
  model::RobotParams their;
  model::Field field;
  double step;                     // m
  double preferred_ball_distance;  // m
  double pass_speed;               // m/s
  RunWeights weights;
  const Opponent* opps;
  int n_opps;
  const ZoneGrid* zones;
  int n_zones;
  int points;  // over every zone
};

// Where the lane from p to a post enters their defense area (the post itself when it does not).
TIKI_HD inline Vec2 lane_point(const model::Field& f, Vec2 p, Vec2 post) {
  const Vec2 d = post - p;
  const double len = d.norm();
  double s0 = 0, s1 = 0;
  if (len > 0 && f.their_defense_area().clip(p, d / len, len, s0, s1) && s0 > 0) return p + d * (s0 / len);
  return post;
}

// The score of running to p (higher is better).
TIKI_HD inline double run_point_score(const RunScene& sc, Vec2 p) {
  const model::Field& f = sc.field;
  const double diag = std::hypot(f.length, f.width);
  const RunWeights& w = sc.weights;
  double score = 0;
  score -= w.goal_distance * (f.their_goal() - p).norm() / diag;
  score -= w.ball_distance * std::fabs((p - sc.ball).norm() - sc.preferred_ball_distance) / diag;
  score += w.shot_angle *
           scoring::open_goal_angle(f, p, OppPositions{sc.opps}, sc.n_opps, sc.their.radius + sc.ball_params.radius) /
           scoring::kPi;
  // How long their defenders (not the keeper) need to close the shot's lanes.
  const Vec2 P = lane_point(f, p, f.post(true, true)), Q = lane_point(f, p, f.post(true, false));
  double guard = 2.0;
  for (int k = 0; k < sc.n_opps; ++k) {
    const Opponent& o = sc.opps[k];
    if (o.keeper) continue;
    const double tp = model::time_to_reach(sc.their, o.pos, o.vel, P);
    const double tq = model::time_to_reach(sc.their, o.pos, o.vel, Q);
    guard = model::min_of(guard, model::min_of(tp, tq));
  }
  score += w.guard_time * guard;
  // A pass there: does an opponent get it before it arrives?
  const Vec2 d = p - sc.ball;
  const model::FlatBall ball = model::FlatBall::kick(sc.ball_params, sc.ball, sc.pass_speed, d.angle());
  const double t_arrive = ball.time_at_distance(d.norm());
  model::SbipLimitsT<double> lim;
  lim.field = f;
  lim.t_max = t_arrive >= kNever ? 10.0 : t_arrive;
  bool danger = t_arrive >= kNever;
  for (int k = 0; k < sc.n_opps && !danger; ++k)
    danger = model::sbip(ball, sc.ball_params, interceptor(sc.their, sc.opps[k]), lim).found;
  if (danger) score -= w.pass_danger;
  return score;
}

TIKI_HD inline Vec2 run_point(const RunScene& sc, const ZoneGrid& z, int k) {
  return {z.min.x + (k % z.nx) * sc.step, z.min.y + (k / z.nx) * sc.step};
}

// Point k (x fastest) of zone z.
TIKI_HD inline double run_point_item(const RunScene& sc, int z, int k) {
  return run_point_score(sc, run_point(sc, sc.zones[z], k));
}

// Item i of all zones' points, zone after zone (few zones: a linear scan).
TIKI_HD inline double run_item(const RunScene& sc, int i) {
  int z = 0;
  while (z + 1 < sc.n_zones && i >= sc.zones[z + 1].first) ++z;
  return run_point_item(sc, z, i - sc.zones[z].first);
}

}  // namespace tiki::gpu_search::shot_run
