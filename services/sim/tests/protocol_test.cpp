// The simulation protocol as a team's radio and a test rig use it: RobotControl sets the team's
// robot commands (kept until the next), every packet is answered with feedback for the team's
// robots and errors for what was refused; SimulatorCommand teleports and sets the speed. Bad input
// (undecodable bytes, unknown robots, NaN) is counted, answered with an error, and changes nothing.
// grSim's legacy packet moves robots as the simulation protocol does and replaces ball and robots.
#include "tiki/sim/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

using namespace tiki::sim;
namespace ssl = tiki::ssl;
using tiki::BadInput;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

ssl::RobotCommand* move(ssl::RobotControl& c, std::uint32_t id, float forward, float left,
                        float angular) {
  auto* cmd = c.add_robot_commands();
  cmd->set_id(id);
  auto* v = cmd->mutable_move_command()->mutable_local_velocity();
  v->set_forward(forward);
  v->set_left(left);
  v->set_angular(angular);
  return cmd;
}

bool has_error(const google::protobuf::RepeatedPtrField<ssl::deployed::SimulatorError>& errors,
               const char* code) {
  for (const auto& e : errors) {
    if (e.code() == code) return true;
  }
  return false;
}

struct Fixture : ::testing::Test {
  World world{WorldConfig{}};  // 6 robots a team
  BadInput bad{"test"};
  Protocol protocol{world, bad};
};

}  // namespace

using RobotControl = Fixture;
using SimulatorControl = Fixture;

TEST_F(RobotControl, SetsTheCommandAndAnswersWithFeedbackForTheTeam) {
  ssl::RobotControl c;
  move(c, 2, 1.5F, -0.5F, 2.0F)->set_dribbler_speed(600.0F);
  const auto resp = protocol.robot_control(Team::Blue, bytes_of(c));
  EXPECT_EQ(resp.errors_size(), 0);
  ASSERT_EQ(resp.feedback_size(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(resp.feedback(i).id(), static_cast<std::uint32_t>(i));
    EXPECT_TRUE(resp.feedback(i).has_dribbler_ball_contact());
  }
  const RobotCommand& cmd = world.find(Team::Blue, 2)->command;
  EXPECT_EQ(cmd.frame, RobotCommand::Frame::Local);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v1), 1.5F);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v2), -0.5F);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.angular), 2.0F);
  EXPECT_NEAR(cmd.dribbler, 600.0 * 2 * std::numbers::pi / 60, 1e-3);  // rpm -> rad/s
  EXPECT_EQ(world.find(Team::Yellow, 2)->command.v1, 0.0);  // the other team is untouched
  EXPECT_EQ(bad.total(), 0u);
}

TEST_F(RobotControl, TheRobotKeepsItsLastCommand) {
  ssl::RobotControl c;
  move(c, 0, 1.0F, 0, 0);
  protocol.robot_control(Team::Yellow, bytes_of(c));
  const Vec2 start = world.find(Team::Yellow, 0)->pos;
  for (int i = 0; i < 400; ++i) world.step();
  // Yellow's keeper faces -x: forward takes it towards the centre.
  EXPECT_LT(world.find(Team::Yellow, 0)->pos.x, start.x - 1.5);
  // A command without a move keeps the motion and changes the kicker.
  ssl::RobotControl kick;
  auto* k = kick.add_robot_commands();
  k->set_id(0);
  k->set_kick_speed(3.0F);
  k->set_kick_angle(45.0F);
  protocol.robot_control(Team::Yellow, bytes_of(kick));
  const RobotCommand& cmd = world.find(Team::Yellow, 0)->command;
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v1), 1.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.kick_speed), 3.0F);
  EXPECT_NEAR(cmd.kick_angle, std::numbers::pi / 4, 1e-6);  // degrees -> rad
}

TEST_F(RobotControl, GlobalVelocityIsInTheFieldFrame) {
  ssl::RobotControl c;
  auto* cmd = c.add_robot_commands();
  cmd->set_id(1);
  auto* v = cmd->mutable_move_command()->mutable_global_velocity();
  v->set_vel_x(0.0F);
  v->set_vel_y(1.0F);
  v->set_vel_angular(0.0F);
  EXPECT_EQ(protocol.robot_control(Team::Blue, bytes_of(c)).errors_size(), 0);
  EXPECT_EQ(world.find(Team::Blue, 1)->command.frame, RobotCommand::Frame::Global);
}

