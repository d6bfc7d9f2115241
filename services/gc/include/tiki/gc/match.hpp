// The rig's game controller: runs a match from the simulator's ground truth. Stages and their time,
// the command sequence (HALT, STOP, kickoffs, free kicks), goals and ball-out decisions, the rule
// checks raised as game events, and the match statistics. No sockets and no clock of its own: the
// caller passes the time (seconds, any clock that does not jump; packets carry it in µs) and
// carries out the teleports it asks for.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gc {

enum class Team : std::uint8_t { Unknown, Blue, Yellow };
Team other(Team t);
const char* name_of(Team t);  // "blue", "yellow", "unknown"

// One ground-truth sample (league coordinates, SI units).
struct TruthRobot {
  Team team = Team::Unknown;
  int id = 0;
  model::Vec2 pos, vel;
};
struct Truth {
  double t_sim = 0;  // s of simulated time
  model::Vec2 ball;
  double ball_z = 0;
  model::Vec2 ball_vel;
  double ball_vz = 0;
  std::vector<TruthRobot> robots;
  std::uint32_t kicks = 0;  // kicks since the simulator started
  Team last_kick_team = Team::Unknown;
  int last_kick_id = -1;
  double last_kick_speed = 0;  // m/s
  Team last_touch_team = Team::Unknown;
  int last_touch_id = -1;
};

struct Settings {
  model::Field field = model::Field::division_a();
  double ball_radius = 0.0215;    // m
  double goal_height = 0.155;     // m: a ball higher than this passes over the goal
  double half_s = 300;            // s, length of each half
  double half_time_s = 300;       // s, the break between the halves
  double halt_s = 1.0;            // s of HALT before each half's first STOP
  double stop_s = 3.0;            // s of STOP before each kickoff or free kick
  double kickoff_delay_s = 3.0;   // s from PREPARE_KICKOFF to NORMAL_START
  Team first_kickoff = Team::Blue;
  bool blue_on_positive_half = false;  // in the first half; the second half swaps
  double placement_offset = 0.2;       // m inside the lines a ball out is placed
  double placement_tolerance = 0.15;   // m: a placed ball farther than this from its spot is re-sent
  double placement_retry_s = 0.5;      // s to wait after re-sending a teleport
  int placement_attempts = 5;          // re-sends before the restart goes ahead anyway
  double stop_speed_max = model::rules::kStopMaxRobotSpeed;  // m/s, robot speed limit in STOP
  double stop_grace_s = 2.0;           // s after STOP before the limit is checked
  double kick_speed_max = model::rules::kMaxBallSpeed;  // m/s, the rule's ball speed limit
  std::string blue_name = "tiki blue", yellow_name = "tiki yellow";
  int blue_goalkeeper = 0, yellow_goalkeeper = 0;
  int max_allowed_bots = 11;
  int timeouts = 4;                    // per team
  double timeout_time_s = 300;         // s of timeouts per team
  std::size_t max_events = 16;         // game events kept in the packet
};

// "Put the ball at rest here" (the simulator's TeleportBall).
struct Teleport {
  model::Vec2 pos;
};

struct TeamStats {
  std::uint32_t goals = 0;
  std::uint32_t kicks = 0;
  std::uint32_t passes = 0;
  double possession_s = 0;  // s of running play with this team's last touch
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

  // The Referee packet as of time t (the last update's state).
  ssl::Referee referee(double t) const;
  // True once after anything a team must hear at once changed (command, stage, score, events).
  bool take_changed();
  // Teleports asked for since the last call.
  std::vector<Teleport> take_teleports();

  Stage stage() const { return stage_; }
  Command command() const { return command_; }
  std::optional<Command> next_command() const { return next_command_; }
  std::uint32_t command_counter() const { return counter_; }
  std::uint32_t score(Team t) const { return stats(t).goals; }
  bool blue_on_positive_half() const { return blue_positive_; }
  std::optional<model::Vec2> designated_position() const { return designated_; }
  double stage_time_left(double t) const;
  // Game events in the current packet, and every event raised so far (type -> count).
  const std::vector<ssl::GameEvent>& events() const { return events_; }
  const std::map<std::string, std::uint32_t>& event_counts() const { return event_counts_; }
  const TeamStats& stats(Team t) const { return t == Team::Yellow ? yellow_ : blue_; }
  // The ball is in play (NORMAL_START, FORCE_START or a free kick).
  bool running() const;

  // The match summary as JSON (score, kicks, passes, possession, run time, events).
  nlohmann::json summary(double t) const;

 private:
  enum class Step { None, FirstStop, Kickoff, KickoffStart, FreeKick, SecondHalf };

  void set_command(Command c, double t, std::optional<Command> next = std::nullopt);
  void set_stage(Stage s, double t);
  void schedule(Step step, double at) { step_ = step; step_at_ = at; }
  void do_step(double t);
  bool placed(Step retry, double t);
  void teleport(model::Vec2 p);
  void raise(ssl::GameEvent e, double t, bool stoppage);
  void check_ball(const Truth& truth, double t);
  void check_stop_speed(const Truth& truth, double t);
  void check_kicks(const Truth& truth, double t);
  void track_touches(const Truth& truth);
  // The team whose goal is at +x (or -x).
  Team defender_of(bool positive_x) const;
  Command kickoff_of(Team t) const;
  Command free_kick_of(Team t) const;
  TeamStats& stats_mut(Team t) { return t == Team::Yellow ? yellow_ : blue_; }

  Settings s_;
  double t_start_;
  double t_ = 0;

  Stage stage_ = ssl::Referee::NORMAL_FIRST_HALF_PRE;
  double stage_start_ = 0;
  Command command_ = ssl::Referee::HALT;
  std::optional<Command> next_command_;
  std::uint32_t counter_ = 0;
  double command_time_ = 0;
  bool blue_positive_;
  bool changed_ = true;

  Step step_ = Step::None;
  double step_at_ = 0;
  Team restart_team_ = Team::Unknown;
  model::Vec2 restart_spot_;
  int placement_tries_ = 0;
  std::optional<model::Vec2> designated_;
  std::vector<Teleport> teleports_;

  std::vector<ssl::GameEvent> events_;
  std::uint64_t event_id_ = 0;
  std::map<std::string, std::uint32_t> event_counts_;
  std::set<std::pair<Team, int>> too_fast_reported_;

  // Ground truth as last seen.
  bool have_truth_ = false;
  Truth last_;
  double last_truth_t_ = 0;
  std::optional<std::pair<model::Vec2, double>> last_inside_;  // ball centre in the field, and z
  std::optional<std::pair<Team, int>> pending_kick_;           // a kick not yet received
  model::Vec2 kick_location_;
  double first_t_sim_ = 0;
  std::uint64_t truth_samples_ = 0;

  TeamStats blue_, yellow_;
  std::uint32_t unknown_kicks_ = 0;
  double unknown_possession_s_ = 0;
};

}  // namespace tiki::gc
