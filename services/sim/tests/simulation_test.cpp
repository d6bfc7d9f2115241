// tiki-sim's running simulation (Simulation) without sockets, DDS or a real clock: the test's clock
// moves only when told. Steps follow the time owed and the simulation speed, frames and truth go
// out at their rates and latency, a tick that cannot catch up says so, datagrams are answered,
// live vision settings apply, and settings it cannot run with are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_deployed.pb.h"
#include "tiki/common/udp.hpp"
#include "tiki/sim/simulation.hpp"

using namespace tiki;
using namespace tiki::sim;

namespace {

struct Rig {
  explicit Rig(Settings settings = {}) : s(std::move(settings)) {
    sim = std::make_unique<Simulation>(
        s, Physics{},
        Simulation::Outputs{.vision = [this](const ssl::SSL_WrapperPacket& p) {
                              packets.push_back(p);
                              return vision_works;
                            },
                            .vision_target = "test",
                            .truth = [this](const World& w) { truths.push_back(w.time()); }},
        [this] { return t += clock_step; });
  }
  // Advances the clock by dt and ticks.
  std::string run(double dt) {
    t += dt;
    return sim->tick();
  }
  int frames() const {  // every camera's packet of a frame, counted once
    int n = 0;
    for (const auto& p : packets) n += p.detection().camera_id() == 0 ? 1 : 0;
    return n;
  }

  Settings s;
  double t = 100.0;
  double clock_step = 0.0;  // what each reading of the clock adds (a slow machine)
  bool vision_works = true;
  std::vector<ssl::SSL_WrapperPacket> packets;
  std::vector<double> truths;
  std::unique_ptr<Simulation> sim;
};

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  std::vector<std::uint8_t> b(m.ByteSizeLong());
  m.SerializeToArray(b.data(), static_cast<int>(b.size()));
  return b;
}

const sockaddr_in kPeer = Endpoint{"127.0.0.1", 40000}.sockaddr();

}  // namespace

TEST(Simulation, StepsTheTimeOwedAndSendsFramesAndTruthAtTheirRates) {
  Rig rig;  // 200 Hz steps, 60 Hz frames from 4 cameras, truth at 100 Hz
  EXPECT_EQ(rig.run(0.5), "");
  EXPECT_NEAR(rig.sim->world().time(), 0.5, 0.005);
  EXPECT_NEAR(rig.frames(), 30, 1);
  EXPECT_EQ(rig.packets.size() % 4, 0u);
  EXPECT_NEAR(static_cast<double>(rig.truths.size()), 50, 1);
}

