#include "tiki/worldmodel/tracks.hpp"

#include <cmath>

#include "tiki/model/ball_flat.hpp"

namespace tiki::worldmodel {

namespace {

bool outlier(double nis_x, double nis_y, double distance, const FilterSettings& s) {
  return std::sqrt(nis_x + nis_y) > s.gate_sigma && distance > s.gate_min;
}

}  // namespace

void RobotTrack::predict_to(double t_to, const FilterSettings& s) {
  const double dt = t_to - t;
  if (dt <= 0) return;
  x.predict(dt, s.robot_accel_noise);
  y.predict(dt, s.robot_accel_noise);
  th.predict(dt, s.robot_angular_noise);
  t = t_to;
}

bool RobotTrack::measure(Vec2 pos, double orientation, double t_meas, const FilterSettings& s) {
  if (!initialised) {
    x.reset(pos.x, 0, s.robot_sigma_pos, 1.0);
    y.reset(pos.y, 0, s.robot_sigma_pos, 1.0);
    th.reset(orientation, 0, s.robot_sigma_angle, 2.0);
    t = t_seen = t_meas;
    initialised = true;
    return true;
  }
  predict_to(t_meas, s);  // a slightly older frame from another camera updates without going back
  const double sp = s.robot_sigma_pos;
  const double d = std::hypot(x.innovation(pos.x), y.innovation(pos.y));
  if (outlier(x.nis(pos.x, sp), y.nis(pos.y, sp), d, s)) {
    if (++outliers < s.outliers_to_reset) return false;
    initialised = false;  // it really is elsewhere now (id swap, teleport): start again
    outliers = 0;
    return measure(pos, orientation, t_meas, s);
  }
  outliers = 0;
  x.update(pos.x, sp);
  y.update(pos.y, sp);
  th.update(orientation, s.robot_sigma_angle);
  t_seen = std::max(t_seen, t_meas);
  return true;
}

namespace {
// The ball's motion from the filter's state: FlatBall rolls when the switch speed is above its speed.
model::FlatBall motion(const BallTrack& b, const model::BallParams& ball) {
  return model::FlatBall::from_state(ball, b.pos(), b.vel(), b.sliding ? b.switch_speed : 1e9);
}
}  // namespace

Vec2 BallTrack::pos_at(double t_to, const model::BallParams& ball) const {
  if (flying_at(t_to)) return flight->position(t_to - t_flight0);
  return motion(*this, ball).position(t_to - t);
}

Vec2 BallTrack::vel_at(double t_to, const model::BallParams& ball) const {
  if (flying_at(t_to)) return flight->velocity(t_to - t_flight0);
  return motion(*this, ball).velocity(t_to - t);
}

void BallTrack::predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s) {
  const double dt = t_to - t;
  if (dt <= 0) return;
  const Vec2 p = pos_at(t_to, ball), v = vel_at(t_to, ball);
  // Covariance as for constant velocity; the mean follows the two-phase model.
  x.predict(dt, s.ball_accel_noise);
  y.predict(dt, s.ball_accel_noise);
  x.p = p.x;
  y.p = p.y;
  x.v = v.x;
  y.v = v.y;
  if (sliding && v.norm() <= switch_speed) sliding = false;
  t = t_to;
}

void BallTrack::hold(Vec2 at, double t_now) {
  flight.reset();
  x.reset(at.x, 0, 0.02, 0.1);
  y.reset(at.y, 0, 0.02, 0.1);
  sliding = false;
  t = t_now;
}

std::optional<Kick> BallTrack::measure(Vec2 z, double t_meas, double nearest_robot,
                                       const model::BallParams& ball, const FilterSettings& s) {
  const double sp = s.ball_sigma_pos;
  if (!initialised) {
    x.reset(z.x, 0, sp, 1.0);
    y.reset(z.y, 0, sp, 1.0);
    sliding = false;
    t = t_seen = t_meas;
    initialised = true;
    return std::nullopt;
  }
  if (flight) {
    if (flying_at(t_meas)) {  // in the air: the flight model holds; the detections were fitted
      t_seen = std::max(t_seen, t_meas);
      return std::nullopt;
    }
    // Landed and rolling: the ground filter takes over from the model's roll.
    const double tau = t_meas - t_flight0;
    const Vec2 p = flight->position(tau), v = flight->velocity(tau);
    x.reset(p.x, v.x, 0.01, 0.2);
    y.reset(p.y, v.y, 0.01, 0.2);
    sliding = false;
    t = t_meas;
    flight.reset();
  }
  const Vec2 before = pos();
  const double t_before = t;
  const double speed_before = vel().norm();
  predict_to(t_meas, ball, s);
  const double d = std::hypot(x.innovation(z.x), y.innovation(z.y));
  // A kick: near a robot, the ball suddenly much faster than it was, beyond the noise.
  const double dt = t_meas - t_before;
  const Vec2 v_kick = dt > 1e-4 ? (z - before) / dt : Vec2{};
  if (nearest_robot < s.kick_robot_distance && dt > 1e-4 && d > 4 * sp &&
      v_kick.norm() > speed_before + s.kick_speed_jump && t_meas - t_kick > s.kick_refractory) {
    // Start again from the kick, sliding until k_switch of its speed.
    x.reset(z.x, v_kick.x, sp, 0.5);
    y.reset(z.y, v_kick.y, sp, 0.5);
    sliding = true;
    switch_speed = ball.k_switch * v_kick.norm();
    t = t_seen = t_kick = t_meas;
    outliers = 0;
    return Kick{t_meas, v_kick.norm(), before};
  }
  if (outlier(x.nis(z.x, sp), y.nis(z.y, sp), d, s)) {
    if (++outliers < s.outliers_to_reset) return std::nullopt;
    initialised = false;
    outliers = 0;
    return measure(z, t_meas, nearest_robot, ball, s);
  }
  outliers = 0;
  x.update(z.x, sp);
  y.update(z.y, sp);
  t_seen = std::max(t_seen, t_meas);
  return std::nullopt;
}

}  // namespace tiki::worldmodel
