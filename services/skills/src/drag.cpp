// DRAG (the paper's): a robot marked by an opponent drags the marker off the pass line, then
// turns back to receive. It moves perpendicular to its line to the ball, to the side the marker
// already stands on: the sign of Judge = (xb - xm)(yo - ym) - (xo - xm)(yb - ym), m ours, o the
// marker, b the ball. Once the marker follows faster than kFollow (the paper's v_min), or the
// robot has gone kDragDistance without it following, it reverses at full speed to the receive
// point and receives there (catch.cpp): the marker, a reaction behind, is left on the wrong side.
// A marker not seen: straight to the receive point.
#include <cmath>

#include "tiki/common/vec.hpp"
#include "tiki/skills/skill.hpp"

namespace tiki::skills {

using model::Vec2;

namespace {
constexpr double kFollow = 1.0;        // m/s of the marker: it follows, turn back
constexpr double kDragDistance = 1.0;  // m: at most this far off the receive point
}  // namespace

Step drag(const tiki_msg_RobotIntent& in, const Scene& sc, Memory& m) {
  const Vec2 t = vec(in.target), b = sc.ball(), p = sc.pos();
  const tiki_msg_RobotState* o = sc.opponent(in.opponent_id);
  if (!m.set && o != nullptr) {
    const Vec2 mk = vec(o->pos);
    const double judge = (b.x - p.x) * (mk.y - p.y) - (mk.x - p.x) * (b.y - p.y);
    m = {true, {}, judge >= 0 ? 1.0 : -1.0};
  }
  const bool dragging = m.set && m.side != 0 && o != nullptr && vec(o->vel).norm() < kFollow &&
                        model::distance(p, t) < kDragDistance;
  if (!dragging) {
    m.side = 0;  // turned back: for good
    return catch_ball(sc, t, true);
  }
  const Vec2 to_ball = b - t;
  const Vec2 u = to_ball.norm() > 1e-6 ? to_ball.unit() : Vec2{1, 0};
  const Vec2 n = Vec2{-u.y, u.x} * m.side;  // left of the line to the ball for +1
  Step st;
  // Well past the turning point: the robot must not brake before it turns (braking there lets
  // the marker catch up: 0.46 m opened with the target 0.2 m past it, 0.60 m with 0.5 m).
  st.drive.target = t + n * (kDragDistance + 0.5);
  st.drive.heading = sc.facing_ball();
  st.phase = tiki_msg_SKILL_GOING;
  st.note = "drag: pulling the marker off the pass line";
  return st;
}

}  // namespace tiki::skills
