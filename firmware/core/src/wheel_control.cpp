#include "tiki/fw/wheel_control.hpp"

namespace tiki::fw {

SpeedEstimator::SpeedEstimator(float counts_per_rev, int window_ticks, float dt_s)
    : window_(window_ticks < 1 ? 1 : (window_ticks > kMaxWindow ? kMaxWindow : window_ticks)),
      rad_per_count_(6.2831853F / counts_per_rev),
      dt_(dt_s) {}

void SpeedEstimator::reset() {
  head_ = 0;
  filled_ = 0;
  started_ = false;
  speed_ = 0;
}

void SpeedEstimator::update(std::uint16_t count) {
  if (!started_) {
    started_ = true;
    last_count_ = count;
  }
  position_now_ += static_cast<std::int16_t>(static_cast<std::uint16_t>(count - last_count_));
  last_count_ = count;
  position_[head_] = position_now_;
  const int oldest_back = filled_ < window_ ? filled_ : window_;
  const int oldest = (head_ - oldest_back + (kMaxWindow + 1)) % (kMaxWindow + 1);
  speed_ = oldest_back == 0 ? 0.0F
                            : static_cast<float>(position_now_ - position_[oldest]) *
                                  rad_per_count_ / (static_cast<float>(oldest_back) * dt_);
  head_ = (head_ + 1) % (kMaxWindow + 1);
  if (filled_ < window_) ++filled_;
}

float PiController::step(float setpoint, float measured) {
  const float error = setpoint - measured;
  const float base = c_.kff * setpoint + c_.kp * error;
  const float candidate = integral_ + c_.ki * error * dt_;
  float out = base + candidate;
  const bool saturated_high = out > c_.max_duty;
  const bool saturated_low = out < -c_.max_duty;
  if (!(saturated_high && error > 0) && !(saturated_low && error < 0)) integral_ = candidate;
  out = base + integral_;
  if (out > c_.max_duty) out = c_.max_duty;
  if (out < -c_.max_duty) out = -c_.max_duty;
  return out;
}

}  // namespace tiki::fw
