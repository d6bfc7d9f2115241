// The whole rig plays a match to its end, in a private network namespace: the match stack (tiki-sim,
// tiki-gc, two teams: tiki-decision against tiki-decision-baseline). What a user checks of every
// match: the game controller reaches POST_GAME on its own (no set piece stalls it) and the stack
// stops with the match, both teams kicked the ball, no process died, and every robot command blue
// sent was computed from a camera frame captured at most 0.1 s before. Of two one-minute halves
// (part of the tests): the summary's possession rates add up to the share of time the ball was in
// play (every instant of play goes to the team that reaches the ball first) and the match's log
// gives the same table (tiki-stats). Of a whole match, two halves of 5 minutes (`ctest -L long`,
// about half an hour): goals happen and tiki scores more than the baseline.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"

using namespace tiki;

namespace {

// Plays the match stack to its end with halves of half_s seconds of game time, logs in dir, checking
// what every match must show; the game controller's summary.
nlohmann::json play_match(const std::string& dir, int half_s) {
  // The match stack as run-match.sh runs it, with halves of half_s and a 10-s break.
  test::Proc launch({std::string(TIKI_BIN_DIR) + "/tiki-launch", TIKI_MATCH_STACK, "--duration", "0", "--log_dir", dir,
                     "--extra_args", "gc:--half_s=" + std::to_string(half_s) + " --half_time_s=10 --stop_s=1.5"},
                    true);

  // Blue's view of the referee (its tiki-referee on domain 1).
  dds::Participant d1(1);
  dds::Reader<tiki_msg_RefereeState> referee(d1, topics::game_referee);
  Loop loop(d1);
  tiki_msg_GameStage stage = tiki_msg_STAGE_UNKNOWN;
  std::uint32_t commands = 0;
  loop.on_data(referee, [&](std::vector<dds::Sample<tiki_msg_RefereeState>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      stage = s->stage;
      commands = s->command_counter;
    }
  });
  // Every robot command blue sends is fresh: computed from a camera frame captured just before.
  dds::Reader<tiki_msg_RobotCommand> robot_commands(d1, topics::control_command);
  std::size_t sent = 0, stale = 0;
  double oldest = 0;  // s from the camera's capture to the command, at worst
  loop.on_data(robot_commands, [&](std::vector<dds::Sample<tiki_msg_RobotCommand>>& samples) {
    for (auto& c : samples) {
      if (!c.valid() || c->t_capture <= 0) continue;
      ++sent;
      const double age = c->t_issued - c->t_capture;
      oldest = std::max(oldest, age);
      if (age > 0.1) ++stale;  // older than the radio would send (its command timeout)
    }
  });
  // A half of game time takes about twice as long with its stoppages (placements, free kicks).
  const double half_limit_s = 6.0 * half_s + 40;
  if (!loop.run_until([&] { return stage == tiki_msg_STAGE_NORMAL_FIRST_HALF; }, 60)) {
    ADD_FAILURE() << "no first half: " << launch.output();
    return {};
  }
  if (!loop.run_until([&] { return stage == tiki_msg_STAGE_NORMAL_SECOND_HALF; }, half_limit_s)) {
    ADD_FAILURE() << "stage " << stage << " after " << commands << " commands";
    return {};
  }
  if (!loop.run_until([&] { return stage == tiki_msg_STAGE_POST_GAME; }, half_limit_s)) {
    ADD_FAILURE() << "stage " << stage << " after " << commands << " commands";
    return {};
  }
  ::testing::Test::RecordProperty("commands", static_cast<int>(commands));
  ::testing::Test::RecordProperty("robot_commands", static_cast<int>(sent));
  ::testing::Test::RecordProperty("oldest_robot_command_ms", static_cast<int>(oldest * 1000));
  EXPECT_GT(sent, 10000u);
  EXPECT_EQ(stale, 0u) << "of " << sent << " robot commands; the oldest " << oldest << " s after its frame";

