// What every search refuses before it starts: numbers no world state or configuration can hold
// (a robot at NaN would intercept every pass; a NaN origin or zone sizes the tables from garbage).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "common.hpp"
#include "tiki/gpu_search/running_points.hpp"
#include "tiki/gpu_search/shot_search.hpp"

namespace tiki::gpu_search::detail {
namespace {

constexpr double kMaxCoord = 100.0;  // m: far beyond any field
constexpr double kMaxSpeed = 50.0;   // m/s: far beyond any robot
constexpr int kMaxGrid = 8192;       // directions, speeds or rays
constexpr double kMaxPoints = 4e6;   // running points over all zones

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("gpu_search: bad input: " + what); }

bool finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool on_field(Vec2 p) { return finite(p) && p.norm() <= kMaxCoord; }
bool kick(double v) { return std::isfinite(v) && v > 0 && v <= kMaxSpeed; }  // m/s

void check_robots(const std::vector<RobotState>& robots, const char* team) {
  if (robots.size() > static_cast<std::size_t>(model::kMaxRobotsPerTeam))
    bad(std::string("more than 16 robots of ") + team + " (" + std::to_string(robots.size()) + ")");
  for (const RobotState& r : robots) {
    const std::string who = std::string(team) + " robot " + std::to_string(r.id);
    if (!on_field(r.pos)) bad(who + ": position off any field");
    if (!finite(r.vel) || r.vel.norm() > kMaxSpeed) bad(who + ": velocity not a robot's");
  }
}

void check_params(const model::RobotParams& p, const char* team) {
  const bool ok = std::isfinite(p.radius) && p.radius >= 0 && std::isfinite(p.height) && p.height > 0 &&
                  std::isfinite(p.max_speed) && p.max_speed > 0 && std::isfinite(p.max_accel) && p.max_accel > 0 &&
                  std::isfinite(p.max_brake) && p.max_brake > 0 && std::isfinite(p.reaction_time) &&
                  p.reaction_time >= 0 && std::isfinite(p.dribbler_reach) && p.dribbler_reach >= 0;
  if (!ok) bad(std::string("robot parameters of ") + team);
}

void check_ball(const model::BallParams& b) {
  const auto unit = [](double x) { return std::isfinite(x) && x >= 0 && x <= 1; };
  if (!(std::isfinite(b.radius) && b.radius > 0 && std::isfinite(b.acc_slide) && b.acc_slide > 0 &&
        std::isfinite(b.acc_roll) && b.acc_roll > 0 && unit(b.k_switch) && b.k_switch > 0 &&
        std::isfinite(b.max_speed) && b.max_speed > 0 && std::isfinite(b.gravity) && b.gravity > 0 &&
        unit(b.chip_damping_xy_first) && unit(b.chip_damping_xy_others) && unit(b.chip_damping_z) &&
        std::isfinite(b.chip_min_hop_height) && b.chip_min_hop_height >= 0))
    bad("ball parameters");
}

void check_field(const model::Field& f) {
  const auto size = [](double x) { return std::isfinite(x) && x > 0 && x <= kMaxCoord; };
  if (!(size(f.length) && size(f.width) && size(f.goal_width) && size(f.goal_depth) && size(f.defense_depth) &&
        size(f.defense_width) && std::isfinite(f.boundary) && f.boundary >= 0 && f.boundary <= kMaxCoord))
    bad("field dimensions");
}

}  // namespace

void check_input(const PassSearchInput& in) {
  if (!on_field(in.origin)) bad("kick origin off any field");
  check_robots(in.ours, "ours");
  check_robots(in.theirs, "theirs");
  check_params(in.our_params, "ours");
  check_params(in.their_params, "theirs");
  check_ball(in.ball);
  check_field(in.field);
  const Grid& g = in.grid;
  if (g.directions < 1 || g.directions > kMaxGrid || g.speeds < 1 || g.speeds > kMaxGrid)
    bad("grid of " + std::to_string(g.directions) + " directions x " + std::to_string(g.speeds) + " speeds");
  if (!(std::isfinite(g.dir_from) && std::isfinite(g.dir_span) && std::fabs(g.dir_span) <= 2 * std::numbers::pi))
    bad("grid directions");
  if (!(kick(g.speed_min) && kick(g.speed_max) && g.speed_max >= g.speed_min))
    bad("grid speeds");
  if (g.chip && !(g.chip_elevation > 0 && g.chip_elevation < std::numbers::pi / 2)) bad("chip elevation");
  if (!(std::isfinite(in.margin_threshold) && std::isfinite(in.margin_cap) && in.margin_cap >= 0 &&
        std::isfinite(in.t_max) && in.t_max > 0 && in.t_max <= 60))
    bad("margins or horizon");
  const Weights& w = in.weights;
  if (!(std::isfinite(w.time) && std::isfinite(w.shot_angle) && std::isfinite(w.goal_distance) &&
        std::isfinite(w.refraction) && std::isfinite(w.margin)))
    bad("weights");
}

void check_input(const ShotInput& in) {
  if (!on_field(in.origin)) bad("shot origin off any field");
  if (!kick(in.kick_speed)) bad("shot kick speed");
  check_robots(in.theirs, "theirs");
  check_params(in.their_params, "theirs");
  check_ball(in.ball);
  check_field(in.field);
  if (in.rays > kMaxGrid || !std::isfinite(in.margin_threshold)) bad("shot rays or margin");
  const int rays = std::max(1, in.rays);
  if (in.ray_first < 0 || in.ray_first >= rays || in.ray_count < -1 || in.ray_count == 0 ||
      (in.ray_count > 0 && in.ray_count > rays - in.ray_first))
    bad("shot ray block (ray_first, ray_count) outside the rays");
}

void check_input(const RunInput& in) {
  if (!on_field(in.ball)) bad("ball off any field");
  check_robots(in.theirs, "theirs");
  check_params(in.their_params, "theirs");
  check_ball(in.ball_params);
  check_field(in.field);
  if (!(std::isfinite(in.step) && in.step >= 0.01 && in.step <= 10)) bad("running points' step (0.01-10 m)");
  double points = 0;
  for (const auto& z : in.zones) {
    if (!on_field(z.min) || !on_field(z.max) || z.min.x > z.max.x || z.min.y > z.max.y) bad("a zone");
    points += (std::floor((z.max.x - z.min.x) / in.step) + 1) * (std::floor((z.max.y - z.min.y) / in.step) + 1);
  }
  if (points > kMaxPoints) bad("more than 4 million running points");
  const RunWeights& w = in.weights;
  if (!(std::isfinite(in.preferred_ball_distance) && kick(in.pass_speed) && std::isfinite(w.goal_distance) &&
        std::isfinite(w.ball_distance) && std::isfinite(w.shot_angle) && std::isfinite(w.guard_time) &&
        std::isfinite(w.pass_danger)))
    bad("running points' distances, pass speed or weights");
}

}  // namespace tiki::gpu_search::detail
