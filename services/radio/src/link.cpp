#include "tiki/radio/link.hpp"

#include "tiki/common/config.hpp"
#include "tiki/radio/serial_link.hpp"
#include "tiki/radio/udp_link.hpp"

namespace tiki::radio {

LinkKind link_kind(const LinkSettings& s) {
  if (s.backend == "sim") return LinkKind::Sim;
  if (s.backend == "serial") return LinkKind::Serial;
  if (s.backend == "grsim") return LinkKind::GrSim;
  throw ConfigError("backend '" + s.backend + "' is not known (sim, serial, grsim)");
}

Team our_team(const LinkSettings& s) {
  if (s.our_color == "blue") return Team::Blue;
  if (s.our_color == "yellow") return Team::Yellow;
  throw ConfigError("our_color must be blue or yellow, not '" + s.our_color + "'");
}

std::uint16_t checked_port(int port, const char* name) {
  if (port < 1 || port > 65535) throw ConfigError(std::string(name) + ": port out of range");
  return static_cast<std::uint16_t>(port);
}

std::unique_ptr<Link> open_link(const LinkSettings& s) {
  const LinkKind kind = link_kind(s);
  const Team team = our_team(s);
  if (kind == LinkKind::Serial) {
    return std::make_unique<SerialLink>(s.serial_device, s.serial_baud, s.serial_retry_s);
  }
  const int port = kind == LinkKind::GrSim    ? s.grsim_port
                   : team == Team::Blue ? s.sim_blue_port
                                        : s.sim_yellow_port;
  const Endpoint target{kind == LinkKind::GrSim ? s.grsim_address : s.sim_address,
                        checked_port(port, "target port")};
  return std::make_unique<UdpLink>(s.bind_address, target, kind != LinkKind::GrSim);
}

}  // namespace tiki::radio
