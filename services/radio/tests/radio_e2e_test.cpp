// The real tiki-radio against the test playing the simulator: control/command in over DDS,
// RobotControl packets out over UDP at the configured rate, RobotControlResponse back and
// radio/feedback out, stops once a robot's command is stale.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sys/socket.h>
#include <string>
#include <vector>

#include "proc.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"
#include "commands.hpp"

using namespace tiki;
using test::Proc;

namespace {

struct Packet {
  double t;  // steady s at arrival
  ssl::RobotControl control;
  const ssl::RobotCommand* robot(std::uint32_t id) const {
    for (const auto& c : control.robot_commands()) {
      if (c.id() == id) return &c;
    }
    return nullptr;
  }
};

bool is_zero_velocity(const ssl::RobotCommand& c) {
  const auto& v = c.move_command().local_velocity();
  return v.forward() == 0.0F && v.left() == 0.0F && v.angular() == 0.0F && c.kick_speed() == 0.0F &&
         c.dribbler_speed() == 0.0F;
}

// The test's side: a simulator socket on the team's port and a DDS participant writing commands.
class Rig {
 public:
  explicit Rig(std::uint16_t port)
      : sim_(UdpSocket::bound("127.0.0.1", port)),
        commands_(participant_, topics::control_command),
        feedback_(participant_, topics::radio_feedback),
        status_(participant_, topics::system_status),
        loop_(participant_) {
    loop_.on_datagram(sim_.fd(), [this](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
      Packet p{steady_s(), {}};
      if (!p.control.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
        unparsable++;
        return;
      }
      radio = from;
      if (answer) {
        ssl::RobotControlResponse r;
        for (const auto& c : p.control.robot_commands()) {
          auto* f = r.add_feedback();
          f->mutable_id()->set_id(c.id());
          f->mutable_id()->set_team(ssl::BLUE);
          f->set_dribbler_ball_contact(contact);
        }
        const std::string out = r.SerializeAsString();
        sim_.send_to({reinterpret_cast<const std::uint8_t*>(out.data()), out.size()}, from);
      }
      packets.push_back(std::move(p));
    });
    loop_.on_data(feedback_, [this](std::vector<dds::Sample<tiki_msg_RobotFeedback>>& samples) {
      for (auto& s : samples) {
        if (s.valid()) feedback.push_back(*s);
      }
    });
    loop_.on_data(status_, [this](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
      for (auto& s : samples) {
        if (!s.valid() || str(s->name) != "radio") continue;
        radio_errors = s->errors;
        if (s->cycles > 0) {
          radio_period = s->loop_period;
          radio_latency = s->latency;
        }
      }
    });
    // The commanding side: the current command at 100 Hz while `writing`.
    loop_.every(0.01, [this] {
      if (!writing) return;
      ++frame;
      for (auto& c : current) {
        c.t_issued = now_s();
        if (as_sets) {  // as tiki-skills writes them: one set per world frame
          c.frame_id = frame;
          c.set_size = static_cast<std::uint8_t>(current.size());
        }
        commands_.write(c);
      }
      if (as_sets) set_written.push_back(steady_s());
      t_last_write = steady_s();
      for (auto& c : current) {
        c.kick_kind = tiki_msg_KICK_NONE;  // a kick goes into one sample only
        c.kick_speed = 0;
      }
    });
  }

