// The paper's passing power and free-kick timing. The receiver needs t_r to reach the receive
// point; the ball should get there receive_buffer later. The kicker needs t_k to be behind the
// ball. Passing power picks the kick speed so the ball covers the distance in t_r + buffer - t_k;
// when even the softest allowed kick would arrive early, the kicker waits the difference (the
// receiver runs first); when even the hardest is late, it kicks at once (the receiver is there
// first and waits). A free kick's wait never goes past the rules' time left for the kick.
#include <algorithm>
#include <cmath>

#include "geometry.hpp"
#include "paper.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/model/ball_chip.hpp"
#include "tiki/model/passing.hpp"

namespace tiki::decision::paper {

namespace {
constexpr double kBehind = 0.2;   // m behind the ball where the kicker lines up
constexpr double kAlign = 0.3;    // s the kicker needs to line up and touch the ball there
}  // namespace

Timing time_pass(const Ctx& c, const Cand& p, const Robot* kicker, const Robot* receiver, bool may_wait) {
  const Vec2 at = vec(p.receive_point);
  const Vec2 u = (at - c.ball).norm() > 1e-6 ? (at - c.ball).unit() : Vec2{1, 0};
  const double d = model::distance(c.ball, at);
  const double t_k = kicker == nullptr ? 0.0
                     : model::distance(vec(kicker->pos), c.ball) < kRobotRadius + 0.1
                         ? 0.0
                         : arrival(c, *kicker, c.ball - u * kBehind) + kAlign;
  const double t_r = receiver != nullptr ? arrival(c, *receiver, at) : p.receive_time;
  const double max_speed = c.ph.ball.max_speed;
  Timing tm;
  double t_ball = 0;
  if (p.kind == tiki_msg_KICK_CHIP) {
    tm.speed = p.kick_speed;  // a chip's speed sets where it lands: the search's
    t_ball = model::ChipBall::kick(c.ph.ball, c.ball, tm.speed, c.ph.ours.chip_elevation, u.angle())
                 .time_at_distance(d);
  } else {
    const double tau = t_r + c.t.receive_buffer - t_k;
    tm.speed = tau > 0.05 ? model::pass_speed(c.ph.ball, d, tau, c.t.pass_min_speed, max_speed).speed : max_speed;
    t_ball = model::FlatBall::kick(c.ph.ball, c.ball, tm.speed, u.angle()).time_at_distance(d);
    if (!std::isfinite(t_ball) || t_ball > 1e6) {  // stops short: as hard as allowed
      tm.speed = max_speed;
      t_ball = model::FlatBall::kick(c.ph.ball, c.ball, tm.speed, u.angle()).time_at_distance(d);
    }
  }
  if (!std::isfinite(t_ball) || t_ball > 1e6) t_ball = p.receive_time;
  tm.wait = t_r + c.t.receive_buffer - (t_k + t_ball);
  double kick = t_k;
  if (may_wait && tm.wait > 0) {
    const double latest = std::max(0.0, std::min(c.f.game.action_time_left, rules::kFreeKickTimeS) -
                                             c.t.kick_deadline_margin);
    kick = std::min(t_k + tm.wait, std::max(t_k, latest));
    tm.not_before = c.f.now + kick;
  }
  tm.ball_arrival = c.f.now + kick + t_ball;
  tm.receiver_arrival = c.f.now + t_r;
  return tm;
}

}  // namespace tiki::decision::paper