TEST_F(RobotControl, UnknownRobotsAreCountedAndTheRestApplies) {
  ssl::RobotControl c;
  move(c, 7, 1.0F, 0, 0);   // only 0..5 are on the field
  move(c, 99, 1.0F, 0, 0);  // beyond any id
  move(c, 3, 0.5F, 0, 0);
  const auto resp = protocol.robot_control(Team::Blue, bytes_of(c));
  EXPECT_EQ(resp.errors_size(), 2);
  EXPECT_TRUE(has_error(resp.errors(), error_code::kUnknownRobot));
  EXPECT_EQ(bad.count("unknown robot"), 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(Team::Blue, 3)->command.v1), 0.5F);
}

TEST_F(RobotControl, NanIsCountedAndDroppedKeepingThePreviousCommand) {
  ssl::RobotControl good;
  move(good, 4, 0.8F, 0, 0);
  protocol.robot_control(Team::Blue, bytes_of(good));
  ssl::RobotControl nan_velocity;
  move(nan_velocity, 4, kNaN, 0, 0);
  ssl::RobotControl inf_kick;
  move(inf_kick, 4, 0, 0, 0)->set_kick_speed(std::numeric_limits<float>::infinity());
  ssl::RobotControl negative_kick;
  move(negative_kick, 4, 0, 0, 0)->set_kick_speed(-1.0F);
  ssl::RobotControl steep_chip;
  move(steep_chip, 4, 0, 0, 0)->set_kick_angle(95.0F);
  for (const auto* c : {&nan_velocity, &inf_kick, &negative_kick, &steep_chip}) {
    const auto resp = protocol.robot_control(Team::Blue, bytes_of(*c));
    EXPECT_TRUE(has_error(resp.errors(), error_code::kInvalidCommand));
    EXPECT_EQ(resp.feedback_size(), 6);
  }
  EXPECT_EQ(bad.count("invalid command"), 4u);
  const RobotCommand& cmd = world.find(Team::Blue, 4)->command;
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v1), 0.8F);
  EXPECT_EQ(cmd.kick_speed, 0.0);
}

TEST_F(RobotControl, WheelVelocitiesAreRefusedAsUnsupported) {
  ssl::RobotControl c;
  auto* cmd = c.add_robot_commands();
  cmd->set_id(0);
  auto* w = cmd->mutable_move_command()->mutable_wheel_velocity();
  w->set_front_right(1);
  w->set_back_right(1);
  w->set_back_left(1);
  w->set_front_left(1);
  const auto resp = protocol.robot_control(Team::Blue, bytes_of(c));
  ASSERT_EQ(resp.errors_size(), 1);
  EXPECT_EQ(resp.errors(0).code(), error_code::kUnsupported);
  EXPECT_NE(resp.errors(0).message().find("wheel velocities"), std::string::npos);
  EXPECT_EQ(world.find(Team::Blue, 0)->command.v1, 0.0);
}

TEST_F(RobotControl, UndecodableBytesAreCountedAndAnsweredWithAnError) {
  const std::vector<std::uint8_t> garbage(16, 0xff);
  const auto resp = protocol.robot_control(Team::Yellow, garbage);
  ASSERT_EQ(resp.errors_size(), 1);
  EXPECT_EQ(resp.errors(0).code(), error_code::kInvalidMessage);
  EXPECT_EQ(bad.count("undecodable robot control"), 1u);
  // A command without its required id does not decode either.
  ssl::RobotCommand no_id;
  no_id.set_kick_speed(1.0F);
  std::string partial = "\x0a";  // field 1 (robot_commands), length-delimited
  partial += static_cast<char>(no_id.SerializePartialAsString().size());
  partial += no_id.SerializePartialAsString();
  const std::vector<std::uint8_t> partial_bytes(partial.begin(), partial.end());
  const auto resp2 = protocol.robot_control(Team::Yellow, partial_bytes);
  EXPECT_TRUE(has_error(resp2.errors(), error_code::kInvalidMessage));
  EXPECT_EQ(bad.count("undecodable robot control"), 2u);
  // The answer still says where the team's robots stand.
  EXPECT_EQ(resp2.feedback_size(), 6);
}

