// The serial dongle's and grSim's backends and HALT, without sockets or DDS: tiki-radio's side of
// the radio protocol's golden frames (firmware/protocol/golden.hpp, which the firmware's tests
// check too), the split into frames, feedback, and grSim's packets.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "grSim_Packet.pb.h"
#include "tiki/protocol/cobs.hpp"
#include "tiki/protocol/frame.hpp"
#include "tiki/protocol/golden.hpp"
#include "tiki/radio/command_table.hpp"
#include "tiki/radio/grsim_backend.hpp"
#include "tiki/radio/serial_backend.hpp"
#include "commands.hpp"

using namespace tiki::radio;
namespace protocol = tiki::protocol;

namespace {

tiki_msg_RobotCommand command(std::uint8_t id, double fwd, double left, double ang,
                              tiki_msg_KickKind kick = tiki_msg_KICK_NONE, double kick_speed = 0,
                              double dribbler = 0) {
  return test::robot_command(id, fwd, left, ang, dribbler, 1000.0, kick, kick_speed);
}

// The frames in one tick's serial bytes, decoded as the dongle and a robot would.
std::vector<protocol::CommandFrame> frames_of(const std::vector<std::uint8_t>& bytes) {
  std::vector<protocol::CommandFrame> out;
  FrameStream stream;
  stream.push(bytes, [&](std::span<const std::uint8_t> f) {
    protocol::CommandFrame c;
    EXPECT_EQ(protocol::decode(f.data(), f.size(), c), protocol::DecodeError::None);
    out.push_back(c);
  });
  EXPECT_EQ(stream.errors(), 0u);
  return out;
}

}  // namespace

TEST(SerialBackend, GoldenCommandFrameOnTheLine) {
  // The golden frame's robots as the command table hands them over.
  RobotOutput a{3, 1.5, -0.5, 2.0, Kick::Flat, 3.0, 0.2, false, 1.0, true, false};
  RobotOutput b{12, -4.0, 0.25, -10.0, Kick::Chip, 6.5, 1.0, false, 1.0, false, false};
  RobotOutput c{15, 0, 0, 0, Kick::None, 0, 0, true, 0, true, false};
  const std::vector<RobotOutput> robots{a, b, c};
  const SerialBackend serial;
  for (int i = 0; i < 7; ++i) serial.encode(robots);  // the golden frame has sequence 7
  const auto bytes = serial.encode(robots);
  std::vector<std::uint8_t> want{0x00};  // every tick's batch starts with a delimiter
  want.insert(want.end(), std::begin(protocol::golden::kCommandSerial),
              std::end(protocol::golden::kCommandSerial));
  EXPECT_EQ(bytes, want);
}

TEST(SerialBackend, GoldenFeedbackFrameBecomesRadioFeedback) {
  const SerialBackend serial;
  Reply reply;
  std::string why;
  ASSERT_TRUE(serial.decode(protocol::golden::kFeedbackBytes, 12.5, reply, why)) << why;
  ASSERT_EQ(reply.feedback.size(), 1u);
  const tiki_msg_RobotFeedback m = to_msg(reply.feedback[0]);
  EXPECT_EQ(m.robot_id, 3);
  EXPECT_TRUE(m.ball_in_dribbler);
  EXPECT_TRUE(m.kick_done);
  EXPECT_NEAR(m.battery, 15.8, 0.001);
  EXPECT_NEAR(m.capacitor, 231.5, 0.05);
  EXPECT_EQ(m.packets_lost, 17u);
  EXPECT_DOUBLE_EQ(m.t_received, 12.5);
  EXPECT_TRUE(reply.errors.empty());

  // The serial bytes go through the stream splitter first.
  FrameStream stream;
  int frames = 0;
  stream.push(protocol::golden::kFeedbackSerial, [&](std::span<const std::uint8_t> f) {
    Reply r;
    EXPECT_TRUE(serial.decode(f, 1.0, r, why)) << why;
    frames++;
  });
  EXPECT_EQ(frames, 1);
}

