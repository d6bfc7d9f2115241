// UDP sockets for the league's protocols: multicast (SSL-Vision, game controller) joined and sent on
// one named interface (default `lo`), and plain unicast (simulation protocol, grSim commands).
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <span>
#include <string>

namespace tiki {

struct Endpoint {
  std::string address;  // dotted IPv4
  std::uint16_t port = 0;
  sockaddr_in sockaddr() const;
  static Endpoint from(const sockaddr_in& a);
  std::string str() const { return address + ":" + std::to_string(port); }
};

class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  UdpSocket& operator=(UdpSocket&& o) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Joins group on the interface and listens on port (shared with other listeners on this host).
  static UdpSocket multicast_receiver(const std::string& group, std::uint16_t port,
                                      const std::string& interface_name);
  // Sends to a multicast group through the interface only, looped back to local listeners.
  static UdpSocket multicast_sender(const std::string& interface_name);
  // A unicast socket bound to address:port (port 0: any free port).
  static UdpSocket bound(const std::string& address, std::uint16_t port);

  bool send_to(std::span<const std::uint8_t> data, const Endpoint& to);
  bool send_to(std::span<const std::uint8_t> data, const sockaddr_in& to);
  int fd() const { return fd_; }
  std::uint16_t local_port() const;

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_ = -1;
};

// The interface index of a name such as "lo"; throws when there is no such interface.
unsigned interface_index(const std::string& name);

}  // namespace tiki
