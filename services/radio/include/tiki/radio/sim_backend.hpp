// The SSL simulation protocol backend: RobotControl to the simulator's blue (10301) or yellow
// (10302) port, RobotControlResponse back on the same socket, read in both forms (the id as a
// plain number, as grSim and ER-Force send it, or as the league's RobotId; an error's message at
// field 2 or 3). The protocol's units: m/s, rad/s, kick speed m/s, kick angle in degrees,
// dribbler in rpm.
#pragma once

#include <numbers>

#include "tiki/model/robot.hpp"
#include "tiki/radio/backend.hpp"

namespace tiki::radio {

enum class Team : std::uint8_t { Blue, Yellow };

struct SimOptions {
  Team team = Team::Blue;
  double chip_angle_deg = model::RobotParams{}.chip_elevation * 180.0 / std::numbers::pi;  // a chip's kick angle
  double max_dribbler_rpm = 10000;  // dribbler 1.0
};

class SimBackend final : public Backend {
 public:
  explicit SimBackend(SimOptions options) : options_(options) {}
  void set_options(const SimOptions& options) { options_ = options; }
  const SimOptions& options() const { return options_; }

  std::string_view name() const override { return "sim"; }
  std::vector<std::uint8_t> encode(std::span<const RobotOutput> robots) const override;
  bool decode(std::span<const std::uint8_t> bytes, double t_received, Reply& out,
              std::string& why) const override;

 private:
  SimOptions options_;
};

}  // namespace tiki::radio