TEST(SerialBackend, RobotFaultsComeBackAsErrorsAndBadFramesAreRefused) {
  protocol::FeedbackFrame f = protocol::golden::feedback_frame();
  f.robots[0].fault = protocol::Fault::Tipped;
  const protocol::Frame bytes = protocol::encode(f);
  const SerialBackend serial;
  Reply reply;
  std::string why;
  ASSERT_TRUE(serial.decode(bytes, 1.0, reply, why));
  ASSERT_EQ(reply.errors.size(), 1u);
  EXPECT_EQ(reply.errors[0], "robot 3: tipped over");

  protocol::Frame broken = bytes;
  broken[5] ^= 0x10;
  Reply none;
  EXPECT_FALSE(serial.decode(broken, 1.0, none, why));
  EXPECT_NE(why.find("CRC"), std::string::npos) << why;
  EXPECT_FALSE(serial.decode(protocol::golden::kCommandBytes, 1.0, none, why));
  EXPECT_FALSE(serial.decode(std::span<const std::uint8_t>(bytes.data(), 20), 1.0, none, why));
  EXPECT_TRUE(none.feedback.empty());
}

TEST(SerialBackend, AFullTeamGoesThreeToAFrameWithRisingSequence) {
  constexpr int kTeam = tiki::model::kMaxRobotsPerTeam;
  CommandTable table(test::kLimits);
  for (std::uint8_t id = 0; id < kTeam; ++id) {
    ASSERT_FALSE(table.accept(command(id, 0.1 * id, -0.05 * id, 0.2 * id), 1.0).rejected);
  }
  const SerialBackend serial;
  const auto frames = frames_of(serial.encode(table.tick(1.01).robots));
  ASSERT_EQ(frames.size(), static_cast<std::size_t>((kTeam + 2) / 3));  // the last one may be short
  std::set<int> ids;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].sequence, i);
    EXPECT_FALSE(frames[i].halt);
    for (int s = 0; s < frames[i].count; ++s) {
      const auto& c = frames[i].robots[s];
      ids.insert(c.id);
      EXPECT_NEAR(c.forward_mps, 0.1 * c.id, 0.0006);
      EXPECT_NEAR(c.left_mps, -0.05 * c.id, 0.0006);
      EXPECT_NEAR(c.turn_radps, 0.2 * c.id, 0.0006);
      EXPECT_TRUE(c.charge);
      EXPECT_FALSE(c.stop);
    }
  }
  EXPECT_EQ(frames.back().count, kTeam % 3 == 0 ? 3 : kTeam % 3);
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kTeam));
  // The next tick goes on counting.
  EXPECT_EQ(frames_of(serial.encode(table.tick(1.02).robots)).front().sequence, frames.size());
}

TEST(SerialBackend, KickGoesOutOnceAndStaleRobotsGetAStop) {
  CommandTable table(test::kLimits);
  table.accept(command(2, 1.0, 0, 0, tiki_msg_KICK_CHIP, 4.0, 0.5), 1.0);
  const SerialBackend serial;
  auto f = frames_of(serial.encode(table.tick(1.01).robots));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].robots[0].kick, protocol::KickKind::Chip);
  EXPECT_NEAR(f[0].robots[0].kick_speed_mps, 4.0, 0.025);
  EXPECT_NEAR(f[0].robots[0].dribbler, 0.5, 0.002);
  f = frames_of(serial.encode(table.tick(1.02).robots));
  EXPECT_EQ(f[0].robots[0].kick, protocol::KickKind::None);
  f = frames_of(serial.encode(table.tick(1.2).robots));  // stale
  EXPECT_TRUE(f[0].robots[0].stop);
  EXPECT_FALSE(f[0].robots[0].charge);  // no charging without a live command
  EXPECT_EQ(f[0].robots[0].forward_mps, 0.0F);
}

