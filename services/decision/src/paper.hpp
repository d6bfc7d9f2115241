// The parts of the paper's play (paper_play.hpp), shared between its files.
#pragma once

#include <vector>

#include "tiki/decision/paper_play.hpp"

namespace tiki::decision::paper {

using model::Vec2;
using Robot = tiki_msg_RobotState;
using Cand = tiki_msg_PassCandidate;

// One frame of the play: what every part reads.
struct Ctx {
  const Frame& f;
  const Tactics& t;
  const Physics& ph;
  PaperPlay::State& st;
  Vec2 ball, ball_vel;
  double ball_speed;
  Ctx(const Frame& f_, const Tactics& t_, const Physics& ph_, PaperPlay::State& st_);
  const Robot* player(int id) const;  // one of ours on the field, keeper excluded
};

// roles.cpp ---------------------------------------------------------------------------------
// The assignment of rows to columns of a square cost matrix (row-major, n x n) with the least
// total cost: result[row] = column (the Hungarian method, O(n^3)).
std::vector<int> hungarian(const std::vector<double>& cost, int n);
// model/'s arrival time of one of our robots at p.
double arrival(const Ctx& c, const Robot& r, Vec2 p);
// When robot r (ours or theirs) can have the ball: SBIP on the rolling ball, the arrival time at
// a ball at rest.
double ball_time(const Ctx& c, const Robot& r, bool ours);

struct Slot {
  tiki_msg_Role role = tiki_msg_ROLE_NONE;
  int sub = 0;            // runner: zone 1..4; defender: its line; marker: the opponent's id
  Vec2 target;
  int key() const { return static_cast<int>(role) * 64 + sub; }
};
// robots[i] takes slots[result[i]] (robots.size() <= slots.size()), each cost the arrival time
// less role_hysteresis for the slot its robot held last frame; remembers the keys.
std::vector<int> assign(Ctx& c, const std::vector<const Robot*>& robots, const std::vector<Slot>& slots);

// attack.cpp --------------------------------------------------------------------------------
// The shooting decision from the ball: shot/map's rays when fresh, else a small search of our own.
PaperPlay::Shot judge_shot(const Ctx& c);
// The pass map's best pass by the chip rule (a chip only when it beats the best flat by the
// margin); passer's passes to itself left out, and with stay_in_shot_zone those that would take
// the ball out of the shot zone.
std::optional<Cand> best_pass(const Ctx& c, int passer, bool stay_in_shot_zone = false);
bool pass_good(const Ctx& c, const Cand& p);
// Within shot_zone of their goal.
bool in_shot_zone(const Ctx& c, Vec2 p);
// The ball is in the shot zone and the pass would take it out of it.
bool backwards_from_shot_zone(const Ctx& c, const Cand& p);
// The paper's refraction angle (rad): at `at`, between where the ball comes from (`from`) and
// where it is sent (`to`), as the pass search scores it. 0: sent straight back the way it came;
// a robot kicks only with its front, so only a small angle can be redirected in one touch.
double refraction(Vec2 from, Vec2 at, Vec2 to);
// The attacker's intent on a ball it can play, the receiver's when it passes (written into out),
// the choice recorded in the debug account.
void attack(Ctx& c, const Robot& attacker, Intents& out, Debug& dbg);
// The keeper's kick of a ball at rest in our defense area: a chip to the best pass's point, else
// out to the wing on the ball's side.
tiki_msg_RobotIntent clear(const Ctx& c, const Robot& keeper, Debug& dbg);
// The receiver of the held pass: to the receive point, a one-touch redirect at the goal when the
// turn allows.
tiki_msg_RobotIntent receive(const Ctx& c, const Robot& r, const Cand& p, double ball_arrival);

// free_kick.cpp -----------------------------------------------------------------------------
struct Timing {
  double speed = 0;             // m/s
  double not_before = 0;        // s: the kick's earliest time, 0: at once
  double wait = 0;              // s: > 0 the kicker waits for the receiver's run
  double ball_arrival = 0;      // s (clock): the ball at the receive point
  double receiver_arrival = 0;  // s (clock): the receiver there
};
// Passing power and the free kick's timing: the ball should reach the receive point
// receive_buffer after the receiver does. may_wait: the kicker may hold the kick (a free kick,
// within the rules' time left).
Timing time_pass(const Ctx& c, const Cand& p, const Robot* kicker, const Robot* receiver, bool may_wait);

// running.cpp -------------------------------------------------------------------------------
// The runners' points, zones IV, III, II, I in that order (the paper: III and IV first), the zone
// holding `skip` (the pass point) left out; run/map's best with hysteresis, else spots ahead of
// the ball. Fills the debug account's zones.
std::vector<Slot> runner_slots(Ctx& c, const Vec2* skip, Debug& dbg);

// defense.cpp -------------------------------------------------------------------------------
// n points on our defense area's line covering the shot lines from the ball.
std::vector<Vec2> defend_points(const Ctx& c, int n);
// The opponents worth marking, most dangerous first (their keeper and the one on the ball left out).
std::vector<const Robot*> dangerous(const Ctx& c);
Vec2 mark_point(const Ctx& c, const Robot& opponent);
// Whether their possession: an opponent has the ball before any of ours (SBIP).
bool theirs_first(const Ctx& c);

}  // namespace tiki::decision::paper
