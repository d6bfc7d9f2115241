// tiki-gc's loop around the match (GameController) without DDS, sockets or a real clock: packets at
// once on a change, teleports to the simulator and their answers, the health of sim/truth, the
// summary file, and settings it cannot run with.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssl_simulation_control.pb.h"
#include "tiki/common/config.hpp"
#include "tiki/gc/game_controller.hpp"

using namespace tiki;
using namespace tiki::gc;

namespace {

struct Rig {
  explicit Rig(ControllerSettings settings = {}) : s(std::move(settings)) {
    gc = std::make_unique<GameController>(
        s, Physics{}, "sim:10300",
        GameController::Outputs{
            .referee = [this](std::span<const std::uint8_t> b) {
              referee.emplace_back();
              EXPECT_TRUE(referee.back().ParseFromArray(b.data(), static_cast<int>(b.size())));
            },
            .simulator = [this](std::span<const std::uint8_t> b) {
              simulator.emplace_back();
              EXPECT_TRUE(simulator.back().ParseFromArray(b.data(), static_cast<int>(b.size())));
            }},
        Clock{.wall = [this] { return 1000.0 + t; }, .steady = [this] { return t; }});
  }
  // Time passes in the match's 10 ms steps.
  void advance(double dt) {
    for (double end = t + dt; t < end - 1e-9;) {
      t += GameController::kUpdatePeriodS;
      gc->update();
    }
  }

  ControllerSettings s;
  double t = 0;
  std::vector<ssl::Referee> referee;
  std::vector<ssl::SimulatorCommand> simulator;
  std::unique_ptr<GameController> gc;
};

tiki_msg_SimTruth truth_sample(double ball_x) {
  tiki_msg_SimTruth m{};
  m.ball.pos.x = ball_x;
  return m;
}

std::vector<std::uint8_t> answer() {
  ssl::SimulatorResponse r;
  const std::string s = r.SerializeAsString();
  return {s.begin(), s.end()};
}

const sockaddr_in kSim = Endpoint{"127.0.0.1", 10300}.sockaddr();

}  // namespace

TEST(GameController, SendsThePacketAtOnceOnAChangeAndAtItsRate) {
  Rig rig;
  rig.gc->update();  // the first state is news
  ASSERT_EQ(rig.referee.size(), 1u);
  EXPECT_EQ(rig.referee[0].command(), ssl::Referee::HALT);
  rig.gc->update();
  EXPECT_EQ(rig.referee.size(), 1u) << "nothing changed: no packet until the rate's";
  rig.gc->send_referee();
  EXPECT_EQ(rig.referee.size(), 2u);
}

TEST(GameController, FirstStopTeleportsTheBallToTheCentreAndWatchesTheAnswer) {
  Rig rig;  // HALT for halt_s (1 s), then STOP with the ball placed for the kickoff
  rig.advance(1.05);
  ASSERT_EQ(rig.simulator.size(), 1u);
  const auto& b = rig.simulator[0].control().teleport_ball();
  EXPECT_EQ(b.x(), 0.0F);
  EXPECT_EQ(b.y(), 0.0F);
  EXPECT_EQ(rig.referee.back().command(), ssl::Referee::STOP);
  EXPECT_EQ(rig.gc->teleports_sent(), 1u);

  rig.gc->on_sim_response(std::vector<std::uint8_t>{0xff, 0xff}, kSim);  // unparsable: no answer
  EXPECT_EQ(rig.gc->answers(), 0u);
  rig.gc->on_sim_response(answer(), kSim);
  EXPECT_EQ(rig.gc->answers(), 1u);
}

TEST(GameController, DegradedWithoutFreshFiniteTruth) {
  Rig rig;  // truth_timeout_s 1 s
  EXPECT_EQ(rig.gc->check_health(), "no sim/truth");
  rig.gc->on_truth(truth_sample(std::nan("")));  // dropped as bad input
  EXPECT_EQ(rig.gc->check_health(), "no sim/truth");
  rig.gc->on_truth(truth_sample(1.0));
  EXPECT_EQ(rig.gc->check_health(), "");
  rig.t += 1.5;
  EXPECT_EQ(rig.gc->check_health(), "no sim/truth");
}

