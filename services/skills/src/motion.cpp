#include "tiki/skills/motion.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/vec.hpp"

namespace tiki::skills {

using model::Vec2;

tiki_msg_RobotCommand Motion::stop(std::uint8_t id, double now) {
  tiki_msg_RobotCommand c{};
  c.robot_id = id;
  c.t_issued = now;
  c.kick_kind = tiki_msg_KICK_NONE;
  return c;
}

tiki_msg_RobotCommand Motion::command(const tiki_msg_RobotState& robot,
                                      const tiki_msg_RobotIntent& intent,
                                      const tiki_msg_BallState& ball, double now, double dt) {
  tiki_msg_RobotCommand c = stop(robot.id, now);
  Vec2& last = last_vel_[robot.id % model::kMaxRobotsPerTeam];
  const bool moving = intent.kind == tiki_msg_INTENT_GO_TO || intent.kind == tiki_msg_INTENT_GET_BALL ||
                      intent.kind == tiki_msg_INTENT_RECEIVE || intent.kind == tiki_msg_INTENT_KEEP_GOAL ||
                      intent.kind == tiki_msg_INTENT_KICK;
  if (!moving || now - intent.t_issued > limits_.intent_timeout) {
    last = {};
    return c;
  }
  const Vec2 pos = vec(robot.pos);
  const Vec2 b = vec(ball.pos);
  Vec2 target = vec(intent.target);
  if (intent.kind == tiki_msg_INTENT_GET_BALL || intent.kind == tiki_msg_INTENT_KICK) {
    // Stop with the front just short of the ball, on the robot's side of it.
    const double reach = limits_.robot.radius + limits_.ball.radius + limits_.ball_gap;
    const Vec2 from_ball = (pos - b).unit();
    target = b + (from_ball.norm2() > 0 ? from_ball : Vec2{-1, 0}) * reach;
  }
  const double top = limits_.robot.max_speed;
  const double vmax = intent.max_speed > 0 ? std::min(intent.max_speed, top) : top;
  const Vec2 to = target - pos;
  const double d = to.norm();
  // Fast enough to be there soon, slow enough to brake in time.
  double speed = 0;
  if (d > limits_.position_tolerance) {
    speed = std::min({vmax, std::sqrt(2 * limits_.robot.max_brake * d), 4.0 * d + 0.05});
  }
  Vec2 want = to.unit() * speed;
  const Vec2 dv = want - last;
  const double max_dv = limits_.robot.max_accel * std::clamp(dt, 0.0, 0.1);
  if (dv.norm() > max_dv && dv.norm() > 0 && (want.norm() > last.norm())) {
    want = last + dv.unit() * max_dv;  // accelerate within limits; braking is never held back
  }
  last = want;

  double heading = intent.face_target ? intent.target_orientation : (b - pos).angle();
  if (!intent.face_target && (b - pos).norm() < 1e-3) heading = robot.orientation;
  const double err = model::wrap_angle(heading - robot.orientation);
  const double w = std::clamp(limits_.angle_gain * err, -limits_.max_angular, limits_.max_angular);

  // Field frame -> robot frame (x forward, y left).
  const Vec2 local = want.rotated(-robot.orientation);
  c.vel_forward = local.x;
  c.vel_left = local.y;
  c.vel_angular = w;
  c.dribbler = std::clamp(intent.dribbler, 0.0, 1.0);
  if (intent.kind == tiki_msg_INTENT_KICK) {
    c.kick_kind = intent.kick_kind;
    c.kick_speed = std::clamp(intent.kick_speed, 0.0, limits_.ball.max_speed);
  }
  return c;
}

}  // namespace tiki::skills
