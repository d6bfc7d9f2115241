// The firmware core's cases: kinematics, wheel control, kicker, watchdog, and the closed loop of
// the whole core against the plant model (sim_board.hpp). Run by GoogleTest on the host and on
// the emulated Cortex-M7. Time is simulated: the core ticks at 1 kHz, frames come at 100 Hz.
#include <cmath>

#include "sim_board.hpp"
#include "testkit.hpp"
#include "tiki/fw/kicker.hpp"
#include "tiki/fw/kinematics.hpp"
#include "tiki/fw/robot.hpp"
#include "tiki/fw/watchdog.hpp"
#include "tiki/fw/wheel_control.hpp"
#include "tiki/protocol/frame.hpp"

namespace tiki::fw::test {
namespace {

using protocol::Command;
using protocol::CommandFrame;
using protocol::KickKind;

constexpr float kDt = 0.001F;

// The core on the plant, fed like a base station would: a frame every 10 ms while streaming.
struct Rig {
  explicit Rig(const RobotConfig& c = config()) : robot(c, board_ref()) {}
  static RobotConfig config() {
    RobotConfig c;
    c.id = 5;
    return c;
  }
  hal::Board board_ref() { return board.board(); }

  void send(const Command& c, bool with_halt = false) {
    CommandFrame f;
    f.sequence = sequence++;
    f.halt = with_halt;
    f.count = 1;
    f.robots[0] = c;
    board.rx.push(protocol::encode(f));
  }
  // One millisecond: maybe a frame, one core tick, the plant moves on.
  void tick() {
    if (streaming && ms % 10 == 0) send(command, halt);
    robot.tick();
    board.step(kDt);
    ++ms;
  }
  void run_ms(int n) {
    for (int i = 0; i < n; ++i) tick();
  }
  float wheel(int i) const { return static_cast<float>(board.wheels[i].omega); }
  float max_wheel_speed() const {
    float m = 0;
    for (int i = 0; i < hal::kWheels; ++i) m = std::fabs(wheel(i)) > m ? std::fabs(wheel(i)) : m;
    return m;
  }
  // Drops every feedback frame sent so far; returns how many.
  int drain_tx() {
    protocol::Frame f;
    int n = 0;
    while (board.tx.pop(f)) ++n;
    return n;
  }