TEST_F(RobotControl, FeedbackReportsBallContactAtTheDribbler) {
  Robot* r = world.find(Team::Blue, 0);
  Ball b;
  b.pos = r->pos +
          Vec2::polar(1.0, r->heading) * world.config().robot.ball_at_dribbler(world.config().ball.radius);
  world.set_ball(b);
  world.step();
  const auto resp = protocol.robot_control(Team::Blue, {});  // an empty RobotControl is valid
  ASSERT_EQ(resp.feedback_size(), 6);
  EXPECT_TRUE(resp.feedback(0).dribbler_ball_contact());
  EXPECT_FALSE(resp.feedback(1).dribbler_ball_contact());
}

TEST_F(SimulatorControl, TeleportsTheBall) {
  ssl::SimulatorCommand c;
  auto* t = c.mutable_control()->mutable_teleport_ball();
  t->set_x(1.0F);
  t->set_y(-2.0F);
  t->set_vx(0.5F);
  t->set_roll(true);
  const auto resp = protocol.simulator_command(bytes_of(c));
  EXPECT_EQ(resp.errors_size(), 0);
  EXPECT_FLOAT_EQ(static_cast<float>(world.ball().pos.x), 1.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(world.ball().pos.y), -2.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(world.ball().vel.x), 0.5F);
  EXPECT_FALSE(world.ball().sliding);
  // Only y given: x stays, the ball stops.
  ssl::SimulatorCommand c2;
  c2.mutable_control()->mutable_teleport_ball()->set_y(1.0F);
  protocol.simulator_command(bytes_of(c2));
  EXPECT_FLOAT_EQ(static_cast<float>(world.ball().pos.x), 1.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(world.ball().pos.y), 1.0F);
  EXPECT_EQ(world.ball().vel.norm(), 0.0);
}

TEST_F(SimulatorControl, TeleportSafelyClearsRobotsFromTheBall) {
  const Vec2 keeper = world.find(Team::Blue, 0)->pos;
  ssl::SimulatorCommand c;
  auto* t = c.mutable_control()->mutable_teleport_ball();
  t->set_x(static_cast<float>(keeper.x + 0.05));
  t->set_y(static_cast<float>(keeper.y));
  t->set_teleport_safely(true);
  EXPECT_EQ(protocol.simulator_command(bytes_of(c)).errors_size(), 0);
  const double gap = (world.find(Team::Blue, 0)->pos - world.ball().pos).norm();
  EXPECT_GE(gap, world.config().robot.radius + world.config().ball.radius);
}

TEST_F(SimulatorControl, TeleportsAddsAndRemovesRobots) {
  ssl::SimulatorCommand c;
  auto* move_it = c.mutable_control()->add_teleport_robot();
  move_it->mutable_id()->set_id(1);
  move_it->mutable_id()->set_team(ssl::YELLOW);
  move_it->set_x(-1.0F);
  move_it->set_y(2.0F);
  move_it->set_orientation(1.5F);
  auto* add = c.mutable_control()->add_teleport_robot();
  add->mutable_id()->set_id(9);
  add->mutable_id()->set_team(ssl::BLUE);
  add->set_x(0.5F);
  add->set_y(0.5F);
  add->set_present(true);
  auto* remove = c.mutable_control()->add_teleport_robot();
  remove->mutable_id()->set_id(5);
  remove->mutable_id()->set_team(ssl::BLUE);
  remove->set_present(false);
  const auto resp = protocol.simulator_command(bytes_of(c));
  EXPECT_EQ(resp.errors_size(), 0);
  const Robot* y1 = world.find(Team::Yellow, 1);
  ASSERT_NE(y1, nullptr);
  EXPECT_FLOAT_EQ(static_cast<float>(y1->pos.x), -1.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(y1->pos.y), 2.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(y1->heading), 1.5F);
  ASSERT_NE(world.find(Team::Blue, 9), nullptr);
  EXPECT_EQ(world.find(Team::Blue, 5), nullptr);
  // The new robot takes commands; the removed one is unknown now.
  ssl::RobotControl rc;
  move(rc, 9, 1.0F, 0, 0);
  move(rc, 5, 1.0F, 0, 0);
  const auto r2 = protocol.robot_control(Team::Blue, bytes_of(rc));
  ASSERT_EQ(r2.errors_size(), 1);
  EXPECT_EQ(r2.errors(0).code(), error_code::kUnknownRobot);
  EXPECT_EQ(r2.feedback_size(), 6);  // 0..4 and 9
}

