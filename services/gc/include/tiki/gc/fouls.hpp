// The auto-referee's part of the rig: the fouls the league's auto-referees see in the ground truth,
// each as the league's GameEvent with its fields. It only reports; the match decides what follows
// (the foul counter, cards, the free kick or penalty, or play on).
#pragma once

#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "ssl_gc_game_event.pb.h"
#include "ssl_gc_referee_message.pb.h"
#include "tiki/gc/truth.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/rules.hpp"

namespace tiki::gc {

namespace rules = model::rules;

struct FoulSettings {
  model::Field field = model::Field::division_a();
  double ball_radius = 0.0215;   // m
  double robot_radius = 0.09;    // m
  double kick_speed_max = rules::kMaxBallSpeed;
  double stop_speed_max = rules::kStopMaxRobotSpeed;
  double ball_distance = rules::kStopBallDistance;  // in STOP and the opponents' set pieces
  double grace_s = rules::kGraceS;
  double contact_margin = 0.01;  // m of slack in "two robots touch"
};

// What the game controller knows of the moment.
struct Situation {
  ssl::Referee::Command command = ssl::Referee::HALT;
  bool in_play = false;             // the ball is in play
  double since_command_s = 0;       // s since the command
  Team set_piece = Team::Unknown;   // the team that takes the kickoff, free kick, penalty or placement
  std::optional<model::Vec2> placement_target;  // during ball placement
  std::optional<std::pair<Team, int>> kicker;   // who brought the ball into play (double touch)
  bool blue_positive = false;       // blue defends the +x half
  int blue_goalie = 0, yellow_goalie = 0;
};

enum class Sanction { None, FreeKick, Penalty };

struct Foul {
  ssl::GameEvent event;
  Team offender = Team::Unknown;
  bool stops = false;        // the game stops for it
  Sanction sanction = Sanction::None;  // for the other team
  model::Vec2 where;         // where the free kick is taken (before the spot rules move it)
};

class AutoRef {
 public:
  explicit AutoRef(FoulSettings s) : s_(std::move(s)) {}

  // The fouls in this sample (t: the match's time, s). Fouls that persist are reported once per
  // stoppage or once per situation (a robot too fast in one STOP, a crash once per contact).
  std::vector<Foul> check(const Truth& now, const Situation& g, double t);
  // Play stopped: what was reported once per phase may be reported again.
  void new_phase();

 private:
  using Bot = std::pair<Team, int>;
  void check_kick(const Truth& now, const Situation& g, std::vector<Foul>& out);
  void check_stop(const Truth& now, const Situation& g, std::vector<Foul>& out);
  void check_set_piece(const Truth& now, const Situation& g, std::vector<Foul>& out);
  void check_placement(const Truth& now, const Situation& g, double t, std::vector<Foul>& out);
  void check_touches(const Truth& now, const Situation& g, double t, std::vector<Foul>& out);
  void check_contacts(const Truth& now, const Situation& g, std::vector<Foul>& out);
  void check_ball_boundary(const Truth& now, const Situation& g, std::vector<Foul>& out);
  // The defense area of this team's goal, in league coordinates.
  model::RectT<double> defense_area(Team defender, bool blue_positive) const;
  int goalie_of(Team t, const Situation& g) const;
  bool reported_once(int kind, Bot bot);

  FoulSettings s_;
  bool have_prev_ = false;
  Truth prev_;
  std::set<std::tuple<int, Team, int>> reported_;   // once-per-phase fouls
  std::map<Bot, model::Vec2> dribble_from_;          // robots in contact: where the ball was then
  // Blue and yellow robots in contact: where each was when the contact began.
  std::map<std::pair<Bot, Bot>, std::pair<model::Vec2, model::Vec2>> push_from_;
  std::map<Bot, double> interfering_since_;          // in the way of a placement since (s)
  std::optional<std::pair<Team, double>> ball_in_area_since_;  // whose area, since (s)
  std::optional<Bot> kicker_;  // the kicker of the current set piece
  bool kicker_left_ = false;   // it let go of the ball after bringing it into play
};

}  // namespace tiki::gc
