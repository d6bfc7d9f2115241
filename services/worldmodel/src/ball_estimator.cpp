#include "tiki/worldmodel/ball_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Dense>

namespace tiki::worldmodel {

using model::Vec2;

namespace {

// A window's length: long enough that ~2 mm of vision noise averages down to a few percent of the
// deceleration (its error falls as span^-2.5), short enough that a pass or a slide yields some.
struct WindowShape {
  double min_span, max_span;  // s: shorter leftovers are dropped; a window this long is fitted
  std::size_t min_points;
};
constexpr WindowShape kRolling{0.4, 0.6, 20};
constexpr WindowShape kSliding{0.2, 0.4, 10};  // a slide lasts only (1 - k_switch) v0 / acc_slide

constexpr double kMinSpeed = 0.15;  // m/s over the whole window: a stop breaks the quadratic
constexpr double kMinAcc = 0.05, kMaxAcc = 10;  // m/s^2, what a carpet can do
constexpr double kMaxRms = 0.02;  // m of residual: more is a disturbance the caller missed (a jump)
constexpr std::size_t kRecent = 15;  // fits in the median: few enough to follow a change of carpet
constexpr int kMinFits = 5;          // per phase, before the estimate replaces the nominal value

}  // namespace

BallEstimator::BallEstimator(const model::BallParams& nominal) : nominal_(nominal) {}

bool BallEstimator::add(double t, Vec2 pos, std::uint64_t segment, bool sliding) {
  bool fitted = false;
  if (!window_.empty() && (segment != segment_ || sliding != sliding_)) fitted = close_window();
  segment_ = segment;
  sliding_ = sliding;
  if (window_.empty()) t_min_ = t_max_ = t;
  t_min_ = std::min(t_min_, t);
  t_max_ = std::max(t_max_, t);
  window_.push_back({t, pos});
  if (t_max_ - t_min_ >= (sliding_ ? kSliding : kRolling).max_span) fitted = close_window() || fitted;
  return fitted;
}

bool BallEstimator::close_window() {
  const auto acc = fit();
  window_.clear();
  if (!acc) return false;
  // The phase is told by the deceleration found, not by the caller's flag alone: a ball deflected
  // off a robot may roll where its filter expects a slide. Sliding and rolling differ tenfold.
  Phase& p = *acc > std::sqrt(nominal_.acc_slide * nominal_.acc_roll) ? slide_ : roll_;
  p.recent.push_back(*acc);
  if (p.recent.size() > kRecent) p.recent.pop_front();
  ++p.fits;
  return true;
}

// x(t) and y(t) as quadratics about the window's middle time: the deceleration is the acceleration
// against the middle velocity; nullopt when the window cannot tell it.
std::optional<double> BallEstimator::fit() const {
  const WindowShape& shape = sliding_ ? kSliding : kRolling;
  const double half = (t_max_ - t_min_) / 2;
  if (2 * half < shape.min_span || window_.size() < shape.min_points) return std::nullopt;
  const double t_mid = t_min_ + half;
  const Vec2 origin = window_.front().pos;  // keeps the sums small
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();  // normal equations of c0 + c1 tau + c2 tau^2, for x and y
  Eigen::Matrix<double, 3, 2> b = Eigen::Matrix<double, 3, 2>::Zero();
  for (const Detection& d : window_) {
    const double tau = d.t - t_mid;
    const Eigen::Vector3d w{1, tau, tau * tau};
    const Vec2 p = d.pos - origin;
    m += w * w.transpose();
    b.col(0) += w * p.x;
    b.col(1) += w * p.y;
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
  if (lu.rank() < 3) return std::nullopt;  // fewer than three distinct instants
  const Eigen::Matrix<double, 3, 2> c = lu.solve(b);
  const Eigen::Vector3d cx = c.col(0), cy = c.col(1);
  const Vec2 v{cx[1], cy[1]}, a{2 * cx[2], 2 * cy[2]};
  const double acc = -a.dot(v.unit());
  // The speed along the path is lowest at the window's end.
  if (acc < kMinAcc || acc > kMaxAcc || v.norm() - acc * half < kMinSpeed) return std::nullopt;

  double sq = 0;
  for (const Detection& e : window_) {
    const double tau = e.t - t_mid;
    const Vec2 fitted{cx[0] + tau * (cx[1] + tau * cx[2]), cy[0] + tau * (cy[1] + tau * cy[2])};
    sq += (e.pos - origin - fitted).norm2();
  }
  if (std::sqrt(sq / static_cast<double>(window_.size())) > kMaxRms) return std::nullopt;
  return acc;
}

double BallEstimator::Phase::value(double nominal) const {
  if (fits < kMinFits) return nominal;
  std::vector<double> v(recent.begin(), recent.end());
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2) return *mid;
  return (*mid + *std::max_element(v.begin(), mid)) / 2;
}

model::BallParams BallEstimator::estimate() const {
  model::BallParams b = nominal_;
  b.acc_roll = roll_.value(nominal_.acc_roll);
  b.acc_slide = slide_.value(nominal_.acc_slide);
  return b;
}

int BallEstimator::roll_fits() const { return roll_.fits; }
int BallEstimator::slide_fits() const { return slide_.fits; }

}  // namespace tiki::worldmodel
