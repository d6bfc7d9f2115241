#include "tiki/radio/udp_link.hpp"

#include <cerrno>
#include <cstring>

#include <spdlog/spdlog.h>

namespace tiki::radio {

UdpLink::UdpLink(const std::string& bind_address, const Endpoint& target, bool answers)
    : target_(target.sockaddr()),  // throws on a bad address
      name_(target.str()),
      answers_(answers) {
  socket_ = UdpSocket::bound(bind_address, 0);
}

std::string UdpLink::silence_problem() const {
  return answers_ ? "no reply from the simulator at " + name_ : "";
}

bool UdpLink::send(std::span<const std::uint8_t> bytes, double) {
  const bool ok = socket_.send_to(bytes, target_);
  if (!ok && !failing_) spdlog::warn("send to {} failed: {}", name_, std::strerror(errno));
  failing_ = !ok;
  return ok;
}

bool UdpLink::is_peer(const sockaddr_in& from) const {
  return from.sin_addr.s_addr == target_.sin_addr.s_addr && from.sin_port == target_.sin_port;
}

}  // namespace tiki::radio
