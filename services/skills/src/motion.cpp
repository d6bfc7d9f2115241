#include "tiki/skills/motion.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/vec.hpp"
#include "tiki/model/robot_motion.hpp"
#include "tiki/skills/crash.hpp"
#include "tiki/skills/path.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
// Of max_accel counted on to stop before an area: turning away from it while keeping its speed,
// a robot changes its velocity only as fast as it accelerates.
constexpr double kAreaBrakeShare = 0.5;

// The last leg (the way is the target): model/'s time-optimal trajectory from the robot's velocity
// to rest on the target, planned in the leg's own frame (from rest a single axis: a straight line)
// and re-planned every frame from where the robot is; the command is its velocity at the end of
// this frame (feed-forward), the re-planning from the seen pose the feedback.
Vec2 leg_velocity(Vec2 pos, Vec2 vel, Vec2 target, double vmax, double dt, const Settings& s) {
  const Vec2 to = target - pos;
  const double d = to.norm();
  if (d <= s.position_tolerance && vel.norm() < s.robot.max_brake * dt) return {};
  const double angle = d > 1e-9 ? std::atan2(to.y, to.x) : 0.0;
  model::RobotParams r = s.robot;
  r.max_speed = vmax;
  const auto tr = model::Trajectory2D<double>::make(r, {0, 0}, vel.rotated(-angle), {d, 0});
  return tr.velocity(dt).rotated(angle);
}

// Kept to a line (a catch giving way along the ball's path): along it the line's own speed, across
// it straight onto it, as fast as the robot can brake to the line (an axis of its own: a 2-D
// trajectory would slow the crossing to end with the long move along the line).
Vec2 line_velocity(Vec2 pos, Vec2 target, Vec2 line, Vec2 target_vel, double vmax, const Settings& s) {
  constexpr double kGain = 10.0;  // 1/s near the line
  const Vec2 across{-line.y, line.x};
  const double e = (target - pos).dot(across);
  const double speed = std::min({vmax, std::sqrt(2 * s.robot.max_brake * std::fabs(e)), kGain * std::fabs(e)});
  return line * target_vel.dot(line) + across * std::copysign(speed, e);
}
}  // namespace

tiki_msg_RobotCommand Motion::stop(std::uint8_t id, double now) {
  tiki_msg_RobotCommand c{};
  c.robot_id = id;
  c.t_issued = now;
  c.kick_kind = tiki_msg_KICK_NONE;
  return c;
}

void Motion::see(const tiki_msg_WorldState& world, double now) {
  obstacles_.see(world, now, paths_);
  ahead_ = s_.command_latency + std::clamp(now - world.t_state, 0.0, s_.world_timeout);
}

tiki_msg_RobotCommand Motion::drive(const tiki_msg_RobotState& robot, const Drive& d, Vec2 ball,
                                    const model::Field& field, double now, double dt) {
  tiki_msg_RobotCommand c = stop(robot.id, now);
  Vec2& last = last_vel_[robot.id % model::kMaxRobotsPerTeam];
  Keepout k;
  k.field = field;
  k.ball = ball;
  k.ball_radius = d.keep_off;
  k.robot_radius = s_.robot.radius;
  k.their_margin = s_.defense_margin;
  k.our_area = !d.keeper;
  const std::size_t slot = robot.id % model::kMaxRobotsPerTeam;
  const Vec2 pos = vec(robot.pos) + last * ahead_;  // where this command finds the robot
  const double orientation = robot.orientation + last_turn_[slot] * ahead_;
  const Vec2 target = legal_target(d.target, k);
  const double top = s_.robot.max_speed;
  const double vmax = d.max_speed > 0 ? std::min(d.max_speed, top) : top;

  PlanRequest req;
  req.id = robot.id;
  req.pos = pos;
  req.vel = vec(robot.vel);
  if (!std::isfinite(req.vel.x) || !std::isfinite(req.vel.y)) req.vel = last;
  req.target = target;
  req.vmax = vmax;
  req.robots = !d.at_ball;
  req.keepout = k;
  plans_[slot] = planner_.plan(req, obstacles_, paths_[slot]);
  const Vec2 way = plans_[slot].way;
  const double frame = std::clamp(dt, 0.005, 0.1);
  const bool direct = model::distance(way, target) < 1e-6;
  Vec2 want = direct && d.line.norm() > 0 ? line_velocity(pos, target, d.line, d.target_vel, vmax, s_)
              : direct ? leg_velocity(pos, last - d.target_vel, target, vmax, frame, s_) + d.target_vel
                       : (way - pos).unit() * approach_speed(pos, way, target, k, vmax, s_) + d.target_vel;
  if (want.norm() > vmax) want = want.unit() * vmax;
  const Vec2 dv = want - last;
  const double max_dv = s_.robot.max_accel * std::clamp(dt, 0.0, 0.1);
  if (dv.norm() > max_dv && want.norm() > last.norm()) {
    if (d.line.norm() > 0) {
      // Kept to a line (a catch): getting onto it comes first, what is left goes along it (the
      // ball must meet the bar, not the hull beside it).
      const Vec2 across = dv - d.line * dv.dot(d.line);
      const Vec2 lat = across.norm() > max_dv ? across.unit() * max_dv : across;
      const double rest = std::sqrt(std::max(0.0, max_dv * max_dv - lat.dot(lat)));
      want = last + lat + d.line * std::clamp(dv.dot(d.line), -rest, rest);
    } else {
      want = last + dv.unit() * max_dv;  // accelerate within limits; braking is never held back
    }
  }
  want = area_limit(pos, want, target, k, kAreaBrakeShare * s_.robot.max_accel);
  const Vec2 free = want;
  want = crash_limit(robot.id, pos, want, vmax, d.at_ball, obstacles_, s_);
  if (d.line.norm() > 0) want = d.line * want.dot(d.line) + (free - d.line * free.dot(d.line));
  last = want;

  const double err = model::wrap_angle(d.heading - orientation);
  const Vec2 local = want.rotated(-orientation);  // field frame -> robot frame
  c.vel_forward = local.x;
  c.vel_left = local.y;
  const double turn = d.max_turn > 0 ? std::min(d.max_turn, s_.max_angular) : s_.max_angular;
  c.vel_angular = std::clamp(s_.angle_gain * err, -turn, turn);
  last_turn_[slot] = c.vel_angular;
  c.dribbler = std::clamp(d.dribbler, 0.0, 1.0);
  if (d.kick_speed > 0) {
    c.kick_kind = d.kick == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
    c.kick_speed = std::min(d.kick_speed, s_.ball.max_speed);
  }
  return c;
}

}  // namespace tiki::skills
