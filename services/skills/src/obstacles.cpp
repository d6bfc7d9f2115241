#include "tiki/skills/obstacles.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::skills {

model::Vec2 PlannedPath::at(double t) const {
  if (n == 0) return {};
  const double k = std::max(0.0, (t - t0) / step);
  const int i = static_cast<int>(k);
  if (i + 1 >= n) return pos[n - 1];
  const double f = k - i;
  return pos[i] * (1 - f) + pos[i + 1] * f;
}

void Obstacles::see(const tiki_msg_WorldState& world, double now,
                    const std::array<PlannedPath, model::kMaxRobotsPerTeam>& paths) {
  all_.clear();
  now_ = now;
  for (const bool ours : {true, false}) {
    for (const auto& r : view(ours ? world.ours : world.theirs)) {
      Mover m;
      m.pos = vec(r.pos);
      m.vel = vec(r.vel);
      if (!std::isfinite(m.pos.x) || !std::isfinite(m.pos.y)) continue;
      if (!std::isfinite(m.vel.x) || !std::isfinite(m.vel.y)) m.vel = {};
      m.ours = ours;
      m.id = r.id;
      if (ours && r.id < model::kMaxRobotsPerTeam) m.path = &paths[r.id];
      all_.push_back(m);
    }
  }
}

}  // namespace tiki::skills
