// The robot's hardware as the core sees it: small interfaces, implemented by the STM32H743 board
// (platform/stm32h743) and by the plant models of the tests. Everything is polled from the 1 kHz
// control tick, one context, so no implementation needs locks against the core. No virtual
// destructors: nothing is ever deleted through these (and a deleting destructor would drag
// operator delete into a firmware without a heap).
#pragma once

#include <cstddef>
#include <cstdint>

#include "tiki/protocol/frame.hpp"

namespace tiki::fw::hal {

inline constexpr int kWheels = 4;

// Four wheel motors (brushless, commutated by the driver) and the dribbler motor.
class Motors {
 public:
  // duty -1..1 of the supply voltage; the sign turns the wheel counter-clockwise seen from outside
  // (which drives the robot counter-clockwise about its centre).
  virtual void set_wheel(int wheel, float duty) = 0;
  virtual void set_dribbler(float duty) = 0;  // 0..1
  // Every motor unpowered (coasting): faults and shutdown.
  virtual void disable() = 0;

 protected:
  ~Motors() = default;
};

// Quadrature encoders on the wheel shafts: the hardware counter, wrapping at 16 bits.
class Encoders {
 public:
  virtual std::uint16_t count(int wheel) const = 0;

 protected:
  ~Encoders() = default;
};

// Kicker: a boost charger for the capacitor, a bleeder to discharge it, and two solenoids (flat,
// chip) fired for a pulse timed in hardware.
class Kicker {
 public:
  virtual float capacitor_v() const = 0;
  virtual void set_charging(bool on) = 0;
  virtual void set_discharging(bool on) = 0;
  virtual void fire(protocol::KickKind kind, std::uint32_t pulse_us) = 0;

 protected:
  ~Kicker() = default;
};

class BallSensor {
 public:
  virtual bool ball_present() const = 0;  // the light barrier in front of the dribbler

 protected:
  ~BallSensor() = default;
};

class Battery {
 public:
  virtual float voltage_v() const = 0;

 protected:
  ~Battery() = default;
};

// Accelerometer, robot frame (x forward, y left, z up), m/s^2; false when it has no reading.
class Imu {
 public:
  virtual bool acceleration(float& x, float& y, float& z) const = 0;

 protected:
  ~Imu() = default;
};

// Whole radio frames (the driver strips the link's framing): receive is non-blocking.
class Radio {
 public:
  virtual bool receive(protocol::Frame& frame) = 0;
  virtual bool send(const protocol::Frame& frame) = 0;

 protected:
  ~Radio() = default;
};

// A free-running microsecond clock (for measurements; the core's time is its tick count).
class Clock {
 public:
  virtual std::uint32_t micros() const = 0;

 protected:
  ~Clock() = default;
};

// Everything the core drives, by reference.
struct Board {
  Motors& motors;
  Encoders& encoders;
  Kicker& kicker;
  BallSensor& ball;
  Battery& battery;
  Imu& imu;
  Radio& radio;
  Clock& clock;
};

}  // namespace tiki::fw::hal
