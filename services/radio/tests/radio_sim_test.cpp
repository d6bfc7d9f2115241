// The real tiki-radio against the real tiki-sim, with the test in between as a UDP relay that
// sees every RobotControl and every RobotControlResponse: commands arrive at the rate and the
// simulator takes them (no errors, the robot moves at the commanded speed in its vision), the
// simulator's feedback comes back as radio/feedback, and silence becomes a stop within 100 ms of
// the timeout, after which the robot comes to rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <vector>

#include "proc.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/proto/sim_replies.hpp"

using namespace tiki;

namespace {

constexpr std::uint16_t kRelayPort = 10401;

struct Seen {
  double t;  // simulation s
  double x, y;  // m
};

// Speed of the robot over the detections in the last `window` simulated seconds.
std::optional<double> speed(const std::vector<Seen>& seen, double window) {
  if (seen.size() < 2) return std::nullopt;
  const Seen& last = seen.back();
  for (auto it = seen.rbegin(); it != seen.rend(); ++it) {
    if (last.t - it->t >= window) {
      return std::hypot(last.x - it->x, last.y - it->y) / (last.t - it->t);
    }
  }
  return std::nullopt;
}

}  // namespace

TEST(RadioSim, CommandsReachTiKiSimAndSilenceStopsTheRobot) {
  dds::Participant participant(0);
  dds::Writer<tiki_msg_RobotCommand> commands(participant, topics::control_command);
  dds::Reader<tiki_msg_RobotFeedback> feedback(participant, topics::radio_feedback);
  Loop loop(participant);

  // The relay: radio -> relay -> tiki-sim's blue port and back.
  UdpSocket from_radio = UdpSocket::bound("127.0.0.1", kRelayPort);
  UdpSocket to_sim = UdpSocket::bound("127.0.0.1", 0);
  const sockaddr_in sim_port = Endpoint{"127.0.0.1", 10301}.sockaddr();
  std::optional<sockaddr_in> radio_at;
  struct Sent {
    double t;
    float forward;
  };
  std::vector<Sent> sent;  // robot 0's forward speed per packet
  int responses = 0;
  int sim_errors = 0;
  loop.on_datagram(from_radio.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in& from) {
    radio_at = from;
    ssl::RobotControl rc;
    if (rc.ParseFromArray(b.data(), static_cast<int>(b.size()))) {
      for (const auto& c : rc.robot_commands()) {
        if (c.id() == 0) sent.push_back({steady_s(), c.move_command().local_velocity().forward()});
      }
    }
    to_sim.send_to(b, sim_port);
  });
  loop.on_datagram(to_sim.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    if (const auto r = proto::read_robot_control_response(b)) {
      responses++;
      sim_errors += static_cast<int>(r->errors.size());
    }
    if (radio_at) from_radio.send_to(b, *radio_at);
  });
  std::set<int> feedback_ids;
  loop.on_data(feedback, [&](std::vector<dds::Sample<tiki_msg_RobotFeedback>>& samples) {
    for (auto& s : samples) {
      if (s.valid()) feedback_ids.insert(s->robot_id);
    }
  });
  // Vision: blue robot 0, as tiki-sim shows it.
  UdpSocket vision = UdpSocket::multicast_receiver("224.5.23.2", 10020, "lo");
  std::vector<Seen> robot0;
  loop.on_datagram(vision.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    ssl::SSL_WrapperPacket p;
    if (!p.ParseFromArray(b.data(), static_cast<int>(b.size())) || !p.has_detection()) return;
    for (const auto& r : p.detection().robots_blue()) {
      if (r.robot_id() != 0) continue;
      if (!robot0.empty() && p.detection().t_capture() <= robot0.back().t) continue;  // other cameras
      robot0.push_back({p.detection().t_capture(), r.x() / 1000.0, r.y() / 1000.0});
    }
  });

  test::Proc sim({TIKI_SIM_BIN, "--domain=7"});
  test::Proc radio({TIKI_RADIO_BIN, "--sim_blue_port=" + std::to_string(kRelayPort)});
  tiki_msg_RobotCommand c{};
  c.robot_id = 0;
  c.vel_forward = 1.0;
  bool writing = true;
  double t_last = 0;
  loop.every(0.01, [&] {
    if (!writing) return;
    c.t_issued = now_s();
    commands.write(c);
    t_last = steady_s();
  });

  ASSERT_TRUE(loop.run_until([&] { return responses > 0; }, 15)) << "no answer from tiki-sim";
  // Driving: at the rate, taken by the simulator, seen moving at the commanded speed.
  loop.run_for(0.3);
  const std::size_t n0 = sent.size();
  const double t0 = steady_s();
  loop.run_for(1.0);
  const double per_s = static_cast<double>(sent.size() - n0) / (steady_s() - t0);
  const auto v = speed(robot0, 0.3);
  std::printf("measured: %.1f packets/s to tiki-sim; robot 0 seen at %.2f m/s (commanded 1.0)\n",
              per_s, v ? *v : -1.0);
  EXPECT_GE(per_s, 90.0);
  EXPECT_LE(per_s, 110.0);
  EXPECT_EQ(sim_errors, 0) << "tiki-sim refused commands";
  ASSERT_TRUE(v.has_value()) << "robot 0 not in tiki-sim's vision";
  EXPECT_NEAR(*v, 1.0, 0.15);
  for (std::size_t i = n0; i < sent.size(); ++i) EXPECT_FLOAT_EQ(sent[i].forward, 1.0F);
  // tiki-sim answers for each of its blue robots; tiki-radio publishes them all.
  ASSERT_TRUE(loop.run_until([&] { return feedback_ids.size() >= 6; }, 3));

  // Silence: a stop within 100 ms of the last command, once that is 80 ms old (command_timeout_s).
  writing = false;
  const double last = t_last;
  const std::size_t from = sent.size();
  std::optional<double> t_stop;
  ASSERT_TRUE(loop.run_until([&] {
    for (std::size_t i = from; i < sent.size() && !t_stop; ++i) {
      if (sent[i].forward == 0.0F) t_stop = sent[i].t;
    }
    return t_stop.has_value();
  }, 2));
  const double after_last = *t_stop - last;
  loop.run_for(1.0);
  const auto rest = speed(robot0, 0.2);
  std::printf("measured: stop to tiki-sim %.1f ms after the last command; robot 0 at %.3f m/s 1 s "
              "later\n", after_last * 1e3, rest ? *rest : -1.0);
  EXPECT_GE(after_last, 0.08 - 0.005);
  EXPECT_LE(after_last, 0.1);
  ASSERT_TRUE(rest.has_value());
  EXPECT_LT(*rest, 0.05);
  EXPECT_EQ(sim_errors, 0);
}
