#include "tiki/fw/robot.hpp"

#include <cmath>

namespace tiki::fw {

namespace {

float clamp(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

bool configuration_valid(const RobotConfig& c, const Omni4& kinematics) {
  return c.id <= protocol::kMaxRobotId && c.control_hz > 0 && kinematics.valid() &&
         c.command_timeout_s > 0 && c.wheels.counts_per_rev > 0 && c.wheels.max_duty > 0 &&
         c.wheels.max_duty <= 1 && c.kicker.flat.valid() && c.kicker.chip.valid();
}

}  // namespace

Robot::Robot(const RobotConfig& config, const hal::Board& board)
    : config_(config),
      board_(board),
      dt_(1.0F / config.control_hz),
      timeout_ticks_(static_cast<std::uint32_t>(
          clamp(config.command_timeout_s, 0.0F, kMaxCommandTimeoutS) * config.control_hz + 0.5F)),
      halt_ticks_(static_cast<std::uint32_t>(config.halt_hold_s * config.control_hz + 0.5F)),
      kinematics_(config.geometry),
      estimators_{{config.wheels.counts_per_rev, config.wheels.window_ticks, dt_},
                  {config.wheels.counts_per_rev, config.wheels.window_ticks, dt_},
                  {config.wheels.counts_per_rev, config.wheels.window_ticks, dt_},
                  {config.wheels.counts_per_rev, config.wheels.window_ticks, dt_}},
      controllers_{{config.wheels, dt_}, {config.wheels, dt_}, {config.wheels, dt_},
                   {config.wheels, dt_}},
      kicker_(config.kicker, dt_),
      watchdog_(config.watchdog, dt_) {
  status_.configured = configuration_valid(config_, kinematics_);
  board_.motors.disable();
}

void Robot::handle(const protocol::Frame& frame) {
  protocol::CommandFrame f;
  const protocol::DecodeError e = protocol::decode(frame.data(), frame.size(), f);
  if (e != protocol::DecodeError::None) {
    // Feedback of other robots on a shared channel is not ours to count.
    protocol::FrameKind kind;
    if (!(protocol::peek_kind(frame.data(), frame.size(), kind) &&
          kind == protocol::FrameKind::Feedback)) {
      ++status_.bad_frames;
    }
    return;
  }
  ++status_.frames;
  if (have_sequence_) {
    const auto gap = static_cast<std::uint8_t>(f.sequence - status_.last_sequence - 1U);
    // A gap over half the sequence space is a repeat or a reordering, not a loss.
    if (gap < 128 && status_.packets_lost < 0xFFFF) {
      const std::uint32_t lost = static_cast<std::uint32_t>(status_.packets_lost) + gap;
      status_.packets_lost = static_cast<std::uint16_t>(lost > 0xFFFF ? 0xFFFF : lost);
    }
  }
  have_sequence_ = true;
  status_.last_sequence = f.sequence;
  if (f.halt) {
    halt_seen_ = true;
    halt_tick_ = status_.ticks;
    kicker_.cancel();
  }
  for (std::uint8_t s = 0; s < f.count; ++s) {
    const protocol::Command& c = f.robots[s];
    if (c.id != config_.id) continue;
    command_ = c;
    have_command_ = true;
    command_tick_ = status_.ticks;
    if (c.stop || f.halt) {
      kicker_.cancel();
    } else if (c.kick != protocol::KickKind::None) {
      kicker_.request(c.kick, c.kick_speed_mps);
    }
    reply_due_ = true;
  }
}

void Robot::send_feedback() {
  protocol::FeedbackFrame f;
  f.sequence = feedback_sequence_++;
  f.count = 1;
  protocol::Feedback& b = f.robots[0];
  b.id = config_.id;
  b.ball_in_dribbler = board_.ball.ball_present();
  b.kick_done = kicker_.kick_done();
  b.battery_v = board_.battery.voltage_v();
  b.capacitor_v = board_.kicker.capacitor_v();
  b.packets_lost = status_.packets_lost;
  b.last_sequence = status_.last_sequence;
  b.kicker = kicker_.state();
  b.fault = status_.fault;
  if (status_.fault == Fault::None && kicker_.state() == KickerState::Discharging &&
      !(b.battery_v >= config_.kicker.low_battery_v)) {
    b.fault = Fault::LowBattery;
  }
  if (board_.radio.send(protocol::encode(f))) ++status_.feedback_sent;
}

void Robot::tick() {
  ++status_.ticks;
  protocol::Frame frame;
  for (int n = 0; n < 16 && board_.radio.receive(frame); ++n) handle(frame);

  const std::uint32_t now = status_.ticks;
  status_.link_alive = have_command_ && now - command_tick_ <= timeout_ticks_;
  status_.halted = halt_seen_ && now - halt_tick_ <= halt_ticks_;

  for (int i = 0; i < hal::kWheels; ++i) {
    estimators_[i].update(board_.encoders.count(i));
    status_.measured.radps[i] = estimators_[i].speed_radps();
  }
  status_.odometry = kinematics_.forward(status_.measured);

  status_.driving = status_.configured && status_.link_alive && !status_.halted &&
                    !command_.stop && !shutdown_ && status_.fault == Fault::None;
  WheelSpeeds target;
  if (status_.driving) {
    target = kinematics_.inverse({command_.forward_mps, command_.left_mps, command_.turn_radps});
    for (float& w : target.radps) {
      w = clamp(w, -config_.wheels.max_speed_radps, config_.wheels.max_speed_radps);
    }
  }
  status_.setpoint = target;

  bool finite = true;
  float duty[hal::kWheels];
  for (int i = 0; i < hal::kWheels; ++i) {
    const float sp = target.radps[i];
    const float measured = status_.measured.radps[i];
    if (sp == 0 && std::fabs(measured) < config_.stopped_below_radps) {
      controllers_[i].reset();  // stopped: no creeping on a leftover integral
      duty[i] = 0;
    } else {
      duty[i] = controllers_[i].step(sp, measured);
    }
    finite = finite && std::isfinite(duty[i]) && std::isfinite(measured);
  }

  float ax = 0;
  float ay = 0;
  float az = 0;
  const bool has_accel = board_.imu.acceleration(ax, ay, az);
  const float battery = board_.battery.voltage_v();
  const float capacitor = board_.kicker.capacitor_v();
  status_.fault = watchdog_.step(has_accel, ax, ay, az, finite);

  if (!status_.configured || status_.fault != Fault::None) {
    board_.motors.disable();
    for (int i = 0; i < hal::kWheels; ++i) {
      controllers_[i].reset();
      status_.duty[i] = 0;
    }
    status_.dribbler = 0;
  } else {
    for (int i = 0; i < hal::kWheels; ++i) {
      status_.duty[i] = duty[i];
      board_.motors.set_wheel(i, duty[i]);
    }
    status_.dribbler = status_.driving ? clamp(command_.dribbler, 0.0F, 1.0F) : 0.0F;
    board_.motors.set_dribbler(status_.dribbler);
  }

  KickerInputs k;
  k.link_alive = status_.link_alive;  // HALT: the base station decides on CHARGE
  k.charge_requested = command_.charge;
  k.ball_present = board_.ball.ball_present();
  k.fault = status_.fault != Fault::None || !status_.configured;
  k.shutdown = shutdown_;
  k.capacitor_v = capacitor;
  k.battery_v = battery;
  if (!status_.driving) kicker_.cancel();
  const KickerOutputs out = kicker_.step(k);
  board_.kicker.set_charging(out.charge);
  board_.kicker.set_discharging(out.discharge);
  if (out.fire) board_.kicker.fire(out.kind, out.pulse_us);

  if (reply_due_) {
    reply_due_ = false;
    send_feedback();
  }
}

}  // namespace tiki::fw
