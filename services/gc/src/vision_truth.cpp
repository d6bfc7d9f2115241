#include "tiki/gc/vision_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tiki/common/seq.hpp"

namespace tiki::gc {

namespace {

worldmodel::Settings world_settings(const Physics& p) {
  worldmodel::Settings s;
  // Blue as "ours", never told a side: the world stays in league coordinates (not flipped).
  s.our_color = tiki_msg_TEAM_BLUE;
  s.default_defend_positive_x = false;
  s.measure_latency = false;  // no commands of ours to read the delay from
  s.set_physics(p);
  return s;
}

// The team and id of a world state's last_touched_by (our id, -(their id + 1), -100 unknown).
void toucher(int by, Team& team, int& id) {
  if (by >= 0) {
    team = Team::Blue;
    id = by;
  } else if (by > -100) {
    team = Team::Yellow;
    id = -by - 1;
  }
}

}  // namespace

VisionTruth::VisionTruth(const Physics& physics, BadInput& bad)
    : physics_(physics), decoder_(bad), world_(world_settings(physics)) {}

std::optional<Truth> VisionTruth::add(std::span<const std::uint8_t> packet, double t, const std::string& sender) {
  auto d = decoder_.decode(packet, t, sender);
  if (d.geometry) {
    world_.set_geometry(**d.geometry);
    field_ = field_from(**d.geometry);
  }
  if (!d.frame || !world_.add_frame(**d.frame)) return std::nullopt;
  auto w = world_.build(t);
  return truth_of(*w);
}

Truth VisionTruth::truth_of(const tiki_msg_WorldState& w) {
  Truth truth;
  truth.t_sim = w.t_state;
  truth.ball = {w.ball.pos.x, w.ball.pos.y};
  truth.ball_z = w.ball.z;
  truth.ball_vel = {w.ball.vel.x, w.ball.vel.y};
  truth.ball_vz = w.ball.vz;
  // A ball on the ground stays inside the walls at the field's boundary: the filter's prediction
  // runs on through a wall until the cameras see the bounce.
  if (truth.ball_z < kOnGround) {
    const double r = world_.ball_params().radius;
    const double hx = field_.half_length() + field_.boundary - r, hy = field_.half_width() + field_.boundary - r;
    if (std::abs(truth.ball.x) > hx) truth.ball.x = std::copysign(hx, truth.ball.x), truth.ball_vel.x = 0;
    if (std::abs(truth.ball.y) > hy) truth.ball.y = std::copysign(hy, truth.ball.y), truth.ball_vel.y = 0;
  }
  for (const auto& r : view(w.ours)) truth.robots.push_back({Team::Blue, r.id, {r.pos.x, r.pos.y}, {r.vel.x, r.vel.y}});
  for (const auto& r : view(w.theirs)) truth.robots.push_back({Team::Yellow, r.id, {r.pos.x, r.pos.y}, {r.vel.x, r.vel.y}});

  if (world_.kicks() > detected_) {
    detected_ = world_.kicks();
    Pending k{w.t_state, Team::Unknown, -1, ball_speed_, truth.ball};
    toucher(w.ball.last_touched_by, k.team, k.id);
    // The kicker beside the ball, or the ball jumped (put elsewhere, a false detection taken) and
    // the robot that stood by where it was is no kicker.
    const auto kicker = std::find_if(truth.robots.begin(), truth.robots.end(),
                                     [&](const TruthRobot& r) { return r.team == k.team && r.id == k.id; });
    if (kicker != truth.robots.end() && model::distance(kicker->pos, truth.ball) <= kNearKick) pending_ = k;
  }
  ball_speed_ = truth.ball_vel.norm();
  if (pending_ && w.t_state - pending_->t >= kConfirmS) {
    const Pending k = *pending_;
    pending_.reset();
    // Its speed from where the ball went since, not the filter's velocity just after a kick.
    const double speed = model::distance(truth.ball, k.pos) / std::max(w.t_state - k.t, 1e-3);
    for (const auto& r : truth.robots) {
      if (r.team != k.team || r.id != k.id) continue;
      const bool kicked = model::distance(r.pos, truth.ball) >= kLeftKicker &&
                          ball_speed_ >= r.vel.norm() + kOutrunsKicker && ball_speed_ > k.speed_before &&
                          speed <= kNoKickFaster;
      if (!kicked) continue;
      ++kicks_;
      last_kick_speed_ = speed;
      last_kick_team_ = last_touch_team_ = k.team;
      last_kick_id_ = last_touch_id_ = k.id;
    }
  }
  if (!pending_) {
    // The robot whose body the ball touches, the nearest when several do.
    double nearest = std::numeric_limits<double>::infinity();
    for (auto& r : truth.robots) {
      const double body = r.team == Team::Blue ? physics_.ours.radius : physics_.theirs.radius;
      const double d = model::distance(r.pos, truth.ball);
      r.ball_contact = d <= body + world_.ball_params().radius + kTouchGap;
      if (r.ball_contact && d < nearest) {
        nearest = d;
        last_touch_team_ = r.team;
        last_touch_id_ = r.id;
      }
    }
  }
  truth.kicks = static_cast<std::uint32_t>(kicks_);
  truth.last_kick_team = last_kick_team_;
  truth.last_kick_id = last_kick_id_;
  truth.last_kick_speed = last_kick_speed_;
  truth.last_touch_team = last_touch_team_;
  truth.last_touch_id = last_touch_id_;
  return truth;
}

}  // namespace tiki::gc
