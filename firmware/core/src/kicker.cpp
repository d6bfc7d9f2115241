#include "tiki/fw/kicker.hpp"

namespace tiki::fw {

bool KickTable::valid() const {
  if (points < 1 || points > kMaxPoints) return false;
  for (int i = 0; i < points; ++i) {
    if (!(pulse_us[i] > 0) || !(speed_mps[i] > 0)) return false;
    if (i > 0 && !(speed_mps[i] > speed_mps[i - 1])) return false;
  }
  return true;
}

std::uint32_t KickTable::pulse_for(float speed) const {
  if (!(speed > 0) || points < 1) return 0;
  float us = pulse_us[points - 1];
  if (speed <= speed_mps[0]) {
    us = pulse_us[0];
  } else {
    for (int i = 1; i < points; ++i) {
      if (speed <= speed_mps[i]) {
        const float t = (speed - speed_mps[i - 1]) / (speed_mps[i] - speed_mps[i - 1]);
        us = pulse_us[i - 1] + t * (pulse_us[i] - pulse_us[i - 1]);
        break;
      }
    }
  }
  return static_cast<std::uint32_t>(us + 0.5F);
}

void Kicker::request(KickKind kind, float speed_mps) {
  if (kind == KickKind::None || !(speed_mps > 0)) return;
  armed_kind_ = kind;
  armed_speed_ = speed_mps;
  armed_s_ = c_.arm_s;
}

KickerOutputs Kicker::step(const KickerInputs& in) {
  KickerOutputs out;
  const bool cap_known = in.capacitor_v == in.capacitor_v;  // NaN: a broken measurement
  link_lost_s_ = in.link_alive ? 0.0F : link_lost_s_ + dt_;
  low_battery_for_s_ = (in.battery_v == in.battery_v && in.battery_v >= c_.low_battery_v)
                           ? 0.0F
                           : low_battery_for_s_ + dt_;
  if (since_kick_s_ < 1e9F) since_kick_s_ += dt_;
  if (recovery_left_s_ > 0) recovery_left_s_ -= dt_;
  if (armed_s_ > 0) armed_s_ -= dt_;

  const bool must_discharge = in.shutdown || in.fault || !cap_known ||
                              link_lost_s_ >= c_.discharge_after_link_loss_s ||
                              low_battery_for_s_ >= c_.low_battery_s ||
                              in.capacitor_v > c_.max_v;
  if (must_discharge) {
    discharging_ = true;
  } else if (discharging_ && in.capacitor_v < c_.safe_v) {
    discharging_ = false;  // the cause is gone and the capacitor is down: back to normal
  }
  if (discharging_ || !in.link_alive) armed_s_ = 0;  // never kick late or while draining

  // Charge with hysteresis, only on a live link that asks for it.
  const bool may_charge = !discharging_ && in.link_alive && in.charge_requested &&
                          recovery_left_s_ <= 0 && cap_known;
  if (!may_charge || in.capacitor_v >= c_.target_v) {
    charging_ = false;
  } else if (in.capacitor_v < c_.recharge_below_v) {
    charging_ = true;
  }

  if (armed_s_ > 0 && recovery_left_s_ <= 0 && in.capacitor_v >= c_.min_fire_v &&
      (in.ball_present || !c_.require_ball)) {
    const KickTable& table = armed_kind_ == KickKind::Chip ? c_.chip : c_.flat;
    std::uint32_t pulse = table.pulse_for(armed_speed_);
    if (pulse > c_.max_pulse_us) pulse = c_.max_pulse_us;
    if (pulse > 0) {
      out.fire = true;
      out.kind = armed_kind_;
      out.pulse_us = pulse;
      charging_ = false;  // never charge into a firing solenoid
      recovery_left_s_ = c_.recovery_s;
      since_kick_s_ = 0;
      last_pulse_us_ = pulse;
      ++kicks_;
    }
    armed_s_ = 0;
  }

  out.charge = charging_;
  out.discharge = discharging_;
  if (discharging_) {
    state_ = KickerState::Discharging;
  } else if (recovery_left_s_ > 0) {
    state_ = KickerState::Firing;
  } else if (charging_) {
    state_ = KickerState::Charging;
  } else if (in.capacitor_v >= c_.min_fire_v) {
    state_ = KickerState::Ready;
  } else {
    state_ = KickerState::Off;
  }
  return out;
}

}  // namespace tiki::fw
