#include "tiki/worldmodel/robot_track.hpp"

#include <algorithm>
#include <cmath>

namespace tiki::worldmodel {

namespace {

using KF = RobotFilter::KF;
constexpr double kSubStep = 0.005;  // s: a set point is followed in steps this short

Eigen::Vector2d position_innovation(const KF& kf, const RobotDetection& d) {
  return {d.pos.x - kf.x(0), d.pos.y - kf.x(1)};
}

double position_nis(const KF& kf, const Eigen::Vector2d& y, double sigma) {
  const Eigen::Matrix2d S = kf.P.topLeftCorner<2, 2>() + Eigen::Matrix2d::Identity() * sigma * sigma;
  return y.dot(S.ldlt().solve(y));
}

}  // namespace

const Control* in_effect(std::span<const Control> controls, double t, double timeout_s) {
  const auto it = std::upper_bound(controls.begin(), controls.end(), t,
                                   [](double tt, const Control& c) { return tt < c.t; });
  if (it == controls.begin()) return nullptr;
  const Control& c = *(it - 1);
  return t - c.t <= timeout_s ? &c : nullptr;
}

Follow follow(Vec2 vel, double angular_vel, double heading, const Control* c, const model::RobotParams& limits,
              double h) {
  if (c == nullptr) return {vel, angular_vel};
  Vec2 target = Vec2{c->forward, c->left}.rotated(heading);
  if (target.norm() > limits.max_speed) target = target * (limits.max_speed / target.norm());
  const double reach = (target.norm() < vel.norm() ? limits.max_brake : limits.max_accel) * h;
  Vec2 dv = target - vel;
  if (dv.norm() > reach) dv = dv * (reach / dv.norm());
  const double turn = limits.max_angular_accel * h;
  return {vel + dv, angular_vel + std::clamp(c->angular - angular_vel, -turn, turn)};
}

RobotFilter::RobotFilter(const RobotDetection& d, const FilterSettings& s) : t_(d.t) {
  kf_.x << d.pos.x, d.pos.y, d.orientation, 0, 0, 0;
  const double sp = s.robot_sigma_pos, sa = s.robot_sigma_angle;
  kf_.P = KF::Cov::Zero();
  kf_.P.diagonal() << sp * sp, sp * sp, sa * sa, 1.0, 1.0, 4.0;  // moving at up to a few m/s, unknown
}

void RobotFilter::predict(KF& kf, double& t, double& nis_avg, double t_to, std::span<const Control> controls,
                          const model::RobotParams& limits, const FilterSettings& s) {
  auto& x = kf.x;
  while (t_to - t > 1e-9) {
    const double h = std::min(kSubStep, t_to - t);
    const Control* c = in_effect(controls, t, s.command_timeout_s);
    const bool follows = c != nullptr && nis_avg < s.maneuver_nis;
    const Vec2 v{x(3), x(4)};
    const double w = x(5);
    const Follow f = follow(v, w, x(2), follows ? c : nullptr, limits, h);
    const Vec2 v1 = f.vel;
    const double w1 = f.angular_vel;
    const double sigma_a = follows ? s.command_accel_noise : std::max(limits.max_accel, limits.max_brake);
    const double sigma_w = follows ? s.command_angular_noise : limits.max_angular_accel;
    x(0) += 0.5 * (v.x + v1.x) * h;
    x(1) += 0.5 * (v.y + v1.y) * h;
    x(2) = model::wrap_angle(x(2) + 0.5 * (w + w1) * h);
    x(3) = v1.x;
    x(4) = v1.y;
    x(5) = w1;
    KF::Cov F = KF::Cov::Identity();
    F(0, 3) = F(1, 4) = F(2, 5) = h;
    KF::Cov Q = KF::Cov::Zero();
    add_white_accel(Q, 0, 3, h, sigma_a);
    add_white_accel(Q, 1, 4, h, sigma_a);
    add_white_accel(Q, 2, 5, h, sigma_w);
    kf.propagate(F, Q);
    t += h;
  }
  t = std::max(t, t_to);
}

bool RobotFilter::state_before(double t_m, KF& kf, double& t, double& nis_avg, std::size_t& from) const {
  from = steps_.size();
  while (from > 0 && steps_[from - 1].d.t > t_m) --from;
  if (from == steps_.size()) {
    kf = kf_, t = t_, nis_avg = nis_avg_;
    return true;
  }
  const Step& st = steps_[from];
  if (st.t_before > t_m) return false;  // older than everything kept
  kf = st.before, t = st.t_before, nis_avg = st.nis_before;
  return true;
}

RobotFilter::Fit RobotFilter::fit(const RobotDetection& d, std::span<const Control> controls,
                                  const model::RobotParams& limits, const FilterSettings& s) const {
  KF kf;
  double t = 0, nis_avg = 0;
  std::size_t from = 0;
  if (!state_before(d.t, kf, t, nis_avg, from)) return {1e9, 1e9};
  predict(kf, t, nis_avg, d.t, controls, limits, s);
  const Eigen::Vector2d y = position_innovation(kf, d);
  return {position_nis(kf, y, s.robot_sigma_pos), y.norm()};
}

void RobotFilter::fuse(const RobotDetection& d, std::span<const Control> controls,
                       const model::RobotParams& limits, const FilterSettings& s) {
  steps_.push_back({d, kf_, t_, nis_avg_});
  predict(kf_, t_, nis_avg_, d.t, controls, limits, s);
  const Eigen::Vector2d yp = position_innovation(kf_, d);
  const double nis = position_nis(kf_, yp, s.robot_sigma_pos);
  nis_avg_ = 0.7 * nis_avg_ + 0.3 * nis;
  const KF::Meas y{yp.x(), yp.y(), model::wrap_angle(d.orientation - kf_.x(2))};
  KF::Obs H = KF::Obs::Zero();
  H(0, 0) = H(1, 1) = H(2, 2) = 1;
  KF::MeasCov R = KF::MeasCov::Zero();
  R.diagonal() << s.robot_sigma_pos * s.robot_sigma_pos, s.robot_sigma_pos * s.robot_sigma_pos,
      s.robot_sigma_angle * s.robot_sigma_angle;
  kf_.update(y, H, R);
  kf_.x(2) = model::wrap_angle(kf_.x(2));
  while (steps_.size() > 1 && steps_.front().d.t < t_ - s.late_window_s) steps_.erase(steps_.begin());
}

bool RobotFilter::update(const RobotDetection& d, std::span<const Control> controls,
                         const model::RobotParams& limits, const FilterSettings& s) {
  std::size_t from = 0;
  if (!state_before(d.t, kf_, t_, nis_avg_, from)) return false;
  // Rolled back to just before the detection: fuse it, then replay the later ones.
  std::vector<Step> later(steps_.begin() + static_cast<std::ptrdiff_t>(from), steps_.end());
  steps_.resize(from);
  fuse(d, controls, limits, s);
  for (const Step& st : later) fuse(st.d, controls, limits, s);
  return true;
}

RobotMotion RobotFilter::at(double t_to, std::span<const Control> controls, const model::RobotParams& limits,
                            const FilterSettings& s) const {
  KF kf = kf_;
  double t = t_, nis_avg = nis_avg_;
  predict(kf, t, nis_avg, t_to, controls, limits, s);
  return {{kf.x(0), kf.x(1)}, {kf.x(3), kf.x(4)}, kf.x(2), kf.x(5)};
}

double RobotTrack::Hypothesis::weight_at(double t, double tau) const {
  return t > t_weight ? weight * std::exp(-(t - t_weight) / tau) : weight;
}

void RobotTrack::measure(const RobotDetection& d, std::span<const Control> controls,
                         const model::RobotParams& limits, const FilterSettings& s) {
  int pick = -1;
  RobotFilter::Fit best{1e18, 1e18};
  for (std::size_t i = 0; i < hyps_.size(); ++i) {
    const auto f = hyps_[i].filter.fit(d, controls, limits, s);
    if (f.nis < best.nis) best = f, pick = static_cast<int>(i);
  }
  const bool gated = pick >= 0 && (std::sqrt(best.nis) <= s.gate_sigma || best.distance <= s.gate_min);
  if (gated) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(pick)];
    if (!h.filter.update(d, controls, limits, s)) return;  // too late to fuse
    // The likelihood under the filter's spread, or the gate's where that is wider (cameras that
    // disagree by a centimetre still see one robot).
    const double spread = s.gate_min / s.gate_sigma;
    const double nis = std::min(best.nis, best.distance * best.distance / (spread * spread));
    h.weight = h.weight_at(d.t, s.hypothesis_tau_s) + std::exp(-0.5 * nis);
    h.t_weight = std::max(h.t_weight, d.t);
    h.t_seen = std::max(h.t_seen, d.t);
  } else {
    Hypothesis fresh{RobotFilter(d, s), 1.0, d.t, d.t};
    if (static_cast<int>(hyps_.size()) < s.max_hypotheses) {
      hyps_.push_back(fresh);
    } else {  // replaces the weakest that is not the one published
      int weakest = -1;
      for (std::size_t i = 0; i < hyps_.size(); ++i) {
        if (static_cast<int>(i) == best_) continue;
        if (weakest < 0 || hyps_[i].weight_at(d.t, s.hypothesis_tau_s) <
                               hyps_[static_cast<std::size_t>(weakest)].weight_at(d.t, s.hypothesis_tau_s)) {
          weakest = static_cast<int>(i);
        }
      }
      hyps_[static_cast<std::size_t>(weakest)] = fresh;
    }
  }
  choose(d.t, s);
}

