// The robot's hardware as a plant model, for closed-loop tests of the core: four wheel motors
// (first order: the speed follows duty * no-load speed with the time constant of motor plus the
// robot's share of inertia; about 6 m/s^2 at stall for the default wheel), their encoders (1000
// lines, quadrature), a capacitor charged at a fixed rate and drained by the bleeder and by each
// pulse, a ball sensor, battery, accelerometer, and radio queues. Header-only, no allocation:
// it runs on the host and on the emulated Cortex-M7.
#pragma once

#include <cmath>
#include <cstdint>

#include "tiki/fw/hal/hal.hpp"
#include "tiki/protocol/frame.hpp"

namespace tiki::fw::test {

struct WheelPlant {
  float no_load_radps = 150;  // at duty 1
  float tau_s = 0.7F;         // driven
  float coast_tau_s = 3.0F;   // unpowered: only friction
  float counts_per_rev = 4000;
  double omega = 0;           // rad/s
  double angle = 0;           // rad
  void step(float duty, bool powered, float dt) {
    if (powered) {
      omega += (static_cast<double>(no_load_radps * duty) - omega) * static_cast<double>(dt / tau_s);
    } else {
      omega -= omega * static_cast<double>(dt / coast_tau_s);
    }
    angle += omega * static_cast<double>(dt);
  }
  std::uint16_t count() const {
    const double counts = std::floor(angle / 6.283185307179586 * static_cast<double>(counts_per_rev));
    return static_cast<std::uint16_t>(static_cast<std::int64_t>(counts) & 0xFFFF);
  }
};

template <int N>
class FrameQueue {
 public:
  bool push(const protocol::Frame& f) {
    if (size_ == N) return false;
    frames_[(head_ + size_) % N] = f;
    ++size_;
    return true;
  }
  bool pop(protocol::Frame& f) {
    if (size_ == 0) return false;
    f = frames_[head_];
    head_ = (head_ + 1) % N;
    --size_;
    return true;
  }
  int size() const { return size_; }

 private:
  protocol::Frame frames_[N] = {};
  int head_ = 0;
  int size_ = 0;
};

class SimBoard final : public hal::Motors,
                       public hal::Encoders,
                       public hal::Kicker,
                       public hal::BallSensor,
                       public hal::Battery,
                       public hal::Imu,
                       public hal::Radio,
                       public hal::Clock {
 public:
  // Motors
  void set_wheel(int wheel, float duty) override {
    duty_[wheel] = duty;
    powered_ = true;
  }
  void set_dribbler(float duty) override { dribbler = duty; }
  void disable() override {
    powered_ = false;
    dribbler = 0;
    for (float& d : duty_) d = 0;
  }
  // Encoders
  std::uint16_t count(int wheel) const override { return wheels[wheel].count(); }
  // Kicker
  float capacitor_v() const override { return capacitor_nan ? NAN : capacitor; }
  void set_charging(bool on) override { charging = on; }
  void set_discharging(bool on) override { discharging = on; }
  void fire(protocol::KickKind kind, std::uint32_t pulse_us) override {
    ++kicks;
    last_kick = kind;
    last_pulse_us = pulse_us;
    fired_with_ball = ball;
    const float drop = static_cast<float>(pulse_us) * 0.03F;
    capacitor = capacitor > drop ? capacitor - drop : 0.0F;
  }
  // Ball, battery, IMU
  bool ball_present() const override { return ball; }
  float voltage_v() const override { return battery; }
  bool acceleration(float& x, float& y, float& z) const override {
    x = accel[0];
    y = accel[1];
    z = accel[2];
    return imu_ok;
  }
  // Radio
  bool receive(protocol::Frame& f) override { return rx.pop(f); }
  bool send(const protocol::Frame& f) override {
    ++sent;
    return tx.push(f);
  }
  // Clock
  std::uint32_t micros() const override { return us; }

  hal::Board board() { return {*this, *this, *this, *this, *this, *this, *this, *this}; }

  // Advances the plant by dt with the outputs the core set.
  void step(float dt) {
    for (int i = 0; i < hal::kWheels; ++i) wheels[i].step(duty_[i], powered_, dt);
    if (discharging) capacitor -= capacitor * dt / bleed_tau_s;
    if (charging && !discharging) capacitor += charge_vps * dt;
    capacitor -= capacitor * dt / leak_tau_s;
    us += static_cast<std::uint32_t>(dt * 1e6F + 0.5F);
  }
  float duty(int wheel) const { return duty_[wheel]; }
  bool powered() const { return powered_; }

  WheelPlant wheels[hal::kWheels];
  float dribbler = 0;
  float capacitor = 0;          // V
  float charge_vps = 400;       // V/s while charging (empty to 230 V in about 0.6 s)
  float bleed_tau_s = 0.3F;
  float leak_tau_s = 600;
  bool capacitor_nan = false;
  bool charging = false;
  bool discharging = false;
  int kicks = 0;
  protocol::KickKind last_kick = protocol::KickKind::None;
  std::uint32_t last_pulse_us = 0;
  bool fired_with_ball = false;
  bool ball = false;
  float battery = 16.0F;
  float accel[3] = {0, 0, 9.81F};
  bool imu_ok = true;
  FrameQueue<32> rx;
  FrameQueue<64> tx;
  int sent = 0;
  std::uint32_t us = 0;

 private:
  float duty_[hal::kWheels] = {};
  bool powered_ = false;
};

}  // namespace tiki::fw::test
