#include "tiki/worldmodel/latency_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace tiki::worldmodel {

namespace {

constexpr double kPathStep = 0.001;  // s: the set points' path is followed in steps this short
constexpr double kMoved = 0.01;      // m from rest: moving

double speed(const Control& c) { return std::hypot(c.forward, c.left); }

}  // namespace

void LatencyEstimator::arrived(double t_capture, double t_received) {
  if (!std::isfinite(t_capture) || !std::isfinite(t_received) || t_received <= 0) return;
  const double age = t_received - t_capture;
  stamped_age_ = aged_ ? stamped_age_ + (age - stamped_age_) / kAgeTau : age;
  aged_ = true;
}

double LatencyEstimator::stamp_error() const {
  if (lags_.size() < kMinStarts) return 0.0;
  // Never a capture after its arrival: a robot seen earlier than its set points say accelerates
  // faster than the filters' model, which the stamps do not owe.
  return std::max(median_, -stamped_age_);
}

void LatencyEstimator::add(std::uint32_t camera, std::size_t id, const RobotDetection& d,
                           std::span<const Control> controls, const model::RobotParams& limits,
                           const FilterSettings& s) {
  Watch& w = watches_[{camera, id}];
  if (w.watching) {
    w.seen.push_back(d);
    if ((d.pos - w.rest).norm() > kFitDistance || d.t > w.t_start + kWatchS) {
      fit(w, controls, limits, s);
      w.watching = false;
      w.recent.clear();
    }
    return;
  }
  if (!w.recent.empty() && d.t <= w.recent.back().t) return;  // a late detection: rest is read in order
  w.recent.push_back(d);
  while (d.t - w.recent.front().t > 2 * kRestS) w.recent.pop_front();
  look_for_start(w, controls, s);
}

void LatencyEstimator::look_for_start(Watch& w, std::span<const Control> controls, const FilterSettings& s) {
  for (const Control& c : controls) {
    if (c.t <= w.t_checked) continue;
    w.t_checked = c.t;
    if (speed(c) < kRestSpeed) continue;
    // The first set point off rest after kRestS of rest ...
    const Control* before = in_effect(controls, c.t - kRestS, s.command_timeout_s);
    bool rest = before != nullptr && speed(*before) < kRestSpeed;
    for (const Control& b : controls) rest = rest && !(b.t > c.t - kRestS && b.t < c.t && speed(b) >= kRestSpeed);
    // ... and detections at rest through as much of that time as they cover.
    std::vector<const RobotDetection*> still;
    for (const auto& d : w.recent) {
      if (d.t >= c.t - kRestS) still.push_back(&d);
    }
    if (!rest || still.size() < 3 || still.back()->t - still.front()->t < kRestS / 2) continue;
    Vec2 mean;
    double sx = 0, sy = 0;
    for (const auto* d : still) mean = mean + d->pos, sx += std::cos(d->orientation), sy += std::sin(d->orientation);
    mean = mean * (1.0 / static_cast<double>(still.size()));
    if (std::any_of(still.begin(), still.end(), [&](const auto* d) { return (d->pos - mean).norm() > kRestSpread; })) {
      continue;
    }
    w.watching = true;
    w.t_start = c.t;
    w.rest = mean;
    w.heading = std::atan2(sy, sx);
    w.seen.clear();
    for (const auto& d : w.recent) {
      if (d.t >= c.t + kMinLag) w.seen.push_back(d);
    }
    return;
  }
}

void LatencyEstimator::fit(const Watch& w, std::span<const Control> controls, const model::RobotParams& limits,
                           const FilterSettings& s) {
  // Where the set points take the robot from rest, from the start on.
  const auto steps = static_cast<std::size_t>((kWatchS + kMaxLag) / kPathStep) + 2;
  std::vector<Vec2> path;
  path.reserve(steps);
  Vec2 p = w.rest, v;
  double heading = w.heading, turn = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    path.push_back(p);
    const Control* c = in_effect(controls, w.t_start + static_cast<double>(k) * kPathStep, s.command_timeout_s);
    const Follow f = follow(v, turn, heading, c, limits, kPathStep);
    p = p + (v + f.vel) * (0.5 * kPathStep);
    heading += 0.5 * (turn + f.angular_vel) * kPathStep;
    v = f.vel;
    turn = f.angular_vel;
  }
  const auto at = [&](double t) {
    const double k = (t - w.t_start) / kPathStep;
    if (k <= 0) return path.front();
    const auto i = static_cast<std::size_t>(k);
    if (i + 1 >= path.size()) return path.back();
    const double a = k - static_cast<double>(i);
    return path[i] * (1 - a) + path[i + 1] * a;
  };
  std::vector<const RobotDetection*> used;
  int moving = 0;
  for (const auto& d : w.seen) {
    const double from_rest = (d.pos - w.rest).norm();
    if (from_rest > kFitDistance) continue;
    used.push_back(&d);
    moving += from_rest > kMoved ? 1 : 0;
  }
  if (moving < kMinMoving) {
    ++rejected_;
    return;
  }
  double best = 1e18, best_lag = 0;
  for (double lag = kMinLag; lag <= kMaxLag + 1e-12; lag += kLagStep) {
    double cost = 0;
    for (const auto* d : used) cost += (at(d->t - lag) - d->pos).norm2();
    if (cost < best) best = cost, best_lag = lag;
  }
  const double rms = std::sqrt(best / static_cast<double>(used.size()));
  const bool edge = best_lag <= kMinLag + kLagStep / 2 || best_lag >= kMaxLag - kLagStep / 2;
  if (rms > kMaxRms || edge) {
    ++rejected_;
    return;
  }
  ++starts_;
  lags_.push_back(best_lag);
  if (lags_.size() > kKept) lags_.pop_front();
  std::vector<double> sorted(lags_.begin(), lags_.end());
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  median_ = *mid;
}

}  // namespace tiki::worldmodel