TEST_F(SimulatorControl, InvalidTeleportsAreRefused) {
  auto refused = [&](auto fill) {
    ssl::SimulatorCommand c;
    fill(*c.mutable_control());
    const Ball before = world.ball();
    const auto resp = protocol.simulator_command(bytes_of(c));
    EXPECT_EQ(world.ball().pos.x, before.pos.x);
    return resp.errors_size() == 1;
  };
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) { c.mutable_teleport_ball()->set_x(kNaN); }));
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) { c.mutable_teleport_ball()->set_x(50.0F); }));
  EXPECT_TRUE(
      refused([](ssl::SimulatorControl& c) { c.mutable_teleport_ball()->set_by_force(true); }));
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) {
    auto* t = c.add_teleport_robot();
    t->mutable_id()->set_id(12);  // not on the field, present not set
    t->mutable_id()->set_team(ssl::BLUE);
    t->set_x(0);
    t->set_y(0);
  }));
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) {
    auto* t = c.add_teleport_robot();
    t->mutable_id()->set_id(1);  // no team
    t->set_x(0);
  }));
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) {
    auto* t = c.add_teleport_robot();
    t->mutable_id()->set_id(1);
    t->mutable_id()->set_team(ssl::YELLOW);
    t->set_y(kNaN);
  }));
  EXPECT_TRUE(refused([](ssl::SimulatorControl& c) {
    auto* t = c.add_teleport_robot();
    t->mutable_id()->set_id(11);
    t->mutable_id()->set_team(ssl::YELLOW);
    t->set_present(true);  // new, but where?
  }));
  EXPECT_EQ(bad.count("invalid teleport"), 7u);
  EXPECT_EQ(world.find(Team::Blue, 12), nullptr);
  EXPECT_EQ(world.find(Team::Yellow, 11), nullptr);
}

TEST_F(SimulatorControl, SetsTheSimulationSpeedWithinLimits) {
  EXPECT_EQ(protocol.simulation_speed(), 1.0);
  ssl::SimulatorCommand c;
  c.mutable_control()->set_simulation_speed(2.5F);
  EXPECT_EQ(protocol.simulator_command(bytes_of(c)).errors_size(), 0);
  EXPECT_EQ(protocol.simulation_speed(), 2.5);
  for (float s : {-1.0F, kNaN, 1000.0F}) {
    c.mutable_control()->set_simulation_speed(s);
    const auto resp = protocol.simulator_command(bytes_of(c));
    EXPECT_TRUE(has_error(resp.errors(), error_code::kInvalidSpeed)) << s;
  }
  EXPECT_EQ(protocol.simulation_speed(), 2.5);
  c.mutable_control()->set_simulation_speed(0.0F);  // pause
  EXPECT_EQ(protocol.simulator_command(bytes_of(c)).errors_size(), 0);
  EXPECT_EQ(protocol.simulation_speed(), 0.0);
}

TEST_F(SimulatorControl, UndecodableAndConfigAreAnsweredWithErrors) {
  const std::vector<std::uint8_t> garbage = {0x0f, 0x01, 0x02, 0x03};
  auto resp = protocol.simulator_command(garbage);
  ASSERT_EQ(resp.errors_size(), 1);
  EXPECT_EQ(resp.errors(0).code(), error_code::kInvalidMessage);
  ssl::SimulatorCommand c;
  c.mutable_config()->set_vision_port(10999);
  resp = protocol.simulator_command(bytes_of(c));
  ASSERT_EQ(resp.errors_size(), 1);
  EXPECT_EQ(resp.errors(0).code(), error_code::kUnsupported);
  EXPECT_EQ(bad.total(), 2u);
}