  // The match over, the game controller ends and the stack stops with it.
  const auto exit_status = launch.wait_exit(30);
  if (!exit_status) {
    ADD_FAILURE() << "the stack did not stop: " << launch.output();
    return {};
  }
  EXPECT_TRUE(WIFEXITED(*exit_status) && WEXITSTATUS(*exit_status) == 0) << launch.output();
  // No process died on the way: the launcher restarted none.
  EXPECT_NE(launch.output().find(" processes, 0 restarts"), std::string::npos) << launch.output();
  std::ifstream summary_file(dir + "/summary.json");
  if (!summary_file) {
    ADD_FAILURE() << "no summary in " << dir;
    return {};
  }
  const auto j = nlohmann::json::parse(summary_file);
  EXPECT_EQ(j["stage"], "POST_GAME");
  EXPECT_GT(j["teams"]["blue"]["kicks"].get<int>(), 0);
  EXPECT_GT(j["teams"]["yellow"]["kicks"].get<int>(), 0);
  EXPECT_GT(j["match_s"].get<double>(), 2.0 * half_s);  // two halves of game time, and the stoppages
  ::testing::Test::RecordProperty("goals", j["goals"].get<int>());
  return j;
}

}  // namespace

TEST(MatchRig, TwoOneMinuteHalvesEndInPostGameWithATableThatAddsUp) {
  test::TempDir dir;
  const auto j = play_match(dir.path, 60);
  ASSERT_FALSE(j.is_null());
  const double match_s = j["match_s"].get<double>(), in_play_s = j["in_play_s"].get<double>();
  EXPECT_GT(in_play_s, 10.0);
  const double rates = j["possession"]["blue"].get<double>() + j["possession"]["yellow"].get<double>();
  EXPECT_NEAR(rates, in_play_s / match_s, 0.01) << j.dump(2);
  RecordProperty("in_play_share_pct", static_cast<int>(100 * in_play_s / match_s));

  // The match's log (tiki-record's, of the multicast) gives the same table: tiki-stats rebuilds the
  // world from the vision packets and the game's course from the referee packets, and counts with
  // the game controller's code; the ground truth's and the cameras' view differ a little.
  test::Proc stats({std::string(TIKI_BIN_DIR) + "/tiki-stats", dir.path + "/match.log", "--json"});
  const auto stats_exit = stats.wait_exit(120);
  ASSERT_TRUE(stats_exit && WIFEXITED(*stats_exit) && WEXITSTATUS(*stats_exit) == 0) << stats.output();
  const auto table = nlohmann::json::parse(stats.output())["matches"].at(0);
  EXPECT_EQ(table["score"], j["score"]) << table.dump(2);
  EXPECT_NEAR(table["match_s"].get<double>(), match_s, 2.0);
  EXPECT_NEAR(table["in_play_s"].get<double>(), in_play_s, 0.05 * in_play_s);
  for (const char* team : {"blue", "yellow"}) {
    const auto& live = j["teams"][team];
    const auto& logged = table["teams"][team];
    EXPECT_EQ(logged["goals_by"], live["goals_by"]) << team;
    EXPECT_EQ(logged["fouls"], live["fouls"]) << team;
    EXPECT_EQ(logged["yellow_cards"], live["yellow_cards"]) << team;
    EXPECT_NEAR(logged["possession"].get<double>(), live["possession"].get<double>(), 0.03) << team;
    // What the cameras cannot tell: a ball knocked on by a robot running into it may pass for a
    // kick, a shot judged by the ball's way 0.1 s on for a pass, and a shot blocked at once by
    // the robot in front of the kicker is no kick at all (matches, live / log: kicks 26/26 and
    // 23/22 blue, 9/10, 13/11, 15/8 yellow; shots 9/7, 13/10, 15/9 and 15/7 yellow): the log
    // counts more by a few at most, fewer by up to about half.
    for (const char* count : {"kicks", "shots", "passes_tried", "passes_completed"}) {
      const double n = live[count].get<double>(), got = logged[count].get<double>();
      EXPECT_LE(got, n + std::max(5.0, 0.45 * n)) << team << " " << count;
      EXPECT_GE(got, 0.4 * n - 2.0) << team << " " << count;
    }
  }
}

// tiki against the baseline over a whole match (matches so far: 3:2, 6:1, 4:2, 3:0, 4:0, 6:1; the
// baseline shoots at every chance, tiki keeps the ball).
TEST(MatchRig, AWholeMatchHasGoalsAndTikiScoresMore) {
  test::TempDir dir;
  const auto j = play_match(dir.path, 300);
  ASSERT_FALSE(j.is_null());
  const int tiki = j["score"]["blue"].get<int>(), baseline = j["score"]["yellow"].get<int>();
  std::printf("tiki %d : %d baseline, %s\n", tiki, baseline, j["teams"]["blue"]["goals_by"].dump().c_str());
  EXPECT_GT(tiki + baseline, 0) << j.dump(2);
  EXPECT_GT(tiki, baseline) << j.dump(2);
}
