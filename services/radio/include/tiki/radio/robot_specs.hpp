// Our robots' specs for a simulator that accepts them (the simulation protocol's
// SimulatorConfig.robot_specs, on its control port), so the simulated robot is the one tiki plans
// for: each id's body, limits, dribbler bar and kicker from the physics file (the class, or the
// robot's own ours_<id> section). Sent at start and again now and then, so a simulator started
// later gets them too; the simulator's errors are read back.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tiki/common/physics.hpp"
#include "tiki/radio/sim_backend.hpp"

namespace tiki::radio {

// A SimulatorCommand holding the spec of every robot id of our team.
std::vector<std::uint8_t> robot_specs_command(const Physics& physics, Team team);

// The simulator's answer on the control port: its errors as "code: message" (none when it took
// them; ER-Force, which wants its own custom spec too, says why it did not); nullopt: bytes that
// are no SimulatorResponse.
std::optional<std::vector<std::string>> robot_specs_reply(std::span<const std::uint8_t> bytes);

}  // namespace tiki::radio
