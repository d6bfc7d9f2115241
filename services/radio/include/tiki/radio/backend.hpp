// What every radio backend shares: one tick's output per robot (SI units, already validated) going
// out, feedback per robot coming back. A backend only encodes and decodes bytes; the service owns
// the link (a UDP socket for the simulation protocol and grSim, a serial port for the dongle), so
// every backend is testable without sockets.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tiki/model/robot.hpp"

extern "C" {
#include "control.h"
}

namespace tiki::radio {

// Robot ids per team, as the league's patterns and tiki's sequences allow.
inline constexpr int kMaxRobotId = model::kMaxRobotsPerTeam - 1;

enum class Kick : std::uint8_t { None, Flat, Chip };

// What one robot is told in one packet.
struct RobotOutput {
  std::uint8_t id = 0;
  double forward_mps = 0;     // robot frame, towards the dribbler
  double left_mps = 0;
  double angular_radps = 0;   // counter-clockwise
  Kick kick = Kick::None;     // None in every packet but the first one after a kick command
  double kick_speed_mps = 0;  // 0 unless kick != None
  double dribbler = 0;        // 0..1 of the dribbler's top speed
  bool stop = false;          // its command went stale: everything above is zero
  double t_issued = 0;        // s (now_s clock), the command's t_issued; 0 for a stop
  bool charge = false;        // the kicker may charge (fresh command, not halted, charging on)
  bool halt = false;          // stopped because the game is halted (a robot radio says so too)
  double t_capture = 0;       // s, capture time of the world state it was computed for; 0: unknown
};

// What one robot reported, as radio/feedback carries it.
struct Feedback {
  std::uint8_t id = 0;
  bool ball_in_dribbler = false;
  double battery_v = -1;      // negative: the backend does not know
  double capacitor_v = -1;
  bool kick_done = false;
  std::uint32_t packets_lost = 0;
  double t_received = 0;      // s (now_s clock)
};

// One reply from the link.
struct Reply {
  std::vector<Feedback> feedback;
  std::vector<std::string> errors;  // what the peer reported as wrong ("code: message")
  std::uint32_t dropped = 0;        // feedback entries refused (bad id, the other team's robot)
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::string_view name() const = 0;
  // One packet carrying every robot of one tick.
  virtual std::vector<std::uint8_t> encode(std::span<const RobotOutput> robots) const = 0;
  // Decodes a reply received at t_received; false (with why) when it is malformed.
  virtual bool decode(std::span<const std::uint8_t> bytes, double t_received, Reply& out,
                      std::string& why) const = 0;
};

// The radio/feedback sample of one robot's feedback.
tiki_msg_RobotFeedback to_msg(const Feedback& f);

}  // namespace tiki::radio
