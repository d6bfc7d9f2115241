// The real tiki-sim binary, as a team's stack meets it (inside the test's private network
// namespace): it reports on system/status (DDS domain 0), answers RobotControl on the blue port,
// sends vision by multicast on lo where the commanded robot is seen to move, and shows a ball
// teleported over the control port in the next frames. With vision and command latency set, grSim's
// legacy port (20011) replaces ball and robots and moves a robot, and the latencies are measured.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "grSim_Packet.pb.h"
#include "proc.hpp"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_deployed.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;
namespace ssl = tiki::ssl;

namespace {

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

struct Seen {
  double t;  // t_capture, simulation s
  float x, y;
};

}  // namespace

TEST(SimEndToEnd, CommandsMoveRobotsAndTeleportsShowInVision) {
  // Commands sent once are kept, as grSim keeps them (no robot watchdog).
  test::Proc sim({TIKI_SIM_BINARY, "--domain=0", "--command_timeout_s=0"});
  ASSERT_GT(sim.pid(), 0);

  dds::Participant participant(0);
  dds::Reader<tiki_msg_ServiceStatus> status(participant, topics::system_status);
  Loop loop(participant);
  bool sim_status = false;
  loop.on_data(status, [&](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
    for (auto& s : samples) {
      if (s.valid() && str(s->name) == "sim" && s->pid == static_cast<std::uint32_t>(sim.pid())) {
        sim_status = true;
      }
    }
  });

  // Ground truth on sim/truth.
  dds::Reader<tiki_msg_SimTruth> truth(participant, topics::sim_truth);
  std::optional<tiki_msg_TruthBall> truth_ball;
  std::size_t truth_robots = 0;
  loop.on_data(truth, [&](std::vector<dds::Sample<tiki_msg_SimTruth>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      truth_ball = s->ball;
      truth_robots = view(s->robots).size();
    }
  });

  // Vision: every frame, per camera; blue robot 0 and the ball as seen.
  UdpSocket vision = UdpSocket::multicast_receiver("224.5.23.2", 10020, "lo");
  std::map<std::uint32_t, std::vector<double>> frame_times;
  std::vector<Seen> robot0;
  std::optional<Seen> last_ball_cam1;
  bool geometry = false;
  int undecodable = 0;
  loop.on_datagram(vision.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    ssl::SSL_WrapperPacket p;
    if (!p.ParseFromArray(b.data(), static_cast<int>(b.size()))) {
      ++undecodable;
      return;
    }
    if (p.has_geometry()) geometry = p.geometry().field().field_length() == 12000;
    if (!p.has_detection()) return;
    const auto& d = p.detection();
    frame_times[d.camera_id()].push_back(d.t_capture());
    for (const auto& r : d.robots_blue()) {
      if (r.robot_id() == 0 && d.camera_id() == 2) robot0.push_back({d.t_capture(), r.x(), r.y()});
    }
    if (d.camera_id() == 1) {
      for (const auto& ball : d.balls()) last_ball_cam1 = Seen{d.t_capture(), ball.x(), ball.y()};
    }
  });

  // Blue robot control: whatever the sim answers.
  UdpSocket team = UdpSocket::bound("127.0.0.1", 0);
  std::optional<ssl::deployed::RobotControlResponse> team_reply;
  loop.on_datagram(team.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in& from) {
    EXPECT_EQ(Endpoint::from(from).port, 10301);
    ssl::deployed::RobotControlResponse r;
    if (r.ParseFromArray(b.data(), static_cast<int>(b.size()))) team_reply = r;
  });
  UdpSocket control = UdpSocket::bound("127.0.0.1", 0);
  std::optional<ssl::deployed::SimulatorResponse> control_reply;
  loop.on_datagram(control.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    ssl::deployed::SimulatorResponse r;
    if (r.ParseFromArray(b.data(), static_cast<int>(b.size()))) control_reply = r;
  });

  ASSERT_TRUE(loop.run_until([&] { return sim_status; }, 15))
      << "no system/status from tiki-sim";
  ASSERT_TRUE(loop.run_until([&] { return robot0.size() >= 3; }, 5))
      << "no vision of blue 0";
  const Seen start = robot0.back();
  EXPECT_NEAR(start.x, -5700.0F, 1.0F);  // the keeper, in mm

  // Blue 0 forward at 1 m/s; until the simulator answers (it may still be binding its ports).
  ssl::RobotControl cmd;
  auto* c = cmd.add_robot_commands();
  c->set_id(0);
  auto* v = c->mutable_move_command()->mutable_local_velocity();
  v->set_forward(1.0F);
  v->set_left(0.0F);
  v->set_angular(0.0F);
  const Endpoint blue_port{"127.0.0.1", 10301};
  ASSERT_TRUE(loop.run_until(
      [&] {
        if (!team_reply) team.send_to(bytes_of(cmd), blue_port);
        return team_reply.has_value();
      },
      5))
      << "no RobotControlResponse";
  EXPECT_EQ(team_reply->errors_size(), 0);
  ASSERT_EQ(team_reply->feedback_size(), 6);
  EXPECT_EQ(team_reply->feedback(0).id(), 0u);

  // Seen moving: one metre per second along +x once at speed.
  std::optional<double> t_moving;
  ASSERT_TRUE(loop.run_until(
      [&] {
        for (const auto& s : robot0) {
          if (!t_moving && s.x > start.x + 1.0F) t_moving = s.t;
        }
        return t_moving && robot0.back().t > *t_moving + 2.0;
      },
      10))
      << "blue 0 did not move";
  auto at = [&](double t) {
    for (const auto& s : robot0) {
      if (s.t >= t) return s;
    }
    return robot0.back();
  };
  const Seen a = at(*t_moving + 1.0), b = at(*t_moving + 2.0);
  const double speed = (b.x - a.x) / (b.t - a.t);
  RecordProperty("robot_speed_mm_per_s", static_cast<int>(std::lround(speed)));
  EXPECT_NEAR(speed, 1000.0, 50.0);  // mm/s
  EXPECT_NEAR(b.y, 0.0F, 1.0F);

  // About 60 frames per simulated second from each of the 4 cameras, and the geometry.
  EXPECT_EQ(frame_times.size(), 4u);
  for (const auto& [cam, times] : frame_times) {
    ASSERT_GE(times.size(), 60u) << cam;
    const double rate = static_cast<double>(times.size() - 1) / (times.back() - times.front());
    EXPECT_NEAR(rate, 60.0, 1.5) << "camera " << cam;
    RecordProperty("camera" + std::to_string(cam) + "_rate_mHz",
                   static_cast<int>(std::lround(rate * 1000)));
  }
  EXPECT_TRUE(loop.run_until([&] { return geometry; }, 4))
      << "no geometry within 3 s";
  EXPECT_EQ(undecodable, 0);

  // Teleport the ball into camera 1's quadrant (+x, -y).
  ssl::SimulatorCommand tp;
  auto* tb = tp.mutable_control()->mutable_teleport_ball();
  tb->set_x(1.0F);
  tb->set_y(-2.0F);
  control.send_to(bytes_of(tp), Endpoint{"127.0.0.1", 10300});
  ASSERT_TRUE(loop.run_until([&] { return control_reply.has_value(); }, 2))
      << "no SimulatorResponse";
  EXPECT_EQ(control_reply->errors_size(), 0);
  const double replied = steady_s();
  ASSERT_TRUE(loop.run_until([&] { return last_ball_cam1 && std::abs(last_ball_cam1->x - 1000.0F) < 1.0F; }, 2))
      << "the teleported ball is not seen";
  RecordProperty("teleport_seen_us", static_cast<int>((steady_s() - replied) * 1e6));
  EXPECT_LT(steady_s() - replied, 0.1);  // in the next frames
  EXPECT_NEAR(last_ball_cam1->y, -2000.0F, 1.0F);
  // The ground truth says the same, with every robot of both teams.
  ASSERT_TRUE(loop.run_until([&] { return truth_ball && std::abs(truth_ball->pos.x - 1.0) < 1e-6; }, 2));
  EXPECT_NEAR(truth_ball->pos.y, -2.0, 1e-6);
  EXPECT_EQ(truth_robots, 12u);

  // A bad packet is answered with an error and the simulator carries on.
  const std::vector<std::uint8_t> garbage(8, 0xff);
  control_reply.reset();
  control.send_to(garbage, Endpoint{"127.0.0.1", 10300});
  ASSERT_TRUE(loop.run_until([&] { return control_reply.has_value(); }, 2));
  EXPECT_EQ(control_reply->errors_size(), 1);
  const std::size_t frames = frame_times[1].size();
  EXPECT_TRUE(loop.run_until([&] { return frame_times[1].size() > frames + 5; }, 2));

  // Twice as fast: simulation time runs at 2 s per real second.
  ssl::SimulatorCommand fast;
  fast.mutable_control()->set_simulation_speed(2.0F);
  control_reply.reset();
  control.send_to(bytes_of(fast), Endpoint{"127.0.0.1", 10300});
  ASSERT_TRUE(loop.run_until([&] { return control_reply.has_value(); }, 2));
  EXPECT_EQ(control_reply->errors_size(), 0);
  loop.run_for(0.1);  // frames sent before the change drain
  const double real0 = steady_s(), sim0 = frame_times[1].back();
  loop.run_for(1.0);
  const double ratio = (frame_times[1].back() - sim0) / (steady_s() - real0);
  RecordProperty("speed2_ratio_milli", static_cast<int>(std::lround(ratio * 1000)));
  EXPECT_NEAR(ratio, 2.0, 0.1);

  // Clean stop on SIGTERM.
  sim.signal(SIGTERM);
  const auto exit_status = sim.wait_exit(10);
  ASSERT_TRUE(exit_status.has_value());
  EXPECT_TRUE(WIFEXITED(*exit_status) && WEXITSTATUS(*exit_status) == 0);
}