// A team sends its robots' specs at start (tiki-radio does): the simulated robot becomes the one
// the team plans for; what a spec leaves out stays; a spec that is no body is refused.
TEST_F(SimulatorControl, RobotSpecsBuildTheSimulatedRobots) {
  ssl::SimulatorCommand c;
  auto* s = c.mutable_config()->add_robot_specs();
  s->mutable_id()->set_id(2);
  s->mutable_id()->set_team(ssl::YELLOW);
  s->set_center_to_dribbler(0.075F);
  s->set_max_linear_kick_speed(5.0F);
  s->mutable_limits()->set_vel_absolute_max(2.5F);
  auto* later = c.mutable_config()->add_robot_specs();  // not on the field yet
  later->mutable_id()->set_id(9);
  later->mutable_id()->set_team(ssl::BLUE);
  later->set_radius(0.092F);
  auto* bad_spec = c.mutable_config()->add_robot_specs();
  bad_spec->mutable_id()->set_id(1);
  bad_spec->mutable_id()->set_team(ssl::BLUE);
  bad_spec->set_center_to_dribbler(0.2F);  // outside the body
  const auto resp = protocol.simulator_command(bytes_of(c));
  ASSERT_EQ(resp.errors_size(), 1);
  EXPECT_EQ(resp.errors(0).code(), error_code::kInvalidSpec);
  EXPECT_EQ(bad.count("invalid robot spec"), 1u);
  const Robot& r = *world.find(Team::Yellow, 2);
  EXPECT_FLOAT_EQ(static_cast<float>(r.spec.center_to_dribbler), 0.075F);
  EXPECT_FLOAT_EQ(static_cast<float>(r.spec.kick_flat_max), 5.0F);
  EXPECT_FLOAT_EQ(static_cast<float>(r.spec.max_speed), 2.5F);
  EXPECT_DOUBLE_EQ(r.spec.radius, world.config().robot.radius);
  EXPECT_DOUBLE_EQ(world.find(Team::Blue, 1)->spec.center_to_dribbler, world.config().robot.center_to_dribbler);
  EXPECT_DOUBLE_EQ(world.find(Team::Yellow, 3)->spec.center_to_dribbler, world.config().robot.center_to_dribbler);
  ASSERT_TRUE(world.add_robot(Team::Blue, 9, {1, 1}, 0));
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(Team::Blue, 9)->spec.radius), 0.092F);
}

namespace {

ssl::grSim_Robot_Command* grsim_move(ssl::grSim_Packet& p, bool yellow, std::uint32_t id,
                                     float tangent, float normal, float angular) {
  auto* cmds = p.mutable_commands();
  cmds->set_timestamp(0.0);
  cmds->set_isteamyellow(yellow);
  auto* c = cmds->add_robot_commands();
  c->set_id(id);
  c->set_kickspeedx(0.0F);
  c->set_kickspeedz(0.0F);
  c->set_veltangent(tangent);
  c->set_velnormal(normal);
  c->set_velangular(angular);
  c->set_spinner(false);
  c->set_wheelsspeed(false);
  return c;
}

void run(World& w, double seconds) {
  const auto n = static_cast<int>(std::lround(seconds / w.dt()));
  for (int i = 0; i < n; ++i) w.step();
}

}  // namespace

using GrSim = Fixture;

