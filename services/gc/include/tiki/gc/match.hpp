// The rig's game controller: runs a match from the simulator's ground truth as the league's game
// controller and auto-referee do together. Stages and their time (which, as the rules say, stands
// still in HALT, STOP and ball placement), the command sequence (kickoffs, free kicks, penalties,
// ball placement by the teams, force start), goals and ball-out decisions, the fouls (fouls.hpp)
// with their foul counter, yellow cards and free kicks or penalties, and the match's table
// (match_stats.hpp). No sockets and no clock of its own: the caller passes the match's time (s, a
// clock that does not jump: the simulator's) and carries out the teleports it asks for.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/gc/fouls.hpp"
#include "tiki/gc/match_stats.hpp"
#include "tiki/gc/truth.hpp"
#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/model/rules.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gc {

struct Settings {
  model::Field field = model::Field::division_a();
  model::BallParams ball;         // its radius and model (the table's interception times)
  model::RobotParams robot;       // the robots' radius and limits (fouls, the table)
  double goal_height = 0.155;     // m: a ball higher than this passes over the goal
  double half_s = 300;            // s of game time in each half
  double half_time_s = 300;       // s, the break between the halves
  double halt_s = 1.0;            // s of HALT before each half's first STOP
  double stop_s = 3.0;            // s of STOP before a placement, kickoff or free kick
  double kickoff_delay_s = rules::kGraceS;  // s of PREPARE_* at least, before NORMAL_START
  double prepare_timeout_s = rules::kPrepareTimeoutS;  // s of PREPARE_* at most
  double free_kick_time_s = rules::kFreeKickTimeS;     // s to bring a kickoff or free kick into play
  double no_progress_s = rules::kNoProgressS;          // s the ball may rest in play
  double penalty_time_s = rules::kPenaltyTimeS;        // s to score a penalty
  double placement_time_s = rules::kPlacementTimeS;    // s a team has to place the ball
  bool blue_can_place = true, yellow_can_place = true;  // the teams place the ball themselves
  Team first_kickoff = Team::Blue;
  bool blue_on_positive_half = false;  // in the first half; the second half swaps
  double placement_tolerance = rules::kPlacementTolerance;  // m, a placed ball from its spot
  double placement_retry_s = 0.5;      // s to wait after re-sending a teleport
  int placement_attempts = 5;          // re-sends before the restart goes ahead anyway
  double stop_speed_max = rules::kStopMaxRobotSpeed;  // m/s, robot speed limit in STOP
  double kick_speed_max = rules::kMaxBallSpeed;  // m/s, the rule's ball speed limit
  std::string blue_name = "tiki blue", yellow_name = "tiki yellow";
  int blue_goalkeeper = 0, yellow_goalkeeper = 0;
  int max_allowed_bots = 11;
  int timeouts = 4;                    // per team
  double timeout_time_s = 300;         // s of timeouts per team
  double timeout_length_s = 60;        // s a team's timeout lasts (at most its time left)
  std::size_t max_events = 16;         // game events kept in the packet
};

// "Put the ball at rest here" (the simulator's TeleportBall).
struct Teleport {
  model::Vec2 pos;
};

class Match {
 public:
  using Stage = ssl::Referee::Stage;
  using Command = ssl::Referee::Command;

  // Throws std::invalid_argument on settings it cannot run with.
  Match(Settings settings, double t_start);

  // Time passes: timed commands and stage changes happen.
  void update(double t);
  // A ground-truth sample at time t (also updates the time).
  void on_truth(const Truth& truth, double t);

  // The Referee packet as of time t (the last update's state); wall: the sender's clock for the
  // timestamps (t itself when not given).
  ssl::Referee referee(double t, std::optional<double> wall = std::nullopt) const;
  // True once after anything a team must hear at once changed (command, stage, score, events).
  bool take_changed();
  // Teleports asked for since the last call.
  std::vector<Teleport> take_teleports();

  Stage stage() const { return stage_; }
  Command command() const { return command_; }
  std::optional<Command> next_command() const { return next_command_; }
  std::uint32_t command_counter() const { return counter_; }
  std::uint32_t score(Team t) const { return stats_.team(t).goals(); }
  bool blue_on_positive_half() const { return blue_positive_; }
  std::optional<model::Vec2> designated_position() const { return designated_; }
  double stage_time_left() const;
  // Game events in the current packet, and every event raised so far (type -> count).
  const std::vector<ssl::GameEvent>& events() const { return events_; }
  const std::map<std::string, std::uint32_t>& event_counts() const { return event_counts_; }
  const MatchStats& stats() const { return stats_; }
  // The ball is in play (after FORCE_START, or once it moved 0.05 m after a kickoff, free kick or
  // penalty).
  bool running() const { return in_play_; }
  // The team asks for a timeout: it begins at the next stoppage, when it has timeouts left.
  void request_timeout(Team t);
  // Robots this team may have on the field now (fewer for each running yellow card).
  int allowed_bots(Team t) const;
  std::uint32_t foul_counter(Team t) const { return side(t).fouls; }

  // The match summary as JSON (score, the table, run time, events).
  nlohmann::json summary(double t) const;

