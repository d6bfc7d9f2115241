// Per-wheel speed control at the control rate (1 kHz): the speed is estimated from encoder counts
// over a short window (a 1000-line quadrature encoder gives 4000 counts per turn, so one count per
// millisecond is 1.57 rad/s: a single-tick difference is too coarse), and a PI controller with
// feed-forward turns the speed error into a motor duty.
#pragma once

#include <cstdint>

namespace tiki::fw {

struct WheelControlConfig {
  float counts_per_rev = 4000;  // 1000 lines, quadrature (x4)
  int window_ticks = 8;         // speed = counts over this many ticks (1..kMaxWindow)
  float kp = 0.14F;             // duty per rad/s of error
  float ki = 0.2F;              // duty per rad of accumulated error (per rad/s per s)
  float kff = 1.0F / 150.0F;    // duty per rad/s of the setpoint (1 / no-load speed at full duty)
  float max_duty = 1.0F;
  float max_speed_radps = 140;  // setpoints are clamped here
};

class SpeedEstimator {
 public:
  static constexpr int kMaxWindow = 32;
  SpeedEstimator(float counts_per_rev, int window_ticks, float dt_s);
  // One encoder reading per tick; the counter wraps at 16 bits (differences up to +-32767 counts
  // per tick are unambiguous: far beyond any wheel).
  void update(std::uint16_t count);
  float speed_radps() const { return speed_; }
  void reset();

 private:
  std::int32_t position_[kMaxWindow + 1] = {};
  int head_ = 0;
  int filled_ = 0;
  int window_;
  std::uint16_t last_count_ = 0;
  bool started_ = false;
  std::int32_t position_now_ = 0;
  float rad_per_count_;
  float dt_;
  float speed_ = 0;
};

class PiController {
 public:
  PiController(const WheelControlConfig& c, float dt_s) : c_(c), dt_(dt_s) {}
  // The duty for this tick. The integral only grows while the output is not saturated in the
  // direction of the error (anti-windup), so a long saturation does not overshoot afterwards.
  float step(float setpoint, float measured);
  void reset() { integral_ = 0; }
  float integral() const { return integral_; }

 private:
  WheelControlConfig c_;
  float dt_;
  float integral_ = 0;
};

}  // namespace tiki::fw
