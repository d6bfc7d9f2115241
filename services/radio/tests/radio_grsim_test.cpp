// The real tiki-radio with its grSim backend against the test as grSim's command port (tiki-sim
// has no legacy port 20011, so a UDP peer stands in): grSim_Packet commands at the rate in
// grSim's units, the team flag, a chip split by its angle, and stops on silence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <vector>

#include "grSim_Packet.pb.h"
#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;

namespace {

struct Packet {
  double t;
  ssl::grSim_Packet p;
  const ssl::grSim_Robot_Command* robot(std::uint32_t id) const {
    for (const auto& c : p.commands().robot_commands()) {
      if (c.id() == id) return &c;
    }
    return nullptr;
  }
};

bool stopped(const ssl::grSim_Robot_Command& c) {
  return c.veltangent() == 0.0F && c.velnormal() == 0.0F && c.velangular() == 0.0F &&
         c.kickspeedx() == 0.0F && c.kickspeedz() == 0.0F && !c.spinner();
}

}  // namespace

TEST(RadioGrSim, CommandsInGrSimUnitsAtTheRateAndStopsOnSilence) {
  dds::Participant participant(0);
  dds::Writer<tiki_msg_RobotCommand> commands(participant, topics::control_command);
  Loop loop(participant);
  UdpSocket grsim = UdpSocket::bound("127.0.0.1", 20011);
  std::vector<Packet> packets;
  int unparsable = 0;
  loop.on_datagram(grsim.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    Packet p{steady_s(), {}};
    if (!p.p.ParseFromArray(b.data(), static_cast<int>(b.size())) || !p.p.has_commands()) {
      unparsable++;
      return;
    }
    packets.push_back(std::move(p));
  });
  tiki_msg_RobotCommand c{};
  c.robot_id = 4;
  c.vel_forward = 1.2;
  c.vel_left = 0.3;
  c.vel_angular = -1.5;
  c.dribbler = 0.8;
  bool writing = true;
  bool chip = false;
  double t_last = 0;
  loop.every(0.01, [&] {
    if (!writing) return;
    c.t_issued = now_s();
    if (chip) {
      c.kick_kind = tiki_msg_KICK_CHIP;
      c.kick_speed = 4.0;
      chip = false;
    }
    commands.write(c);
    c.kick_kind = tiki_msg_KICK_NONE;
    c.kick_speed = 0;
    t_last = steady_s();
  });
  // Our robots chip at 30 degrees (the physics file's ours.chip_elevation).
  const std::string physics = test::write_temp_file("ours:\n  chip_elevation: 0.5235987755982988\n");
  test::Proc radio({TIKI_RADIO_BIN, "--backend=grsim", "--our_color=yellow", "--physics=" + physics});

  ASSERT_TRUE(loop.run_until([&] { return !packets.empty(); }, 15)) << "nothing on 20011";
  const auto* r = packets.front().robot(4);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(packets.front().p.commands().isteamyellow());
  EXPECT_FLOAT_EQ(r->veltangent(), 1.2F);
  EXPECT_FLOAT_EQ(r->velnormal(), 0.3F);
  EXPECT_FLOAT_EQ(r->velangular(), -1.5F);
  EXPECT_TRUE(r->spinner());
  EXPECT_FALSE(r->wheelsspeed());

  loop.run_for(0.2);
  const std::size_t n0 = packets.size();
  const double t0 = steady_s();
  loop.run_for(1.0);
  const double per_s = static_cast<double>(packets.size() - n0) / (steady_s() - t0);
  std::printf("measured: %.1f grSim packets/s\n", per_s);
  EXPECT_GE(per_s, 90.0);
  EXPECT_LE(per_s, 110.0);

  // A chip at 30 degrees: 4 m/s split into x and z, in one packet only.
  const std::size_t mark = packets.size();
  chip = true;
  ASSERT_TRUE(loop.run_until([&] {
    for (std::size_t i = mark; i < packets.size(); ++i) {
      if (packets[i].robot(4)->kickspeedz() > 0) return true;
    }
    return false;
  }, 2));
  loop.run_for(0.2);
  int kicks = 0;
  for (std::size_t i = mark; i < packets.size(); ++i) {
    const auto* k = packets[i].robot(4);
    if (k->kickspeedz() > 0) {
      kicks++;
      EXPECT_NEAR(k->kickspeedx(), 4.0 * std::cos(std::numbers::pi / 6), 1e-5);
      EXPECT_NEAR(k->kickspeedz(), 4.0 * std::sin(std::numbers::pi / 6), 1e-5);
    }
  }
  EXPECT_EQ(kicks, 1);

  // Silence: a stop within 100 ms of the last command, once that is 80 ms old (command_timeout_s).
  writing = false;
  const double last = t_last;
  const std::size_t from = packets.size();
  std::optional<double> t_stop;
  ASSERT_TRUE(loop.run_until([&] {
    for (std::size_t i = from; i < packets.size() && !t_stop; ++i) {
      if (stopped(*packets[i].robot(4))) t_stop = packets[i].t;
    }
    return t_stop.has_value();
  }, 2));
  std::printf("measured: grSim stop %.1f ms after the last command\n", (*t_stop - last) * 1e3);
  EXPECT_GE(*t_stop - last, 0.08 - 0.005);
  EXPECT_LE(*t_stop - last, 0.1);
  EXPECT_EQ(unparsable, 0);
}
