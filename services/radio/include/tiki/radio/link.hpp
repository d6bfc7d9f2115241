// The link a tick's packet goes out on and replies come back on: a UDP socket (a simulator or grSim)
// or the radio dongle's serial line. A link moves bytes only; what they mean is the backend's.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "tiki/radio/sim_backend.hpp"

namespace tiki::radio {

// Where the packets go (tiki-radio's parameters of the same names).
struct LinkSettings {
  std::string backend = "sim";  // sim, serial or grsim
  std::string our_color = "blue";
  std::string sim_address = "127.0.0.1";
  int sim_blue_port = 10301;
  int sim_yellow_port = 10302;
  int sim_control_port = 10300;       // the simulator's control port: our robots' specs go there
  double robot_specs_period_s = 5.0;  // sim backend: specs sent at start and this often (0: never)
  std::string grsim_address = "127.0.0.1";
  int grsim_port = 20011;
  std::string bind_address = "127.0.0.1";  // the UDP packets leave from here (any free port)
  std::string serial_device = "/dev/ttyACM0";
  int serial_baud = 460800;
  double serial_retry_s = 1.0;  // a dongle that failed to open or went away is tried again after this
};

enum class LinkKind : std::uint8_t { Sim, Serial, GrSim };
// Both throw ConfigError on a name they do not know.
LinkKind link_kind(const LinkSettings& s);
Team our_team(const LinkSettings& s);
// A configured UDP port, or ConfigError naming the parameter.
std::uint16_t checked_port(int port, const char* name);

class Link {
 public:
  using ReplyFn = std::function<void(std::span<const std::uint8_t>)>;
  virtual ~Link() = default;
  // The device or address, for logs and the status.
  virtual const std::string& name() const = 0;
  // The degraded state's text when the peer stays silent; empty for a peer that never answers.
  virtual std::string silence_problem() const = 0;
  // One tick's packet at steady time now; false when it could not go out.
  virtual bool send(std::span<const std::uint8_t> bytes, double now) = 0;
  // Called on every tick before send: hands each reply that arrived since to fn (the serial line;
  // a UDP link's replies come through the loop, see datagram_fd).
  virtual void receive(double /*now*/, const ReplyFn& /*fn*/) {}
  // The socket whose datagrams the loop should hand to Radio::on_datagram; -1 for none.
  virtual int datagram_fd() const { return -1; }
  // Whether a datagram from `from` comes from the peer.
  virtual bool is_peer(const sockaddr_in& /*from*/) const { return false; }
};

// The link the settings name: a bound UDP socket or a serial line (opened at the first tick).
// Throws ConfigError on settings it cannot use (a port out of range, an unsupported baud rate).
std::unique_ptr<Link> open_link(const LinkSettings& s);

}  // namespace tiki::radio
