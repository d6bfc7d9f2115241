// A simulator's robot port or grSim's command port: one datagram per tick, replies from the peer
// only (anything else is counted as bad input by the Radio).
#pragma once

#include "tiki/common/udp.hpp"
#include "tiki/radio/link.hpp"

namespace tiki::radio {

class UdpLink final : public Link {
 public:
  // Binds a socket to bind_address (any free port). answers: whether the peer replies (grSim does
  // not). Throws on a bad address.
  UdpLink(const std::string& bind_address, const Endpoint& target, bool answers);

  const std::string& name() const override { return name_; }
  std::string silence_problem() const override;
  bool send(std::span<const std::uint8_t> bytes, double now) override;
  int datagram_fd() const override { return socket_.fd(); }
  bool is_peer(const sockaddr_in& from) const override;

 private:
  UdpSocket socket_;
  sockaddr_in target_{};
  std::string name_;
  bool answers_;
  bool failing_ = false;  // the last send failed (logged once per failure run)
};

}  // namespace tiki::radio