TEST(Simulation, SpeedFromTheControlPortScalesTheStepsAndZeroPauses) {
  Rig rig;
  ssl::SimulatorCommand cmd;
  cmd.mutable_control()->set_simulation_speed(2.0F);
  const auto bytes = rig.sim->on_control(bytes_of(cmd), kPeer);
  ssl::deployed::SimulatorResponse answer;
  ASSERT_TRUE(answer.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(answer.errors_size(), 0);
  rig.run(0.25);
  EXPECT_NEAR(rig.sim->world().time(), 0.5, 0.005);

  cmd.mutable_control()->set_simulation_speed(0.0F);
  rig.sim->on_control(bytes_of(cmd), kPeer);
  const double paused_at = rig.sim->world().time();
  rig.run(1.0);
  EXPECT_EQ(rig.sim->world().time(), paused_at);
}

TEST(Simulation, TickThatCannotCatchUpSaysSoAndDropsWhatIsOwed) {
  Rig rig;
  rig.clock_step = 0.001;  // each step costs 1 ms: 50 steps fit the tick's 50 ms
  const std::string problem = rig.run(1.0);
  EXPECT_EQ(problem, "cannot keep up with simulation speed 1");
  EXPECT_LT(rig.sim->world().time(), 0.3);
  rig.clock_step = 0.0;
  EXPECT_EQ(rig.run(0.01), "") << "what it could not step was dropped, not owed";
}

TEST(Simulation, VisionLatencyHoldsFramesBack) {
  Settings s;
  s.vision.latency = 0.1;
  Rig rig(s);
  rig.run(0.09);
  EXPECT_TRUE(rig.packets.empty());
  rig.run(0.05);
  ASSERT_FALSE(rig.packets.empty());
  const auto& d = rig.packets.front().detection();
  EXPECT_NEAR(d.t_sent() - d.t_capture(), 0.1, 1e-6);
}

TEST(Simulation, RobotControlIsAnsweredAndMovesTheTeamsRobot) {
  Rig rig;
  ssl::RobotControl control;
  auto* c = control.add_robot_commands();
  c->set_id(1);
  c->mutable_move_command()->mutable_local_velocity()->set_forward(1.0F);
  c->mutable_move_command()->mutable_local_velocity()->set_left(0.0F);
  c->mutable_move_command()->mutable_local_velocity()->set_angular(0.0F);
  const auto answered = rig.sim->on_robot_control(Team::Yellow, bytes_of(control), kPeer);
  ASSERT_TRUE(answered.has_value());
  const auto& bytes = *answered;
  ssl::deployed::RobotControlResponse answer;
  ASSERT_TRUE(answer.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(answer.errors_size(), 0);
  const Vec2 before = rig.sim->world().robots()[7].pos;  // blue 0..5, then yellow 0..5
  ASSERT_EQ(rig.sim->world().robots()[7].team, Team::Yellow);
  rig.run(0.5);
  EXPECT_GT((rig.sim->world().robots()[7].pos - before).norm(), 0.2);
}

// Command and reply losses at their rates: a lost command moves nothing and gets no answer, a lost
// answer is not sent though its command was taken.
TEST(Simulation, CommandsAndAnswersAreLostAtTheirRates) {
  Settings s;
  s.command_loss = 0.03;
  s.reply_loss = 0.1;
  Rig rig(s);
  ssl::RobotControl control;
  auto* c = control.add_robot_commands();
  c->set_id(1);
  c->mutable_move_command()->mutable_local_velocity()->set_forward(0.5F);
  c->mutable_move_command()->mutable_local_velocity()->set_left(0.0F);
  c->mutable_move_command()->mutable_local_velocity()->set_angular(0.0F);
  int answered = 0;
  for (int k = 0; k < 5000; ++k) answered += rig.sim->on_robot_control(Team::Blue, bytes_of(control), kPeer) ? 1 : 0;
  const double commands = static_cast<double>(rig.sim->commands_lost());
  const double replies = static_cast<double>(rig.sim->replies_lost());
  EXPECT_NEAR(commands / 5000, 0.03, 0.01);
  EXPECT_NEAR(replies / (5000 - commands), 0.1, 0.015);
  EXPECT_EQ(answered + commands + replies, 5000);
  Settings bad;
  bad.reply_loss = 1.5;
  EXPECT_THROW(Rig{bad}, std::invalid_argument);
}

TEST(Simulation, LiveVisionSettingsApplyAndOutOfRangeIsRefused) {
  Rig rig;
  rig.s.vision.missed_detection = 2.0;  // as a live update writes it
  EXPECT_NO_THROW(rig.sim->apply_live_settings());
  rig.s.vision.missed_detection = 1.0;
  rig.sim->apply_live_settings();
  rig.run(0.1);
  ASSERT_FALSE(rig.packets.empty());
  for (const auto& p : rig.packets) {
    EXPECT_EQ(p.detection().robots_blue_size() + p.detection().robots_yellow_size() +
                  p.detection().balls_size(),
              0);
  }
}

TEST(Simulation, SettingsItCannotRunWithAreRefused) {
  auto refused = [](auto change) {
    Settings s;
    change(s);
    EXPECT_THROW(Simulation(s, Physics{}, {}), std::invalid_argument);
  };
  refused([](Settings& s) { s.division = "C"; });
  refused([](Settings& s) { s.vision_rate_hz = 0; });
  refused([](Settings& s) { s.simulation_speed = kMaxSimulationSpeed + 1; });
  refused([](Settings& s) { s.world.robots_per_team = model::kMaxRobotsPerTeam + 1; });
  EXPECT_THROW(checked_port(0, "control_port"), std::invalid_argument);
  EXPECT_EQ(checked_port(10300, "control_port"), 10300);
}
