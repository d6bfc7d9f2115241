#include "tiki/gc/truth.hpp"

#include <cmath>

#include "tiki/common/seq.hpp"

namespace tiki::gc {

Team other(Team t) {
  switch (t) {
    case Team::Blue: return Team::Yellow;
    case Team::Yellow: return Team::Blue;
    default: return Team::Unknown;
  }
}

const char* name_of(Team t) {
  switch (t) {
    case Team::Blue: return "blue";
    case Team::Yellow: return "yellow";
    default: return "unknown";
  }
}

Team team_of(tiki_msg_TeamColor c) {
  switch (c) {
    case tiki_msg_TEAM_BLUE: return Team::Blue;
    case tiki_msg_TEAM_YELLOW: return Team::Yellow;
    default: return Team::Unknown;
  }
}

std::optional<Truth> truth_from(const tiki_msg_SimTruth& m, std::string* why) {
  auto fail = [&](const std::string& what) -> std::optional<Truth> {
    if (why != nullptr) *why = what;
    return std::nullopt;
  };
  auto finite = [](std::initializer_list<double> v) {
    for (double x : v) {
      if (!std::isfinite(x)) return false;
    }
    return true;
  };
  const auto& b = m.ball;
  if (!finite({m.t_sim, b.pos.x, b.pos.y, b.z, b.vel.x, b.vel.y, b.vz, m.last_kick_speed})) {
    return fail("ball or kick speed not finite at step " + std::to_string(m.step));
  }
  Truth t;
  t.t_sim = m.t_sim;
  t.ball = {b.pos.x, b.pos.y};
  t.ball_z = b.z;
  t.ball_vel = {b.vel.x, b.vel.y};
  t.ball_vz = b.vz;
  for (const auto& r : view(m.robots)) {
    if (!finite({r.pos.x, r.pos.y, r.vel.x, r.vel.y})) {
      return fail("robot " + std::to_string(r.id) + " not finite at step " + std::to_string(m.step));
    }
    t.robots.push_back({team_of(r.team), r.id, {r.pos.x, r.pos.y}, {r.vel.x, r.vel.y}, r.ball_contact});
  }
  t.kicks = m.kicks;
  t.last_kick_team = team_of(m.last_kick_team);
  t.last_kick_id = t.last_kick_team == Team::Unknown ? -1 : m.last_kick_id;
  t.last_kick_speed = m.last_kick_speed;
  t.last_touch_team = team_of(m.last_touch_team);
  t.last_touch_id = t.last_touch_team == Team::Unknown ? -1 : m.last_touch_id;
  return t;
}

}  // namespace tiki::gc
