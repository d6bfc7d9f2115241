#include "tiki/skills/planner.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/model/robot_motion.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {

constexpr double kViaReached = 0.25;  // m: an intermediate point this close is passed
constexpr double kStickBonus = 0.15;  // s: the last frame's point wins unless beaten by more
constexpr double kArrived = 0.05;     // m/s: slower than this at the target: there
// The fan of intermediate points: angles (rad) off the direction to the target, each to both
// sides, at these distances (m) from the robot.
constexpr double kFanAngles[] = {0.35, 0.7, 1.1, 1.6};
constexpr double kFanDistances[] = {0.6, 1.2, 2.0};
// Beside the first robot the direct way hits: this much beyond its keep-off, to both sides.
constexpr double kBeside[] = {0.1, 0.35};

constexpr double kSlack = 0.01;    // m a rolled-out way may graze what it keeps off
constexpr double kTracking = 0.05; // m inside an area's keep-off a start still counts as outside
                                   // (tracking along its edge), the way then kept from going deeper

bool outside(const model::RectT<double>& r, Vec2 p, double slack) { return !r.grown(-slack).contains(p); }
// m p lies inside r (0 outside).
double depth(const model::RectT<double>& r, Vec2 p) {
  if (!r.contains(p)) return 0;
  return std::min({p.x - r.min.x, r.max.x - p.x, p.y - r.min.y, r.max.y - p.y});
}

}  // namespace

double approach_speed(Vec2 p, Vec2 way, Vec2 target, const Keepout& k, double vmax, const Settings& s) {
  const double to_way = model::distance(p, way);
  const double rest = to_way + model::distance(way, target);
  if (rest <= s.position_tolerance) return 0;
  const double turn = turn_speed(p, way, target, k, s.robot.max_accel);
  const double at_turn = std::isfinite(turn) ? std::sqrt(turn * turn + 2 * s.robot.max_brake * to_way) : vmax;
  return std::min({vmax, std::sqrt(2 * s.robot.max_brake * rest), 4.0 * rest + 0.05, at_turn});
}

void Planner::predict(const PlanRequest& r, const Obstacles& obs) {
  const double h = s_.plan_step;
  steps_ = std::clamp(static_cast<int>(s_.plan_horizon / h + 0.5), 1, PlannedPath::kMaxSteps - 1);
  now_ = obs.now();
  near_n_ = 0;
  if (!r.robots) return;
  const double reach = 2 * s_.robot.radius + s_.robot_margin + s_.speed_margin * 2 * s_.robot.max_speed;
  for (const Mover& m : obs.all()) {
    if ((m.ours && m.id == r.id) || near_n_ >= static_cast<int>(near_.size())) continue;
    // Out of reach within the horizon, whatever either does: no obstacle.
    const double far = model::distance(r.pos, m.pos) - (r.vmax + std::max(m.vel.norm(), s_.robot.max_speed)) * s_.plan_horizon;
    if (far > reach) continue;
    Near& n = near_[near_n_++];
    n.vel = m.vel;
    n.keep_now = model::distance(r.pos, m.pos) - 0.01;
    for (int i = 0; i <= steps_; ++i) n.at[i] = m.at(i * h, now_);
  }
}

