// Reads a simulator's replies (RobotControlResponse, SimulatorResponse) in both forms seen on the
// wire: the deployed simulators' (grSim, ER-Force: the robot id a plain number, an error's message
// at field 2; what tiki sends) and the league's current files' (the id a RobotId with a team, the
// message at field 3). A field of the other form's wire type lands in protobuf's unknown fields,
// so each form's parse keeps exactly what that form declares.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ssl_gc_common.pb.h"

namespace tiki::proto {

struct SimError {
  std::string code;     // empty when the simulator sent none
  std::string message;  // empty when it sent none (grSim leaves some out)
  // "code: message", with "no code" / "no message" for what is missing.
  std::string text() const;
};

struct SimFeedback {
  std::uint32_t id = 0;
  ssl::Team team = ssl::UNKNOWN;  // the league's form may name it; the deployed one never does
  bool dribbler_ball_contact = false;
};

struct RobotReply {
  std::vector<SimFeedback> feedback;
  std::vector<SimError> errors;
  std::uint32_t without_id = 0;  // feedback entries with no robot id in either form
};

// nullopt when the bytes are neither form.
std::optional<RobotReply> read_robot_control_response(std::span<const std::uint8_t> bytes);
std::optional<std::vector<SimError>> read_simulator_response(std::span<const std::uint8_t> bytes);

}  // namespace tiki::proto
