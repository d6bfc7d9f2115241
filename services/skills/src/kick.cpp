// KICK: round the ball to a point behind it on the line ball -> target without touching it
// (GOING), line up there or on the line on the way in (ALIGNING, holding until kick_not_before),
// move onto the ball with the kicker armed and the dribbler on (KICKING) once the ball lies well
// within what the robot's dribbler bar takes (a bar in a mouth takes a ball only a little off its
// middle; beside it the hull would push the ball away unkicked), lining up again when it no longer
// does; KICKED once the ball runs away along the line (the ball says so, not the command). The
// kicker is asked the ball's speed less the robot's own along the kick (kicker_speed). A ball already held at the front is not gone round: the robot turns
// with it (ALIGNING, dribbler on) and kicks.
// When it has stopped again, the same intent starts over.
#include <algorithm>
#include <cmath>

#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kBehindThere = 0.05;  // m from the point behind the ball: lined up
constexpr double kLostLine = 0.15;     // m from it while aligning: start over
constexpr double kThrough = 0.1;       // m past the ball the kick drives towards
constexpr double kBallAtRest = 0.3;    // m/s: a kicked ball slower than this has stopped
constexpr double kLeadSpeed = 2.0;     // m/s: the robot's way to the ball is judged at this speed ...
constexpr double kMaxLead = 0.6;       // s ... and a rolling ball's place that far ahead at most
constexpr double kRunUp = 0.3;         // m behind the point behind the ball: on the line there,
                                       // the robot lines up on its way in, without stopping
constexpr double kHeldGap = 0.03;      // m beyond reach: the ball sits at the front ...
constexpr double kHeldWidth = 0.03;    // m ... this far off the front's middle at most ...
constexpr double kHeldSlip = 0.5;      // m/s ... moving with the robot: held
constexpr double kTurnWithBall = 4.0;  // rad/s: turning faster flings a held ball off the front
constexpr double kMinFit = 0.003;      // m: the least a bar is taken to fit the ball off its middle
constexpr double kArmShare = 0.8;      // of that fit: the kicker arms within it ...
constexpr double kLoseShare = 1.6;     // ... and gives up past this share of it (hysteresis)
constexpr double kSettle = 0.1;        // s of sideways drift counted when arming
}  // namespace