Planner::Rollout Planner::roll(const PlanRequest& r, const std::optional<Vec2>& via, PlannedPath* record,
                               const Rollout* beat) const {
  const Keepout& k = r.keepout;
  const double h = s_.plan_step;
  const double body = 2 * s_.robot.radius;
  // What the start already breaks (tracking error, a target beside a robot) is no reason to
  // refuse a way: the areas and the circle count only when the start is outside them, and a
  // robot's keep-off shrinks to how close we already are and how close the target lies.
  const auto theirs = their_area_for_centre(k), ours = our_area_for_centre(k);
  const auto floor = k.field.playing_area().grown(k.field.boundary - k.robot_radius);
  const double in_theirs = depth(theirs, r.pos), in_ours = depth(ours, r.pos);
  const bool check_theirs = in_theirs < kTracking, check_ours = k.our_area && in_ours < kTracking;
  const bool check_ball = k.ball_radius > 0 && model::distance(r.pos, k.ball) >= k.ball_radius;
  const double hit_bound = beat != nullptr ? beat->hit : -1;
  const double arrive_bound = beat != nullptr && beat->hit > 1e8 ? beat->arrive : 1e9;

  Rollout out;
  Vec2 p = r.pos, v = r.vel;
  bool passed = !via.has_value();
  if (record != nullptr) {
    record->t0 = now_;
    record->step = h;
    record->n = 1;
    record->pos[0] = p;
  }
  for (int i = 1; i <= steps_; ++i) {
    if (!passed && (model::distance(p, *via) < kViaReached || (*via - p).dot(*via - r.pos) <= 0)) passed = true;
    const Vec2 way = passed ? next_waypoint(p, r.target, k) : *via;
    const Vec2 want = (way - p).unit() * approach_speed(p, way, r.target, k, r.vmax, s_);
    const Vec2 dv = want - v;
    const double most = (want.norm() > v.norm() ? s_.robot.max_accel : s_.robot.max_brake) * h;
    const Vec2 v1 = dv.norm() > most ? v + dv.unit() * most : want;
    p += (v + v1) * (0.5 * h);
    v = v1;
    const double t = i * h;
    if (record != nullptr) record->pos[record->n++] = p;

    if (!passed) {
      if ((check_theirs && !outside(theirs, p, in_theirs + kSlack)) || (check_ours && !outside(ours, p, in_ours + kSlack)) ||
          (check_ball && model::distance(p, k.ball) < k.ball_radius - kSlack) || !floor.contains(p)) {
        out.legal = false;
        return out;
      }
    }
    if (out.hit > 1e8) {
      for (int j = 0; j < near_n_; ++j) {
        const Near& m = near_[j];
        const Vec2 q = m.at[i];
        const double d2 = (p - q).norm2();
        if (d2 > (body + 1.0) * (body + 1.0)) continue;
        const double keep = std::min({body + s_.robot_margin + s_.speed_margin * (v - m.vel).norm(),
                                      m.keep_now, model::distance(r.target, q)});
        if (d2 < keep * keep) {
          out.hit = t;
          out.hit_at = q;
          out.hit_from = p;
          break;
        }
      }
      if (out.hit <= hit_bound && record == nullptr) return out;  // no better than the best so far
    }
    if (passed && model::distance(p, r.target) < s_.position_tolerance && v.norm() < kArrived) {
      out.arrive = t;
      return out;
    }
    if (out.hit > 1e8 && t > arrive_bound && record == nullptr) return out;  // arrives later
  }
  // Past the horizon: the time-optimal rest of the way (model/), straight.
  out.arrive = s_.plan_horizon + model::Trajectory2D<double>::make(s_.robot, p, v, r.target).duration();
  return out;
}

PlanResult Planner::plan(const PlanRequest& r, const Obstacles& obs, PlannedPath& out) {
  std::optional<Vec2>& last = via_[r.id % model::kMaxRobotsPerTeam];
  if (last && model::distance(r.pos, *last) < kViaReached) last.reset();
  predict(r, obs);
  PlanResult res;
  const Rollout direct = roll(r, std::nullopt, nullptr, nullptr);
  res.candidates = 1;
  std::optional<Vec2> best;
  Rollout best_roll = direct;
  if (direct.hit < 1e8) {
    const Vec2 to = r.target - r.pos;
    const Vec2 dir = to.norm() > 1e-6 ? to.unit() : Vec2{1, 0};
    const Vec2 side{-dir.y, dir.x};
    std::array<Vec2, 64> points;
    int n = 0;
    if (last) points[n++] = *last;
    const double keep = 2 * s_.robot.radius + s_.robot_margin;
    const Vec2 hit_dir = direct.hit_at - direct.hit_from;
    const Vec2 across = hit_dir.norm() > 1e-6 ? Vec2{-hit_dir.unit().y, hit_dir.unit().x} : side;
    for (const double extra : kBeside) {
      for (const double sgn : {1.0, -1.0}) points[n++] = direct.hit_at + across * (sgn * (keep + extra));
    }
    for (const double a : kFanAngles) {
      for (const double dist : kFanDistances) {
        for (const double sgn : {1.0, -1.0}) points[n++] = r.pos + dir.rotated(sgn * a) * dist;
      }
    }
    // Scored: clear ones by arrival, else by how late they hit.
    auto score = [](const Rollout& ro) { return ro.hit < 1e8 ? 1e6 - ro.hit : ro.arrive; };
    double best_score = score(direct);
    for (int i = 0; i < n; ++i) {
      const Vec2 via = legal_target(points[i], r.keepout);
      if (model::distance(via, r.pos) < kViaReached) continue;
      const Rollout ro = roll(r, via, nullptr, &best_roll);
      ++res.candidates;
      if (!ro.legal) continue;
      const double sc = score(ro) - (last && i == 0 ? kStickBonus : 0.0);
      if (sc < best_score) {
        best_score = sc;
        best = via;
        best_roll = ro;
      }
    }
  }
  last = best;
  roll(r, best, &out, nullptr);
  ++res.candidates;
  res.clear = best_roll.hit > 1e8;
  res.first_hit = res.clear ? s_.plan_horizon : best_roll.hit;
  res.way = best ? *best : next_waypoint(r.pos, r.target, r.keepout);
  return res;
}

}  // namespace tiki::skills
