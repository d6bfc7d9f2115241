// DRIBBLE_TO and PLACE_BALL: the ball taken to a point with the dribbler. Behind the ball (seen
// from the point), onto it, then slowly there; pulled back instead of pushed where there is no
// room behind it (a wall, a defense area). DRIBBLE_TO lets go before the rules' 1 m of dribbling
// (counted from where the robot took the ball) and is DONE there or at the point; PLACE_BALL may
// carry it any distance, then releases it and backs off as the rules ask.
#include <algorithm>
#include <cmath>

#include "tiki/common/vec.hpp"
#include "tiki/model/rules.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {

constexpr double kThere = 0.03;        // m: behind the ball, lined up
constexpr double kPlaced = 0.1;        // m from the designated position (the rules allow 0.15)
constexpr double kAtFront = 0.02;      // m beyond the bar: the ball is at the dribbler
constexpr double kLost = 0.06;         // m beyond the bar: the ball got away
constexpr double kStill = 0.05;        // m/s: a placed ball and its robot at rest
constexpr double kSlowDown = 1.0;      // 1/s: the placing speed per metre still to go
constexpr double kPullGrip = 0.03;     // m past touching the robot drives onto a ball it will pull
constexpr double kWallRoom = 0.05;     // m a robot keeps from the walls when lining up behind
constexpr double kWallOut = 0.1;       // m beyond the robot's reach from a wall a ball there is pulled
// m of dribbling at which DRIBBLE_TO lets go: the rules' limit less what the ball rolls on after
constexpr double kDribbleLimit = model::rules::kMaxDribbleDistance - 0.15;

}  // namespace

// Take the ball to t: behind it (seen from t), onto it with the dribbler, then slowly to t.
// Placing, once the ball lies within kPlaced of t: dribbler off and straight back from the ball
// to the rules' clearance (DONE), starting over if the ball is no longer where it should be.
Step carry(Vec2 t, const Scene& sc, tiki_msg_SkillPhase phase, bool place, Memory& m) {
  const Settings& s = sc.s;
  const Vec2 b = sc.ball(), p = sc.pos();
  const auto floor = sc.field.playing_area().grown(sc.field.boundary - s.robot.radius - kWallRoom);
  // A ball nearer a wall than the robot reaches round it is first pulled straight out from the
  // wall (from any other side the robot's front could not meet it); then on to t.
  const auto room = floor.grown(-sc.reach());
  const Vec2 aim = room.contains(b) ? t : Vec2{std::clamp(b.x, room.min.x + kWallOut, room.max.x - kWallOut),
                                               std::clamp(b.y, room.min.y + kWallOut, room.max.y - kWallOut)};
  const Vec2 to_t = (aim - b).norm() > 1e-6 ? (aim - b).unit() : (b - p).unit();
  // The robot's front faces u while it carries: towards t (pushing) or, when there is no room
  // behind the ball (a wall, or a defense area it may not enter), back from t (pulling it with the
  // dribbler). Kept once on the ball.
  const Vec2 push_from = b - to_t * (sc.reach() + s.kick_approach);
  const bool no_room = !floor.contains(push_from) ||
                       sc.field.our_defense_area().grown(s.robot.radius).contains(push_from) ||
                       sc.field.their_defense_area().grown(s.robot.radius + s.defense_margin).contains(push_from);
  const bool on_ball = phase == tiki_msg_SKILL_DRIBBLING || phase == tiki_msg_SKILL_ALIGNING;
  const bool pull = on_ball ? std::cos(sc.robot.orientation - to_t.angle()) < 0 : no_room;
  const Vec2 u = pull ? -to_t : to_t;
  Step st;
  st.drive.heading = u.angle();
  st.drive.dribbler = 1.0;
  const double gap = model::distance(b, p) - sc.at_bar();
  if (place) {
    if (phase == tiki_msg_SKILL_DONE && model::distance(b, t) > model::rules::kPlacementTolerance - 0.02) {
      phase = tiki_msg_SKILL_GOING;  // the ball got away: place it again
    }
    if (phase == tiki_msg_SKILL_DRIBBLING && model::distance(b, t) < kPlaced && gap < kLost) {
      // There: brake with the ball held, and let go only once robot and ball are still.
      if (vec(sc.robot.vel).norm() > kStill || sc.ball_vel().norm() > kStill) {
        st.phase = phase;
        st.drive.target = p;
        return st;
      }
      phase = tiki_msg_SKILL_DONE;
    }
    if (phase == tiki_msg_SKILL_DONE) {
      const Vec2 back = (p - b).norm() > 1e-6 ? (p - b).unit() : -to_t;
      st.phase = phase;
      st.drive.target = b + back * (sc.reach() + s.place_clearance);
      st.drive.heading = (-back).angle();
      st.drive.dribbler = 0.0;
      st.drive.max_speed = s.place_backoff_speed;
      return st;
    }
  } else if (gap < kLost && (model::distance(b, t) < kPlaced ||
                              (m.set && model::distance(b, m.at) > kDribbleLimit))) {
    st.phase = tiki_msg_SKILL_DONE;  // there, or as far as the rules let it go: let go
    st.stop = true;
    if (model::distance(b, t) >= kPlaced) st.note = "dribble_to: let go before the rules' 1 m";
    return st;
  }
  // Pulling needs the ball held (the dribbler's contact), pushing only the ball at the front.
  const bool held = pull ? sc.robot.has_ball || gap < 0.0 : gap < kAtFront;
  if (held && u.dot(b - p) > 0) phase = tiki_msg_SKILL_DRIBBLING;
  if (phase == tiki_msg_SKILL_DRIBBLING && gap > kLost) phase = tiki_msg_SKILL_GOING;
  if (phase == tiki_msg_SKILL_DRIBBLING && !m.set) m = {true, b, 0};  // the dribbling starts here
  if (gap > kLost) m.set = false;  // contact lost: the rules count afresh
  const Vec2 behind = b - u * (sc.reach() + s.kick_approach);
  if (phase == tiki_msg_SKILL_GOING && model::distance(p, behind) < kThere + 0.02) {
    phase = tiki_msg_SKILL_ALIGNING;
  }
  st.phase = phase;
  st.drive.at_ball = phase != tiki_msg_SKILL_GOING;
  if (phase == tiki_msg_SKILL_DRIBBLING) {
    st.drive.target = aim - u * sc.at_bar();  // the ball's centre at aim
    // Slower on the last centimetres, so the ball stops where it should.
    st.drive.max_speed = place ? std::min(s.dribble_speed, kSlowDown * model::distance(b, t) + 0.1)
                               : s.dribble_speed;
  } else if (phase == tiki_msg_SKILL_ALIGNING) {
    st.drive.target = b - u * (sc.at_bar() - (pull ? kPullGrip : 0.0));
    st.drive.max_speed = s.dribble_speed;
  } else {
    st.drive.target = behind;
    st.drive.keep_off = sc.reach() + s.keep_off_margin;
    st.phase = tiki_msg_SKILL_GOING;
  }
  return st;
}

}  // namespace tiki::skills
