// tiki-radio's logic: takes control/command and game/referee, sends every robot's newest command
// on each tick through a link (stale ones as stops, all stops at once on HALT), turns replies into
// feedback, and says whether the link is healthy. No DDS, sockets or clock of its own: the caller
// hands samples in, gets feedback, ticks and health out through callbacks, and may give a clock.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <span>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/radio/backend.hpp"
#include "tiki/radio/command_table.hpp"
#include "tiki/radio/link.hpp"

namespace tiki::radio {

struct Settings {
  LinkSettings link;
  // "set": a packet as soon as the commands of one world state are all in (or set_wait_s after
  // the first of them), the timer only resending after resend_s without one; "tick": a packet
  // every 1/rate_hz, whatever came in (the fixed-rate way, kept as a reference).
  std::string send_on = "set";
  double set_wait_s = 0.002;        // an incomplete set goes out this long after its first command
  double resend_s = 0.05;           // "set": nothing sent this long, the timer sends (stops, HALT)
  double rate_hz = 100.0;           // the timer's rate ("tick": every robot's command this often)
  // A robot whose newest command is older is sent a stop: with the 100 Hz watchdog the stop leaves
  // within 100 ms of the last command (8 frames missed at 100 Hz).
  double command_timeout_s = 0.08;
  // Commands may ask this much more than the robots' top speed (physics ours.max_speed): a
  // controller may briefly ask more than a robot can do, and the robot clips it itself.
  double speed_margin_mps = 1.0;
  double max_angular_radps = 10.0;
  double max_dribbler_rpm = 10000.0; // dribbler speed sent for dribbler 1.0 (sim)
  bool charge_kickers = true;        // robots with a fresh command may charge (serial)
  bool charge_in_halt = false;       // and may go on charging during HALT (serial)
  double response_timeout_s = 1.0;   // no reply for this long: degraded (0: never)
};

// The two clocks: steady (staleness, timeouts; never jumps) and wall (message time stamps).
struct Clock {
  std::function<double()> steady = steady_s;
  std::function<double()> wall = now_s;
};

// What the radio hands back to the service.
struct Outputs {
  std::function<void(const Feedback&)> feedback;  // one robot's reply (radio/feedback)
  // A packet went out; latency_s from the oldest fresh command's capture time (its world
  // state's camera frame; t_issued where unknown), negative when none is fresh.
  std::function<void(double latency_s)> sent;
  // After every tick: what is wrong with the link, empty when nothing is.
  std::function<void(const std::string& problem)> health;
  // Call on_wake() after delay_s (an incomplete command set's deadline).
  std::function<void(double delay_s)> wake_after;
};

class Radio {
 public:
  // settings is read at every use (live parameters write it) and must outlive the Radio, as must
  // link. The command bounds come from physics: ours.max_speed (plus speed_margin_mps) and
  // ball.max_speed; so does a chip's angle (ours.chip_elevation, for simulators). Throws ConfigError on settings it cannot run with.
  Radio(const Settings& settings, const Physics& physics, Link& link, Outputs outputs,
        Clock clock = {});
  ~Radio();
  Radio(const Radio&) = delete;
  Radio& operator=(const Radio&) = delete;

  // Takes one robot's command; with send_on "set", sends at once when it completes its frame's set.
  void on_command(const tiki_msg_RobotCommand& cmd);
  // The deadline of an incomplete set asked by wake_after: sends it if still incomplete.
  void on_wake();
  // HALT stops every robot at once (a tick right away), not at the next tick.
  void on_referee(const tiki_msg_RefereeState& referee);
  // A datagram on the link's socket: a reply when it comes from the peer, else bad input.
  void on_datagram(std::span<const std::uint8_t> bytes, const sockaddr_in& from);
  // One reply (a datagram, or a frame of the serial line).
  void on_reply(std::span<const std::uint8_t> bytes);
  // The timer: every 1/rate_hz seconds (sends always with "tick", as a watchdog with "set").
  void tick();
  // Packets sent so far.
  std::uint64_t packets() const { return packets_; }

  double period_s() const { return 1.0 / settings_.rate_hz; }
  // The limits commands are checked against now.
  Limits limits() const;
  const CommandTable& table() const { return table_; }
  const BadInput& bad_replies() const { return bad_replies_; }
  // The kinds of error the peer reported that were logged (once each).
  const std::set<std::string>& reported_errors() const { return reported_; }
  // One line for the start-up log.
  std::string summary() const;

 private:
  void apply_settings();
  bool reactive() const { return settings_.send_on == "set"; }
  void send();  // every robot's newest command (stale ones as stops) in one packet, now
  void receive(double now);  // the link's replies (serial: what the line holds)
  void update_health(double now);

  const Settings& settings_;
  double robot_max_speed_mps_;
  double ball_max_speed_mps_;
  double chip_angle_deg_;
  Link& link_;
  Outputs out_;
  Clock clock_;
  LinkKind kind_;
  Team team_;
  std::unique_ptr<Backend> backend_;
  CommandTable table_;
  BadInput bad_replies_;
  std::set<std::string> reported_;  // peer errors already logged, by kind
  double first_send_ = -1;          // steady s
  double last_reply_ = -1;
  bool send_failing_ = false;
  // The command set being gathered ("set"): its world frame, commands in, when the first came.
  bool set_open_ = false;
  std::uint64_t set_frame_ = 0;
  int set_in_ = 0;
  double set_first_ = -1;  // steady s
  double last_send_ = -1;  // steady s
  std::uint64_t packets_ = 0;
};

}  // namespace tiki::radio
