// The real tiki-gc binary as a team and a simulator meet it (inside the test's private network
// namespace). The test is the simulator: it publishes sim/truth on DDS domain 0, owns the simulator
// control port (127.0.0.1:10300) and carries out the teleports it is sent. It listens to the Referee
// multicast on lo like a team: HALT, STOP, the kickoff and NORMAL_START come in order, then a ball
// pushed over the goal line in the truth changes the score, brings a teleport to the centre and the
// other team's kickoff. The summary written on SIGTERM counts the goal and the kick.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "proc.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;
namespace ssl = tiki::ssl;
using R = ssl::Referee;

namespace {

template <class Message>
std::vector<std::uint8_t> bytes_of(const Message& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

struct Command {
  R::Command command;
  std::uint32_t counter;
};

struct Teleported {
  float x, y;
  double t;  // steady s
};

}  // namespace

TEST(GcEndToEnd, KickoffSequenceThenAGoalFromTheTruth) {
  const std::string summary_path =
      ::testing::TempDir() + "gc_e2e_summary_" + std::to_string(::getpid()) + ".json";
  std::remove(summary_path.c_str());

  // The simulator's side, ready before the game controller starts.
  UdpSocket control = UdpSocket::bound("127.0.0.1", 10300);
  UdpSocket referee = UdpSocket::multicast_receiver("224.5.23.1", 10003, "lo");
  dds::Participant participant(0);
  dds::Writer<tiki_msg_SimTruth> truth_out(participant, topics::sim_truth);
  Loop loop(participant);

  test::Proc gc({TIKI_GC_BINARY, "--domain=0", "--halt_s=0.5", "--stop_s=1", "--kickoff_delay_s=1",
                 "--half_s=60", "--summary=" + summary_path});
  ASSERT_GT(gc.pid(), 0);

  // The fake simulator: a ball that rolls at constant velocity, robots standing, 100 Hz truth.
  struct {
    double x = 0, y = 0, vx = 0, vy = 0;
    std::uint32_t kicks = 0;
    tiki_msg_TeamColor touch_team = tiki_msg_TEAM_UNKNOWN;
    std::uint8_t touch_id = 0;
  } ball;
  std::uint64_t step = 0;
  loop.every(0.01, [&] {
    ball.x += ball.vx * 0.01;
    ball.y += ball.vy * 0.01;
    dds::Sample<tiki_msg_SimTruth> s(&tiki_msg_SimTruth_desc);
    s->step = ++step;
    s->t_sim = static_cast<double>(step) * 0.01;
    s->t = now_s();
    s->ball.pos = {ball.x, ball.y};
    s->ball.vel = {ball.vx, ball.vy};
    for (std::uint8_t id = 0; id < 2; ++id) {
      tiki_msg_TruthRobot r{};
      r.team = id == 0 ? tiki_msg_TEAM_BLUE : tiki_msg_TEAM_YELLOW;
      r.id = id;
      r.pos = {id == 0 ? -2.0 : 2.0, 0.0};
      push(s->robots, r);
    }
    s->kicks = ball.kicks;
    s->last_kick_team = ball.touch_team;
    s->last_kick_id = ball.touch_id;
    s->last_kick_speed = ball.kicks > 0 ? 3.0 : 0.0;
    s->last_touch_team = ball.touch_team;
    s->last_touch_id = ball.touch_id;
    truth_out.write(*s);
  });
  std::vector<Teleported> teleports;
  int bad_control = 0;
  loop.on_datagram(control.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in& from) {
    ssl::SimulatorCommand cmd;
    if (!cmd.ParseFromArray(b.data(), static_cast<int>(b.size())) || !cmd.control().has_teleport_ball()) {
      ++bad_control;
      return;
    }
    const auto& tb = cmd.control().teleport_ball();
    teleports.push_back({tb.x(), tb.y(), steady_s()});
    ball.x = tb.x();
    ball.y = tb.y();
    ball.vx = ball.vy = 0;
    control.send_to(bytes_of(ssl::SimulatorResponse{}), from);
  });