  bool run_until(const std::function<bool()>& done, double timeout_s) {
    return loop_.run_until(done, timeout_s);
  }
  void run_for(double s) { loop_.run_for(s); }
  void write_once(const tiki_msg_RobotCommand& c) { commands_.write(c); }
  void send_to_radio(const std::string& bytes) {
    sim_.send_to({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, radio);
  }

  std::vector<tiki_msg_RobotCommand> current;
  bool writing = false;
  bool as_sets = false;              // stamp `current` as one frame's command set
  std::uint64_t frame = 0;
  std::vector<double> set_written;   // steady s, when each set was written
  double t_last_write = 0;
  bool answer = false;
  bool contact = true;
  std::vector<Packet> packets;
  std::vector<tiki_msg_RobotFeedback> feedback;
  std::optional<std::uint64_t> radio_errors;
  double radio_period = 0;   // s, from its system/status
  double radio_latency = 0;  // s
  sockaddr_in radio{};
  int unparsable = 0;

 private:
  UdpSocket sim_;
  dds::Participant participant_{0};
  dds::Writer<tiki_msg_RobotCommand> commands_;
  dds::Reader<tiki_msg_RobotFeedback> feedback_;
  dds::Reader<tiki_msg_ServiceStatus> status_;
  Loop loop_;
};

tiki_msg_RobotCommand command(std::uint8_t id) { return radio::test::robot_command(id, 1.5, -0.5, 2.0, 0.5); }

// Packets from index `from` on that carry robot `id` with a kick.
int kicks_since(const Rig& rig, std::size_t from, std::uint32_t id, float* angle = nullptr) {
  int n = 0;
  for (std::size_t i = from; i < rig.packets.size(); ++i) {
    const auto* c = rig.packets[i].robot(id);
    if (c != nullptr && c->kick_speed() > 0) {
      n++;
      if (angle != nullptr) *angle = c->kick_angle();
    }
  }
  return n;
}

}  // namespace

TEST(RadioEndToEnd, CommandsFeedbackKicksAndStops) {
  Rig rig(10301);
  Proc radio({TIKI_RADIO_BIN, "--our_color=blue", "--send_on=tick"});  // the fixed-rate way
  rig.current = {command(3)};
  rig.writing = true;

  // The first packet carries robot 3's command, in the simulation protocol's units.
  ASSERT_TRUE(rig.run_until([&] { return !rig.packets.empty(); }, 15)) << "no packet from tiki-radio";
  const Packet& first = rig.packets.front();
  ASSERT_EQ(first.control.robot_commands_size(), 1) << "only robots heard of are sent";
  const auto* c = first.robot(3);
  ASSERT_NE(c, nullptr);
  ASSERT_TRUE(c->move_command().has_local_velocity());
  EXPECT_FLOAT_EQ(c->move_command().local_velocity().forward(), 1.5F);
  EXPECT_FLOAT_EQ(c->move_command().local_velocity().left(), -0.5F);
  EXPECT_FLOAT_EQ(c->move_command().local_velocity().angular(), 2.0F);
  EXPECT_FLOAT_EQ(c->dribbler_speed(), 5000.0F);  // 0.5 of max_dribbler_rpm 10000
  EXPECT_FLOAT_EQ(c->kick_speed(), 0.0F);

  // The rate: packets over one second.
  rig.run_for(0.2);
  const std::size_t n0 = rig.packets.size();
  const double t0 = steady_s();
  rig.run_for(1.0);
  const double window = steady_s() - t0;
  const auto per_s = static_cast<double>(rig.packets.size() - n0) / window;
  std::printf("measured: %.1f packets/s over %.3f s\n", per_s, window);
  RecordProperty("packets_per_s", static_cast<int>(std::lround(per_s)));
  EXPECT_GE(per_s, 90.0);
  EXPECT_LE(per_s, 110.0);
  // Its own report agrees: one cycle per packet, latency from the command's t_issued.
  ASSERT_TRUE(rig.run_until([&] { return rig.radio_period > 0; }, 3));
  std::printf("measured: system/status loop period %.2f ms, latency %.2f ms\n",
              rig.radio_period * 1e3, rig.radio_latency * 1e3);
  EXPECT_NEAR(rig.radio_period, 0.01, 0.002);
  EXPECT_GT(rig.radio_latency, 0.0);
  EXPECT_LT(rig.radio_latency, 0.05);
  for (std::size_t i = n0; i < rig.packets.size(); ++i) {
    ASSERT_NE(rig.packets[i].robot(3), nullptr);
    EXPECT_FALSE(is_zero_velocity(*rig.packets[i].robot(3))) << "a fresh command was stopped";
  }

  // Feedback: the simulator's ball contact comes back as radio/feedback.
  rig.answer = true;
  const double t_answer = now_s();
  ASSERT_TRUE(rig.run_until([&] { return !rig.feedback.empty(); }, 5)) << "no radio/feedback";
  EXPECT_EQ(rig.feedback.back().robot_id, 3);
  EXPECT_TRUE(rig.feedback.back().ball_in_dribbler);
  EXPECT_GE(rig.feedback.back().t_received, t_answer - 0.01);
  EXPECT_LE(rig.feedback.back().t_received, now_s() + 0.01);
  rig.contact = false;
  ASSERT_TRUE(rig.run_until([&] { return !rig.feedback.back().ball_in_dribbler; }, 5));

  // A kick goes out once, though the command goes on at 100 Hz.
  std::size_t mark = rig.packets.size();
  rig.current[0].kick_kind = tiki_msg_KICK_FLAT;
  rig.current[0].kick_speed = 3.0;
  ASSERT_TRUE(rig.run_until([&] { return kicks_since(rig, mark, 3) > 0; }, 2));
  rig.run_for(0.3);
  float angle = -1;
  EXPECT_EQ(kicks_since(rig, mark, 3, &angle), 1);
  EXPECT_FLOAT_EQ(angle, 0.0F);
  mark = rig.packets.size();
  rig.current[0].kick_kind = tiki_msg_KICK_CHIP;
  rig.current[0].kick_speed = 2.0;
  ASSERT_TRUE(rig.run_until([&] { return kicks_since(rig, mark, 3) > 0; }, 2));
  rig.run_for(0.3);
  EXPECT_EQ(kicks_since(rig, mark, 3, &angle), 1);
  EXPECT_FLOAT_EQ(angle, 45.0F);

  // Silence: zero-velocity packets within 100 ms of the last command, once that is 80 ms old (the
  // radio's command_timeout_s).
  rig.writing = false;
  const double t_last = rig.t_last_write;
  mark = rig.packets.size();
  std::optional<double> t_stop;
  ASSERT_TRUE(rig.run_until([&] {
    for (std::size_t i = mark; i < rig.packets.size() && !t_stop; ++i) {
      const auto* r = rig.packets[i].robot(3);
      if (r != nullptr && is_zero_velocity(*r)) t_stop = rig.packets[i].t;
    }
    return t_stop.has_value();
  }, 2)) << "robot 3 was never stopped";
  std::printf("measured: stop %.1f ms after the last command\n", (*t_stop - t_last) * 1e3);
  RecordProperty("stop_after_last_command_ms", static_cast<int>(std::lround((*t_stop - t_last) * 1e3)));
  EXPECT_GE(*t_stop - t_last, 0.08 - 0.005) << "stopped before the command was stale";
  EXPECT_LE(*t_stop - t_last, 0.1);
  // It stays stopped.
  const std::size_t stopped_at = rig.packets.size();
  rig.run_for(0.2);
  ASSERT_GT(rig.packets.size(), stopped_at + 10);
  for (std::size_t i = stopped_at; i < rig.packets.size(); ++i) {
    ASSERT_NE(rig.packets[i].robot(3), nullptr);
    EXPECT_TRUE(is_zero_velocity(*rig.packets[i].robot(3)));
  }
  EXPECT_EQ(rig.unparsable, 0);
}

TEST(RadioEndToEnd, YellowPortAndBadInputNeverReachesTheSimulator) {
  UdpSocket blue = UdpSocket::bound("127.0.0.1", 10301);  // must hear nothing
  int blue_packets = 0;
  Rig rig(10302);
  Proc radio({TIKI_RADIO_BIN, "--our_color=yellow"});
  auto good = command(2);
  auto nan = command(5);
  nan.vel_forward = std::nan("");
  auto fast = command(6);
  fast.vel_forward = 5.0;
  auto id = command(20);
  rig.current = {good, nan, fast, id};
  rig.writing = true;

  ASSERT_TRUE(rig.run_until([&] { return !rig.packets.empty(); }, 15)) << "nothing on 10302";
  rig.run_for(0.5);
  for (const auto& p : rig.packets) {
    ASSERT_EQ(p.control.robot_commands_size(), 1);
    EXPECT_EQ(p.control.robot_commands(0).id(), 2u);
    EXPECT_TRUE(std::isfinite(p.control.robot_commands(0).move_command().local_velocity().forward()));
  }
  // The dropped commands are counted: system/status reports them as errors.
  ASSERT_TRUE(rig.run_until([&] { return rig.radio_errors && *rig.radio_errors >= 3; }, 5))
      << "errors in system/status: " << (rig.radio_errors ? *rig.radio_errors : 0);

  // A garbage reply is counted too, and the radio goes on.
  const std::uint64_t before = *rig.radio_errors;
  rig.send_to_radio(std::string(16, '\xff'));
  ASSERT_TRUE(rig.run_until([&] { return *rig.radio_errors > before; }, 5));
  const std::size_t n = rig.packets.size();
  ASSERT_TRUE(rig.run_until([&] { return rig.packets.size() > n + 10; }, 2));

  std::uint8_t buf[2048];
  while (recv(blue.fd(), buf, sizeof buf, MSG_DONTWAIT) > 0) blue_packets++;
  EXPECT_EQ(blue_packets, 0) << "a yellow radio sent to the blue port";
}

// send_on set (the default): one packet per command set, as soon as the set is in; a packet
// between sets only from the watchdog, after resend_s.
TEST(RadioEndToEnd, SendsEachCommandSetAtOnce) {
  Rig rig(10301);
  Proc radio({TIKI_RADIO_BIN, "--our_color=blue"});
  rig.current = {command(1), command(2), command(3)};
  rig.as_sets = true;
  rig.writing = true;
  ASSERT_TRUE(rig.run_until([&] { return rig.packets.size() >= 10; }, 15)) << "no packets from tiki-radio";
  const std::size_t p0 = rig.packets.size(), s0 = rig.set_written.size();
  rig.run_for(1.0);
  rig.writing = false;
  const std::size_t packets = rig.packets.size() - p0, sets = rig.set_written.size() - s0;
  std::printf("measured: %zu packets for %zu command sets in 1 s\n", packets, sets);
  EXPECT_GE(packets + 2, sets);
  EXPECT_LE(packets, sets + 2) << "more packets than sets: something else sends";
  for (std::size_t i = p0; i < rig.packets.size(); ++i) {
    EXPECT_EQ(rig.packets[i].control.robot_commands_size(), 3) << "a packet carries the whole set";
  }
  // Each packet follows its set closely: the time from a set's write to the next packet.
  std::vector<double> delay;
  std::size_t k = p0;
  for (std::size_t i = s0; i < rig.set_written.size(); ++i) {
    while (k < rig.packets.size() && rig.packets[k].t < rig.set_written[i]) ++k;
    if (k < rig.packets.size()) delay.push_back(rig.packets[k].t - rig.set_written[i]);
  }
  ASSERT_FALSE(delay.empty());
  std::sort(delay.begin(), delay.end());
  const double median = delay[delay.size() / 2];
  std::printf("measured: a set's packet %.2f ms after the set (median)\n", median * 1e3);
  EXPECT_LT(median, 0.005) << "the radio waited for something (a timer) instead of sending at once";
}