TEST_F(GrSim, CommandsMoveARobotAsTheSimulationProtocolDoes) {
  // The same motion once over each protocol, from the same start: the same place after 1 s.
  World other{WorldConfig{}};
  BadInput other_bad{"other"};
  Protocol other_protocol{other, other_bad};
  ssl::grSim_Packet g;
  grsim_move(g, true, 3, 1.2F, -0.4F, 0.5F);
  protocol.grsim_packet(bytes_of(g));
  ssl::RobotControl c;
  move(c, 3, 1.2F, -0.4F, 0.5F);
  EXPECT_EQ(other_protocol.robot_control(Team::Yellow, bytes_of(c)).errors_size(), 0);
  const RobotCommand& cmd = world.find(Team::Yellow, 3)->command;
  EXPECT_EQ(cmd.frame, RobotCommand::Frame::Local);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v1), 1.2F);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.v2), -0.4F);
  EXPECT_FLOAT_EQ(static_cast<float>(cmd.angular), 0.5F);
  run(world, 1.0);
  run(other, 1.0);
  const Robot& a = *world.find(Team::Yellow, 3);
  const Robot& b = *other.find(Team::Yellow, 3);
  EXPECT_GT((a.pos - World::formation(world.config().field, 3, 6, true)).norm(), 0.5);
  EXPECT_NEAR(a.pos.x, b.pos.x, 1e-9);
  EXPECT_NEAR(a.pos.y, b.pos.y, 1e-9);
  EXPECT_NEAR(a.heading, b.heading, 1e-9);
  // isteamyellow false: blue's robot 3; yellow's keeps its command.
  ssl::grSim_Packet blue;
  grsim_move(blue, false, 3, 0.7F, 0.0F, 0.0F);
  protocol.grsim_packet(bytes_of(blue));
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(Team::Blue, 3)->command.v1), 0.7F);
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(Team::Yellow, 3)->command.v1), 1.2F);
  EXPECT_EQ(bad.total(), 0u);
}

TEST_F(GrSim, KickSpeedsAreFlatOrChipAndTheSpinnerDribbles) {
  ssl::grSim_Packet g;
  grsim_move(g, false, 1, 0, 0, 0)->set_kickspeedx(4.0F);
  auto* chip = grsim_move(g, false, 2, 0, 0, 0);
  chip->set_kickspeedx(3.0F);
  chip->set_kickspeedz(3.0F);
  grsim_move(g, false, 4, 0, 0, 0)->set_spinner(true);
  protocol.grsim_packet(bytes_of(g));
  const RobotCommand& flat = world.find(Team::Blue, 1)->command;
  EXPECT_DOUBLE_EQ(flat.kick_speed, 4.0);
  EXPECT_DOUBLE_EQ(flat.kick_angle, 0.0);
  const RobotCommand& c = world.find(Team::Blue, 2)->command;
  EXPECT_NEAR(c.kick_speed, 3.0 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(c.kick_angle, std::numbers::pi / 4, 1e-6);
  EXPECT_GT(world.find(Team::Blue, 4)->command.dribbler, 0.0);
  EXPECT_EQ(world.find(Team::Blue, 1)->command.dribbler, 0.0);
  EXPECT_EQ(bad.total(), 0u);
}

TEST_F(GrSim, WheelSpeedsBadValuesAndBadBytesAreCountedAndDropped) {
  ssl::grSim_Packet g;
  grsim_move(g, false, 0, 1.0F, 0, 0)->set_wheelsspeed(true);
  grsim_move(g, false, 1, kNaN, 0, 0);
  grsim_move(g, false, 2, 0, 0, 0)->set_kickspeedx(-1.0F);
  grsim_move(g, false, 9, 1.0F, 0, 0);   // not on the field
  grsim_move(g, false, 5, 0.5F, 0, 0);   // applies
  protocol.grsim_packet(bytes_of(g));
  EXPECT_EQ(bad.count("unsupported command"), 1u);
  EXPECT_EQ(bad.count("invalid command"), 2u);
  EXPECT_EQ(bad.count("unknown robot"), 1u);
  for (int id : {0, 1, 2}) EXPECT_EQ(world.find(Team::Blue, id)->command.v1, 0.0) << id;
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(Team::Blue, 5)->command.v1), 0.5F);
  const std::vector<std::uint8_t> garbage(8, 0xff);
  protocol.grsim_packet(garbage);
  // A command missing required fields does not decode either.
  ssl::grSim_Packet partial;
  partial.mutable_commands()->set_isteamyellow(false);
  partial.mutable_commands()->add_robot_commands()->set_id(0);
  const std::string partial_bytes = partial.SerializePartialAsString();
  protocol.grsim_packet({reinterpret_cast<const std::uint8_t*>(partial_bytes.data()),
                         partial_bytes.size()});
  EXPECT_EQ(bad.count("undecodable grSim packet"), 2u);
}

