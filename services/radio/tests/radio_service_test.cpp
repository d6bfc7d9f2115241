// tiki-radio's logic (Radio) without DDS, sockets or a real clock: a fake link records what goes out
// and can fail; the test's clock moves only when told. The send tick, staleness, HALT at once, the
// bounds from the physics file, live settings, replies to feedback, and the link's health.
#include <optional>
#include <gtest/gtest.h>

#include <arpa/inet.h>

#include <set>
#include <string>
#include <vector>

#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "tiki/common/udp.hpp"
#include "tiki/proto/bytes.hpp"
#include "tiki/radio/radio.hpp"
#include "commands.hpp"

using namespace tiki;
using namespace tiki::radio;

namespace {

class FakeLink final : public Link {
 public:
  const std::string& name() const override { return name_; }
  std::string silence_problem() const override { return answers ? "silent peer" : ""; }
  bool send(std::span<const std::uint8_t> bytes, double now) override {
    if (!works) return false;
    sent.push_back({now, ssl::RobotControl()});
    EXPECT_TRUE(sent.back().control.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
    return true;
  }
  bool is_peer(const sockaddr_in& from) const override { return from.sin_port == htons(10301); }

  struct Packet {
    double t;
    ssl::RobotControl control;
  };
  std::vector<Packet> sent;
  bool works = true;
  bool answers = true;

 private:
  std::string name_ = "fake peer";
};

// The fixed-rate way unless a test asks for the reactive one.
Settings ticking() {
  Settings s;
  s.send_on = "tick";
  return s;
}

struct Rig {
  explicit Rig(Settings s = ticking()) : settings(s) {
    physics.ours.max_speed = 2.0;
    physics.ball.max_speed = 5.0;
    radio = std::make_unique<Radio>(
        settings, physics, link,
        Outputs{.feedback = [this](const Feedback& f) { feedback.push_back(f); },
                .sent = [this](double latency_s) { latencies.push_back(latency_s); },
                .health = [this](const std::string& p) { health = p; },
                .wake_after = [this](double d) { wakes.push_back(d); }},
        Clock{.steady = [this] { return t; }, .wall = [this] { return 1000.0 + t; }});
  }
  const ssl::RobotCommand* last(int id) const {
    if (link.sent.empty()) return nullptr;
    for (const auto& c : link.sent.back().control.robot_commands()) {
      if (c.id() == static_cast<unsigned>(id)) return &c;
    }
    return nullptr;
  }
  static bool is_stop(const ssl::RobotCommand& c) {
    const auto& v = c.move_command().local_velocity();
    return v.forward() == 0.0F && v.left() == 0.0F && v.angular() == 0.0F;
  }

