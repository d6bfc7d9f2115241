// The set plays, one per phase, with the rules' positions: the keeper guards (on the goal line at
// their penalty), one robot takes our set piece or places the ball, the others take the decider's
// formation; guard.cpp then holds every target to the phase's distances.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/decision/decider.hpp"

namespace tiki::decision {

using model::Vec2;
using Robot = tiki_msg_RobotState;

namespace {

constexpr double kBehindBall = 0.25;       // m between the ball and the body of a kicker waiting
constexpr double kKickerKeepOff = 0.15;    // m, ball centre to the waiting kicker's body
constexpr double kRowSpacing = 0.4;        // m between robots lined up behind a penalty's ball
constexpr double kBallAtRest = 0.1;        // m/s
constexpr double kInsidePost = 0.15;       // m inside a post where a penalty is aimed
constexpr double kGlanceTurn = std::numbers::pi / 4;  // rad: the wall's contact normal turns this far from the ball at most

tiki_msg_RobotIntent go_to(const Frame& f, const Robot& r, Vec2 p) {
  tiki_msg_RobotIntent in = f.intent(r, tiki_msg_INTENT_GO_TO);
  in.target = msg(p);
  return in;
}

tiki_msg_RobotIntent kick(const Frame& f, const Robot& r, const Kick& k) {
  tiki_msg_RobotIntent in = f.intent(r, tiki_msg_INTENT_KICK);
  in.target = msg(k.target);
  in.kick_kind = k.kind == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
  in.kick_speed = k.speed;
  in.kick_not_before = k.not_before;
  return in;
}

// Behind the ball on the line to `at`, close but not touching.
tiki_msg_RobotIntent wait_behind(const Frame& f, const Robot& r, Vec2 at) {
  const Vec2 b = f.ball();
  const Vec2 u = (at - b).norm() > 1e-6 ? (at - b).unit() : Vec2{1, 0};
  tiki_msg_RobotIntent in = go_to(f, r, b - u * (kRobotRadius + kBehindBall));
  in.avoid_ball = true;
  in.keep_off_radius = kKickerKeepOff;
  return in;
}

// The wall: on the line from the ball to our goal, moved sideways so that a kick along that line
// meets its round body off centre and glances towards the field's middle (kGlanceTurn at most),
// not straight back over the line the ball was placed at (a corner's free kick, deflected out,
// gives them another). A ball meeting a circle leaves mirrored about the contact's normal: the
// normal halfway between where the ball came from and where it should go.
Vec2 glancing_wall(Vec2 spot, Vec2 ball) {
  const Vec2 back = (ball - spot).norm() > 1e-6 ? (ball - spot).unit() : Vec2{1, 0};
  const Vec2 middle = spot.norm() > 1e-6 ? (-spot).unit() : back;
  // n between back (no deflection: straight back) and the wanted way out; a quarter turn of n
  // from back sends the ball off at right angles, the most a body this round gives reliably.
  const double want = model::wrap_angle(middle.angle() - back.angle());
  const double turn = std::clamp(0.5 * want, -kGlanceTurn, kGlanceTurn);
  const Vec2 n = Vec2::polar(1.0, back.angle() + turn);  // from the wall's centre to the ball at contact
  // The ball meets it level with the spot: the centre sideways from the line by reach * sin(turn).
  return spot - (n - back * std::cos(turn)) * (kRobotRadius + kBallRadius);
}

// Spots to robots: each spot in turn takes the nearest robot still free.
void assign(const Frame& f, std::vector<const Robot*> robots, const std::vector<Vec2>& spots,
            Intents& out) {
  for (std::size_t i = 0; i < spots.size() && !robots.empty(); ++i) {
    auto it = std::min_element(robots.begin(), robots.end(), [&](auto* a, auto* b) {
      return model::distance(vec(a->pos), spots[i]) < model::distance(vec(b->pos), spots[i]);
    });
    out.push_back(go_to(f, **it, spots[i]));
    robots.erase(it);
  }
  for (const auto* r : robots) out.push_back(f.intent(*r, tiki_msg_INTENT_STOP));  // none left
}

// A line of n spots across the field at x.
std::vector<Vec2> row(const Frame& f, std::size_t n, double x) {
  std::vector<Vec2> spots;
  const double hw = f.s.field.half_width() - kRobotRadius - 0.1;
  for (std::size_t i = 0; i < n; ++i) {
    const double k = (static_cast<double>(i) - 0.5 * static_cast<double>(n - 1)) * kRowSpacing;
    spots.push_back({x, std::clamp(k + (k >= 0 ? 1.0 : -1.0) * 0.6, -hw, hw)});
  }
  return spots;
}

// Where our penalty goes: inside the post farther from their keeper (the robot nearest their goal).
Vec2 penalty_target(const Frame& f) {
  const Vec2 goal = f.s.field.their_goal();
  double keeper_y = 0, best = std::numeric_limits<double>::infinity();
  for (const auto& o : view(f.world.theirs)) {
    const double d = model::distance(vec(o.pos), goal);
    if (d < best) {
      best = d;
      keeper_y = o.pos.y;
    }
  }
  const double y = f.s.field.goal_width * 0.5 - kInsidePost;
  return {goal.x, keeper_y > 0 ? -y : y};
}

}  // namespace

Intents set_play(const Frame& f, const Play& play, GameTracker& tracker, int& placer, int& special) {
  Intents out;
  special = -1;
  const GameState& g = f.game;
  const Vec2 b = f.ball();
  const model::Field& field = f.s.field;
  std::vector<const Robot*> others;
  for (const auto* r : f.players) {
    if (r != f.keeper) others.push_back(r);
  }
  auto take = [&](const Robot* r) {
    if (r != nullptr) others.erase(std::find(others.begin(), others.end(), r));
  };
  auto formation = [&] { assign(f, others, play.formation(f, others.size()), out); };

  if (g.phase == Phase::Halted || g.phase == Phase::OurTimeout || g.phase == Phase::TheirTimeout) {
    for (const auto* r : f.players) out.push_back(f.intent(*r, tiki_msg_INTENT_STOP));
    return out;
  }
  const bool their_penalty = g.phase == Phase::TheirPenaltyPrepare || g.phase == Phase::TheirPenalty;
  if (f.keeper != nullptr) {
    if (their_penalty) {  // touching the goal line, in front of the ball
      const double y = std::clamp(b.y, -field.goal_width * 0.5 + kRobotRadius,
                                  field.goal_width * 0.5 - kRobotRadius);
      out.push_back(go_to(f, *f.keeper, {-field.half_length() + 0.5 * kRobotRadius, y}));
    } else {
      out.push_back(f.intent(*f.keeper, tiki_msg_INTENT_KEEP_GOAL));
    }
  }

  switch (g.phase) {
    case Phase::Stopped: {  // the robot nearest waits between the ball and our goal
      const Robot* w = f.nearest(b);
      take(w);
      if (w != nullptr) out.push_back(go_to(f, *w, b + (field.our_goal() - b).unit() * kBallClear));
      formation();
      break;
    }
    case Phase::OurKickoffPrepare: case Phase::OurKickoff: case Phase::OurFreeKick: {
      const Robot* k = f.nearest(b);
      take(k);
      if (k != nullptr) {
        tracker.set_kicker(k->id);
        special = k->id;
        const Kick aim = play.set_piece_kick(f);
        out.push_back(g.phase == Phase::OurKickoffPrepare ? wait_behind(f, *k, aim.target)
                                                          : kick(f, *k, aim));
        // Our free kick's receiver runs to the pass point (a kickoff's stays in our half).
        if (g.phase == Phase::OurFreeKick && aim.receiver >= 0 && aim.receiver != k->id) {
          const auto it = std::find_if(others.begin(), others.end(),
                                       [&](const Robot* r) { return r->id == aim.receiver; });
          if (it != others.end()) {
            tiki_msg_RobotIntent in = f.intent(**it, tiki_msg_INTENT_RECEIVE);
            in.target = msg(aim.target);
            in.ball_arrival_time = aim.ball_arrival;
            out.push_back(in);
            others.erase(it);
          }
        }
      }
      formation();
      break;
    }
    case Phase::OurPenaltyPrepare: case Phase::OurPenalty: {
      const Robot* k = f.nearest(b);
      take(k);
      const Vec2 aim = penalty_target(f);
      if (k != nullptr) {
        tracker.set_kicker(k->id);
        special = k->id;
        out.push_back(g.phase == Phase::OurPenaltyPrepare ? wait_behind(f, *k, aim)
                                                          : kick(f, *k, Kick{aim}));
      }
      assign(f, others,
             row(f, others.size(), b.x - rules::kPenaltyBehindDistance - kRobotRadius - kMargin), out);
      break;
    }
    case Phase::TheirPenaltyPrepare: case Phase::TheirPenalty:
      assign(f, others,
             row(f, others.size(), b.x + rules::kPenaltyBehindDistance + kRobotRadius + kMargin), out);
      break;
    case Phase::TheirFreeKick: {  // one robot walls the line from the ball to our goal
      const Vec2 wall = b + (field.our_goal() - b).unit() * kBallClear;
      const Robot* w = f.nearest(wall);
      take(w);
      if (w != nullptr) out.push_back(go_to(f, *w, glancing_wall(wall, b)));
      formation();
      break;
    }
    case Phase::OurPlacement: {
      const Robot* p = nullptr;
      for (const auto* r : others) {
        if (r->id == placer) p = r;
      }
      if (p == nullptr) p = f.nearest(b);
      take(p);
      placer = special = p != nullptr ? p->id : -1;
      if (p != nullptr) {
        const bool placed = g.has_target && model::distance(b, g.target) < rules::kPlacementTolerance &&
                            vec(f.world.ball.vel).norm() < kBallAtRest;
        if (!g.has_target) {  // nowhere to go: wait as in STOP
          out.push_back(go_to(f, *p, b + (field.our_goal() - b).unit() * kBallClear));
        } else if (placed && g.force_start_next &&
                   model::distance(vec(p->pos), b) > kRobotRadius + 0.05) {
          // A force start follows: the rules want 0.5 m, not the free kick's 0.05 m.
          tiki_msg_RobotIntent in = go_to(f, *p, b + (vec(p->pos) - b).unit() * kBallClear);
          in.avoid_ball = true;
          in.keep_off_radius = kKeepOff;
          out.push_back(in);
        } else {
          tiki_msg_RobotIntent in = f.intent(*p, tiki_msg_INTENT_PLACE_BALL);
          in.target = msg(g.target);
          out.push_back(in);
        }
      }
      formation();
      break;
    }
    default:  // their kickoff, their placement
      formation();
      break;
  }
  return out;
}

}  // namespace tiki::decision