TEST(SimEndToEnd, GrSimPacketsWithVisionAndCommandLatency) {
  constexpr double kVisionLatency = 0.1, kCommandLatency = 0.2;  // s
  test::Proc sim({TIKI_SIM_BINARY, "--domain=0", "--vision_latency_s=0.1",
                  "--command_latency_s=0.2", "--command_timeout_s=0"});
  ASSERT_GT(sim.pid(), 0);
  dds::Participant participant(0);
  Loop loop(participant);

  UdpSocket vision = UdpSocket::multicast_receiver("224.5.23.2", 10020, "lo");
  std::vector<Seen> blue0;  // every camera's sighting
  std::optional<Seen> ball;
  double last_capture = -1.0;
  double max_sent_lag = 0.0, min_sent_lag = 1e9;
  bool yellow0_seen = false;
  loop.on_datagram(vision.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    ssl::SSL_WrapperPacket p;
    if (!p.ParseFromArray(b.data(), static_cast<int>(b.size())) || !p.has_detection()) return;
    const auto& d = p.detection();
    last_capture = std::max(last_capture, d.t_capture());
    max_sent_lag = std::max(max_sent_lag, d.t_sent() - d.t_capture());
    min_sent_lag = std::min(min_sent_lag, d.t_sent() - d.t_capture());
    for (const auto& r : d.robots_blue()) {
      if (r.robot_id() == 0) blue0.push_back({d.t_capture(), r.x(), r.y()});
    }
    for (const auto& r : d.robots_yellow()) {
      if (r.robot_id() == 0) yellow0_seen = true;
    }
    for (const auto& x : d.balls()) ball = Seen{d.t_capture(), x.x(), x.y()};
  });
  ASSERT_TRUE(loop.run_until([&] { return blue0.size() >= 3; }, 15)) << "no vision";
  EXPECT_NEAR(min_sent_lag, kVisionLatency, 1e-6);
  EXPECT_NEAR(max_sent_lag, kVisionLatency, 1e-6);

  // Replacement: the ball, blue 0 (facing +y, in degrees), yellow 0 off the field.
  UdpSocket sender = UdpSocket::bound("127.0.0.1", 0);
  const Endpoint grsim{"127.0.0.1", 20011};
  ssl::grSim_Packet rep;
  auto* rb = rep.mutable_replacement()->mutable_ball();
  rb->set_x(1.0);
  rb->set_y(-2.0);
  auto* rr = rep.mutable_replacement()->add_robots();
  rr->set_x(-2.0);
  rr->set_y(1.0);
  rr->set_dir(90.0);
  rr->set_id(0);
  rr->set_yellowteam(false);
  auto* off = rep.mutable_replacement()->add_robots();
  off->set_x(0.0);
  off->set_y(0.0);
  off->set_dir(0.0);
  off->set_id(0);
  off->set_yellowteam(true);
  off->set_turnon(false);
  ASSERT_TRUE(sender.send_to(bytes_of(rep), grsim));
  const double sent = steady_s();
  ASSERT_TRUE(loop.run_until(
      [&] { return ball && std::abs(ball->x - 1000.0F) < 1.0F && std::abs(ball->y + 2000.0F) < 1.0F; },
      3))
      << "the replaced ball is not seen";
  // Vision latency, measured: from the replacement to the first frame showing it.
  const double seen_after = steady_s() - sent;
  RecordProperty("replacement_seen_after_us", static_cast<int>(seen_after * 1e6));
  EXPECT_GE(seen_after, kVisionLatency - 0.005);
  EXPECT_LT(seen_after, kVisionLatency + 1.0 / 60 + 0.03);
  loop.run_for(0.05);  // frames from several cameras
  ASSERT_FALSE(blue0.empty());
  EXPECT_NEAR(blue0.back().x, -2000.0F, 1.0F);
  EXPECT_NEAR(blue0.back().y, 1000.0F, 1.0F);
  yellow0_seen = false;
  loop.run_for(0.1);
  EXPECT_FALSE(yellow0_seen) << "yellow 0 was taken off the field";

  // grSim command: blue 0 forward (veltangent) at 1 m/s, which is +y as it faces.
  ssl::grSim_Packet cmd;
  cmd.mutable_commands()->set_timestamp(0.0);
  cmd.mutable_commands()->set_isteamyellow(false);
  auto* c = cmd.mutable_commands()->add_robot_commands();
  c->set_id(0);
  c->set_kickspeedx(0.0F);
  c->set_kickspeedz(0.0F);
  c->set_veltangent(1.0F);
  c->set_velnormal(0.0F);
  c->set_velangular(0.0F);
  c->set_spinner(false);
  c->set_wheelsspeed(false);
  // The simulation time now: the newest capture plus the vision latency.
  const double sim_now = last_capture + kVisionLatency;
  ASSERT_TRUE(sender.send_to(bytes_of(cmd), grsim));
  const std::size_t before = blue0.size();
  std::optional<double> t_start;
  ASSERT_TRUE(loop.run_until(
      [&] {
        for (std::size_t i = before; i < blue0.size(); ++i) {
          if (!t_start && blue0[i].y > 1000.5F) t_start = blue0[i].t;
        }
        return t_start && blue0.back().t > *t_start + 2.0;
      },
      6))
      << "blue 0 did not move";
  // Command latency, measured in simulation time: from sending to the first frame it moved in
  // (it needs a few ms to cover the first half millimetre, a frame is 17 ms, and the newest
  // capture may be a frame old).
  const double delay = *t_start - sim_now;
  RecordProperty("motion_start_after_ms", static_cast<int>(std::lround(delay * 1000)));
  EXPECT_GE(delay, kCommandLatency - 0.01);
  EXPECT_LT(delay, kCommandLatency + 0.1);
  auto at = [&](double t) {
    for (const auto& s : blue0) {
      if (s.t >= t) return s;
    }
    return blue0.back();
  };
  const Seen a = at(*t_start + 1.0), b = at(*t_start + 2.0);
  const double speed = (b.y - a.y) / (b.t - a.t);
  RecordProperty("grsim_robot_speed_mm_per_s", static_cast<int>(std::lround(speed)));
  EXPECT_NEAR(speed, 1000.0, 50.0);
  EXPECT_NEAR(b.x, -2000.0F, 1.0F);

  sim.signal(SIGTERM);
  const auto exit_status = sim.wait_exit(10);
  ASSERT_TRUE(exit_status.has_value());
  EXPECT_TRUE(WIFEXITED(*exit_status) && WEXITSTATUS(*exit_status) == 0);
}