 private:
  // What the game goes on with after a stoppage.
  enum class Restart { Kickoff, FreeKick, Penalty, ForceStart };
  enum class Step {
    None, FirstStop, AfterStop, AfterPlacement, Prepared, SecondHalf, TimeoutEnd, TimeoutHalt
  };
  struct Side {
    std::uint32_t fouls = 0;
    std::uint32_t cards = 0;              // yellow cards so far
    std::vector<double> card_left;        // s of game time left on each running card
    int placement_failures = 0;           // in a row, this half
    double too_many_since = -1;           // s, more robots than allowed since then
    int timeouts_left = 0;
    double timeout_time_left = 0;         // s
    bool timeout_asked = false;
  };

  void set_command(Command c, double t, std::optional<Command> next = std::nullopt);
  void set_stage(Stage s, double t);
  void schedule(Step step, double at) { step_ = step; step_at_ = at; }
  void do_step(double t);
  // Stop the game; it goes on with this restart for this team at this spot.
  void stoppage(Restart r, Team team, model::Vec2 spot, double t);
  void begin_restart(double t);       // after the placement: the restart's command
  void force_start(double t);
  void start_placement(Team team, double t);
  void check_placement(double t);
  bool teleported(Step retry, double t);
  void teleport(model::Vec2 p);
  void raise(ssl::GameEvent e, double t, bool stoppage);
  void on_foul(const Foul& f, double t);
  void yellow_card(Team t, double now);
  void check_ball(const Truth& truth, double t);
  void check_in_play(const Truth& truth, double t);
  void check_progress(const Truth& truth, double t);
  void check_team_sizes(const Truth& truth, double t);
  // The kickoff's or penalty's positions are taken (why: who is not in place).
  bool positions_ready(const Truth& truth, std::string* why = nullptr) const;
  // Where a free kick for something at p is taken: 0.2 m inside the lines, 1 m from a defense area.
  model::Vec2 free_kick_spot(model::Vec2 p) const;
  model::Vec2 penalty_mark(Team attacker) const;
  // The teams may place a ball lying here (else the referee, the rig, does).
  bool placeable(model::Vec2 ball) const;
  bool can_place(Team t) const;
  Situation situation(double t) const;
  bool game_time_runs() const;
  // The team whose goal is at +x (or -x).
  Team defender_of(bool positive_x) const;
  Command kickoff_of(Team t) const;
  Command free_kick_of(Team t) const;
  Command penalty_of(Team t) const;
  Command placement_of(Team t) const;
  Command timeout_of(Team t) const;
  // A team that asked for a timeout takes it now, in a stoppage; true when one began.
  bool begin_timeout(double t);
  Command command_of(Restart r, Team t) const;
  Side& side(Team t) { return t == Team::Yellow ? yellow_ : blue_; }
  const Side& side(Team t) const { return t == Team::Yellow ? yellow_ : blue_; }

  Settings s_;
  double t_start_;
  double t_ = 0;

  Stage stage_ = ssl::Referee::NORMAL_FIRST_HALF_PRE;
  double stage_game_s_ = 0;  // s of game time played in this stage
  Command command_ = ssl::Referee::HALT;
  std::optional<Command> next_command_;
  std::uint32_t counter_ = 0;
  double command_time_ = 0;
  bool blue_positive_;
  bool changed_ = true;

  Step step_ = Step::None;
  double step_at_ = 0;
  Restart restart_ = Restart::Kickoff;
  Team restart_team_ = Team::Unknown;
  model::Vec2 restart_spot_;
  Team placing_ = Team::Unknown;
  double placement_start_ = 0;
  model::Vec2 placement_from_;         // where the ball lay when the placement began
  Team in_timeout_ = Team::Unknown;    // whose timeout runs
  std::uint32_t force_starts_ = 0;     // the teams place for a force start in turn
  bool tried_other_placer_ = false;
  int placement_tries_ = 0;
  std::optional<model::Vec2> designated_;
  std::vector<Teleport> teleports_;

  // The ball's way into play.
  bool in_play_ = false;
  std::optional<model::Vec2> set_piece_ball_;  // where it lay when the set piece's command came
  Team set_piece_team_ = Team::Unknown;
  Restart set_piece_ = Restart::Kickoff;
  std::optional<std::pair<Team, int>> kicker_;  // who brought it into play, until another touch
  Restart play_origin_ = Restart::ForceStart;   // how the current play began, and by whom
  Team play_origin_team_ = Team::Unknown;
  bool origin_team_only_ = true;                // only that team touched the ball since
  model::Vec2 progress_ball_;                   // where the ball was when it last moved
  double progress_t_ = 0;

  std::vector<ssl::GameEvent> events_;
  std::uint64_t event_id_ = 0;
  std::map<std::string, std::uint32_t> event_counts_;
  AutoRef auto_ref_;
  MatchStats stats_;
  Side blue_, yellow_;

  // Ground truth as last seen.
  bool have_truth_ = false;
  Truth last_;
  double last_truth_t_ = 0;
  std::optional<std::pair<model::Vec2, double>> last_inside_;  // ball centre in the field, and z
  model::Vec2 kick_location_;
  double first_t_sim_ = 0;
  std::uint64_t truth_samples_ = 0;
};

}  // namespace tiki::gc
