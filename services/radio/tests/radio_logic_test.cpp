// The radio's logic without DDS or sockets: checks, the command table (staleness, kick once) and
// the simulation protocol's packets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "tiki/radio/command_table.hpp"
#include "tiki/radio/sim_backend.hpp"
#include "commands.hpp"

using namespace tiki::radio;

namespace {

tiki_msg_RobotCommand command(std::uint8_t id, double fwd = 1.5, double left = -0.5,
                              double ang = 2.0) {
  return test::robot_command(id, fwd, left, ang, 0.5, 1000.0);
}

tiki_msg_RobotCommand kick(std::uint8_t id, tiki_msg_KickKind kind, double speed) {
  auto c = command(id);
  c.kick_kind = kind;
  c.kick_speed = speed;
  return c;
}

tiki::ssl::RobotControl decode_control(const std::vector<std::uint8_t>& bytes) {
  tiki::ssl::RobotControl control;
  EXPECT_TRUE(control.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  return control;
}

std::vector<std::uint8_t> bytes_of(const google::protobuf::Message& m) {
  std::vector<std::uint8_t> b(m.ByteSizeLong());
  m.SerializeToArray(b.data(), static_cast<int>(b.size()));
  return b;
}

const RobotOutput* find(const CommandTable::Tick& t, int id) {
  for (const auto& r : t.robots) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// Command table

TEST(CommandTable, FreshCommandIsSentAsIs) {
  CommandTable table(test::kLimits);
  ASSERT_FALSE(table.accept(command(3), 10.0).rejected);
  const auto t = table.tick(10.01);
  ASSERT_EQ(t.robots.size(), 1u);
  const RobotOutput& r = t.robots[0];
  EXPECT_EQ(r.id, 3);
  EXPECT_DOUBLE_EQ(r.forward_mps, 1.5);
  EXPECT_DOUBLE_EQ(r.left_mps, -0.5);
  EXPECT_DOUBLE_EQ(r.angular_radps, 2.0);
  EXPECT_DOUBLE_EQ(r.dribbler, 0.5);
  EXPECT_EQ(r.kick, Kick::None);
  EXPECT_FALSE(r.stop);
  EXPECT_DOUBLE_EQ(r.t_issued, 1000.0);
}

TEST(CommandTable, RobotsNeverHeardOfAreNotSent) {
  CommandTable table(test::kLimits);
  EXPECT_TRUE(table.tick(1.0).robots.empty());
  table.accept(command(7), 1.0);
  table.accept(command(2), 1.0);
  const auto t = table.tick(1.01);
  ASSERT_EQ(t.robots.size(), 2u);
  EXPECT_EQ(t.robots[0].id, 2);  // in id order
  EXPECT_EQ(t.robots[1].id, 7);
  EXPECT_EQ(table.size(), 2u);
}

TEST(CommandTable, NewestCommandWins) {
  CommandTable table(test::kLimits);
  table.accept(command(1, 1.0), 1.0);
  table.accept(command(1, 2.0), 1.005);
  const auto t = table.tick(1.01);
  ASSERT_EQ(t.robots.size(), 1u);
  EXPECT_DOUBLE_EQ(t.robots[0].forward_mps, 2.0);
}

TEST(CommandTable, StaleRobotIsSentAStopAndReportedOnce) {
  CommandTable table(test::kLimits);  // timeout 0.1 s
  const auto first = table.accept(command(4), 5.0);
  EXPECT_TRUE(first.first);
  EXPECT_FALSE(table.tick(5.099).robots[0].stop);
  EXPECT_TRUE(table.tick(5.099).went_stale.empty());

  const auto t1 = table.tick(5.101);
  ASSERT_EQ(t1.robots.size(), 1u);
  const RobotOutput& s = t1.robots[0];
  EXPECT_TRUE(s.stop);
  EXPECT_EQ(s.forward_mps, 0.0);
  EXPECT_EQ(s.left_mps, 0.0);
  EXPECT_EQ(s.angular_radps, 0.0);
  EXPECT_EQ(s.dribbler, 0.0);
  EXPECT_EQ(s.kick, Kick::None);
  ASSERT_EQ(t1.went_stale.size(), 1u);
  EXPECT_EQ(t1.went_stale[0], 4);

  // Still stopped, but the event was already reported.
  const auto t2 = table.tick(6.0);
  EXPECT_TRUE(t2.robots[0].stop);
  EXPECT_TRUE(t2.went_stale.empty());

  // A new command revives it.
  const auto again = table.accept(command(4), 6.0);
  EXPECT_TRUE(again.resumed);
  EXPECT_FALSE(again.first);
  EXPECT_FALSE(table.tick(6.01).robots[0].stop);
}

TEST(CommandTable, OneStaleRobotDoesNotStopTheOthers) {
  CommandTable table(test::kLimits);
  table.accept(command(1), 1.0);
  table.accept(command(2), 1.08);
  const auto t = table.tick(1.15);
  EXPECT_TRUE(find(t, 1)->stop);
  EXPECT_FALSE(find(t, 2)->stop);
}

TEST(CommandTable, TimeoutFollowsTheLimits) {
  CommandTable table(test::kLimits);
  table.set_limits({4.0, 10.0, 6.5, 0.5});
  table.accept(command(1), 1.0);
  EXPECT_FALSE(table.tick(1.4).robots[0].stop);
  EXPECT_TRUE(table.tick(1.6).robots[0].stop);
}

TEST(CommandTable, KickIsSentOncePerSample) {
  CommandTable table(test::kLimits);
  table.accept(kick(1, tiki_msg_KICK_FLAT, 3.0), 1.0);
  const auto t1 = table.tick(1.01);
  EXPECT_EQ(t1.robots[0].kick, Kick::Flat);
  EXPECT_DOUBLE_EQ(t1.robots[0].kick_speed_mps, 3.0);
  // The same command goes on at 100 Hz, the kick does not.
  for (int i = 2; i < 8; ++i) {
    const auto t = table.tick(1.0 + 0.01 * i);
    EXPECT_EQ(t.robots[0].kick, Kick::None);
    EXPECT_EQ(t.robots[0].kick_speed_mps, 0.0);
    EXPECT_DOUBLE_EQ(t.robots[0].forward_mps, 1.5);
  }
  // A new sample asking for a kick kicks again.
  table.accept(kick(1, tiki_msg_KICK_CHIP, 2.0), 1.08);
  const auto t2 = table.tick(1.09);
  EXPECT_EQ(t2.robots[0].kick, Kick::Chip);
  EXPECT_DOUBLE_EQ(t2.robots[0].kick_speed_mps, 2.0);
  EXPECT_EQ(table.tick(1.10).robots[0].kick, Kick::None);
}

TEST(CommandTable, KickSurvivesANewerSampleBeforeTheTick) {
  CommandTable table(test::kLimits);
  table.accept(kick(1, tiki_msg_KICK_FLAT, 3.0), 1.0);
  table.accept(command(1), 1.002);  // no kick: the writer is faster than the radio
  const auto t = table.tick(1.01);
  EXPECT_EQ(t.robots[0].kick, Kick::Flat);
  EXPECT_EQ(table.tick(1.02).robots[0].kick, Kick::None);
}

TEST(CommandTable, KickKindWithoutSpeedOrSpeedWithoutKindIsNoKick) {
  CommandTable table(test::kLimits);
  table.accept(kick(1, tiki_msg_KICK_FLAT, 0.0), 1.0);
  table.accept(kick(2, tiki_msg_KICK_NONE, 3.0), 1.0);
  const auto t = table.tick(1.01);
  EXPECT_EQ(find(t, 1)->kick, Kick::None);
  EXPECT_EQ(find(t, 2)->kick, Kick::None);
  EXPECT_EQ(find(t, 2)->kick_speed_mps, 0.0);
}

TEST(CommandTable, StaleRobotNeverKicksLate) {
  CommandTable table(test::kLimits);
  table.accept(kick(1, tiki_msg_KICK_FLAT, 3.0), 1.0);
  const auto t = table.tick(1.5);  // the first tick after the command is already too late
  EXPECT_TRUE(t.robots[0].stop);
  EXPECT_EQ(t.robots[0].kick, Kick::None);
  table.accept(command(1), 1.6);
  EXPECT_EQ(table.tick(1.61).robots[0].kick, Kick::None);
}

// ----------------------------------------------------------------------------------------------
// Checks

TEST(Validation, NaNAndInfinityAreDroppedAndCounted) {
  CommandTable table(test::kLimits);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto a = command(1);
  a.vel_forward = nan;
  auto b = command(1);
  b.vel_angular = -inf;
  auto c = command(1);
  c.kick_speed = nan;
  c.kick_kind = tiki_msg_KICK_FLAT;
  auto d = command(1);
  d.dribbler = inf;
  for (const auto& bad : {a, b, c, d}) {
    const auto r = table.accept(bad, 1.0);
    ASSERT_TRUE(r.rejected);
    EXPECT_EQ(r.rejected->kind, "non_finite");
  }
  EXPECT_EQ(table.bad_input().count("non_finite"), 4u);
  // Never sent: the robot was never heard of with a valid command.
  EXPECT_TRUE(table.tick(1.01).robots.empty());
}

TEST(Validation, DroppedCommandLeavesThePreviousOneInPlace) {
  CommandTable table(test::kLimits);
  table.accept(command(1, 1.0), 1.0);
  auto bad = command(1, 1.0);
  bad.vel_left = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(table.accept(bad, 1.05).rejected);
  const auto t = table.tick(1.06);
  EXPECT_DOUBLE_EQ(t.robots[0].forward_mps, 1.0);
  EXPECT_TRUE(std::isfinite(t.robots[0].left_mps));
  // ... and does not keep it alive: staleness counts from the last valid command.
  EXPECT_TRUE(table.tick(1.11).robots[0].stop);
}

TEST(Validation, OutOfRangeValuesAreDroppedByKind) {
  CommandTable table(test::kLimits);
  struct Case {
    tiki_msg_RobotCommand cmd;
    const char* kind;
  };
  auto fast = command(1, 3.0, 3.0);  // 4.24 m/s
  auto spin = command(1, 0, 0, -10.5);
  auto hard = kick(1, tiki_msg_KICK_FLAT, 6.6);
  auto backwards = kick(1, tiki_msg_KICK_FLAT, -1.0);
  auto odd = command(1);
  const int seven = 7;  // what a broken writer could put into the enum's bytes
  std::memcpy(&odd.kick_kind, &seven, sizeof odd.kick_kind);
  auto drib = command(1);
  drib.dribbler = 1.2;
  auto id = command(kMaxRobotId + 1);
  for (const Case& k : {Case{fast, "speed_over_limit"}, Case{spin, "angular_over_limit"},
                        Case{hard, "kick_out_of_range"}, Case{backwards, "kick_out_of_range"},
                        Case{odd, "bad_kick_kind"}, Case{drib, "dribbler_out_of_range"},
                        Case{id, "unknown_robot_id"}}) {
    const auto r = table.accept(k.cmd, 1.0);
    ASSERT_TRUE(r.rejected) << k.kind;
    EXPECT_EQ(r.rejected->kind, k.kind);
  }
  EXPECT_EQ(table.bad_input().total(), 7u);
  EXPECT_TRUE(table.tick(1.01).robots.empty());
}

TEST(Validation, LimitsThemselvesAreAllowedAndConfigurable) {
  Limits limits = test::kLimits;
  EXPECT_FALSE(validate(command(kMaxRobotId, 4.0, 0.0, 10.0), limits));
  EXPECT_FALSE(validate(kick(0, tiki_msg_KICK_CHIP, 6.5), limits));
  limits.max_speed_mps = 2.0;
  EXPECT_TRUE(validate(command(1, 2.1, 0.0), limits));
  limits.max_angular_radps = 1.0;
  EXPECT_TRUE(validate(command(1, 0.0, 0.0, 1.5), limits));
  limits.max_kick_speed_mps = 4.0;
  EXPECT_TRUE(validate(kick(1, tiki_msg_KICK_FLAT, 5.0), limits));
}

// ----------------------------------------------------------------------------------------------
// Simulation protocol packets

TEST(SimBackend, EncodesLocalVelocityKickAndDribbler) {
  const SimBackend sim({Team::Blue, 45.0, 10000.0});
  RobotOutput flat{3, 1.5, -0.5, 2.0, Kick::Flat, 3.0, 0.5, false, 1.0};
  RobotOutput chip{5, 0.0, 0.25, -1.0, Kick::Chip, 2.0, 1.0, false, 1.0};
  RobotOutput none{7, 0.5, 0.0, 0.0, Kick::None, 0.0, 0.0, false, 1.0};
  const std::vector<RobotOutput> robots{flat, chip, none};
  const auto control = decode_control(sim.encode(robots));
  ASSERT_EQ(control.robot_commands_size(), 3);

  const auto& a = control.robot_commands(0);
  EXPECT_EQ(a.id(), 3u);
  ASSERT_TRUE(a.move_command().has_local_velocity());
  EXPECT_FLOAT_EQ(a.move_command().local_velocity().forward(), 1.5F);
  EXPECT_FLOAT_EQ(a.move_command().local_velocity().left(), -0.5F);
  EXPECT_FLOAT_EQ(a.move_command().local_velocity().angular(), 2.0F);
  EXPECT_FLOAT_EQ(a.kick_speed(), 3.0F);
  EXPECT_FLOAT_EQ(a.kick_angle(), 0.0F);
  EXPECT_FLOAT_EQ(a.dribbler_speed(), 5000.0F);

  const auto& b = control.robot_commands(1);
  EXPECT_EQ(b.id(), 5u);
  EXPECT_FLOAT_EQ(b.kick_speed(), 2.0F);
  EXPECT_FLOAT_EQ(b.kick_angle(), 45.0F);
  EXPECT_FLOAT_EQ(b.dribbler_speed(), 10000.0F);

  const auto& c = control.robot_commands(2);
  EXPECT_TRUE(c.has_kick_speed());  // explicit zero: no kick
  EXPECT_FLOAT_EQ(c.kick_speed(), 0.0F);
  EXPECT_FLOAT_EQ(c.dribbler_speed(), 0.0F);
}

TEST(SimBackend, ChipAngleAndDribblerScaleAreParameters) {
  const SimBackend sim({Team::Blue, 60.0, 2000.0});
  const std::vector<RobotOutput> robots{{1, 0, 0, 0, Kick::Chip, 1.0, 0.25, false, 1.0}};
  const auto control = decode_control(sim.encode(robots));
  EXPECT_FLOAT_EQ(control.robot_commands(0).kick_angle(), 60.0F);
  EXPECT_FLOAT_EQ(control.robot_commands(0).dribbler_speed(), 500.0F);
}

TEST(SimBackend, StopIsZeroVelocityNoKickNoDribbler) {
  CommandTable table(test::kLimits);
  table.accept(kick(2, tiki_msg_KICK_FLAT, 4.0), 1.0);
  const auto t = table.tick(2.0);
  const auto control = decode_control(SimBackend({}).encode(t.robots));
  ASSERT_EQ(control.robot_commands_size(), 1);
  const auto& c = control.robot_commands(0);
  EXPECT_EQ(c.id(), 2u);
  EXPECT_EQ(c.move_command().local_velocity().forward(), 0.0F);
  EXPECT_EQ(c.move_command().local_velocity().left(), 0.0F);
  EXPECT_EQ(c.move_command().local_velocity().angular(), 0.0F);
  EXPECT_EQ(c.kick_speed(), 0.0F);
  EXPECT_EQ(c.dribbler_speed(), 0.0F);
}

TEST(SimBackend, DecodesBallContactAsFeedback) {
  tiki::ssl::RobotControlResponse response;
  auto* f = response.add_feedback();
  f->mutable_id()->set_id(3);
  f->mutable_id()->set_team(tiki::ssl::BLUE);
  f->set_dribbler_ball_contact(true);
  auto* g = response.add_feedback();
  g->mutable_id()->set_id(4);  // no team: taken as ours
  auto* e = response.add_errors();
  e->set_code("UNSUPPORTED");
  e->set_message("wheel velocity");

  Reply reply;
  std::string why;
  ASSERT_TRUE(SimBackend({Team::Blue}).decode(bytes_of(response), 123.5, reply, why)) << why;
  ASSERT_EQ(reply.feedback.size(), 2u);
  EXPECT_EQ(reply.feedback[0].id, 3);
  EXPECT_TRUE(reply.feedback[0].ball_in_dribbler);
  EXPECT_DOUBLE_EQ(reply.feedback[0].t_received, 123.5);
  EXPECT_EQ(reply.feedback[1].id, 4);
  EXPECT_FALSE(reply.feedback[1].ball_in_dribbler);
  ASSERT_EQ(reply.errors.size(), 1u);
  EXPECT_EQ(reply.errors[0], "UNSUPPORTED: wheel velocity");

  const tiki_msg_RobotFeedback msg = to_msg(reply.feedback[0]);
  EXPECT_EQ(msg.robot_id, 3);
  EXPECT_TRUE(msg.ball_in_dribbler);
  EXPECT_DOUBLE_EQ(msg.t_received, 123.5);
  EXPECT_LT(msg.battery, 0);  // unknown in a simulator
  EXPECT_LT(msg.capacitor, 0);
  EXPECT_FALSE(msg.kick_done);
}

TEST(SimBackend, FeedbackForTheOtherTeamOrABadIdIsDropped) {
  tiki::ssl::RobotControlResponse response;
  auto* f = response.add_feedback();
  f->mutable_id()->set_id(3);
  f->mutable_id()->set_team(tiki::ssl::YELLOW);
  auto* g = response.add_feedback();
  g->mutable_id()->set_id(kMaxRobotId + 1);
  auto* h = response.add_feedback();
  h->mutable_id()->set_team(tiki::ssl::BLUE);  // no number
  Reply reply;
  std::string why;
  ASSERT_TRUE(SimBackend({Team::Blue}).decode(bytes_of(response), 1.0, reply, why));
  EXPECT_TRUE(reply.feedback.empty());
  EXPECT_EQ(reply.dropped, 3u);
  // The same yellow robot is ours when we are yellow.
  Reply yellow;
  ASSERT_TRUE(SimBackend({Team::Yellow}).decode(bytes_of(response), 1.0, yellow, why));
  ASSERT_EQ(yellow.feedback.size(), 1u);
  EXPECT_EQ(yellow.feedback[0].id, 3);
}

TEST(SimBackend, MalformedRepliesAreRefused) {
  const SimBackend sim({});
  Reply reply;
  std::string why;
  const std::vector<std::uint8_t> garbage(16, 0xff);
  EXPECT_FALSE(sim.decode(garbage, 1.0, reply, why));
  EXPECT_FALSE(why.empty());
  // A feedback entry without its required id is dropped (and counted), the rest is used.
  tiki::ssl::RobotControlResponse response;
  response.add_feedback()->set_dribbler_ball_contact(true);
  response.add_feedback()->mutable_id()->set_id(1);
  std::vector<std::uint8_t> partial(response.ByteSizeLong());
  response.SerializePartialToArray(partial.data(), static_cast<int>(partial.size()));
  EXPECT_TRUE(sim.decode(partial, 1.0, reply, why));
  EXPECT_EQ(reply.dropped, 1u);
  ASSERT_EQ(reply.feedback.size(), 1u);
  EXPECT_EQ(reply.feedback[0].id, 1);
  reply = {};
  // An empty reply is a valid, empty answer.
  EXPECT_TRUE(sim.decode({}, 1.0, reply, why));
}

namespace {

// The peers' real replies (robot id a plain number, error message at field 2).
std::vector<std::uint8_t> peer_reply(const std::string& name) {
  std::ifstream in(std::string(TIKI_PEERS_DIR) + "/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(SimBackend, DecodesGrSimsAndErForcesFeedback) {
  for (const char* name :
       {"grsim_robot_control_response.bin", "erforce_robot_control_response.bin"}) {
    Reply reply;
    std::string why;
    ASSERT_TRUE(SimBackend({Team::Blue}).decode(peer_reply(name), 7.0, reply, why)) << why;
    ASSERT_EQ(reply.feedback.size(), 1u) << name;
    EXPECT_EQ(reply.feedback[0].id, 2);
    EXPECT_FALSE(reply.feedback[0].ball_in_dribbler);
    EXPECT_EQ(reply.dropped, 0u);
    // The port says the team: the same bytes on the yellow port are yellow robot 2.
    Reply yellow;
    ASSERT_TRUE(SimBackend({Team::Yellow}).decode(peer_reply(name), 7.0, yellow, why));
    EXPECT_EQ(yellow.feedback.size(), 1u);
  }
  Reply none;
  std::string why;
  EXPECT_TRUE(SimBackend({}).decode(peer_reply("grsim_robot_control_response_unknown_id.bin"), 7.0,
                                    none, why));
  EXPECT_TRUE(none.feedback.empty());
}

TEST(SimBackend, PeerErrorsArriveWhole) {
  Reply g;
  std::string why;
  ASSERT_TRUE(SimBackend({}).decode(peer_reply("grsim_robot_control_response_error.bin"), 7.0, g,
                                    why));
  ASSERT_EQ(g.errors.size(), 1u);
  EXPECT_EQ(g.errors[0], "GRSIM_UNSUPPORTED_MOVE_COMMAND: Unsupported move command");
  ASSERT_EQ(g.feedback.size(), 1u);
  Reply e;
  ASSERT_TRUE(SimBackend({}).decode(peer_reply("erforce_robot_control_response_error.bin"), 7.0, e,
                                    why));
  ASSERT_EQ(e.errors.size(), 1u);
  EXPECT_EQ(e.errors[0], "VELOCITY_TYPE: The received message had a velocity type unsupported by "
                         "this simulator (Robot :2)");
  EXPECT_TRUE(e.feedback.empty());
}
