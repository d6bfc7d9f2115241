// The SSL simulation protocol as tiki-sim speaks it: RobotControl from a team (its own port) sets
// that team's robot commands and is answered with a RobotControlResponse (feedback for every robot
// of the team, errors for what was refused); SimulatorCommand (the control port) teleports the ball
// and robots, sets the simulation speed and takes robot specs (SimulatorConfig.robot_specs: each
// robot's body, limits, dribbler bar and kicker), answered with a SimulatorResponse. Bytes in, messages
// out, no sockets. Replies go out in the deployed simulators' form (ssl_simulation_deployed.proto:
// the id a plain number, an error's message at field 2), which grSim's and ER-Force's own files
// read. The protocol's units are SI except kick angle (degrees) and dribbler (rpm): converted
// here, once. grSim's legacy packet (its port 20011) carries robot commands (m/s, rad/s;
// kick speeds split into flat and upward m/s) and replacements (m, m/s, robot direction in
// degrees); it has no answer.
#pragma once

#include <cstdint>
#include <span>

#include "grSim_Packet.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_deployed.pb.h"
#include "tiki/common/bad_input.hpp"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

// SimulatorError codes tiki-sim answers with.
namespace error_code {
inline constexpr const char* kInvalidMessage = "INVALID_MESSAGE";  // bytes do not decode
inline constexpr const char* kUnknownRobot = "UNKNOWN_ROBOT";      // no such robot on the field
inline constexpr const char* kInvalidCommand = "INVALID_COMMAND";  // NaN, inf or out of range
inline constexpr const char* kUnsupported = "UNSUPPORTED";         // valid, but not simulated
inline constexpr const char* kInvalidTeleport = "INVALID_TELEPORT";
inline constexpr const char* kInvalidSpeed = "INVALID_SIMULATION_SPEED";
inline constexpr const char* kInvalidSpec = "INVALID_ROBOT_SPEC";
}  // namespace error_code

inline constexpr double kMaxSimulationSpeed = 100.0;
// rad/s of the dribbler when a grSim command turns its spinner on (grSim's is on or off).
inline constexpr double kGrSimDribbler = 100.0;

class Protocol {
 public:
  Protocol(World& world, BadInput& bad) : world_(world), bad_(bad) {}

  // One RobotControl datagram received on `team`'s port.
  ssl::deployed::RobotControlResponse robot_control(Team team, std::span<const std::uint8_t> bytes);
  // One SimulatorCommand datagram received on the control port.
  ssl::deployed::SimulatorResponse simulator_command(std::span<const std::uint8_t> bytes);
  // One grSim_Packet datagram (grSim's legacy port); what is refused is counted in BadInput.
  void grsim_packet(std::span<const std::uint8_t> bytes);

  // Simulated seconds per real second (0: paused), as last set over the control port.
  double simulation_speed() const { return speed_; }
  void set_simulation_speed(double speed) { speed_ = speed; }

 private:
  // Applies one robot command; false (with an error in `out`, counted) when refused.
  bool apply(Team team, const ssl::RobotCommand& in, ssl::deployed::RobotControlResponse& out);
  void robot_spec(const ssl::RobotSpecs& in, ssl::deployed::SimulatorResponse& out);
  void teleport_ball(const ssl::TeleportBall& t, ssl::deployed::SimulatorResponse& out);
  void teleport_robot(const ssl::TeleportRobot& t, ssl::deployed::SimulatorResponse& out);
  void grsim_command(Team team, const ssl::grSim_Robot_Command& in);
  void grsim_ball(const ssl::grSim_BallReplacement& in);
  void grsim_robot(const ssl::grSim_RobotReplacement& in);

  World& world_;
  BadInput& bad_;
  double speed_ = 1.0;
};

}  // namespace tiki::sim
