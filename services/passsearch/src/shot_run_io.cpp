#include "tiki/passsearch/shot_run_io.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::passsearch {

RayBlock shard_rays(int rays, Shard s) {
  const int first = rays * s.index / s.count;
  const int last = rays * (s.index + 1) / s.count;
  return {first, last - first};
}

std::vector<int> shard_zones(Shard s) {
  std::vector<int> out;
  for (int z = 0; z < gpu_search::kZones; ++z)
    if (z % s.count == s.index) out.push_back(z);
  return out;
}

void make_shot_input(const gpu_search::PassSearchInput& p, gpu_search::ShotInput& s) {
  s.origin = p.origin;
  s.theirs = p.theirs;
  s.ball = p.ball;
  s.their_params = p.their_params;
  s.field = p.field;
}

void make_run_input(const gpu_search::PassSearchInput& p, const std::vector<model::RectT<double>>& zones,
                    gpu_search::RunInput& r) {
  r.ball = p.origin;
  r.theirs = p.theirs;
  r.ball_params = p.ball;
  r.their_params = p.their_params;
  r.field = p.field;
  r.zones = zones;
}

namespace {

std::size_t cells(const model::RectT<double>& z, double step) {
  const auto n = [&](double len) { return static_cast<std::size_t>(std::max(0.0, std::floor(len / step)) + 1); };
  return n(z.max.x - z.min.x) * n(z.max.y - z.min.y);
}

}  // namespace

double run_step_for(const std::vector<model::RectT<double>>& zones, double step, std::size_t max_cells) {
  if (!(step > 0) || !std::isfinite(step)) return step;  // the search refuses it, naming it
  for (int i = 0; i < 200; ++i) {
    bool fits = true;
    for (const auto& z : zones) fits = fits && cells(z, step) <= max_cells;
    if (fits) break;
    step *= 1.1;
  }
  return step;
}

ShotMapSample to_shot_map(const gpu_search::ShotResult& r, const gpu_search::ShotInput& in,
                          const tiki_msg_WorldState& w, Shard shard, const std::string& backend,
                          double compute_s) {
  ShotMapSample m(&tiki_msg_ShotMap_desc);
  m->shard = shard.index;
  m->shard_count = shard.count;
  m->frame_id = w.frame_id;
  m->t_state = w.t_state;
  m->t_capture = w.t_capture;
  m->compute_time = compute_s;
  set_str(m->backend, backend);
  m->origin = msg(in.origin);
  m->kick_speed = in.kick_speed;
  m->rays = static_cast<std::uint16_t>(std::max(1, in.rays));
  m->ray_first = static_cast<std::uint16_t>(in.ray_first);
  const std::size_t n = std::min<std::size_t>(r.ray_margin.size(), tiki_msg_MAX_SHOT_RAYS);
  for (std::size_t i = 0; i < n; ++i) push(m->ray_margin, r.ray_margin[i]);
  return m;
}

RunMapSample to_run_map(const std::vector<gpu_search::RunZone>& zones, const std::vector<int>& index,
                        const std::vector<model::RectT<double>>& areas, double step,
                        const tiki_msg_WorldState& w, Shard shard, const std::string& backend,
                        double compute_s) {
  RunMapSample m(&tiki_msg_RunMap_desc);
  m->shard = shard.index;
  m->shard_count = shard.count;
  m->frame_id = w.frame_id;
  m->t_state = w.t_state;
  m->t_capture = w.t_capture;
  m->compute_time = compute_s;
  set_str(m->backend, backend);
  m->ball = w.ball.pos;
  for (std::size_t i = 0; i < zones.size() && i < tiki_msg_MAX_RUN_ZONES; ++i) {
    const gpu_search::RunZone& z = zones[i];
    tiki_msg_RunZone out{};
    out.index = static_cast<std::uint8_t>(index[i]);
    out.area = {msg(areas[i].min), msg(areas[i].max)};
    out.nx = static_cast<std::uint16_t>(z.nx);
    out.ny = static_cast<std::uint16_t>(z.ny);
    out.step = step;
    out.best = msg(z.best);
    out.best_score = z.best_score;
    const std::size_t n = std::min<std::size_t>(z.scores.size(), tiki_msg_MAX_RUN_CELLS);
    for (std::size_t k = 0; k < n; ++k) push(out.scores, z.scores[k]);
    push(m->zones, out);  // the zone's scores now belong to the sample
  }
  return m;
}

}  // namespace tiki::passsearch