TEST_F(GrSim, ReplacementTeleportsBallAndRobotsDirectionInDegrees) {
  ssl::grSim_Packet g;
  auto* ball = g.mutable_replacement()->mutable_ball();
  ball->set_x(1.5);
  ball->set_y(-2.0);
  ball->set_vx(0.5);
  ball->set_vy(0.0);
  auto* r = g.mutable_replacement()->add_robots();
  r->set_x(-1.0);
  r->set_y(2.0);
  r->set_dir(90.0);
  r->set_id(2);
  r->set_yellowteam(true);
  r->set_turnon(true);
  auto* added = g.mutable_replacement()->add_robots();  // a new one: put on the field
  added->set_x(3.0);
  added->set_y(0.0);
  added->set_dir(-180.0);
  added->set_id(10);
  added->set_yellowteam(false);
  auto* off = g.mutable_replacement()->add_robots();  // turnon false: taken off
  off->set_x(0.0);
  off->set_y(0.0);
  off->set_dir(0.0);
  off->set_id(4);
  off->set_yellowteam(false);
  off->set_turnon(false);
  world.find(Team::Yellow, 2)->vel = {1.0, 1.0};
  protocol.grsim_packet(bytes_of(g));
  EXPECT_EQ(bad.total(), 0u);
  EXPECT_DOUBLE_EQ(world.ball().pos.x, 1.5);
  EXPECT_DOUBLE_EQ(world.ball().pos.y, -2.0);
  EXPECT_DOUBLE_EQ(world.ball().vel.x, 0.5);
  const Robot& y2 = *world.find(Team::Yellow, 2);
  EXPECT_DOUBLE_EQ(y2.pos.x, -1.0);
  EXPECT_DOUBLE_EQ(y2.pos.y, 2.0);
  EXPECT_NEAR(y2.heading, std::numbers::pi / 2, 1e-9);
  EXPECT_EQ(y2.vel.norm(), 0.0);
  ASSERT_NE(world.find(Team::Blue, 10), nullptr);
  EXPECT_NEAR(std::abs(world.find(Team::Blue, 10)->heading), std::numbers::pi, 1e-9);
  EXPECT_EQ(world.find(Team::Blue, 4), nullptr);
  // Only the ball's x: y stays, velocity unset is still.
  ssl::grSim_Packet only_x;
  only_x.mutable_replacement()->mutable_ball()->set_x(-0.5);
  protocol.grsim_packet(bytes_of(only_x));
  EXPECT_DOUBLE_EQ(world.ball().pos.x, -0.5);
  EXPECT_DOUBLE_EQ(world.ball().pos.y, -2.0);
  EXPECT_EQ(world.ball().vel.norm(), 0.0);
}

TEST_F(GrSim, InvalidReplacementsAreCountedAndChangeNothing) {
  const Vec2 ball_before = world.ball().pos;
  const Vec2 robot_before = world.find(Team::Blue, 1)->pos;
  ssl::grSim_Packet g;
  g.mutable_replacement()->mutable_ball()->set_x(20.0);  // outside the walls
  auto add = [&](double x, double dir, std::uint32_t id) {
    auto* r = g.mutable_replacement()->add_robots();
    r->set_x(x);
    r->set_y(0.0);
    r->set_dir(dir);
    r->set_id(id);
    r->set_yellowteam(false);
  };
  add(std::numeric_limits<double>::quiet_NaN(), 0, 1);
  add(0.0, std::numeric_limits<double>::infinity(), 1);
  add(-9.0, 0, 1);
  add(0.0, 0, kMaxRobotsPerTeam);
  protocol.grsim_packet(bytes_of(g));
  EXPECT_EQ(bad.count("invalid teleport"), 5u);
  EXPECT_EQ(world.ball().pos.x, ball_before.x);
  EXPECT_EQ(world.find(Team::Blue, 1)->pos.x, robot_before.x);
  EXPECT_EQ(world.find(Team::Blue, kMaxRobotsPerTeam), nullptr);
}

