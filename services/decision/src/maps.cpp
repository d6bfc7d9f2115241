#include "tiki/decision/maps.hpp"

#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::decision {

namespace {

bool finite(model::Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

bool ShotMapMerger::add(const tiki_msg_ShotMap& m) {
  const auto rays = view(m.ray_margin);
  if (m.shard_count == 0 || m.shard >= m.shard_count || m.rays == 0 || m.rays > tiki_msg_MAX_SHOT_RAYS ||
      m.ray_first + rays.size() > m.rays || !finite(vec(m.origin)) || !std::isfinite(m.kick_speed)) {
    return false;
  }
  for (double r : rays) {
    if (std::isnan(r)) return false;
  }
  if (m.frame_id < frame_) return true;  // late: a newer frame is in
  if (m.frame_id > frame_) {
    frame_ = m.frame_id;
    shards_.clear();
  }
  shards_[m.shard] = {m.shard_count, m.rays, m.ray_first, vec(m.origin), m.kick_speed,
                      std::vector<double>(rays.begin(), rays.end())};
  return true;
}

std::optional<ShotRays> ShotMapMerger::merged() const {
  if (shards_.empty()) return std::nullopt;
  ShotRays out;
  out.frame_id = frame_;
  const Shard& head = shards_.begin()->second;
  out.origin = head.origin;
  out.kick_speed = head.kick_speed;
  out.shard_count = head.count;
  out.margin.assign(head.rays, kUnsafeRay);
  for (const auto& [_, s] : shards_) {
    if (s.rays != head.rays) continue;  // shards that disagree on the layout: the first one wins
    ++out.shards;
    for (std::size_t i = 0; i < s.margin.size(); ++i) out.margin[s.first + i] = s.margin[i];
  }
  return out;
}

std::optional<double> ZoneGrid::score_at(model::Vec2 p) const {
  if (!area.grown(0.5 * step).contains(p) || nx <= 0 || ny <= 0 || step <= 0) return std::nullopt;
  const int ix = std::clamp(static_cast<int>(std::lround((p.x - area.min.x) / step)), 0, nx - 1);
  const int iy = std::clamp(static_cast<int>(std::lround((p.y - area.min.y) / step)), 0, ny - 1);
  const std::size_t k = static_cast<std::size_t>(iy) * nx + ix;
  if (k >= scores.size()) return std::nullopt;
  return scores[k];
}

std::optional<std::pair<model::Vec2, double>> ZoneGrid::best_clear_of(model::Vec2 q, double clear) const {
  std::optional<std::pair<model::Vec2, double>> out;
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * nx + ix;
      if (k >= scores.size()) return out;
      const model::Vec2 p = area.min + model::Vec2{ix * step, iy * step};
      if (model::distance(p, q) >= clear && (!out || scores[k] > out->second)) out = {{p, scores[k]}};
    }
  }
  return out;
}

bool RunMapMerger::add(const tiki_msg_RunMap& m) {
  if (m.shard_count == 0 || m.shard >= m.shard_count || !finite(vec(m.ball))) return false;
  std::vector<ZoneGrid> zones;
  for (const auto& z : view(m.zones)) {
    const auto sc = view(z.scores);
    const model::RectT<double> area{vec(z.area.min), vec(z.area.max)};
    if (z.index >= kZones || !finite(area.min) || !finite(area.max) || !finite(vec(z.best)) ||
        !std::isfinite(z.best_score) || !(z.step > 0) ||
        static_cast<std::size_t>(z.nx) * z.ny != sc.size()) {
      return false;
    }
    zones.push_back({z.index, area, z.nx, z.ny, z.step, vec(z.best), z.best_score,
                     std::vector<float>(sc.begin(), sc.end())});
  }
  if (m.frame_id < frame_) return true;
  if (m.frame_id > frame_) {
    frame_ = m.frame_id;
    shards_.clear();
    heads_.clear();
  }
  shards_[m.shard] = std::move(zones);
  heads_[m.shard] = {m.shard_count, vec(m.ball)};
  return true;
}

std::optional<RunGrid> RunMapMerger::merged() const {
  if (shards_.empty()) return std::nullopt;
  RunGrid out;
  out.frame_id = frame_;
  out.shard_count = heads_.begin()->second.first;
  out.ball = heads_.begin()->second.second;
  for (const auto& [_, zones] : shards_) {
    ++out.shards;
    for (const auto& z : zones) out.zones[z.index] = z;
  }
  return out;
}

}  // namespace tiki::decision