TEST(Halt, EveryRobotStopsAndKicksAreDropped) {
  CommandTable table(test::kLimits);
  table.accept(command(1, 1.0, 0, 0), 1.0);
  table.accept(command(4, 0, 1.0, 1.0, tiki_msg_KICK_FLAT, 3.0), 1.0);
  table.set_halt(true);
  const auto t = table.tick(1.01);
  ASSERT_EQ(t.robots.size(), 2u);
  for (const auto& r : t.robots) {
    EXPECT_TRUE(r.stop);
    EXPECT_TRUE(r.halt);
    EXPECT_FALSE(r.charge);  // charge_in_halt is off by default
    EXPECT_EQ(r.kick, Kick::None);
    EXPECT_EQ(r.forward_mps, 0.0);
  }
  const SerialBackend serial;
  const auto frames = frames_of(serial.encode(t.robots));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].halt);  // robots that missed their slot stop too
  EXPECT_TRUE(frames[0].robots[0].stop && frames[0].robots[1].stop);
  // The kick asked for before the HALT never goes out, not even after it.
  table.set_halt(false);
  const auto after = table.tick(1.02);
  EXPECT_FALSE(after.robots[0].stop);
  EXPECT_EQ(after.robots[1].kick, Kick::None);
  EXPECT_DOUBLE_EQ(after.robots[1].left_mps, 1.0);
  // Charging during HALT when asked for.
  table.set_charging(true, true);
  table.set_halt(true);
  EXPECT_TRUE(table.tick(1.03).robots[0].charge);
  table.set_charging(false, true);
  EXPECT_FALSE(table.tick(1.04).robots[0].charge);
}

TEST(GrSimBackend, CommandsInGrSimUnits) {
  const GrSimBackend grsim({Team::Yellow, 45.0, 0.0});
  RobotOutput flat{3, 1.5, -0.5, 2.0, Kick::Flat, 3.0, 0.5, false, 7.0};
  RobotOutput chip{5, 0.0, 0.25, -1.0, Kick::Chip, 2.0, 0.0, false, 8.0};
  RobotOutput stop{7, 0, 0, 0, Kick::None, 0, 0, true, 0};
  const std::vector<RobotOutput> robots{flat, chip, stop};
  const auto bytes = grsim.encode(robots);
  tiki::ssl::grSim_Packet p;
  ASSERT_TRUE(p.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  ASSERT_TRUE(p.has_commands());
  EXPECT_TRUE(p.commands().isteamyellow());
  EXPECT_DOUBLE_EQ(p.commands().timestamp(), 8.0);
  ASSERT_EQ(p.commands().robot_commands_size(), 3);
  const auto& a = p.commands().robot_commands(0);
  EXPECT_EQ(a.id(), 3u);
  EXPECT_FLOAT_EQ(a.veltangent(), 1.5F);
  EXPECT_FLOAT_EQ(a.velnormal(), -0.5F);
  EXPECT_FLOAT_EQ(a.velangular(), 2.0F);
  EXPECT_FLOAT_EQ(a.kickspeedx(), 3.0F);
  EXPECT_FLOAT_EQ(a.kickspeedz(), 0.0F);
  EXPECT_TRUE(a.spinner());
  EXPECT_FALSE(a.wheelsspeed());
  const auto& b = p.commands().robot_commands(1);
  EXPECT_NEAR(b.kickspeedx(), 2.0 * std::cos(std::numbers::pi / 4), 1e-6);
  EXPECT_NEAR(b.kickspeedz(), 2.0 * std::sin(std::numbers::pi / 4), 1e-6);
  EXPECT_FALSE(b.spinner());
  const auto& c = p.commands().robot_commands(2);
  EXPECT_EQ(c.veltangent(), 0.0F);
  EXPECT_EQ(c.kickspeedx(), 0.0F);
  EXPECT_FALSE(c.spinner());
  // grSim answers nothing on this socket: anything arriving there is refused.
  Reply reply;
  std::string why;
  EXPECT_FALSE(grsim.decode(bytes, 1.0, reply, why));
}
