#include "tiki/common/udp.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>

namespace tiki {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error(what + ": " + std::strerror(errno));
}

in_addr parse_ipv4(const std::string& a) {
  in_addr out{};
  if (inet_pton(AF_INET, a.c_str(), &out) != 1) {
    throw std::runtime_error("not an IPv4 address: '" + a + "'");
  }
  return out;
}

int new_socket() {
  int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) fail("socket");
  return fd;
}

}  // namespace

sockaddr_in Endpoint::sockaddr() const {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr = parse_ipv4(address);
  return a;
}

Endpoint Endpoint::from(const sockaddr_in& a) {
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a.sin_addr, buf, sizeof buf);
  return {buf, ntohs(a.sin_port)};
}

unsigned interface_index(const std::string& name) {
  const unsigned idx = if_nametoindex(name.c_str());
  if (idx == 0) throw std::runtime_error("no network interface named '" + name + "'");
  return idx;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) close(fd_);
}

UdpSocket& UdpSocket::operator=(UdpSocket&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

UdpSocket UdpSocket::multicast_receiver(const std::string& group, std::uint16_t port,
                                        const std::string& interface_name) {
  UdpSocket s(new_socket());
  int one = 1;
  setsockopt(s.fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(s.fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  // Bound to the group address, so datagrams for other groups on the same port stay out.
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr = parse_ipv4(group);
  if (bind(s.fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    fail("bind " + group + ":" + std::to_string(port));
  }
  ip_mreqn m{};
  m.imr_multiaddr = parse_ipv4(group);
  m.imr_ifindex = static_cast<int>(interface_index(interface_name));
  if (setsockopt(s.fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
    fail("join " + group + " on " + interface_name);
  }
  return s;
}

namespace {

// The interface's first IPv4 address, so that datagrams name their real source.
std::optional<in_addr> interface_address(const std::string& name) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return std::nullopt;
  std::optional<in_addr> found;
  for (ifaddrs* i = list; i != nullptr && !found; i = i->ifa_next) {
    if (i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET && name == i->ifa_name) {
      found = reinterpret_cast<sockaddr_in*>(i->ifa_addr)->sin_addr;
    }
  }
  freeifaddrs(list);
  return found;
}

}  // namespace

UdpSocket UdpSocket::multicast_sender(const std::string& interface_name) {
  UdpSocket s(new_socket());
  if (auto addr = interface_address(interface_name)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr = *addr;
    if (bind(s.fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) fail("bind " + interface_name);
  }
  ip_mreqn m{};
  m.imr_ifindex = static_cast<int>(interface_index(interface_name));
  if (setsockopt(s.fd_, IPPROTO_IP, IP_MULTICAST_IF, &m, sizeof m) != 0) {
    fail("multicast interface " + interface_name);
  }
  unsigned char loop = 1, ttl = 1;
  setsockopt(s.fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  setsockopt(s.fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  return s;
}

UdpSocket UdpSocket::bound(const std::string& address, std::uint16_t port) {
  UdpSocket s(new_socket());
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr = parse_ipv4(address);
  if (bind(s.fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    fail("bind " + address + ":" + std::to_string(port));
  }
  return s;
}

bool UdpSocket::send_to(std::span<const std::uint8_t> data, const sockaddr_in& to) {
  const ssize_t n = sendto(fd_, data.data(), data.size(), 0,
                           reinterpret_cast<const sockaddr*>(&to), sizeof to);
  return n == static_cast<ssize_t>(data.size());
}

bool UdpSocket::send_to(std::span<const std::uint8_t> data, const Endpoint& to) {
  return send_to(data, to.sockaddr());
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return ntohs(a.sin_port);
}

}  // namespace tiki