  Settings settings;
  Physics physics;
  FakeLink link;
  double t = 10.0;
  std::vector<Feedback> feedback;
  std::vector<double> latencies;
  std::vector<double> wakes;  // what wake_after asked
  std::string health = "not reported";
  std::unique_ptr<Radio> radio;
};

tiki_msg_RobotCommand command(std::uint8_t id, double fwd, double t_issued = 1000.0) {
  return test::robot_command(id, fwd, 0.0, 0.5, 0.0, t_issued);
}

sockaddr_in from_port(std::uint16_t port) { return Endpoint{"127.0.0.1", port}.sockaddr(); }

std::vector<std::uint8_t> response_for(int id) {
  ssl::RobotControlResponse r;
  auto* f = r.add_feedback();
  f->mutable_id()->set_id(static_cast<unsigned>(id));
  f->set_dribbler_ball_contact(true);
  return proto::to_bytes(r);
}

}  // namespace

TEST(Radio, SendsFreshCommandsAndReportsTheirLatency) {
  Rig rig;
  rig.radio->on_command(command(3, 1.5, 1009.98));
  rig.radio->tick();
  ASSERT_EQ(rig.link.sent.size(), 1u);
  const auto* c = rig.last(3);
  ASSERT_NE(c, nullptr);
  EXPECT_FLOAT_EQ(c->move_command().local_velocity().forward(), 1.5F);
  ASSERT_EQ(rig.latencies.size(), 1u);
  EXPECT_NEAR(rig.latencies[0], 0.02, 1e-9);  // wall clock 1010 against t_issued 1009.98
  EXPECT_EQ(rig.health, "");
}

TEST(Radio, NothingIsSentBeforeAnyCommand) {
  Rig rig;
  rig.radio->tick();
  EXPECT_TRUE(rig.link.sent.empty());
  EXPECT_EQ(rig.health, "");
}

TEST(Radio, StaleCommandBecomesAStop) {
  Rig rig;
  rig.radio->on_command(command(3, 1.5));
  rig.t += 0.05;
  rig.radio->tick();
  EXPECT_FALSE(Rig::is_stop(*rig.last(3)));
  rig.t += 0.1;  // past command_timeout_s (0.08 s) since the command
  rig.radio->tick();
  EXPECT_TRUE(Rig::is_stop(*rig.last(3)));
  EXPECT_EQ(rig.latencies.back(), -1.0);  // only stops went out
}

TEST(Radio, HaltStopsEveryRobotAtOnceAndEndsOnAnyOtherCommand) {
  Rig rig;
  rig.radio->on_command(command(1, 1.0));
  rig.radio->on_command(command(2, 1.0));
  tiki_msg_RefereeState referee{};
  referee.command = tiki_msg_CMD_HALT;
  rig.radio->on_referee(referee);  // no tick of the timer: the radio sends at once
  ASSERT_EQ(rig.link.sent.size(), 1u);
  EXPECT_TRUE(Rig::is_stop(*rig.last(1)));
  EXPECT_TRUE(Rig::is_stop(*rig.last(2)));
  rig.radio->on_referee(referee);  // still halted: nothing more at once
  EXPECT_EQ(rig.link.sent.size(), 1u);

  referee.command = tiki_msg_CMD_STOP;
  rig.radio->on_referee(referee);
  rig.radio->on_command(command(1, 1.0));
  rig.radio->tick();
  EXPECT_FALSE(Rig::is_stop(*rig.last(1)));
}

TEST(Radio, SpeedBoundIsThePhysicsTopSpeedPlusTheMarginAndKicksTheBallsLimit) {
  Settings s;
  s.speed_margin_mps = 0.5;
  Rig rig(s);
  EXPECT_DOUBLE_EQ(rig.radio->limits().max_speed_mps, 2.5);  // ours.max_speed 2.0 + 0.5
  EXPECT_DOUBLE_EQ(rig.radio->limits().max_kick_speed_mps, 5.0);
  rig.radio->on_command(command(1, 2.4));
  rig.radio->on_command(command(2, 2.6));
  auto kick = command(3, 1.0);
  kick.kick_kind = tiki_msg_KICK_FLAT;
  kick.kick_speed = 5.5;
  rig.radio->on_command(kick);
  rig.radio->tick();
  EXPECT_NE(rig.last(1), nullptr);
  EXPECT_EQ(rig.last(2), nullptr) << "a command over the bound reached the link";
  EXPECT_EQ(rig.last(3), nullptr) << "a kick over the ball's limit reached the link";
  EXPECT_EQ(rig.radio->table().bad_input().count("speed_over_limit"), 1u);
  EXPECT_EQ(rig.radio->table().bad_input().count("kick_out_of_range"), 1u);
}

TEST(Radio, LiveSettingsApplyAtTheirNextUse) {
  Rig rig;
  rig.radio->on_command(command(1, 2.8));  // within the default bound, 2.0 + 1.0
  rig.settings.speed_margin_mps = 0.5;     // as a live update writes it
  rig.radio->on_command(command(2, 2.8));  // over 2.0 + 0.5
  auto chip = command(1, 1.0);
  chip.kick_kind = tiki_msg_KICK_CHIP;
  chip.kick_speed = 3.0;
  rig.radio->on_command(chip);
  rig.radio->tick();
  ASSERT_NE(rig.last(1), nullptr);
  EXPECT_EQ(rig.last(2), nullptr);
  EXPECT_FLOAT_EQ(rig.last(1)->kick_angle(), 45.0F);  // the physics file's ours.chip_elevation
}

TEST(Radio, RepliesFromThePeerBecomeFeedbackOthersAreBadInput) {
  Rig rig;
  rig.radio->on_datagram(response_for(4), from_port(10301));
  ASSERT_EQ(rig.feedback.size(), 1u);
  EXPECT_EQ(rig.feedback[0].id, 4);
  EXPECT_TRUE(rig.feedback[0].ball_in_dribbler);
  EXPECT_DOUBLE_EQ(rig.feedback[0].t_received, 1010.0);  // the wall clock

  rig.radio->on_datagram(response_for(5), from_port(9999));
  const std::vector<std::uint8_t> junk{0xff, 0xff, 0xff};
  rig.radio->on_datagram(junk, from_port(10301));
  EXPECT_EQ(rig.feedback.size(), 1u);
  EXPECT_EQ(rig.radio->bad_replies().count("unexpected_sender"), 1u);
  EXPECT_EQ(rig.radio->bad_replies().count("malformed_reply"), 1u);
}

TEST(Radio, SilentPeerIsDegradedUntilItAnswers) {
  Rig rig;  // response_timeout_s 1.0
  rig.radio->on_command(command(1, 1.0));
  rig.radio->tick();
  EXPECT_EQ(rig.health, "");
  for (int i = 0; i < 11; ++i) {
    rig.t += 0.1;
    rig.radio->on_command(command(1, 1.0));
    rig.radio->tick();
  }
  EXPECT_EQ(rig.health, "silent peer");
  rig.radio->on_reply(response_for(1));
  rig.radio->tick();
  EXPECT_EQ(rig.health, "");
}

TEST(Radio, PeerThatNeverAnswersIsNeverSilent) {
  Rig rig;
  rig.link.answers = false;  // grSim
  rig.radio->on_command(command(1, 1.0));
  rig.radio->tick();
  rig.t += 5.0;
  rig.radio->on_command(command(1, 1.0));
  rig.radio->tick();
  EXPECT_EQ(rig.health, "");
}

TEST(Radio, FailedSendIsDegradedUntilALaterOneWorks) {
  Rig rig;
  rig.radio->on_command(command(1, 1.0));
  rig.link.works = false;
  rig.radio->tick();
  EXPECT_EQ(rig.health, "cannot send to fake peer");
  EXPECT_TRUE(rig.latencies.empty());
  rig.link.works = true;
  rig.radio->tick();
  EXPECT_EQ(rig.health, "");
  EXPECT_EQ(rig.latencies.size(), 1u);
}

TEST(Radio, SettingsItCannotRunWithAreConfigErrors) {
  Physics physics;
  FakeLink link;
  Settings s;
  s.rate_hz = 0;
  EXPECT_THROW(Radio(s, physics, link, {}), ConfigError);
  s = {};
  s.link.backend = "carrier pigeon";
  EXPECT_THROW(Radio(s, physics, link, {}), ConfigError);
  s = {};
  s.link.our_color = "green";
  EXPECT_THROW(Radio(s, physics, link, {}), ConfigError);
}

// send_on "set": one packet as soon as a world state's commands are all in, stamped latency from
// its capture; the timer only resends after resend_s of silence.
tiki_msg_RobotCommand in_set(std::uint8_t id, std::uint64_t frame, std::uint8_t size, double t_capture) {
  auto c = command(id, 1.0);
  c.frame_id = frame;
  c.set_size = size;
  c.t_capture = t_capture;
  return c;
}

TEST(Radio, SendsAFramesSetAsSoonAsItIsComplete) {
  Rig rig(Settings{});
  rig.radio->on_command(in_set(1, 7, 3, 1009.995));
  rig.radio->on_command(in_set(2, 7, 3, 1009.995));
  EXPECT_TRUE(rig.link.sent.empty()) << "the set is not complete";
  ASSERT_EQ(rig.wakes.size(), 1u);
  EXPECT_DOUBLE_EQ(rig.wakes[0], Settings{}.set_wait_s);
  rig.radio->on_command(in_set(3, 7, 3, 1009.995));
  ASSERT_EQ(rig.link.sent.size(), 1u);
  EXPECT_EQ(rig.link.sent[0].control.robot_commands_size(), 3);
  ASSERT_EQ(rig.latencies.size(), 1u);
  EXPECT_NEAR(rig.latencies[0], 0.005, 1e-9);  // wall 1010 against the capture at 1009.995
  rig.radio->on_wake();  // the set's deadline: it went out already
  EXPECT_EQ(rig.link.sent.size(), 1u);
  rig.t += 0.01;
  rig.radio->tick();  // the timer is a watchdog: a packet went out 10 ms ago
  EXPECT_EQ(rig.link.sent.size(), 1u);
  rig.t += Settings{}.resend_s;
  rig.radio->tick();  // silence for resend_s: the timer sends
  EXPECT_EQ(rig.link.sent.size(), 2u);
}

TEST(Radio, AnIncompleteSetGoesOutAtItsDeadline) {
  Rig rig(Settings{});
  rig.radio->on_command(in_set(1, 7, 2, 1009.99));
  rig.t += 0.001;
  rig.radio->on_wake();  // too early (a wake of an older set)
  EXPECT_TRUE(rig.link.sent.empty());
  rig.t += 0.001;
  rig.radio->on_wake();
  ASSERT_EQ(rig.link.sent.size(), 1u);
  // A newer frame's command starts a new set, even when the old one was not complete.
  rig.radio->on_command(in_set(1, 8, 2, 1009.99));
  rig.radio->on_command(in_set(2, 8, 2, 1009.99));
  EXPECT_EQ(rig.link.sent.size(), 2u);
  EXPECT_EQ(rig.radio->packets(), 2u);
}

TEST(Radio, BadSendModesAreRefused) {
  Settings s;
  s.send_on = "sometimes";
  EXPECT_THROW(Rig{s}, ConfigError);
}

// A simulator repeats one error for every robot and tick: logged once per kind (its code).
TEST(Radio, PeerErrorsAreLoggedOncePerKind) {
  Rig rig;
  for (int robot : {2, 3, 2}) {
    ssl::RobotControlResponse r;
    auto* e = r.add_errors();
    e->set_code("VELOCITY_TYPE");
    e->set_message("unsupported velocity type (Robot :" + std::to_string(robot) + ")");
    rig.radio->on_datagram(proto::to_bytes(r), from_port(10301));
  }
  EXPECT_EQ(rig.radio->reported_errors(), std::set<std::string>{"VELOCITY_TYPE"});
}

// Sending on sets, the watchdog timer stops a robot on its first tick past command_timeout_s, not
// at the next resend: the stop leaves within 100 ms of the last command.
TEST(Radio, AStaleRobotsStopLeavesOnTheFirstTickPastTheTimeout) {
  Rig rig(Settings{});
  rig.radio->on_command(in_set(3, 7, 1, 1009.995));
  ASSERT_EQ(rig.link.sent.size(), 1u);
  const double t_last = rig.t;
  std::optional<double> stopped;
  for (int i = 0; i < 20 && !stopped; ++i) {
    rig.t += 0.01;  // the 100 Hz timer
    rig.radio->tick();
    if (rig.last(3) != nullptr && Rig::is_stop(*rig.last(3))) stopped = rig.t - t_last;
  }
  ASSERT_TRUE(stopped.has_value());
  EXPECT_GT(*stopped, Settings{}.command_timeout_s);
  EXPECT_LE(*stopped, Settings{}.command_timeout_s + 0.01 + 1e-9);
  EXPECT_LE(*stopped, 0.1);
}
