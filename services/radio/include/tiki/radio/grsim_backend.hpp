// grSim's legacy command port (20011): one grSim_Packet with grSim_Commands per tick, in grSim's
// units (m/s, rad/s; a chip kick split into kickspeedx and kickspeedz by the chip angle; the
// dribbler only on or off). grSim sends robot status to a port of its own (30011/30012) in a
// message that idl/proto does not carry, so this backend reads no replies.
#pragma once

#include <numbers>

#include "tiki/model/robot.hpp"
#include "tiki/radio/backend.hpp"
#include "tiki/radio/sim_backend.hpp"

namespace tiki::radio {

struct GrSimOptions {
  Team team = Team::Blue;
  double chip_angle_deg = model::RobotParams{}.chip_elevation * 180.0 / std::numbers::pi;  // a chip's kick angle
  double dribbler_on_above = 0.0;  // dribbler (0..1) above this turns grSim's spinner on
};

class GrSimBackend final : public Backend {
 public:
  explicit GrSimBackend(GrSimOptions options) : options_(options) {}
  void set_options(const GrSimOptions& options) { options_ = options; }

  std::string_view name() const override { return "grsim"; }
  std::vector<std::uint8_t> encode(std::span<const RobotOutput> robots) const override;
  bool decode(std::span<const std::uint8_t> bytes, double t_received, Reply& out,
              std::string& why) const override;

 private:
  GrSimOptions options_;
};

}  // namespace tiki::radio
