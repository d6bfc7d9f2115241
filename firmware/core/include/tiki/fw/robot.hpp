// The robot's program, one call of tick() per control period (the 1 kHz timer interrupt): take
// the radio's frames, keep this robot's newest command, run the safety rules, the kinematics, the
// four wheel speed loops, the dribbler and the kicker, and answer each command frame that carries
// this robot with a feedback frame. Pure logic over the hal interfaces: the same code runs on the
// STM32H743, on the host in tests and on the emulated Cortex-M7.
//
// Safety, in order: a robot that is not validly configured never drives; a watchdog fault (tipped
// over, a non-finite value) unpowers every motor and discharges the kicker; HALT (any command
// frame with the HALT flag) and STOP brake the wheels to zero and stop dribbler and kicks; no
// command for command_timeout_s (at most 0.25 s) does the same and stops charging; a long link
// loss discharges the capacitor.
#pragma once

#include <cstdint>

#include "tiki/fw/hal/hal.hpp"
#include "tiki/fw/kicker.hpp"
#include "tiki/fw/kinematics.hpp"
#include "tiki/fw/watchdog.hpp"
#include "tiki/fw/wheel_control.hpp"
#include "tiki/protocol/frame.hpp"

namespace tiki::fw {

inline constexpr float kMaxCommandTimeoutS = 0.25F;

struct RobotConfig {
  std::uint8_t id = 0;          // 0..15, from the robot's id switch
  float control_hz = 1000;      // tick() rate
  float command_timeout_s = 0.1F;  // no command this long: stop (clamped to kMaxCommandTimeoutS)
  float halt_hold_s = 0.1F;     // a HALT flag holds this long after the last frame carrying it
  float stopped_below_radps = 0.5F;  // a wheel told to stop is unpowered once slower than this
  OmniGeometry geometry;
  WheelControlConfig wheels;
  KickerConfig kicker;
  WatchdogConfig watchdog;
};

// What the robot is doing, for feedback and tests.
struct RobotStatus {
  bool configured = false;      // the configuration was valid: it may drive
  bool link_alive = false;
  bool halted = false;
  bool driving = false;         // wheel setpoints come from a command
  Fault fault = Fault::None;
  WheelSpeeds setpoint;
  WheelSpeeds measured;
  float duty[hal::kWheels] = {};
  float dribbler = 0;
  BodyVelocity odometry;        // forward kinematics of the measured wheel speeds
  std::uint32_t frames = 0;     // valid command frames heard
  std::uint32_t bad_frames = 0; // dropped: bad CRC, version, kind or layout
  std::uint16_t packets_lost = 0;
  std::uint8_t last_sequence = 0;
  std::uint32_t feedback_sent = 0;
  std::uint32_t ticks = 0;
};

class Robot {
 public:
  Robot(const RobotConfig& config, const hal::Board& board);
  void tick();
  // Power-down requested (the switch, a brown-out warning): brake, stop, discharge.
  void shutdown() { shutdown_ = true; }
  const RobotStatus& status() const { return status_; }
  const Kicker& kicker() const { return kicker_; }
  const RobotConfig& config() const { return config_; }

 private:
  void handle(const protocol::Frame& frame);
  void send_feedback();

  RobotConfig config_;
  hal::Board board_;
  float dt_;
  std::uint32_t timeout_ticks_;
  std::uint32_t halt_ticks_;
  Omni4 kinematics_;
  SpeedEstimator estimators_[hal::kWheels];
  PiController controllers_[hal::kWheels];
  Kicker kicker_;
  Watchdog watchdog_;
  protocol::Command command_;
  bool have_command_ = false;
  std::uint32_t command_tick_ = 0;
  std::uint32_t halt_tick_ = 0;
  bool halt_seen_ = false;
  bool have_sequence_ = false;
  bool reply_due_ = false;
  bool shutdown_ = false;
  std::uint8_t feedback_sequence_ = 0;
  RobotStatus status_;
};

}  // namespace tiki::fw
