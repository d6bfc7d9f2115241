#include "tiki/worldmodel/ball_track.hpp"

#include <cmath>

#include "tiki/model/ball_flat.hpp"

namespace tiki::worldmodel {

namespace {

using KF = BallTrack::KF;

KF::Obs position_of() {
  KF::Obs H = KF::Obs::Zero();
  H(0, 0) = H(1, 1) = 1;
  return H;
}

KF::MeasCov noise(double sigma) { return KF::MeasCov::Identity() * sigma * sigma; }

constexpr double kFlightFade = 0.1;   // s: the bank's likelihood sums fade so fast
constexpr double kDropFlight = 4.0;   // the ground this much likelier: the ball is not flying
constexpr double kKickRefine = 0.1;
constexpr double kStrayed = 3.0;      // sigma: a detection this far off the ball moved already   // s after a kick in which its speed is re-estimated

}  // namespace

void BallTrack::reset(Vec2 p, Vec2 v, double sigma_p, double sigma_v, double t) {
  kf_.x << p.x, p.y, v.x, v.y;
  kf_.P = KF::Cov::Zero();
  kf_.P.diagonal() << sigma_p * sigma_p, sigma_p * sigma_p, sigma_v * sigma_v, sigma_v * sigma_v;
  t_ = t;
}

Flight BallTrack::at(double t_to, const model::BallParams& ball, const FilterSettings& s) const {
  if (flight_) {
    const Flight f = flight_->at(std::max(t_to, flight_->t()), ball, s);
    if (!f.landed) return f;
  }
  const auto m = model::FlatBall::from_state(ball, pos(), vel(), sliding_ ? switch_speed_ : 1e9);
  return {m.position(t_to - t_), m.velocity(t_to - t_)};
}

void BallTrack::predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s) {
  const double dt = t_to - t_;
  if (dt <= 0) return;
  const auto motion = model::FlatBall::from_state(ball, pos(), vel(), sliding_ ? switch_speed_ : 1e9);
  const Vec2 p = motion.position(dt), v = motion.velocity(dt);
  // The mean follows the two-phase model, the covariance a constant-velocity step.
  KF::Cov F = KF::Cov::Identity();
  F(0, 2) = F(1, 3) = dt;
  KF::Cov Q = KF::Cov::Zero();
  add_white_accel(Q, 0, 2, dt, s.ball_accel_noise);
  add_white_accel(Q, 1, 3, dt, s.ball_accel_noise);
  kf_.propagate(F, Q);
  kf_.x << p.x, p.y, v.x, v.y;
  if (sliding_ && v.norm() <= switch_speed_) sliding_ = false;
  t_ = t_to;
}

double BallTrack::ground_nis(Vec2 z, double sigma) const {
  const KF::Meas y{z.x - kf_.x(0), z.y - kf_.x(1)};
  return kf_.nis(y, position_of(), noise(sigma));
}

void BallTrack::hold(Vec2 at, double t_now) {
  flight_.reset();
  reset(at, {}, 0.02, 0.1, t_now);
  sliding_ = false;
}

void BallTrack::land() {  // the ground filter takes over from the flight's last hop
  const Flight f = flight_->state();
  reset(f.pos, f.vel, 0.01, 0.2, flight_->t());
  sliding_ = false;
  flight_.reset();
}

std::optional<Kick> BallTrack::measure(const Observation& o, double nearest_robot, const model::BallParams& ball,
                                       const FilterSettings& s) {
  const double sp = s.ball_sigma_pos;
  const Vec2 z = o.seen;
  if (!initialised) {
    reset(z, {}, sp, 1.0, o.t);
    sliding_ = false;
    flight_.reset();
    t_seen = o.t;
    initialised = true;
    return std::nullopt;
  }
  if (flight_) {
    flight_->predict_to(o.t, ball, s);
    if (flight_->state().landed) land();
  }
  const Vec2 before = pos();
  const double t_before = t_;
  const double speed_before = vel().norm();
  predict_to(o.t, ball, s);
  if (flight_) {  // score both hypotheses on this detection, then fuse it into the flight
    const double fade = std::exp(-std::max(0.0, o.t - t_seen) / kFlightFade);
    const double nis_flight = flight_->nis(o, s);
    w_flight_ = w_flight_ * fade + std::exp(-0.5 * nis_flight);
    w_ground_ = w_ground_ * fade + std::exp(-0.5 * ground_nis(z, sp));
    const Flight f = flight_->state();
    const bool off = std::sqrt(nis_flight) > s.gate_sigma && (apparent(o, f.pos, f.z) - z).norm() > s.gate_min;
    flight_outliers_ = off ? flight_outliers_ + 1 : 0;
    if (w_ground_ > kDropFlight * w_flight_ && w_ground_ > 1) {
      flight_.reset();  // not flying after all
    } else if (flight_outliers_ >= s.outliers_to_reset) {
      flight_.reset();  // stopped in the air (a robot's body): start again where it is seen
      initialised = false;
      return measure(o, nearest_robot, ball, s);
    } else if (!off) {
      flight_->update(o, s);
    }
  }
  const double d = std::hypot(z.x - kf_.x(0), z.y - kf_.x(1));
  // A kick: near a robot, the ball suddenly much faster than it was, beyond the noise (not while
  // it flies: a chip rising or falling seems to change speed through the camera).
  const double dt = o.t - t_before;
  const Vec2 v_kick = dt > 1e-4 ? (z - before) / dt : Vec2{};
  if (!flight_ && nearest_robot < s.kick_robot_distance && dt > 1e-4 && d > 4 * sp &&
      v_kick.norm() > speed_before + s.kick_speed_jump && o.t - t_kick_ > s.kick_refractory) {
    // Start again from the kick, sliding until k_switch of its speed.
    reset(z, v_kick, sp, 0.5, o.t);
    flight_.reset();
    sliding_ = true;
    switch_speed_ = ball.k_switch * v_kick.norm();
    t_seen = t_kick_ = o.t;
    outliers_ = 0;
    // Between the detection before and this one; or, when that one had strayed from the ball's
    // path already, between it and the one before it.
    const bool early = last_innovation_ > kStrayed * sp;
    t_kick0_ = early ? 0.5 * (t_before_last_ + t_before) : 0.5 * (t_before + o.t);
    return Kick{t_kick0_, early ? pos_before_last_ : before};
  }
  const double nis = ground_nis(z, sp);
  if (!flight_ && std::sqrt(nis) > s.gate_sigma && d > s.gate_min) {
    if (++outliers_ < s.outliers_to_reset) return std::nullopt;
    initialised = false;  // elsewhere now (placed, a second ball taken away): start again
    outliers_ = 0;
    return measure(o, nearest_robot, ball, s);
  }
  outliers_ = 0;
  last_innovation_ = d;
  pos_before_last_ = pos();
  t_before_last_ = t_before;
  // In the air the ground filter follows where the ball seems to be: the bank's other hypothesis.
  kf_.update({z.x - kf_.x(0), z.y - kf_.x(1)}, position_of(), noise(sp));
  t_seen = std::max(t_seen, o.t);
  // The kick's speed is known better once a few detections followed it (the first saw the ball
  // only part of a frame after the kick): where sliding ends follows it.
  if (sliding_ && o.t - t_kick_ < kKickRefine) {
    switch_speed_ = ball.k_switch * (vel().norm() + ball.acc_slide * (o.t - t_kick0_));
  }
  return std::nullopt;
}

}  // namespace tiki::worldmodel
