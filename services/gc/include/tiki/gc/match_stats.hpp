// The paper's Table 1 for one match, from the ground truth and the game's course: possession as the
// paper counts it (each instant of play goes to the team whose fastest robot reaches the ball
// first, interception times from model/'s SBIP), goals by regular play, free kick and penalty,
// shots, passes tried and completed, kicks, fouls and cards. The live summary and a log's table
// both come from here.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "tiki/gc/truth.hpp"
#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"

namespace tiki::gc {

struct StatsSettings {
  model::Field field = model::Field::division_a();
  model::BallParams ball;
  model::RobotParams robot;     // both teams' robots, as the interception times assume them
  double period_s = 0.02;       // s between two possession samples
  double shot_margin = 0.1;     // m beside the posts a kick still counts as a shot
};

enum class GoalKind { Regular, FreeKick, Penalty };

struct TeamTable {
  std::uint32_t goals_regular = 0, goals_free_kick = 0, goals_penalty = 0;
  std::uint32_t shots = 0;
  std::uint32_t kicks = 0;
  std::uint32_t passes_tried = 0, passes_completed = 0;
  std::uint32_t fouls = 0, yellow_cards = 0, red_cards = 0;
  double possession_s = 0;
  std::uint32_t goals() const { return goals_regular + goals_free_kick + goals_penalty; }
};

class MatchStats {
 public:
  explicit MatchStats(StatsSettings s) : s_(std::move(s)) {}

  // A ground-truth sample at the match's time t. in_half: a half is being played (the table's
  // clock runs); in_play: the ball is in play; blue_positive: blue defends the +x half.
  void on_truth(const Truth& truth, double t, bool in_half, bool in_play, bool blue_positive);
  void on_goal(Team scorer, GoalKind kind);
  void on_foul(Team offender);
  void on_yellow_card(Team team);
  // Play stopped: a pass in flight was not completed.
  void on_stoppage() { pending_.reset(); }

  const TeamTable& team(Team t) const { return t == Team::Yellow ? yellow_ : blue_; }
  double match_s() const { return match_s_; }
  double in_play_s() const { return in_play_s_; }
  // Of the match's time (the two add up to the share of time the ball was in play).
  double possession_rate(Team t) const { return match_s_ > 0 ? team(t).possession_s / match_s_ : 0; }
  nlohmann::json json() const;
  // The summary's table part (what table_text reads, and the totals of both teams), with the
  // teams' names.
  nlohmann::json summary(const std::string& blue_name, const std::string& yellow_name) const;

 private:
  TeamTable& mut(Team t) { return t == Team::Yellow ? yellow_ : blue_; }
  // The team that reaches the ball first (Unknown when no robot of either team is known).
  Team first_at_ball(const Truth& truth) const;
  void count_kick(const Truth& truth, bool blue_positive);
  void count_touch(const Truth& truth);

  StatsSettings s_;
  TeamTable blue_, yellow_;
  double match_s_ = 0, in_play_s_ = 0;
  bool have_last_ = false;
  Truth last_;
  double last_t_ = 0;
  double since_sample_ = 0;  // s of play not yet given to a team
  struct Pending {
    Team team;
    int id;
  };
  std::optional<Pending> pending_;  // a pass in flight
};

// The league's Referee stages whose time the table counts: the halves being played.
bool table_counts_stage(int league_stage);
// The league's Referee commands under which the ball is, or is being brought, into play.
bool play_command(int league_command);

// The paper's Table 1 as a readable table, from a match summary (Match::summary's JSON), its counts
// with this many decimals (an average's).
std::string table_text(const nlohmann::json& summary, int decimals = 0);

}  // namespace tiki::gc