  SimBoard board;
  Robot robot;
  Command command{5, false, false, 0, 0, 0, KickKind::None, 0, 0};
  bool streaming = false;
  bool halt = false;
  std::uint8_t sequence = 0;
  int ms = 0;
};

Command drive(float forward, float left, float turn, bool charge = false) {
  return {5, false, charge, forward, left, turn, KickKind::None, 0, 0};
}

// ----------------------------------------------------------------------------------------------
// Kinematics

void kinematics_round_trip(Context& ctx) {
  const Omni4 k{OmniGeometry{}};
  FW_REQUIRE(k.valid());
  const BodyVelocity cases[] = {{1.0F, 0, 0}, {0, -1.5F, 0}, {0, 0, 6.0F}, {2.1F, -0.7F, 3.3F},
                                {-3.0F, 1.0F, -8.0F}};
  for (const BodyVelocity& v : cases) {
    const BodyVelocity back = k.forward(k.inverse(v));
    FW_CHECK_NEAR(back.forward_mps, v.forward_mps, 1e-4);
    FW_CHECK_NEAR(back.left_mps, v.left_mps, 1e-4);
    FW_CHECK_NEAR(back.turn_radps, v.turn_radps, 1e-4);
  }
}

void kinematics_wheel_speeds(Context& ctx) {
  const OmniGeometry g;  // 60, 135, 225, 300 deg; r 0.028 m; R 0.079 m
  const Omni4 k{g};
  // Turning: every wheel alike, R * w / r.
  const WheelSpeeds t = k.inverse({0, 0, 2.0F});
  for (float w : t.radps) FW_CHECK_NEAR(w, 2.0 * 0.079 / 0.028, 1e-4);
  // Forward 1 m/s: -sin(a) / r per wheel: front wheels backwards, rear wheels forwards.
  const WheelSpeeds f = k.inverse({1.0F, 0, 0});
  FW_CHECK_NEAR(f.radps[0], -std::sin(1.0471976) / 0.028, 1e-3);
  FW_CHECK_NEAR(f.radps[1], -std::sin(2.3561945) / 0.028, 1e-3);
  FW_CHECK_NEAR(f.radps[2], -std::sin(3.9269908) / 0.028, 1e-3);
  FW_CHECK_NEAR(f.radps[3], -std::sin(5.2359878) / 0.028, 1e-3);
  // Left 1 m/s: cos(a) / r.
  const WheelSpeeds l = k.inverse({0, 1.0F, 0});
  FW_CHECK_NEAR(l.radps[0], 0.5 / 0.028, 1e-3);
  FW_CHECK_NEAR(l.radps[1], -0.70710678 / 0.028, 1e-3);
  // Forward kinematics averages a disagreeing wheel: one wheel 10% fast moves the estimate a little.
  WheelSpeeds slip = k.inverse({1.0F, 0, 0});
  slip.radps[0] *= 1.1F;
  const BodyVelocity est = k.forward(slip);
  FW_CHECK_NEAR(est.forward_mps, 1.0, 0.1);
}

void kinematics_configurable_and_invalid(Context& ctx) {
  OmniGeometry square;
  const float a[4] = {0.7853982F, 2.3561945F, 3.9269908F, 5.4977871F};  // 45, 135, 225, 315
  for (int i = 0; i < 4; ++i) square.angle_rad[i] = a[i];
  square.wheel_radius_m = 0.03F;
  square.wheel_distance_m = 0.085F;
  const Omni4 k{square};
  FW_REQUIRE(k.valid());
  const WheelSpeeds w = k.inverse({0, 0, 1.0F});
  FW_CHECK_NEAR(w.radps[2], 0.085 / 0.03, 1e-4);
  const BodyVelocity v = k.forward(k.inverse({0.4F, 0.3F, -1.0F}));
  FW_CHECK_NEAR(v.left_mps, 0.3, 1e-4);

  OmniGeometry zero;
  zero.wheel_radius_m = 0;
  FW_CHECK(!Omni4{zero}.valid());
  OmniGeometry line;  // every wheel at one angle: sideways motion moves no wheel
  for (float& angle : line.angle_rad) angle = 1.0F;
  FW_CHECK(!Omni4{line}.valid());
}

// ----------------------------------------------------------------------------------------------
// Wheel control

void speed_estimate_from_counts(Context& ctx) {
  SpeedEstimator e(4000, 8, kDt);
  std::uint16_t count = 65500;  // wraps on the way
  for (int i = 0; i < 20; ++i) {
    e.update(count);
    count = static_cast<std::uint16_t>(count + 10);
  }
  FW_CHECK_NEAR(e.speed_radps(), 10 * 6.2831853 / 4000 / 0.001, 1e-3);
  for (int i = 0; i < 20; ++i) {
    e.update(count);
    count = static_cast<std::uint16_t>(count - 3);
  }
  FW_CHECK_NEAR(e.speed_radps(), -3 * 6.2831853 / 4000 / 0.001, 1e-3);
  // One count every other tick: the window resolves what a single tick cannot.
  SpeedEstimator slow(4000, 8, kDt);
  for (int i = 0; i < 40; ++i) slow.update(static_cast<std::uint16_t>(i / 2));
  FW_CHECK_NEAR(slow.speed_radps(), 0.5 * 6.2831853 / 4000 / 0.001, 0.2);
}

void pi_does_not_wind_up(Context& ctx) {
  WheelControlConfig c;
  PiController pi(c, kDt);
  for (int i = 0; i < 2000; ++i) pi.step(100, 0);  // saturated for 2 s
  FW_CHECK(pi.integral() < 0.5F);
  // At the setpoint, the output drops out of saturation at once.
  const float u = pi.step(100, 100);
  FW_CHECK(u < 1.0F);
  FW_CHECK_NEAR(u, c.kff * 100 + pi.integral(), 1e-5);
  FW_CHECK_NEAR(pi.step(-500, 0), -1.0, 0.0);  // clamped
}

// ----------------------------------------------------------------------------------------------
// Closed loop

void wheel_speed_step_settles(Context& ctx) {
  Rig rig;
  rig.command = drive(1.0F, 0, 0);
  rig.streaming = true;
  rig.run_ms(20);  // the first frame is in
  const WheelSpeeds want = rig.robot.status().setpoint;
  FW_REQUIRE(std::fabs(want.radps[0]) > 20);
  float peak[hal::kWheels] = {};
  int settled_ms = -1;
  for (int t = 0; t < 600; ++t) {
    rig.tick();
    bool in_band = true;
    for (int i = 0; i < hal::kWheels; ++i) {
      const float ratio = rig.wheel(i) / want.radps[i];
      if (ratio > peak[i]) peak[i] = ratio;
      in_band = in_band && std::fabs(ratio - 1.0F) <= 0.02F;
    }
    if (!in_band) settled_ms = -1;
    else if (settled_ms < 0) settled_ms = t;
  }
  ctx.measure("wheel step 0 -> 1 m/s settles to 2% in ms", settled_ms);
  FW_CHECK(settled_ms >= 0);
  FW_CHECK(settled_ms <= 300);
  for (float p : peak) FW_CHECK(p < 1.10F);  // overshoot under 10%
  // Odometry agrees with the command.
  FW_CHECK_NEAR(rig.robot.status().odometry.forward_mps, 1.0, 0.03);
  FW_CHECK_NEAR(rig.robot.status().odometry.left_mps, 0.0, 0.03);
}

void packets_stop_wheels_at_zero_within_timeout(Context& ctx) {
  Rig rig;
  rig.command = drive(0.5F, 0.2F, 1.0F);
  rig.streaming = true;
  rig.run_ms(800);
  FW_REQUIRE(rig.max_wheel_speed() > 10);
  rig.streaming = false;
  const int last_frame = (rig.ms - 1) / 10 * 10;
  while (rig.ms < last_frame + 95) rig.tick();
  FW_CHECK(rig.robot.status().driving);  // not before the timeout (0.1 s)
  int zero_at = -1;
  while (rig.ms < last_frame + 400) {
    rig.tick();
    if (zero_at < 0 && rig.max_wheel_speed() < 0.5F) zero_at = rig.ms - last_frame;
  }
  ctx.measure("wheels below 0.5 rad/s after the last frame, ms", zero_at);
  FW_CHECK(zero_at > 0);
  FW_CHECK(zero_at <= 250);
  FW_CHECK(!rig.robot.status().link_alive);
  for (int i = 0; i < hal::kWheels; ++i) FW_CHECK_NEAR(rig.board.duty(i), 0.0, 0.0);
  FW_CHECK_NEAR(rig.board.dribbler, 0.0, 0.0);
}

void kicker_charges_only_on_live_link_and_discharges_on_loss(Context& ctx) {
  Rig rig;
  rig.command = drive(0, 0, 0, false);
  rig.streaming = true;
  rig.run_ms(300);
  FW_CHECK(!rig.board.charging);  // not asked for
  FW_CHECK_NEAR(rig.board.capacitor, 0.0, 1.0);
  rig.command.charge = true;
  int ready_at = -1;
  for (int t = 0; t < 1500 && ready_at < 0; ++t) {
    rig.tick();
    if (rig.robot.kicker().state() == KickerState::Ready) ready_at = t;
  }
  ctx.measure("capacitor charged (ready) after, ms", ready_at);
  FW_REQUIRE(ready_at > 0);
  FW_CHECK(rig.board.capacitor >= 225 && rig.board.capacitor <= 240);
  rig.run_ms(500);  // holds the charge, topping up
  FW_CHECK(rig.board.capacitor >= 215);
  // Packets stop: no charging from the command timeout on, discharged on long loss.
  rig.board.capacitor = 200;  // so that it would charge if it were allowed to
  rig.streaming = false;
  const int last_frame = (rig.ms - 1) / 10 * 10;
  while (rig.ms < last_frame + 120) rig.tick();
  FW_CHECK(!rig.board.charging);
  FW_CHECK(!rig.board.discharging);  // not yet: a short loss keeps the charge
  int discharged_at = -1;
  bool drained = false;
  while (rig.ms < last_frame + 4000) {
    rig.tick();
    drained = drained || rig.board.discharging;
    if (discharged_at < 0 && rig.board.capacitor < 30) discharged_at = rig.ms - last_frame;
  }
  ctx.measure("capacitor below 30 V after the last frame, ms", discharged_at);
  FW_CHECK(drained);
  FW_CHECK(discharged_at >= 2000);  // discharge_after_link_loss_s
  FW_CHECK(discharged_at <= 3000);
  FW_CHECK(!rig.board.charging);
  FW_CHECK(rig.robot.kicker().state() == KickerState::Discharging);
}

// Charges the rig's capacitor with a live link asking for it.
bool charge_up(Rig& rig) {
  rig.command = drive(0, 0, 0, true);
  rig.streaming = true;
  for (int t = 0; t < 2000; ++t) {
    rig.tick();
    if (rig.robot.kicker().state() == KickerState::Ready) return true;
  }
  return false;
}

// One command with a kick request, then the plain command again.
void kick(Rig& rig, KickKind kind, float speed) {
  Command c = rig.command;
  c.kick = kind;
  c.kick_speed_mps = speed;
  rig.send(c);
}

void flat_kick_fires_pulse_from_table_once(Context& ctx) {
  Rig rig;
  FW_REQUIRE(charge_up(rig));
  rig.board.ball = true;
  rig.drain_tx();
  kick(rig, KickKind::Flat, 3.0F);
  rig.run_ms(5);
  FW_CHECK_EQ(rig.board.kicks, 1);
  FW_CHECK(rig.board.last_kick == KickKind::Flat);
  FW_CHECK_EQ(rig.board.last_pulse_us, 1400);  // the table's 3.0 m/s point
  FW_CHECK(rig.board.fired_with_ball);
  FW_CHECK(rig.robot.kicker().kick_done());
  FW_CHECK(!rig.board.charging);  // never into a firing solenoid
  // Feedback reports the kick.
  protocol::Frame f;
  bool reported = false;
  while (rig.board.tx.pop(f)) {
    protocol::FeedbackFrame fb;
    if (protocol::decode(f.data(), f.size(), fb) == protocol::DecodeError::None) {
      reported = reported || fb.robots[0].kick_done;
    }
  }
  FW_CHECK(reported);
  rig.run_ms(1000);  // the same command goes on, without a kick: no second kick
  FW_CHECK_EQ(rig.board.kicks, 1);
  FW_CHECK(!rig.robot.kicker().kick_done());
}

void chip_kick_interpolates_and_waits_for_the_ball(Context& ctx) {
  Rig rig;
  FW_REQUIRE(charge_up(rig));
  rig.board.ball = false;
  kick(rig, KickKind::Chip, 2.5F);
  rig.run_ms(50);  // armed for 100 ms, no ball yet
  FW_CHECK_EQ(rig.board.kicks, 0);
  FW_CHECK(rig.robot.kicker().armed());
  rig.board.ball = true;
  rig.run_ms(2);
  FW_CHECK_EQ(rig.board.kicks, 1);
  FW_CHECK(rig.board.last_kick == KickKind::Chip);
  FW_CHECK_EQ(rig.board.last_pulse_us, 1650);  // halfway between 2 (1300) and 3 m/s (2000)
  // A ball arriving after the arm window is not kicked.
  rig.board.ball = false;
  rig.run_ms(400);
  kick(rig, KickKind::Flat, 2.0F);
  rig.run_ms(150);
  rig.board.ball = true;
  rig.run_ms(20);
  FW_CHECK_EQ(rig.board.kicks, 1);
}

void no_kick_without_charge_or_link(Context& ctx) {
  Rig rig;
  rig.command = drive(0, 0, 0, false);
  rig.streaming = true;
  rig.board.ball = true;
  rig.run_ms(50);
  kick(rig, KickKind::Flat, 4.0F);
  rig.run_ms(50);
  FW_CHECK_EQ(rig.board.kicks, 0);  // empty capacitor
  // Charged, but the link is gone: the request dies with the link.
  Rig lost;
  FW_REQUIRE(charge_up(lost));
  lost.streaming = false;
  lost.run_ms(150);
  lost.board.ball = true;
  Command c = lost.command;
  c.kick = KickKind::Flat;
  c.kick_speed_mps = 3;
  c.id = 6;  // another robot's kick
  lost.send(c);
  lost.run_ms(20);
  FW_CHECK_EQ(lost.board.kicks, 0);
}

void low_battery_discharges(Context& ctx) {
  Rig rig;
  FW_REQUIRE(charge_up(rig));
  rig.board.battery = 12.5F;
  rig.run_ms(500);  // a sag shorter than low_battery_s changes nothing
  FW_CHECK(!rig.board.discharging);
  rig.run_ms(1500);
  FW_CHECK(rig.board.discharging);
  FW_CHECK(!rig.board.charging);
  FW_CHECK(rig.board.capacitor < 100);
  // Reported: fault low battery in the feedback.
  rig.drain_tx();
  rig.run_ms(20);
  protocol::Frame f;
  FW_REQUIRE(rig.board.tx.pop(f));
  protocol::FeedbackFrame fb;
  FW_REQUIRE(protocol::decode(f.data(), f.size(), fb) == protocol::DecodeError::None);
  FW_CHECK(fb.robots[0].fault == protocol::Fault::LowBattery);
  FW_CHECK(fb.robots[0].kicker == KickerState::Discharging);
}

void halt_stops_at_once(Context& ctx) {
  Rig rig;
  rig.command = drive(1.0F, 0, 0);
  rig.command.dribbler = 0.6F;
  rig.streaming = true;
  rig.run_ms(400);
  FW_REQUIRE(rig.robot.status().driving);
  FW_CHECK_NEAR(rig.board.dribbler, 0.6, 0.01);
  // A HALT frame that does not even carry this robot.
  CommandFrame h;
  h.sequence = rig.sequence++;
  h.halt = true;
  rig.board.rx.push(protocol::encode(h));
  rig.robot.tick();
  FW_CHECK(rig.robot.status().halted);
  FW_CHECK(!rig.robot.status().driving);
  for (float w : rig.robot.status().setpoint.radps) FW_CHECK_NEAR(w, 0.0, 0.0);
  FW_CHECK_NEAR(rig.board.dribbler, 0.0, 0.0);
  for (int i = 0; i < hal::kWheels; ++i) FW_CHECK(rig.board.duty(i) * rig.wheel(i) <= 0);  // braking
  // HALT frames go on: the robot stays halted, and drives again when they end.
  rig.halt = true;
  rig.run_ms(300);
  FW_CHECK(rig.max_wheel_speed() < 0.5F);
  rig.halt = false;
  rig.run_ms(300);
  FW_CHECK(rig.robot.status().driving);
  FW_CHECK(rig.max_wheel_speed() > 20);
}

void stop_flag_brakes(Context& ctx) {
  Rig rig;
  rig.command = drive(0, 1.0F, 0);
  rig.streaming = true;
  rig.run_ms(400);
  rig.command.stop = true;
  rig.run_ms(250);
  FW_CHECK(rig.robot.status().link_alive);  // a stop is a live command
  FW_CHECK(!rig.robot.status().driving);
  FW_CHECK(rig.max_wheel_speed() < 0.5F);
}

void bad_frames_ignored_and_losses_counted(Context& ctx) {
  Rig rig;
  rig.send(drive(1.0F, 0, 0));
  rig.run_ms(5);
  FW_REQUIRE(rig.robot.status().driving);
  // A corrupted frame telling robot 5 to go the other way is dropped.
  CommandFrame f;
  f.sequence = rig.sequence++;
  f.count = 1;
  f.robots[0] = drive(-2.0F, 0, 0);
  protocol::Frame bad = protocol::encode(f);
  bad[5] = static_cast<std::uint8_t>(bad[5] ^ 0x04);
  rig.board.rx.push(bad);
  rig.run_ms(1);
  FW_CHECK_EQ(rig.robot.status().bad_frames, 1);
  FW_CHECK(rig.robot.status().setpoint.radps[0] < 0);  // still forward: wheel 0 turns backwards
  // The sequence jumps from 0 to 5: frames 1 (the corrupted one) to 4 count as lost.
  rig.sequence = 5;
  rig.drain_tx();
  rig.send(drive(1.0F, 0, 0));
  rig.run_ms(1);
  FW_CHECK_EQ(rig.robot.status().packets_lost, 4);
  protocol::Frame out;
  FW_REQUIRE(rig.board.tx.pop(out));
  protocol::FeedbackFrame fb;
  FW_REQUIRE(protocol::decode(out.data(), out.size(), fb) == protocol::DecodeError::None);
  FW_CHECK_EQ(fb.robots[0].packets_lost, 4);
  FW_CHECK_EQ(fb.robots[0].last_sequence, 5);
}

void answers_its_own_slot_with_feedback(Context& ctx) {
  Rig rig;
  rig.board.battery = 15.8F;
  rig.board.capacitor = 120;
  rig.board.ball = true;
  CommandFrame other;
  other.sequence = 9;
  other.count = 2;
  other.robots[0] = {1, false, false, 1, 0, 0, KickKind::None, 0, 0};
  other.robots[1] = {2, false, false, 1, 0, 0, KickKind::None, 0, 0};
  rig.board.rx.push(protocol::encode(other));
  rig.run_ms(2);
  FW_CHECK_EQ(rig.board.sent, 0);  // not addressed: silent
  FW_CHECK(!rig.robot.status().driving);
  CommandFrame mine = other;
  mine.sequence = 10;
  mine.count = 3;
  mine.robots[2] = drive(0.3F, 0, 0);
  rig.board.rx.push(protocol::encode(mine));
  rig.run_ms(1);
  FW_REQUIRE(rig.board.sent == 1);
  protocol::Frame out;
  FW_REQUIRE(rig.board.tx.pop(out));
  protocol::FeedbackFrame fb;
  FW_REQUIRE(protocol::decode(out.data(), out.size(), fb) == protocol::DecodeError::None);
  FW_CHECK_EQ(fb.count, 1);
  FW_CHECK_EQ(fb.robots[0].id, 5);
  FW_CHECK(fb.robots[0].ball_in_dribbler);
  FW_CHECK_NEAR(fb.robots[0].battery_v, 15.8, 0.001);
  FW_CHECK_NEAR(fb.robots[0].capacitor_v, 120.0, 0.1);
  FW_CHECK_EQ(fb.robots[0].last_sequence, 10);
  FW_CHECK(rig.robot.status().driving);
}

void tipped_over_unpowers_and_discharges(Context& ctx) {
  Rig rig;
  FW_REQUIRE(charge_up(rig));
  rig.command = drive(1.0F, 0, 0, true);
  rig.run_ms(300);
  rig.board.accel[0] = 9.0F;  // lying on its side
  rig.board.accel[2] = 1.0F;
  rig.run_ms(50);
  FW_CHECK(rig.robot.status().fault == protocol::Fault::None);  // one bump is no fault
  rig.run_ms(100);
  FW_CHECK(rig.robot.status().fault == protocol::Fault::Tipped);
  FW_CHECK(!rig.board.powered());
  FW_CHECK(rig.board.discharging);
  FW_CHECK(!rig.board.charging);
  // Upright again: drives after recover_s.
  rig.board.accel[0] = 0;
  rig.board.accel[2] = 9.81F;
  rig.run_ms(500);
  FW_CHECK(rig.robot.status().fault == protocol::Fault::Tipped);
  rig.run_ms(700);
  FW_CHECK(rig.robot.status().fault == protocol::Fault::None);
  FW_CHECK(rig.board.powered());
}

void not_finite_values_unpower(Context& ctx) {
  Rig rig;
  rig.command = drive(1.0F, 0, 0, true);
  rig.streaming = true;
  rig.run_ms(300);
  rig.board.accel[1] = NAN;
  rig.run_ms(1);
  FW_CHECK(rig.robot.status().fault == protocol::Fault::NotFinite);
  FW_CHECK(!rig.board.powered());
  rig.board.accel[1] = 0;
  // A broken capacitor measurement: never charge blind, discharge.
  Rig cap;
  cap.command = drive(0, 0, 0, true);
  cap.streaming = true;
  cap.run_ms(50);
  FW_CHECK(cap.board.charging);
  cap.board.capacitor_nan = true;
  cap.run_ms(2);
  FW_CHECK(!cap.board.charging);
  FW_CHECK(cap.board.discharging);
}

void invalid_configuration_never_drives(Context& ctx) {
  RobotConfig c = Rig::config();
  c.geometry.wheel_radius_m = 0;
  Rig rig(c);
  rig.command = drive(1.0F, 0, 0, true);
  rig.streaming = true;
  rig.run_ms(300);
  FW_CHECK(!rig.robot.status().configured);
  FW_CHECK(!rig.board.powered());
  FW_CHECK(!rig.board.charging);
  FW_CHECK(rig.max_wheel_speed() < 1e-3F);
}

void command_timeout_is_at_most_250ms(Context& ctx) {
  RobotConfig c = Rig::config();
  c.command_timeout_s = 1.0F;
  Rig rig(c);
  rig.command = drive(0.5F, 0, 0);
  rig.streaming = true;
  rig.run_ms(300);
  rig.streaming = false;
  const int last_frame = (rig.ms - 1) / 10 * 10;
  while (rig.ms < last_frame + 240) rig.tick();
  FW_CHECK(rig.robot.status().link_alive);
  while (rig.ms < last_frame + 260) rig.tick();
  FW_CHECK(!rig.robot.status().link_alive);
}

void shutdown_stops_and_discharges(Context& ctx) {
  Rig rig;
  FW_REQUIRE(charge_up(rig));
  rig.command = drive(0.5F, 0, 0, true);
  rig.run_ms(300);
  rig.robot.shutdown();
  rig.run_ms(1000);
  FW_CHECK(!rig.robot.status().driving);
  FW_CHECK(rig.max_wheel_speed() < 0.5F);
  FW_CHECK(rig.board.capacitor < 30);
}

}  // namespace

const Case kCoreCases[] = {
    {"Kinematics", "RoundTrip", kinematics_round_trip},
    {"Kinematics", "WheelSpeeds", kinematics_wheel_speeds},
    {"Kinematics", "ConfigurableAndInvalid", kinematics_configurable_and_invalid},
    {"WheelControl", "SpeedEstimateFromCounts", speed_estimate_from_counts},
    {"WheelControl", "PiDoesNotWindUp", pi_does_not_wind_up},
    {"ClosedLoop", "WheelSpeedStepSettles", wheel_speed_step_settles},
    {"ClosedLoop", "PacketsStopWheelsAtZeroWithinTimeout", packets_stop_wheels_at_zero_within_timeout},
    {"ClosedLoop", "KickerChargesOnLiveLinkDischargesOnLoss",
     kicker_charges_only_on_live_link_and_discharges_on_loss},
    {"Kicker", "FlatKickFiresPulseFromTableOnce", flat_kick_fires_pulse_from_table_once},
    {"Kicker", "ChipInterpolatesAndWaitsForTheBall", chip_kick_interpolates_and_waits_for_the_ball},
    {"Kicker", "NoKickWithoutChargeOrLink", no_kick_without_charge_or_link},
    {"Kicker", "LowBatteryDischarges", low_battery_discharges},
    {"Robot", "HaltStopsAtOnce", halt_stops_at_once},
    {"Robot", "StopFlagBrakes", stop_flag_brakes},
    {"Robot", "BadFramesIgnoredAndLossesCounted", bad_frames_ignored_and_losses_counted},
    {"Robot", "AnswersItsOwnSlotWithFeedback", answers_its_own_slot_with_feedback},
    {"Robot", "InvalidConfigurationNeverDrives", invalid_configuration_never_drives},
    {"Robot", "CommandTimeoutIsAtMost250ms", command_timeout_is_at_most_250ms},
    {"Robot", "ShutdownStopsAndDischarges", shutdown_stops_and_discharges},
    {"Watchdog", "TippedOverUnpowersAndDischarges", tipped_over_unpowers_and_discharges},
    {"Watchdog", "NotFiniteValuesUnpower", not_finite_values_unpower},
};
const int kCoreCaseCount = sizeof kCoreCases / sizeof kCoreCases[0];

}  // namespace tiki::fw::test