TEST(GameController, FinishWritesTheSummary) {
  ControllerSettings s;
  s.summary_path = ::testing::TempDir() + "gc_summary_" + std::to_string(::getpid()) + ".json";
  std::remove(s.summary_path.c_str());
  Rig rig(s);
  rig.gc->on_truth(truth_sample(0.5));
  rig.advance(0.5);
  rig.gc->finish();
  std::ifstream in(s.summary_path);
  ASSERT_TRUE(in) << "no summary at " << s.summary_path;
  const auto summary = nlohmann::json::parse(in);
  EXPECT_EQ(summary["score"]["blue"], 0);
  EXPECT_EQ(summary["score"]["yellow"], 0);
  std::remove(s.summary_path.c_str());
  // The table beside it, for a person: both teams' names and the paper's rows.
  const std::string text_path = s.summary_path.substr(0, s.summary_path.size() - 5) + ".txt";
  std::ifstream text_in(text_path);
  ASSERT_TRUE(text_in) << "no table at " << text_path;
  const std::string table((std::istreambuf_iterator<char>(text_in)), std::istreambuf_iterator<char>());
  for (const char* row : {"tiki blue", "tiki yellow", "possession", "by free kick", "passes completed",
                          "shots", "fouls", "yellow cards"}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << " missing in\n" << table;
  }
  std::remove(text_path.c_str());
}

TEST(GameController, SettingsItCannotRunWithAreConfigErrors) {
  auto refused = [](auto change) {
    ControllerSettings s;
    change(s);
    EXPECT_THROW(GameController(s, Physics{}, "sim", {}), ConfigError);
  };
  refused([](ControllerSettings& s) { s.rate_hz = 0; });
  refused([](ControllerSettings& s) { s.truth_timeout_s = 0; });
  refused([](ControllerSettings& s) { s.duration_s = -1; });
  refused([](ControllerSettings& s) { s.first_kickoff = "green"; });
  refused([](ControllerSettings& s) { s.truth_source = "radar"; });
  NetworkSettings net;
  net.port = 0;
  EXPECT_THROW(net.referee_to(), ConfigError);
  EXPECT_EQ(net.sim_to().port, 10300);
  EXPECT_EQ(net.vision_from().port, 10020);
  net.vision_port = 70000;
  EXPECT_THROW(net.vision_from(), ConfigError);
}

// The rules' clock is the simulator's: at twice real time a 20 s half is over after 10 s of this
// host's time, and a paused simulator stops it.
TEST(GameController, TheStageClockFollowsTheSimulatorsTime) {
  ControllerSettings s;
  s.match.half_s = 20;
  s.match.halt_s = 0.5;
  s.match.stop_s = 1;
  s.match.kickoff_delay_s = 1;
  s.match.no_progress_s = 1000;
  Rig rig(s);
  tiki_msg_SimTruth m = truth_sample(0);
  double host_at_start = -1;
  while (rig.t < 60 && rig.gc->match().stage() != ssl::Referee::NORMAL_HALF_TIME) {
    rig.t += 0.01;
    m.t_sim += 0.02;  // twice real time
    rig.gc->on_truth(m);
    rig.gc->update();
    if (host_at_start < 0 && rig.gc->match().stage() == ssl::Referee::NORMAL_FIRST_HALF) {
      host_at_start = rig.t;
    }
  }
  ASSERT_GE(host_at_start, 0);
  ASSERT_EQ(rig.gc->match().stage(), ssl::Referee::NORMAL_HALF_TIME);
  EXPECT_NEAR(rig.t - host_at_start, 10.0, 0.03);
  // HALT, STOP and the kickoff's 1 s each took half as long on this host's clock.
  EXPECT_NEAR(host_at_start, 0.25 + 0.5 + 0.5, 0.03);

  // Paused: time passes here, not in the simulator, and the break does not run.
  const double left = rig.gc->match().stage_time_left();
  rig.advance(5.0);
  EXPECT_NEAR(rig.gc->match().stage_time_left(), left, 1e-9);
}

TEST(GameController, TimeoutRequestsAreReadAndBadOnesRefused) {
  const auto r = timeout_requests_from("blue:60,yellow:200.5", "timeout_requests");
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].team, Team::Blue);
  EXPECT_EQ(r[0].at_s, 60);
  EXPECT_EQ(r[1].team, Team::Yellow);
  EXPECT_EQ(r[1].at_s, 200.5);
  EXPECT_TRUE(timeout_requests_from("", "timeout_requests").empty());
  for (const char* bad : {"blue", "green:5", "blue:-1", "blue:5s", "yellow:"}) {
    EXPECT_THROW(timeout_requests_from(bad, "timeout_requests"), ConfigError) << bad;
  }
  // Asked for at 2 s of the match's clock: the next stoppage is a timeout.
  ControllerSettings s;
  s.timeout_requests = "yellow:2";
  s.match.halt_s = 0.5;
  Rig rig(s);
  rig.advance(3);
  EXPECT_EQ(rig.gc->match().command(), ssl::Referee::STOP);  // the kickoff's STOP, asked too late
  rig.advance(1);
  EXPECT_EQ(rig.gc->match().command(), ssl::Referee::TIMEOUT_YELLOW);
}
