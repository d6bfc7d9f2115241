// tiki-gc's loop around the Match: the field in (sim/truth, or the cameras' SSL-Vision packets
// through the world model's filters: vision_truth.hpp), Referee packets out at their rate and at once on a
// change, the teleports the match asks for sent to the simulator and their answers watched, the
// health of both inputs, and the summary at the end. No sockets, DDS or clock of its own: the caller
// hands samples and datagrams in and sends the bytes that come out.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/gc/match.hpp"
#include "tiki/gc/vision_truth.hpp"
#include "tiki/idl/topics.hpp"

namespace tiki::gc {

// Where the packets go (the defaults stay on loopback).
struct NetworkSettings {
  std::string group = "224.5.23.1";  // the Referee packets' multicast group
  int port = 10003;
  std::string interface = "lo";
  std::string sim_address = "127.0.0.1";
  int sim_control_port = 10300;
  std::string bind_address = "127.0.0.1";  // of the socket that talks to the simulator
  std::string vision_group = "224.5.23.2";  // the cameras' (truth_source vision)
  int vision_port = 10020;
  std::string vision_interface = "lo";
  // All throw ConfigError when the port is out of range.
  Endpoint referee_to() const;
  Endpoint sim_to() const;
  Endpoint vision_from() const;
};

struct ControllerSettings {
  Settings match;  // its ball and robot come from the physics file, first_kickoff from below
  std::string first_kickoff = name_of(Settings{}.first_kickoff);  // blue or yellow
  double rate_hz = 10.0;          // Referee packets per second
  std::string truth_source = "sim";  // sim: sim/truth; vision: the cameras (any simulator, a field)
  double truth_timeout_s = 1.0;   // no truth for this long: degraded
  double duration_s = 0.0;        // stop after this long; 0: run until stopped
  bool end_with_match = false;    // stop once the match is over (POST_GAME)
  std::string summary_path;       // the summary (JSON) is written here at the end; empty: not
  // Timeouts the teams ask for, "team:seconds" after the start by the match's clock, comma-separated
  // (e.g. "blue:60,yellow:200"); each begins at the next stoppage.
  std::string timeout_requests;
};

// blue or yellow; throws ConfigError naming the parameter otherwise.
Team team_named(const std::string& text, const char* parameter);

struct TimeoutRequest {
  Team team;
  double at_s;  // after the start, by the match's clock
};
// "blue:60,yellow:200"; throws ConfigError naming the parameter on anything else.
std::vector<TimeoutRequest> timeout_requests_from(const std::string& text, const char* parameter);

// The two clocks: wall (the packets' timestamps) and steady (timeouts and the match until the
// simulator speaks; never jumps).
struct Clock {
  std::function<double()> wall = now_s;
  std::function<double()> steady = steady_s;
};

class GameController {
 public:
  struct Outputs {
    std::function<void(std::span<const std::uint8_t>)> referee;    // one Referee packet
    std::function<void(std::span<const std::uint8_t>)> simulator;  // one SimulatorCommand
  };
  // sim_name: the simulator's control address, for logs. Throws ConfigError (or
  // std::invalid_argument from the Match) on settings it cannot run with.
  GameController(const ControllerSettings& settings, const Physics& physics, std::string sim_name,
                 Outputs outputs, Clock clock = {});

  void on_truth(const tiki_msg_SimTruth& sample);
  // An SSL-Vision wrapper packet received at t_received (this host's clock) from sender.
  void on_vision(std::span<const std::uint8_t> packet, double t_received, const std::string& sender);
  bool from_vision() const { return from_vision_; }
  void on_sim_response(std::span<const std::uint8_t> bytes, const sockaddr_in& from);
  // The match's timed steps (every 10 ms, whether truth comes or not).
  void update();
  // The Referee packet of now (every 1/rate_hz s, besides those sent at once on a change).
  void send_referee();
  // Once a second: what is wrong ("" when nothing is); warns once when the simulator stopped
  // answering teleports.
  std::string check_health();
  // The end of the run: the summary, written to summary_path when one is set, and logged.
  void finish();

  const Match& match() const { return match_; }
  std::uint64_t teleports_sent() const { return teleports_sent_; }
  std::uint64_t answers() const { return answers_; }

  static constexpr double kUpdatePeriodS = 0.01;
  static constexpr double kHealthPeriodS = 1.0;
  // A teleport unanswered this long: the simulator's control port is silent.
  static constexpr double kAnswerTimeoutS = 1.0;
  // The most simulated time one truth sample may advance the match (a paused simulator's gap).
  static constexpr double kMaxTruthStepS = 0.5;

 private:
  void take(const Truth& t);
  void flush();

  const ControllerSettings& settings_;
  bool from_vision_;
  std::string sim_name_;
  Outputs out_;
  Clock clock_;
  Match match_;
  BadInput bad_truth_{"gc sim/truth"};
  BadInput bad_vision_{"gc vision"};
  VisionTruth vision_;
  BadInput bad_control_;
  std::uint64_t teleports_sent_ = 0, answers_ = 0;
  double unanswered_since_ = -1;  // steady s of the oldest unanswered teleport
  bool warned_silent_ = false;
  std::set<std::string> refusals_logged_;  // error codes from the simulator, each logged once
  double last_truth_ = -1;        // steady s
  double match_t_;                // s, the match's clock: the simulator's time once it speaks
  double last_t_sim_ = -1;        // s, the last sample's simulated time
  double match_start_;            // s, the match's clock at the start
  std::vector<TimeoutRequest> timeouts_;  // not yet asked for, in the order given
};

}  // namespace tiki::gc