void RobotTrack::choose(double t, const FilterSettings& s) {
  constexpr double kHysteresis = 1.5;  // a rival must be this much likelier to take over
  int top = best_;
  double top_w = best_ >= 0 ? kHysteresis * hyps_[static_cast<std::size_t>(best_)].weight_at(t, s.hypothesis_tau_s) : 0;
  for (std::size_t i = 0; i < hyps_.size(); ++i) {
    const double w = hyps_[i].weight_at(t, s.hypothesis_tau_s);
    if (w > top_w) top = static_cast<int>(i), top_w = w;
  }
  best_ = top;
}

void RobotTrack::prune(double t, double keep_lost_s, const FilterSettings& s) {
  for (std::size_t i = hyps_.size(); i-- > 0;) {
    if (t - hyps_[i].t_seen <= keep_lost_s) continue;
    hyps_.erase(hyps_.begin() + static_cast<std::ptrdiff_t>(i));
    if (best_ == static_cast<int>(i)) best_ = -1;
    else if (best_ > static_cast<int>(i)) --best_;
  }
  if (best_ < 0) choose(t, s);
}

RobotMotion RobotTrack::at(double t_to, std::span<const Control> controls, const model::RobotParams& limits,
                           const FilterSettings& s) const {
  const RobotFilter& f = hyps_[static_cast<std::size_t>(best_)].filter;
  return f.at(std::max(t_to, f.t()), controls, limits, s);
}

}  // namespace tiki::worldmodel