  // The team's side: every Referee packet, and the commands as they change.
  std::vector<Command> commands;
  std::optional<R> last;
  std::vector<double> packet_times;  // steady s
  int undecodable = 0;
  loop.on_datagram(referee.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    R r;
    if (!r.ParseFromArray(b.data(), static_cast<int>(b.size()))) {
      ++undecodable;
      return;
    }
    packet_times.push_back(steady_s());
    if (commands.empty() || commands.back().counter != r.command_counter()) {
      commands.push_back({r.command(), r.command_counter()});
    }
    last = r;
  });

  // Start: HALT, STOP, PREPARE_KICKOFF_BLUE, NORMAL_START, each counted.
  ASSERT_TRUE(loop.run_until([&] { return last && last->command() == R::NORMAL_START; }, 15))
      << "no NORMAL_START from tiki-gc";
  ASSERT_EQ(commands.size(), 4u);
  const R::Command start[] = {R::HALT, R::STOP, R::PREPARE_KICKOFF_BLUE, R::NORMAL_START};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(commands[k].command, start[k]) << k;
    EXPECT_EQ(commands[k].counter, k) << k;
  }
  EXPECT_EQ(last->source_identifier(), "tiki-gc");
  EXPECT_EQ(last->stage(), R::NORMAL_FIRST_HALF);
  EXPECT_EQ(last->blue().name(), "tiki blue");
  EXPECT_FALSE(last->blue_team_on_positive_half());
  // A packet goes out the moment the command changes.
  EXPECT_LT(static_cast<double>(last->packet_timestamp() - last->command_timestamp()) * 1e-6, 0.05);
  ASSERT_GE(teleports.size(), 1u);  // the ball put on the centre for the kickoff
  EXPECT_EQ(teleports[0].x, 0.0F);
  EXPECT_EQ(teleports[0].y, 0.0F);

  // 10 packets a second while nothing changes.
  const std::size_t n0 = packet_times.size();
  const double t0 = steady_s();
  loop.run_for(1.0);
  const double rate = static_cast<double>(packet_times.size() - n0) / (steady_s() - t0);
  RecordProperty("packets_per_s_milli", static_cast<int>(std::lround(rate * 1000)));
  EXPECT_NEAR(rate, 10.0, 1.5);

  // Blue 2 shoots from (5, 0.1) along +x: blue attacks +x in the first half.
  ASSERT_GE(truth_out.matched_readers(), 1u);
  const std::size_t teleports_before = teleports.size();
  const std::uint32_t counter_before = last->command_counter();
  ball.x = 5.0;
  ball.y = 0.1;
  ball.vx = 3.0;
  ball.kicks = 1;
  ball.touch_team = tiki_msg_TEAM_BLUE;
  ball.touch_id = 2;
  const double shot = steady_s();
  ASSERT_TRUE(loop.run_until([&] { return last->blue().score() == 1; }, 3)) << "no goal";
  RecordProperty("goal_after_shot_ms", static_cast<int>((steady_s() - shot) * 1000));
  EXPECT_EQ(last->yellow().score(), 0u);
  EXPECT_EQ(last->command(), R::STOP);
  EXPECT_EQ(last->command_counter(), counter_before + 1);
  EXPECT_EQ(last->next_command(), R::PREPARE_KICKOFF_YELLOW);
  ASSERT_GE(last->game_events_size(), 1);
  EXPECT_EQ(last->game_events(0).type(), ssl::GameEvent::GOAL);
  EXPECT_EQ(last->game_events(0).goal().by_team(), ssl::BLUE);
  EXPECT_EQ(last->game_events(0).goal().kicking_bot(), 2u);
  ASSERT_TRUE(loop.run_until([&] { return teleports.size() > teleports_before; }, 1))
      << "no teleport after the goal";
  EXPECT_EQ(teleports.back().x, 0.0F);
  EXPECT_EQ(teleports.back().y, 0.0F);

  ASSERT_TRUE(loop.run_until([&] { return last->command() == R::PREPARE_KICKOFF_YELLOW; }, 3));
  EXPECT_EQ(last->command_counter(), counter_before + 2);
  ASSERT_TRUE(loop.run_until([&] { return last->command() == R::NORMAL_START; }, 3));
  EXPECT_EQ(last->command_counter(), counter_before + 3);
  EXPECT_EQ(last->blue().score(), 1u);
  EXPECT_EQ(undecodable, 0);
  EXPECT_EQ(bad_control, 0);

  // SIGTERM: a clean exit with the summary written.
  gc.signal(SIGTERM);
  const auto status = gc.wait_exit(10);
  ASSERT_TRUE(status) << "tiki-gc did not stop";
  ASSERT_TRUE(WIFEXITED(*status));
  EXPECT_EQ(WEXITSTATUS(*status), 0);
  std::ifstream in(summary_path);
  ASSERT_TRUE(in) << "no summary at " << summary_path;
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["score"]["blue"], 1);
  EXPECT_EQ(summary["score"]["yellow"], 0);
  EXPECT_EQ(summary["goals"], 1);
  EXPECT_EQ(summary["kicks"], 1);
  EXPECT_EQ(summary["teams"]["blue"]["kicks"], 1);
  EXPECT_GT(summary["run_time_s"].get<double>(), 4.0);
  EXPECT_GT(summary["truth_samples"].get<int>(), 100);
  EXPECT_EQ(summary["events"]["GOAL"], 1);
  std::remove(summary_path.c_str());
}

// --duration ends the run by itself, with the summary, also when no simulator ever spoke.
TEST(GcEndToEnd, DurationEndsTheRunWithASummary) {
  const std::string summary_path =
      ::testing::TempDir() + "gc_e2e_duration_" + std::to_string(::getpid()) + ".json";
  std::remove(summary_path.c_str());
  const double t0 = steady_s();
  test::Proc gc({TIKI_GC_BINARY, "--domain=0", "--halt_s=0.5", "--duration=1.5",
                 "--summary=" + summary_path});
  ASSERT_GT(gc.pid(), 0);
  const auto status = gc.wait_exit(10);
  ASSERT_TRUE(status) << "tiki-gc did not stop by itself";
  const double took = steady_s() - t0;
  RecordProperty("duration_run_ms", static_cast<int>(took * 1000));
  ASSERT_TRUE(WIFEXITED(*status));
  EXPECT_EQ(WEXITSTATUS(*status), 0);
  EXPECT_GT(took, 1.5);
  std::ifstream in(summary_path);
  ASSERT_TRUE(in) << "no summary at " << summary_path;
  const auto summary = nlohmann::json::parse(in);
  EXPECT_NEAR(summary["run_time_s"].get<double>(), 1.5, 0.2);
  EXPECT_EQ(summary["truth_samples"], 0);
  EXPECT_EQ(summary["stage"], "NORMAL_FIRST_HALF_PRE");
  EXPECT_EQ(summary["command"], "STOP");  // after halt_s
  EXPECT_EQ(summary["kicks"], 0);
  std::remove(summary_path.c_str());
}
