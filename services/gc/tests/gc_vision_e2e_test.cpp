// The real tiki-gc binary refereeing from the cameras (--truth_source=vision), inside the test's
// private network namespace. The test is the simulator: tiki-sim's world and cameras, with the
// noise, missed and false detections, camera offsets and occlusion of the Realistic profile, sent
// as SSL-Vision packets by multicast on lo; it owns the simulator control port and carries out the
// teleports it is sent. The game controller, which never sees the ground truth: the kickoff, a ball
// rolled into the goal (the goal, the teleport to the centre, the other team's kickoff), a ball
// rolled over the touch line (the out at its crossing, the placement by teleport inside the field).
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "proc.hpp"
#include "realistic_cameras.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/proto/bytes.hpp"
#include "tiki/sim/vision.hpp"
#include "tiki/sim/world.hpp"

using namespace tiki;
namespace ssl = tiki::ssl;
using R = ssl::Referee;

namespace {

sim::Ball rolling(model::Vec2 from, model::Vec2 vel) {
  sim::Ball b;
  b.pos = from;
  b.vel = vel;
  return b;
}

}  // namespace

TEST(GcVisionEndToEnd, AGoalAndAnOutSeenThroughTheCamerasOfARealisticField) {
  // The field: two robots a side standing clear of the ball's ways.
  sim::WorldConfig wc = sim::WorldConfig::division(sim::Division::A);
  wc.robots_per_team = 2;
  sim::World world(wc);
  const model::Vec2 places[] = {{-3.0, -2.0}, {-1.5, -3.0}, {3.0, -2.0}, {2.0, -3.2}};
  for (std::size_t k = 0; k < world.robots().size(); ++k) {
    const auto& r = world.robots()[k];
    sim::Robot* robot = world.find(r.team, r.id);
    robot->pos = places[k];
    robot->vel = {};
  }
  sim::VisionBuilder cameras(wc, gc::testing::realistic_cameras());

  UdpSocket control = UdpSocket::bound("127.0.0.1", 10300);
  UdpSocket vision_out = UdpSocket::multicast_sender("lo");
  const Endpoint vision_to{"224.5.23.2", 10020};
  UdpSocket referee = UdpSocket::multicast_receiver("224.5.23.1", 10003, "lo");
  dds::Participant participant(0);
  Loop loop(participant);
  test::Proc gc({TIKI_GC_BINARY, "--domain=0", "--truth_source=vision", "--halt_s=0.5", "--stop_s=1",
                 "--kickoff_delay_s=1", "--half_s=60", "--blue_can_place=false", "--yellow_can_place=false"});
  ASSERT_GT(gc.pid(), 0);

  // The simulator: 200 Hz physics, 60 Hz cameras stamped on this host's clock.
  int frames = 0;
  loop.every(0.005, [&] {
    world.step();
    if (++frames % 3 != 0) return;
    const double t = now_s();
    for (auto& w : cameras.frame(world)) {
      if (w.has_detection()) {
        w.mutable_detection()->set_t_capture(t);
        w.mutable_detection()->set_t_sent(t);
      }
      vision_out.send_to(proto::to_bytes(w), vision_to);
    }
  });
  struct Teleported {
    double x, y;
  };
  std::vector<Teleported> teleports;
  loop.on_datagram(control.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in& from) {
    ssl::SimulatorCommand cmd;
    if (!cmd.ParseFromArray(b.data(), static_cast<int>(b.size())) || !cmd.control().has_teleport_ball()) return;
    const auto& tb = cmd.control().teleport_ball();
    teleports.push_back({tb.x(), tb.y()});
    world.set_ball(rolling({tb.x(), tb.y()}, {}));
    control.send_to(proto::to_bytes(ssl::SimulatorResponse{}), from);
  });
  std::optional<R> last;
  std::vector<R::Command> commands;
  loop.on_datagram(referee.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    R r;
    if (!r.ParseFromArray(b.data(), static_cast<int>(b.size()))) return;
    if (!last || last->command_counter() != r.command_counter()) commands.push_back(r.command());
    last = r;
  });

  // The kickoff, the ball put on the centre first.
  ASSERT_TRUE(loop.run_until([&] { return last && last->command() == R::NORMAL_START; }, 20))
      << "no NORMAL_START\n" << gc.output();
  const std::vector<R::Command> start{R::HALT, R::STOP, R::PREPARE_KICKOFF_BLUE, R::NORMAL_START};
  EXPECT_EQ(commands, start);
  ASSERT_GE(teleports.size(), 1u);
  EXPECT_NEAR(teleports[0].x, 0.0, 1e-6);
  EXPECT_NEAR(teleports[0].y, 0.0, 1e-6);

  // A ball rolled into the +x goal, which blue attacks: blue's goal, the ball back on the centre,
  // yellow's kickoff.
  std::size_t teleports_before = teleports.size();
  world.set_ball(rolling({4.8, 0.2}, {3.0, 0.0}));
  ASSERT_TRUE(loop.run_until([&] { return last->blue().score() == 1; }, 5)) << "no goal\n" << gc.output();
  EXPECT_EQ(last->yellow().score(), 0u);
  EXPECT_EQ(last->command(), R::STOP);
  EXPECT_EQ(last->next_command(), R::PREPARE_KICKOFF_YELLOW);
  ASSERT_GE(last->game_events_size(), 1);
  EXPECT_EQ(last->game_events(0).type(), ssl::GameEvent::GOAL);
  ASSERT_TRUE(loop.run_until([&] { return teleports.size() > teleports_before; }, 2)) << "no teleport";
  EXPECT_NEAR(teleports.back().x, 0.0, 1e-6);
  EXPECT_NEAR(teleports.back().y, 0.0, 1e-6);
  ASSERT_TRUE(loop.run_until([&] { return last->command() == R::NORMAL_START; }, 5)) << gc.output();

  // A ball rolled over the touch line at x = 1: the out there, STOP, and the rig's placement inside.
  teleports_before = teleports.size();
  world.set_ball(rolling({1.0, 3.6}, {0.0, 2.5}));
  ASSERT_TRUE(loop.run_until([&] { return last->command() == R::STOP; }, 5)) << "no out\n" << gc.output();
  ASSERT_GE(last->game_events_size(), 1);
  const auto& out = last->game_events(0);
  ASSERT_EQ(out.type(), ssl::GameEvent::BALL_LEFT_FIELD_TOUCH_LINE) << out.DebugString();
  EXPECT_NEAR(out.ball_left_field_touch_line().location().x(), 1.0, 0.1);
  EXPECT_NEAR(out.ball_left_field_touch_line().location().y(), 4.5, 0.1);
  ASSERT_TRUE(loop.run_until([&] { return teleports.size() > teleports_before; }, 5)) << "no placement";
  EXPECT_NEAR(teleports.back().x, 1.0, 0.15);
  EXPECT_GT(teleports.back().y, 3.5);
  EXPECT_LT(teleports.back().y, 4.5);
  ASSERT_TRUE(loop.run_until([&] { return last->command() == R::DIRECT_FREE_YELLOW; }, 8))
      << "no free kick after the placement\n" << gc.output();

  gc.signal(SIGTERM);
  const auto status = gc.wait_exit(10);
  ASSERT_TRUE(status) << "tiki-gc did not stop";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
}
