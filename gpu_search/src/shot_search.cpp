// The shot search on the host: the items of gpu/shot_run_steps.hpp in a loop, and the widest safe
// run (shared with the CUDA backend).
#include "tiki/gpu_search/shot_search.hpp"

#include <algorithm>
#include <cmath>

#include "common.hpp"
#include "gpu/shot_run_host.hpp"

namespace tiki::gpu_search {
namespace detail {

void to_opponents(const std::vector<RobotState>& theirs, std::vector<shot_run::Opponent>& out) {
  out.clear();
  for (const RobotState& r : theirs) out.push_back({r.pos, r.vel, r.keeper});
}

void make_shot_scene(const ShotInput& in, HostShot& hs) {
  check_input(in);
  to_opponents(in.theirs, hs.opps);
  shot_run::ShotScene& sc = hs.scene;
  sc.origin = in.origin;
  sc.kick_speed = in.kick_speed;
  sc.ball = in.ball;
  sc.their = in.their_params;
  sc.field = in.field;
  sc.rays = std::max(1, in.rays);
  sc.first = in.ray_first;
  sc.count = in.ray_count < 0 ? sc.rays - sc.first : in.ray_count;
  sc.opps = hs.opps.data();
  sc.n_opps = static_cast<int>(hs.opps.size());
}

ShotResult finish_shot(const ShotInput& in, const shot_run::ShotScene& sc, const double* margins) {
  ShotResult out;
  const int n = sc.count;
  out.ray_margin.assign(margins, margins + n);
  for (int i = 0; i < n; ++i) {
    if (margins[i] > out.latest_margin) {
      out.latest_margin = margins[i];
      out.latest_target = shot_run::shot_target(sc, sc.first + i);
    }
  }
  // The widest run of safe rays; its middle is the target.
  int best_from = -1, best_len = 0;
  for (int i = 0; i < n;) {
    if (margins[i] <= in.margin_threshold) {
      ++i;
      continue;
    }
    int j = i;
    while (j < n && margins[j] > in.margin_threshold) ++j;
    if (j - i > best_len) best_len = j - i, best_from = i;
    i = j;
  }
  if (best_from < 0) return out;
  out.found = true;
  const Vec2 a = shot_run::shot_target(sc, sc.first + best_from) - in.origin;
  const Vec2 b = shot_run::shot_target(sc, sc.first + best_from + best_len - 1) - in.origin;
  out.open_angle = std::abs(std::remainder(b.angle() - a.angle(), 2 * M_PI));
  const int mid = best_from + best_len / 2;
  out.target = shot_run::shot_target(sc, sc.first + mid);
  out.margin = margins[mid];
  return out;
}

}  // namespace detail

ShotResult shot_from_rays(const ShotInput& in, const std::vector<double>& ray_margin) {
  if (ray_margin.empty()) return {};
  ShotInput whole = in;
  whole.rays = static_cast<int>(ray_margin.size());
  whole.ray_first = 0;
  whole.ray_count = -1;
  whole.theirs.clear();  // the margins already hold what the opponents do
  detail::HostShot hs;
  detail::make_shot_scene(whole, hs);
  return detail::finish_shot(whole, hs.scene, ray_margin.data());
}

ShotResult shot_search(const ShotInput& in) {
  detail::HostShot hs;
  detail::make_shot_scene(in, hs);
  std::vector<double> margins(static_cast<std::size_t>(hs.scene.count));
  for (int i = 0; i < hs.scene.count; ++i) margins[static_cast<std::size_t>(i)] = shot_run::shot_ray_item(hs.scene, i);
  return detail::finish_shot(in, hs.scene, margins.data());
}

}  // namespace tiki::gpu_search
