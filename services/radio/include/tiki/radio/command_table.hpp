// The newest command of every robot, checked before it can reach a robot, and what each robot is
// told on every tick: its command while fresh, a stop once it went stale, a kick only once.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/radio/backend.hpp"

namespace tiki::radio {

// tiki-radio fills them from its settings and the physics file (Radio::limits), so none is a copy
// of a robot's or the ball's limit here.
struct Limits {
  double max_speed_mps = 0;       // |(forward, left)|
  double max_angular_radps = 0;
  double max_kick_speed_mps = 0;
  double command_timeout_s = 0;   // older than this: the robot is sent a stop
};

// Why a command was refused: a BadInput kind and what was wrong.
struct Rejection {
  std::string kind;
  std::string detail;
};

// nullopt when the command may be sent.
std::optional<Rejection> validate(const tiki_msg_RobotCommand& cmd, const Limits& limits);

class CommandTable {
 public:
  explicit CommandTable(Limits limits) : limits_(limits) {}
  CommandTable(const CommandTable&) = delete;
  CommandTable& operator=(const CommandTable&) = delete;
  void set_limits(const Limits& limits) { limits_ = limits; }
  // HALT (game/referee): every robot is sent a stop, pending kicks are dropped, until it ends.
  // Commands are still taken (and age) meanwhile.
  void set_halt(bool halted) { halted_ = halted; }
  bool halted() const { return halted_; }
  // Whether robots with a fresh command may charge their kickers (and whether they may during a
  // HALT).
  void set_charging(bool charge, bool charge_in_halt) {
    charge_ = charge;
    charge_in_halt_ = charge_in_halt;
  }
  const Limits& limits() const { return limits_; }

  struct Accepted {
    std::optional<Rejection> rejected;  // set: dropped, the robot keeps its previous command
    bool first = false;                 // the first command ever of this robot
    bool resumed = false;               // the robot was stale and is commanded again
  };
  // A command that arrived at steady time now_s (steady_s clock: staleness never jumps). A refused
  // one is counted in bad_input() (which logs it, rate-limited).
  Accepted accept(const tiki_msg_RobotCommand& cmd, double now_s);

  struct Tick {
    std::vector<RobotOutput> robots;          // every robot ever heard of, by id
    std::vector<std::uint8_t> went_stale;     // robots whose command timed out on this tick
  };
  // What to send at steady time now_s. A pending kick goes out here, and only here. While halted
  // every robot gets a stop (halt set), fresh or not.
  Tick tick(double now_s);
  // Whether a robot's command has timed out since the last tick (its stop is due now).
  bool stop_due(double now_s) const;

  // Robots heard of so far.
  std::size_t size() const;
  const BadInput& bad_input() const { return bad_; }

 private:
  struct Entry {
    bool known = false;
    bool stale = false;
    tiki_msg_RobotCommand cmd{};
    Kick pending_kick = Kick::None;  // asked for by a sample and not sent yet
    double pending_kick_speed = 0;
    double received = 0;  // steady s
  };
  Limits limits_;
  bool halted_ = false;
  bool charge_ = true;
  bool charge_in_halt_ = false;
  BadInput bad_{"control/command"};
  std::array<Entry, kMaxRobotId + 1> robots_{};
};

}  // namespace tiki::radio
