#include "tiki/worldmodel/flight_filter.hpp"

#include <algorithm>
#include <cmath>

namespace tiki::worldmodel {

namespace {

constexpr double kSigmaStartPos = 0.02;  // m: the kick's place and ...
constexpr double kSigmaStartVel = 0.3;   // ... speeds as the fit knows them
constexpr double kBounceSpread = 0.1;    // of the speed: how well the model's dampings hold
constexpr double kNoHeight = 1e6;        // m^2: the variance of a height the vision did not report

}  // namespace

FlightFilter::FlightFilter(Vec2 p0, double t0, const KickFit& fit) : t_(t0) {
  const Vec2 v = Vec2::polar(fit.speed_xy, fit.direction);
  kf_.x << p0.x, p0.y, 0, v.x, v.y, fit.speed_z;
  kf_.P = KF::Cov::Zero();
  const double sp = kSigmaStartPos * kSigmaStartPos, sv = kSigmaStartVel * kSigmaStartVel;
  kf_.P.diagonal() << sp, sp, 1e-6, sv, sv, sv;
}

Flight FlightFilter::state() const {
  return {{kf_.x(0), kf_.x(1)}, {kf_.x(3), kf_.x(4)}, std::max(0.0, kf_.x(2)), kf_.x(5), landed_};
}

void FlightFilter::step(KF& kf, int& hops, bool& landed, double dt, const model::BallParams& ball,
                        const FilterSettings& s) {
  auto& x = kf.x;
  if (landed) {  // rolling on: the ground filter takes over at the next detection
    x(0) += x(3) * dt;
    x(1) += x(4) * dt;
    return;
  }
  while (dt > 1e-9 && !landed) {
    // Up to the next landing or the end of the step, whichever comes first.
    const double g = ball.gravity, z = std::max(0.0, x(2)), vz = x(5);
    const double t_hit = (vz + std::sqrt(vz * vz + 2 * g * z)) / g;
    const double h = std::min(dt, std::max(t_hit, 0.0));
    x(0) += x(3) * h;
    x(1) += x(4) * h;
    x(2) = z + vz * h - 0.5 * g * h * h;
    x(5) = vz - g * h;
    KF::Cov F = KF::Cov::Identity();
    F(0, 3) = F(1, 4) = F(2, 5) = h;
    KF::Cov Q = KF::Cov::Zero();
    for (int i = 0; i < 3; ++i) add_white_accel(Q, i, i + 3, h, s.ball_accel_noise);
    kf.propagate(F, Q);
    dt -= h;
    if (h < t_hit) break;
    // A landing: the ball keeps the model's share of its speeds.
    const double kxy = hops == 0 ? ball.chip_damping_xy_first : ball.chip_damping_xy_others;
    ++hops;
    x(2) = 0;
    x(3) *= kxy;
    x(4) *= kxy;
    x(5) = -x(5) * ball.chip_damping_z;
    KF::Cov B = KF::Cov::Identity();
    B(3, 3) = B(4, 4) = kxy;
    B(5, 5) = -ball.chip_damping_z;
    Q = KF::Cov::Zero();
    const double spread = kBounceSpread * std::hypot(x(3), x(4), x(5));
    Q(3, 3) = Q(4, 4) = Q(5, 5) = spread * spread;
    kf.propagate(B, Q);
    if (x(5) * x(5) < 2 * g * ball.chip_min_hop_height) {
      landed = true;
      x(5) = 0;
      step(kf, hops, landed, dt, ball, s);
    }
  }
}

void FlightFilter::predict_to(double t_to, const model::BallParams& ball, const FilterSettings& s) {
  if (t_to <= t_) return;
  step(kf_, hops_, landed_, t_to - t_, ball, s);
  t_ = t_to;
}

Flight FlightFilter::at(double t_to, const model::BallParams& ball, const FilterSettings& s) const {
  FlightFilter f = *this;
  f.predict_to(t_to, ball, s);
  return f.state();
}

FlightFilter::Linear FlightFilter::linearise(const Observation& o, const FilterSettings& s) const {
  const auto& x = kf_.x;
  const Vec2 p{x(0), x(1)};
  const double z = std::max(0.0, x(2)), sp2 = s.ball_sigma_pos * s.ball_sigma_pos;
  Linear l{KF::Meas::Zero(), KF::Obs::Zero(), KF::MeasCov::Zero()};
  l.R.diagonal() << sp2, sp2, kNoHeight;
  const bool projected = o.has_camera && o.z <= 0 && o.camera_height > z + 0.1;
  if (projected) {
    // seen = c + (p - c) k with k = H / (H - z): a higher ball seems further from the camera.
    const double hc = o.camera_height, k = hc / (hc - z);
    const Vec2 seen = o.camera + (p - o.camera) * k;
    const Vec2 dz = (p - o.camera) * (hc / ((hc - z) * (hc - z)));
    l.y << o.seen.x - seen.x, o.seen.y - seen.y, 0;
    l.H(0, 0) = l.H(1, 1) = k;
    l.H(0, 2) = dz.x;
    l.H(1, 2) = dz.y;
  } else {
    l.y << o.seen.x - p.x, o.seen.y - p.y, o.z > 0 ? o.z - z : 0;
    l.H(0, 0) = l.H(1, 1) = 1;
    if (o.z > 0) {
      l.H(2, 2) = 1;
      l.R(2, 2) = sp2;
    }
  }
  return l;
}

double FlightFilter::nis(const Observation& o, const FilterSettings& s) const {
  const Linear l = linearise(o, s);
  return kf_.nis(l.y, l.H, l.R);
}

void FlightFilter::update(const Observation& o, const FilterSettings& s) {
  const Linear l = linearise(o, s);
  kf_.update(l.y, l.H, l.R);
}

}  // namespace tiki::worldmodel