TEST_F(GrSim, CommandLatencyAppliesToBothProtocols) {
  WorldConfig c;
  c.command_latency = 0.05;
  World late{c};
  BadInput late_bad{"late"};
  Protocol p{late, late_bad};
  ssl::grSim_Packet g;
  grsim_move(g, false, 0, 1.0F, 0, 0);
  p.grsim_packet(bytes_of(g));
  ssl::RobotControl rc;
  move(rc, 1, 1.0F, 0, 0);
  p.robot_control(Team::Blue, bytes_of(rc));
  EXPECT_EQ(late.find(Team::Blue, 0)->command.v1, 0.0);  // not yet
  EXPECT_EQ(late.find(Team::Blue, 1)->latest_command().v1, 1.0);
  run(late, 0.05);  // ten steps: the last began at 0.045 s
  EXPECT_EQ(late.find(Team::Blue, 0)->command.v1, 0.0);
  late.step();  // begins at 0.05 s: in effect from this step on
  EXPECT_EQ(late.find(Team::Blue, 0)->command.v1, 1.0);
  EXPECT_EQ(late.find(Team::Blue, 1)->command.v1, 1.0);
}

// ----------------------------------------------------------------------------------------------
// The replies as grSim's and ER-Force's own .proto files read them (protoc --decode)

namespace {

// protoc's text decode of `bytes` as `type` of the peer's layout; empty when it cannot decode.
std::string peer_decode(const std::string& peer, const std::string& type,
                        const std::string& bytes) {
  const std::string in = ::testing::TempDir() + "tiki_sim_reply.bin";
  FILE* f = std::fopen(in.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  const std::string dir = std::string(TIKI_PEERS_DIR) + "/" + peer;
  const std::string cmd = std::string(TIKI_PROTOC) + " --decode=" + type + " -I " + dir + " " +
                          dir + "/replies.proto < " + in + " 2>&1";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  return pclose(p) == 0 ? out : "";
}

}  // namespace

TEST_F(RobotControl, RepliesDecodeWithThePeersOwnFiles) {
  ssl::RobotControl c;
  move(c, 2, 1.0F, 0.0F, 0.0F);
  auto* w = c.add_robot_commands();
  w->set_id(3);
  auto* wheels = w->mutable_move_command()->mutable_wheel_velocity();
  wheels->set_front_right(0);
  wheels->set_back_right(0);
  wheels->set_back_left(0);
  wheels->set_front_left(0);
  const std::string reply = protocol.robot_control(Team::Blue, bytes_of(c)).SerializeAsString();
  for (const auto& [peer, type] : {std::pair{"grsim", "RobotControlResponse"},
                                   std::pair{"erforce", "sslsim.RobotControlResponse"}}) {
    const std::string text = peer_decode(peer, type, reply);
    EXPECT_NE(text.find("feedback {\n  id: 2\n  dribbler_ball_contact: false\n}"),
              std::string::npos)
        << peer << ":\n" << text;
    EXPECT_NE(text.find("code: \"UNSUPPORTED\"\n  message: \"blue robot 3: wheel velocities are "
                        "not simulated"),
              std::string::npos)
        << peer << ":\n" << text;
  }
}

TEST_F(SimulatorControl, RepliesDecodeWithThePeersOwnFiles) {
  ssl::SimulatorCommand c;
  c.mutable_config()->set_vision_port(10020);
  c.mutable_control()->mutable_teleport_ball()->set_by_force(true);
  const std::string reply = protocol.simulator_command(bytes_of(c)).SerializeAsString();
  for (const auto& [peer, type] : {std::pair{"grsim", "SimulatorResponse"},
                                   std::pair{"erforce", "sslsim.SimulatorResponse"}}) {
    const std::string text = peer_decode(peer, type, reply);
    EXPECT_NE(text.find("message: \"simulator geometry, realism and vision port are not configurable"),
              std::string::npos)
        << peer << ":\n" << text;
    EXPECT_NE(text.find("message: \"ball: teleport by force is not simulated\""),
              std::string::npos)
        << peer << ":\n" << text;
  }
}
