// Roles by an optimal assignment: every robot's arrival time at every role's point, the least
// total time wins (Hungarian method); the robot that held a role last frame gets role_hysteresis
// off its cost there, so that two nearly equal robots do not swap from frame to frame.
#include <cmath>
#include <limits>

#include "paper.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::decision::paper {

Ctx::Ctx(const Frame& f_, const Tactics& t_, const Physics& ph_, PaperPlay::State& st_)
    : f(f_), t(t_), ph(ph_), st(st_), ball(f_.ball()), ball_vel(vec(f_.world.ball.vel)),
      ball_speed(ball_vel.norm()) {}

const Robot* Ctx::player(int id) const {
  for (const auto* r : f.players) {
    if (r->id == id && r != f.keeper) return r;
  }
  return nullptr;
}

std::vector<int> hungarian(const std::vector<double>& cost, int n) {
  // Potentials u (rows), v (columns); p[j]: the row matched to column j (1-based, 0: none).
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> out(n, -1);
  for (int j = 1; j <= n; ++j) {
    if (p[j] > 0) out[p[j] - 1] = j - 1;
  }
  return out;
}

double arrival(const Ctx& c, const Robot& r, Vec2 p) {
  return model::time_to_reach(c.ph.ours, vec(r.pos), vec(r.vel), p);
}

double ball_time(const Ctx& c, const Robot& r, bool ours) {
  const model::RobotParams& params = ours ? c.ph.ours : c.ph.theirs;
  constexpr double kRolling = 0.3;  // m/s: slower is a ball at rest
  if (c.ball_speed < kRolling) return model::time_to_reach(params, vec(r.pos), vec(r.vel), c.ball);
  // A ball seen moving: it rolls at its speed (the sliding part is short and already behind).
  const auto b = model::FlatBall::from_state(c.ph.ball, c.ball, c.ball_vel, c.ball_speed);
  model::Interceptor who{params, vec(r.pos), vec(r.vel)};
  model::SbipLimitsT<double> lim;
  lim.field = c.f.s.field;
  lim.respect_field = false;  // a ball about to leave is still worth chasing
  lim.t_max = 6.0;
  const auto hit = model::sbip(b, c.ph.ball, who, lim);
  return hit.found ? hit.t : 1e3 + model::time_to_reach(params, vec(r.pos), vec(r.vel), b.stop_point());
}

std::vector<int> assign(Ctx& c, const std::vector<const Robot*>& robots, const std::vector<Slot>& slots) {
  const int m = static_cast<int>(slots.size());
  const int n = static_cast<int>(robots.size());
  if (n == 0 || m == 0) return std::vector<int>(n, -1);
  const int k = std::max(n, m);  // square: dummy rows (robots) cost nothing anywhere
  std::vector<double> cost(static_cast<std::size_t>(k) * k, 0.0);
  for (int i = 0; i < n; ++i) {
    const auto held = c.st.role_key.find(robots[i]->id);
    for (int j = 0; j < m; ++j) {
      double t = arrival(c, *robots[i], slots[j].target);
      if (held != c.st.role_key.end() && held->second == slots[j].key()) t -= c.t.role_hysteresis;
      cost[i * k + j] = t;
    }
  }
  std::vector<int> a = hungarian(cost, k);
  a.resize(n);
  for (int i = 0; i < n; ++i) {
    if (a[i] >= m) a[i] = -1;  // more robots than slots (never asked for by the play)
    if (a[i] >= 0) c.st.role_key[robots[i]->id] = slots[a[i]].key();
  }
  return a;
}

}  // namespace tiki::decision::paper
