// tiki-sim's running simulation: the world advanced in fixed steps as fast as the simulated time
// owed since the last tick (times the simulation speed), the cameras' frames at their rate and
// latency, the ground truth at its rate, and the simulation protocol's datagrams answered. No
// sockets, DDS or clock of its own: the caller hands datagrams in and sends what comes out.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/sim/protocol.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

// Everything tiki-sim's parameters set but the network. The field comes from the division and the
// robots' and ball's physics from the physics file: `world`'s field, markings, robot and ball are
// not read.
struct Settings {
  std::string division = "A";      // A or B
  double simulation_speed = 1.0;   // at the start (the control port changes it)
  WorldConfig world;
  VisionConfig vision;
  int seed = 1;                    // vision.seed, as a parameter can hold it
  double vision_rate_hz = 60.0;    // frames per simulated second, each camera
  double truth_rate_hz = 100.0;    // ground truth per simulated second
  std::string realism = "None";    // the realism profile the values came from (main's parameter)
  double command_loss = 0.0;       // probability a team's RobotControl datagram is lost (ignored)
  double reply_loss = 0.0;         // probability its answer is lost (not sent)
};

// A or B; throws std::invalid_argument on anything else.
Division division_named(const std::string& name);

// Where tiki-sim listens and sends (the defaults stay on loopback).
struct NetworkSettings {
  std::string bind_address = "127.0.0.1";
  int control_port = 10300;
  int blue_port = 10301;
  int yellow_port = 10302;
  int grsim_port = 20011;
  std::string vision_address = "224.5.23.2";
  int vision_port = 10020;
  std::string vision_interface = "lo";
};

// A port parameter's value; throws std::invalid_argument naming it when out of 1..65535.
std::uint16_t checked_port(int value, const char* name);

class Simulation {
 public:
  struct Outputs {
    // One vision packet due now; false when it could not be sent.
    std::function<bool(const ssl::SSL_WrapperPacket&)> vision;
    std::string vision_target;  // where they go, for the log
    std::function<void(const World&)> truth;  // the ground truth is due
  };
  // settings must outlive the Simulation (live vision settings are read from it on
  // apply_live_settings). clock: steady seconds. Throws std::invalid_argument on settings it
  // cannot run with.
  Simulation(const Settings& settings, const Physics& physics, Outputs outputs,
             std::function<double()> clock = steady_s);

  // The timer's tick, every step: steps the world by the time owed since the last tick. Returns
  // the degraded state's text ("" when it kept up).
  std::string tick();
  double step_period_s() const { return world_.dt(); }

  // Datagrams from `from` on the control port, a team's port and grSim's port; the first two
  // return the answer to send back (a team's none when the command or the answer was lost).
  std::vector<std::uint8_t> on_control(std::span<const std::uint8_t> bytes, const sockaddr_in& from);
  std::optional<std::vector<std::uint8_t>> on_robot_control(Team team, std::span<const std::uint8_t> bytes,
                                                            const sockaddr_in& from);
  void on_grsim(std::span<const std::uint8_t> bytes, const sockaddr_in& from);

  // The live vision settings (noise, missed detections) changed: apply them; a value out of range
  // is refused with a warning.
  void apply_live_settings();

  const World& world() const { return world_; }
  const VisionBuilder& vision() const { return vision_; }
  double simulation_speed() const { return protocol_.simulation_speed(); }
  const BadInput& bad_input() const { return bad_; }
  // The end-of-run log line.
  std::string summary() const;
  // Datagrams lost on purpose (Settings::command_loss, reply_loss).
  std::uint64_t commands_lost() const { return commands_lost_; }
  std::uint64_t replies_lost() const { return replies_lost_; }

 private:
  void note_peer(const char* port, const sockaddr_in& from);
  void send_vision();

  const Settings& settings_;
  Outputs out_;
  std::function<double()> clock_;
  World world_;
  VisionBuilder vision_;
  VisionDelay vision_delay_;
  BadInput bad_{"sim"};
  Protocol protocol_;
  double vision_period_;
  double truth_period_;
  double next_vision_ = 0.0;  // simulation time of the next frame
  double next_truth_ = 0.0;
  double owed_ = 0.0;         // simulated seconds not stepped yet
  std::mt19937_64 loss_rng_;  // the losses' own stream, from the seed
  std::uint64_t commands_lost_ = 0, replies_lost_ = 0;
  double last_tick_;          // steady s
  bool vision_failing_ = false;
  std::map<std::string, std::set<std::string>> peers_;  // per port, every sender seen
};

}  // namespace tiki::sim
