#include "tiki/passsearch/direct_pass.hpp"

#include <algorithm>
#include <charconv>
#include <limits>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::passsearch {

using model::Vec2;

bool parse_shard(const std::string& text, std::uint16_t& k, std::uint16_t& n) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  unsigned a = 0, b = 0;
  auto r1 = std::from_chars(text.data(), text.data() + slash, a);
  auto r2 = std::from_chars(text.data() + slash + 1, text.data() + text.size(), b);
  if (r1.ec != std::errc() || r1.ptr != text.data() + slash || r2.ec != std::errc() ||
      r2.ptr != text.data() + text.size() || b == 0 || b > 64 || a >= b) {
    return false;
  }
  k = static_cast<std::uint16_t>(a);
  n = static_cast<std::uint16_t>(b);
  return true;
}

PassMapSample search(const tiki_msg_WorldState& w, const Settings& s) {
  PassMapSample out(&tiki_msg_PassMap_desc);
  out->shard = s.shard;
  out->shard_count = s.shard_count;
  out->frame_id = w.frame_id;
  out->t_state = w.t_state;
  set_str(out->backend, "cpu-direct");
  const Vec2 ball = vec(w.ball.pos);
  out->kick_origin = w.ball.pos;
  const auto ours = view(w.ours);
  if (ours.empty()) return out;

  const auto passer = std::min_element(ours.begin(), ours.end(), [&](const auto& a, const auto& b) {
    return model::distance(vec(a.pos), ball) < model::distance(vec(b.pos), ball);
  });
  const double a = s.ball_deceleration;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const auto& r = ours[i];
    if (&r == &*passer || i % s.shard_count != s.shard) continue;
    const Vec2 target = vec(r.pos);
    const double d = model::distance(target, ball);
    if (d < 0.3) continue;
    // Kick so that the ball still rolls at arrival_speed when it gets there.
    const double v0 = std::min(s.max_kick_speed,
                               std::sqrt(s.arrival_speed * s.arrival_speed + 2 * a * d));
    const double v_end2 = v0 * v0 - 2 * a * d;
    if (v_end2 <= 0) continue;  // the ball would stop short
    const double t_receive = (v0 - std::sqrt(v_end2)) / a;
    // The first opponent to reach any point of the path, compared with the ball's time there.
    double margin = std::numeric_limits<double>::infinity();
    double t_opponent = std::numeric_limits<double>::infinity();
    for (const auto& o : view(w.theirs)) {
      const Vec2 dir = (target - ball).unit();
      const double along = std::clamp((vec(o.pos) - ball).dot(dir), 0.0, d);
      const Vec2 c = ball + dir * along;
      const double t_opp = model::distance(vec(o.pos), c) / s.robot_speed;
      const double disc = v0 * v0 - 2 * a * along;
      const double t_ball = disc > 0 ? (v0 - std::sqrt(disc)) / a : t_receive;
      margin = std::min(margin, t_opp - t_ball);
      t_opponent = std::min(t_opponent, t_opp);
    }
    if (margin < s.min_margin) continue;
    tiki_msg_PassCandidate p{};
    p.kind = tiki_msg_KICK_FLAT;
    p.direction = (target - ball).angle();
    p.kick_speed = v0;
    p.receiver_id = r.id;
    p.receive_point = r.pos;
    p.receive_time = t_receive;
    p.opponent_time = std::isfinite(t_opponent) ? t_opponent : 1e3;
    p.margin = std::isfinite(margin) ? margin : 1e3;
    // Forward passes to open receivers first.
    p.score = 0.5 * target.x - t_receive + std::min(p.margin, 1.0);
    push(out->feasible, p);
    if (!out->has_best_flat || p.score > out->best_flat.score) {
      out->has_best_flat = true;
      out->best_flat = p;
    }
  }
  return out;
}

}  // namespace tiki::passsearch
