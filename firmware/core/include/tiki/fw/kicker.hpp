// The kicker's state machine. The capacitor charges only while the link is alive and the base
// station asks for it (the CHARGE flag); a kick request arms the kicker for a short window and
// fires, when the ball is in front of it and the capacitor holds enough, a pulse whose length
// comes from the wanted ball speed through a calibration table (one per kick kind). It discharges
// the capacitor through the bleeder on long link loss, low battery, a fault or shutdown.
#pragma once

#include <cstdint>

#include "tiki/protocol/frame.hpp"

namespace tiki::fw {

using protocol::KickerState;
using protocol::KickKind;

// Ball speed (m/s, strictly increasing) to solenoid pulse (us), linear in between, clamped at the
// ends. Measured per robot: the defaults are a starting point, not a calibration.
struct KickTable {
  static constexpr int kMaxPoints = 8;
  int points = 0;
  float speed_mps[kMaxPoints] = {};
  float pulse_us[kMaxPoints] = {};
  // 0 for a speed of 0 or less, or an empty table.
  std::uint32_t pulse_for(float speed_mps) const;
  bool valid() const;  // 1..kMaxPoints points, speeds increasing, pulses positive
};

struct KickerConfig {
  float target_v = 230;          // charge up to this
  float recharge_below_v = 220;  // and again once it sagged below this
  float min_fire_v = 150;        // no kick below this (a weak kick is worse than none)
  float safe_v = 30;             // discharged below this
  float max_v = 260;             // above this (a broken charger): stop charging, discharge
  float arm_s = 0.1F;            // a kick request waits this long for the ball
  float recovery_s = 0.25F;      // after a pulse: no charging and no new kick this long
  float kick_done_hold_s = 0.2F; // feedback reports "kick done" this long after a kick
  float discharge_after_link_loss_s = 2.0F;
  float low_battery_v = 13.2F;   // 4S LiPo at 3.3 V per cell
  float low_battery_s = 1.0F;    // below low_battery_v this long (not one sag under load)
  bool require_ball = true;      // false: fire at once (bench tests without a ball)
  std::uint32_t max_pulse_us = 10000;
  KickTable flat{7, {0.5F, 1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.5F},
                 {300, 500, 900, 1400, 2000, 2800, 4200}};
  KickTable chip{6, {0.5F, 1.0F, 2.0F, 3.0F, 4.0F, 5.0F}, {400, 700, 1300, 2000, 2900, 4000}};
};

struct KickerInputs {
  bool link_alive = false;        // a fresh command within the command timeout
  bool charge_requested = false;  // the latest command's CHARGE flag
  bool ball_present = false;
  bool fault = false;             // the watchdog tripped: never fire, discharge
  bool shutdown = false;
  float capacitor_v = 0;
  float battery_v = 0;
};

struct KickerOutputs {
  bool charge = false;
  bool discharge = false;
  bool fire = false;              // fire this tick
  KickKind kind = KickKind::None;
  std::uint32_t pulse_us = 0;
};

class Kicker {
 public:
  Kicker(const KickerConfig& c, float dt_s) : c_(c), dt_(dt_s) {}
  // A kick asked for by a command (speed in m/s); replaces an armed one.
  void request(KickKind kind, float speed_mps);
  void cancel() { armed_s_ = 0; }
  KickerOutputs step(const KickerInputs& in);

  KickerState state() const { return state_; }
  bool kick_done() const { return since_kick_s_ < c_.kick_done_hold_s; }
  bool armed() const { return armed_s_ > 0; }
  std::uint32_t kicks() const { return kicks_; }
  std::uint32_t last_pulse_us() const { return last_pulse_us_; }

 private:
  KickerConfig c_;
  float dt_;
  KickKind armed_kind_ = KickKind::None;
  float armed_speed_ = 0;
  float armed_s_ = 0;           // left of the arm window
  float recovery_left_s_ = 0;
  float since_kick_s_ = 1e9F;
  float link_lost_s_ = 0;
  float low_battery_for_s_ = 0;
  bool charging_ = false;
  bool discharging_ = false;
  KickerState state_ = KickerState::Off;
  std::uint32_t kicks_ = 0;
  std::uint32_t last_pulse_us_ = 0;
};

}  // namespace tiki::fw
