// Off-the-ball running (the paper): one robot per zone at the zone's best point of run/map at
// least a metre from the ball (a runner by the ball blocks the attacker's kick and its shot);
// zones IV and III (nearer their goal) first; the zone holding the pass point is left to the receiver.
// A runner keeps its point while the point still scores within runner_hysteresis of the zone's
// best, so that it does not jitter between nearly equal cells; the zones move with the ball, so
// a point left outside its zone follows. Without run/map (or a zone's shard): spots ahead of the
// ball, one per zone.
#include <algorithm>

#include "geometry.hpp"
#include "paper.hpp"

namespace tiki::decision::paper {

namespace {

constexpr int kOrder[kZones] = {3, 2, 1, 0};  // IV, III, II, I
constexpr double kBallClear = 1.0;  // m: a runner's point leaves the attacker room (and its shot)

// Where a runner of zone `index` stands when run/map says nothing: in front of the ball, wide.
Vec2 fallback_spot(const Ctx& c, int index) {
  const model::Field& field = c.f.s.field;
  const double hl = field.half_length(), hw = field.half_width();
  const bool deep = index >= 2;  // III and IV: near their goal
  const double x = std::clamp(c.ball.x + (deep ? 2.5 : 0.8), -hl * 0.5, hl - field.defense_depth - 0.5);
  const double y = (index % 2 == 0 ? 1.0 : -1.0) * (deep ? 0.3 : 0.6) * hw;  // I and III on the left (+y)
  return {x, y};
}

}  // namespace

std::vector<Slot> runner_slots(Ctx& c, const Vec2* skip, Debug& dbg) {
  std::vector<Slot> out;
  const RunGrid* run = c.st.run;
  if (run != nullptr) {
    for (const auto& z : run->zones) {
      if (!z) continue;
      dbg.zones.push_back(z->area);
      dbg.zone_best.push_back(z->best);
    }
  }
  for (int index : kOrder) {
    const ZoneGrid* z = run != nullptr && run->zones[index] ? &*run->zones[index] : nullptr;
    auto& held = c.st.runner_point[index];
    Vec2 p;
    if (z != nullptr) {
      if (skip != nullptr && z->area.contains(*skip)) continue;  // the receiver's zone
      const auto best = z->best_clear_of(c.ball, kBallClear);
      if (!best) continue;  // the whole zone is about the ball
      const auto kept = held && model::distance(*held, c.ball) >= kBallClear ? z->score_at(*held) : std::nullopt;
      p = kept && *kept >= best->second - c.t.runner_hysteresis ? *held : best->first;
    } else {
      p = fallback_spot(c, index);
      if (skip != nullptr && model::distance(p, *skip) < 1.5) continue;
    }
    held = p;
    out.push_back({tiki_msg_ROLE_RUNNER, index + 1, p});
  }
  return out;
}

}  // namespace tiki::decision::paper
