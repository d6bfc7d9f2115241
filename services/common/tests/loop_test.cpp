// The loop checks the lifetimes of what it is handed: a reader destroyed or a socket closed while the
// loop still runs is a clear error, never a call into a dead object; nothing handed over and then
// released after run() returns is a problem. DDS and sockets: runs in a private network namespace.
#include <poll.h>
#include <sys/socket.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/udp.hpp"

namespace tiki {
namespace {

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

Endpoint local(const UdpSocket& s) { return {"127.0.0.1", s.local_port()}; }

// What arrives on s within timeout_s, read directly (not through a loop).
std::optional<std::string> receive(const UdpSocket& s, double timeout_s) {
  pollfd p{s.fd(), POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0) return std::nullopt;
  char buf[256];
  const ssize_t n = recv(s.fd(), buf, sizeof buf, MSG_DONTWAIT);
  if (n < 0) return std::nullopt;
  return std::string(buf, static_cast<std::size_t>(n));
}

TEST(Loop, DeliversDataAndDatagrams) {
  dds::Participant p(0);
  dds::Reader<tiki_msg_ServiceStatus> reader(p, topics::system_status);
  dds::Writer<tiki_msg_ServiceStatus> writer(p, topics::system_status);
  UdpSocket rx = UdpSocket::bound("127.0.0.1", 0);
  UdpSocket tx = UdpSocket::bound("127.0.0.1", 0);
  Loop loop(p);
  int samples = 0;
  std::string datagram;
  loop.on_data(reader, [&](auto& s) { samples += static_cast<int>(s.size()); });
  loop.on_datagram(rx.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    datagram.assign(b.begin(), b.end());
  });
  tiki_msg_ServiceStatus st{};
  writer.write(st);
  tx.send_to(bytes("hello"), local(rx));
  EXPECT_TRUE(loop.run_until([&] { return samples > 0 && !datagram.empty(); }, 5));
  EXPECT_EQ(datagram, "hello");
}

TEST(Loop, ReaderDestroyedWhileTheLoopRunsIsAnError) {
  dds::Participant p(0);
  Loop loop(p);
  bool called = false;
  {
    dds::Reader<tiki_msg_RobotCommand> reader(p, topics::control_command);
    loop.on_data(reader, [&](auto&) { called = true; });
  }
  try {
    loop.run_for(0.05);
    FAIL() << "no error for a destroyed reader";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find(topics::control_command.name), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(called);
}

TEST(Loop, ReaderDestroyedAfterRunReturnedIsFine) {
  dds::Participant p(0);
  auto loop = std::make_unique<Loop>(p);
  {
    dds::Reader<tiki_msg_RobotCommand> reader(p, topics::control_command);
    loop->on_data(reader, [](auto&) {});
    loop->run_for(0.01);
  }
  // The loop is destroyed after its reader (as in a service whose body returned), and a reader
  // made since keeps working: the loop deletes nothing that is not its own.
  dds::Reader<tiki_msg_ServiceStatus> later(p, topics::system_status);
  dds::Writer<tiki_msg_ServiceStatus> writer(p, topics::system_status);
  loop.reset();
  Loop again(p);
  bool got = false;
  again.on_data(later, [&](auto& s) { got = got || !s.empty(); });
  tiki_msg_ServiceStatus st{};
  writer.write(st);
  EXPECT_TRUE(again.run_until([&] { return got; }, 5));
}

TEST(Loop, SocketClosedWhileTheLoopRunsIsAnErrorAndItsNumberIsNeverRead) {
  dds::Participant p(0);
  Loop loop(p);
  auto rx = std::make_unique<UdpSocket>(UdpSocket::bound("127.0.0.1", 0));
  const Endpoint old_port = local(*rx);
  const int old_fd = rx->fd();
  bool called = false;
  loop.on_datagram(rx->fd(), [&](std::span<const std::uint8_t>, const sockaddr_in&) {
    called = true;
  });
  rx.reset();
  // The closed socket's number (usually) goes to the next socket opened: the loop must not read it.
  UdpSocket reused = UdpSocket::bound("127.0.0.1", 0);
  RecordProperty("number_reused", reused.fd() == old_fd ? "yes" : "no");
  UdpSocket tx = UdpSocket::bound("127.0.0.1", 0);
  tx.send_to(bytes("for the new socket"), local(reused));
  loop.run_for(0.2);
  EXPECT_EQ(receive(reused, 1.0), "for the new socket");

  // A datagram for the closed one: the loop says the socket is gone instead of calling its handler.
  tx.send_to(bytes("for the old socket"), old_port);
  EXPECT_THROW(loop.run_until([] { return false; }, 2.0), std::logic_error);
  EXPECT_FALSE(called);
}

TEST(Loop, SocketClosedAfterRunReturnedIsFine) {
  dds::Participant p(0);
  Loop loop(p);
  {
    UdpSocket rx = UdpSocket::bound("127.0.0.1", 0);
    loop.on_datagram(rx.fd(), [](std::span<const std::uint8_t>, const sockaddr_in&) {});
    loop.stop();
    loop.run();  // returns at once: stopped
  }
  SUCCEED();  // the loop's destructor has no socket left to read
}

}  // namespace
}  // namespace tiki
