#include "tiki/gpu_search/running_points.hpp"

#include <cmath>
#include <numbers>

#include "tiki/model/robot_motion.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search {

namespace {

// Where the lane from p to a post enters their defense area (the post itself when it does not).
Vec2 lane_point(const model::Field& f, Vec2 p, Vec2 post) {
  const Vec2 d = post - p;
  const double len = d.norm();
  double s0 = 0, s1 = 0;
  if (len > 0 && f.their_defense_area().clip(p, d / len, len, s0, s1) && s0 > 0) return p + d * (s0 / len);
  return post;
}

}  // namespace

double run_score(const RunInput& in, Vec2 p) {
  const model::Field& f = in.field;
  const double diag = std::hypot(f.length, f.width);
  const RunWeights& w = in.weights;
  double score = 0;
  score -= w.goal_distance * (f.their_goal() - p).norm() / diag;
  score -= w.ball_distance * std::abs((p - in.ball).norm() - in.preferred_ball_distance) / diag;
  score += w.shot_angle * open_goal_angle(f, p, in.theirs, in.their_params.radius + in.ball_params.radius) /
           std::numbers::pi;
  // How long their defenders (not the keeper) need to close the shot's lanes.
  const Vec2 P = lane_point(f, p, f.post(true, true)), Q = lane_point(f, p, f.post(true, false));
  double guard = 2.0;
  for (const auto& o : in.theirs) {
    if (o.keeper) continue;
    const double tp = model::time_to_reach(in.their_params, o.pos, o.vel, P);
    const double tq = model::time_to_reach(in.their_params, o.pos, o.vel, Q);
    guard = std::min(guard, std::min(tp, tq));
  }
  score += w.guard_time * guard;
  // A pass there: does an opponent get it before it arrives?
  const Vec2 d = p - in.ball;
  const auto ball = model::FlatBall::kick(in.ball_params, in.ball, in.pass_speed, d.angle());
  const double t_arrive = ball.time_at_distance(d.norm());
  model::SbipLimitsT<double> lim;
  lim.field = f;
  lim.t_max = t_arrive >= model::never<double>() ? 10.0 : t_arrive;
  bool danger = t_arrive >= model::never<double>();
  for (const auto& o : in.theirs) {
    if (danger) break;
    model::Interceptor r;
    r.params = in.their_params;
    r.pos = o.pos;
    r.vel = o.vel;
    r.keeper = o.keeper;
    danger = model::sbip(ball, in.ball_params, r, lim).found;
  }
  if (danger) score -= w.pass_danger;
  return score;
}

std::vector<RunZone> running_points(const RunInput& in) {
  std::vector<RunZone> out;
  for (const auto& z : in.zones) {
    RunZone rz;
    rz.nx = std::max(1, static_cast<int>(std::floor((z.max.x - z.min.x) / in.step)) + 1);
    rz.ny = std::max(1, static_cast<int>(std::floor((z.max.y - z.min.y) / in.step)) + 1);
    rz.scores.resize(static_cast<std::size_t>(rz.nx) * static_cast<std::size_t>(rz.ny));
    for (int j = 0; j < rz.ny; ++j) {
      for (int i = 0; i < rz.nx; ++i) {
        const Vec2 p{z.min.x + i * in.step, z.min.y + j * in.step};
        const double s = run_score(in, p);
        rz.scores[static_cast<std::size_t>(j * rz.nx + i)] = static_cast<float>(s);
        if (s > rz.best_score) rz.best_score = s, rz.best = p;
      }
    }
    out.push_back(std::move(rz));
  }
  return out;
}

}  // namespace tiki::gpu_search