Step kick(const tiki_msg_RobotIntent& in, const Scene& sc, tiki_msg_SkillPhase phase) {
  const Settings& s = sc.s;
  const Vec2 p = sc.pos(), target{in.target.x, in.target.y};
  // A ball still rolling is kicked where it will be when the robot gets there: the line-up point
  // moves with it (a ball at rest: where it lies).
  const double lead = std::min(kMaxLead, model::distance(p, sc.ball()) / kLeadSpeed);
  const Vec2 b = sc.ball() + sc.ball_vel() * lead;
  const Vec2 u = (target - b).norm() > 1e-6 ? (target - b).unit() : Vec2{1, 0};
  const Vec2 behind = b - u * (sc.reach() + s.kick_approach);
  const double off = u.cross(p - b);     // m off the line
  const double along = u.dot(p - b);     // m, negative behind the ball
  // The ball must meet the bar, not the hull beside it: m off the bar's middle it may be (a bar
  // in a mouth takes a ball only this far off), where it will be in kSettle at the robot's drift
  // across the line (a robot still moving sideways overshoots it), and where it is in the robot's
  // frame (a heading error moves the bar off the line too).
  const double fit = std::max(kMinFit, sc.spec().dribbler_width / 2 - s.ball.radius);
  const double drift = u.cross(Vec2{sc.robot.vel.x, sc.robot.vel.y} - sc.ball_vel()) * kSettle;
  const double bar_off = std::fabs((b - p).rotated(-sc.robot.orientation).y);
  const double arm_off = std::min(s.line_tolerance, kArmShare * fit);
  const double herr = std::fabs(model::wrap_angle(u.angle() - sc.robot.orientation));
  const double speed = kick_speed_for(in, b, s);
  const double ball_speed = sc.ball_vel().norm();

  Step st;
  st.drive.heading = u.angle();
  st.drive.target = behind;
  // A ball in our defense area is the keeper's alone: it may go in to kick it, nobody else.
  st.drive.keeper = sc.keeper;
  st.phase = phase;
  // The ball held at the front (caught, or kept): the robot turns with it onto the kick line,
  // the dribbler holding it, instead of going round it; lined up, it kicks.
  const Vec2 rel = (sc.ball() - p).rotated(-sc.robot.orientation);
  const Vec2 slip = sc.ball_vel() - Vec2{sc.robot.vel.x, sc.robot.vel.y};
  const bool held = (sc.robot.has_ball || (rel.x > 0 && rel.x < sc.at_bar() + kHeldGap &&
                                           std::fabs(rel.y) < kHeldWidth)) &&
                    slip.norm() < kHeldSlip;
  if (held && (phase == tiki_msg_SKILL_GOING || phase == tiki_msg_SKILL_ALIGNING)) {
    if (herr >= s.align_tolerance || sc.now < in.kick_not_before) {
      st.phase = tiki_msg_SKILL_ALIGNING;
      st.drive.target = p;
      st.drive.at_ball = true;
      st.drive.dribbler = 1.0;
      st.drive.max_turn = kTurnWithBall;
      st.note = "kick: turning with the ball held";
      return st;
    }
    st.phase = tiki_msg_SKILL_KICKING;
  }
  if (st.phase == tiki_msg_SKILL_KICKING) {
    const bool left = ball_speed > std::max(s.kick_push_speed + 0.2, 0.5 * speed) &&
                      sc.ball_vel().dot(u) > 0 && model::distance(b, p) > sc.reach() + 0.01;
    if (left) {
      st.phase = tiki_msg_SKILL_KICKED;
    } else if (std::fabs(off) > 3 * s.line_tolerance || herr > 3 * s.align_tolerance || along > 0) {
      st.phase = tiki_msg_SKILL_GOING;  // off the line: line up again
    } else if (!held && bar_off > kLoseShare * fit) {
      st.phase = tiki_msg_SKILL_ALIGNING;  // it would meet the hull beside the bar: line up first
    }
  }
  if (st.phase == tiki_msg_SKILL_KICKED) {
    if (ball_speed > kBallAtRest) {
      st.stop = true;
      return st;
    }
    st.phase = tiki_msg_SKILL_GOING;
  }
  const bool on_line = std::fabs(off) < s.line_tolerance && along < -sc.reach() &&
                       along > -(sc.reach() + s.kick_approach + kRunUp);
  if (st.phase == tiki_msg_SKILL_GOING && (model::distance(p, behind) < kBehindThere || on_line)) {
    st.phase = tiki_msg_SKILL_ALIGNING;
  }
  if (st.phase == tiki_msg_SKILL_ALIGNING) {
    if (model::distance(p, behind) > kLostLine && !on_line) {
      st.phase = tiki_msg_SKILL_GOING;
    } else if (herr < s.align_tolerance && std::fabs(off + drift) < arm_off && bar_off < kArmShare * fit &&
               sc.now >= in.kick_not_before) {
      st.phase = tiki_msg_SKILL_KICKING;
    }
  }
  switch (st.phase) {
    case tiki_msg_SKILL_GOING:
      st.drive.keep_off = sc.reach() + s.keep_off_margin;  // never touch it on the way
      break;
    case tiki_msg_SKILL_KICKING:
      st.drive.target = b + u * kThrough;
      st.drive.max_speed = s.kick_push_speed;
      st.drive.at_ball = true;
      st.drive.dribbler = 1.0;
      st.drive.kick = in.kick_kind == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
      st.drive.kick_speed = kicker_speed(speed, u, st.drive.kick == tiki_msg_KICK_CHIP, sc);
      break;
    default: break;  // ALIGNING: hold behind the ball, turning
  }
  return st;
}

}  // namespace tiki::skills
