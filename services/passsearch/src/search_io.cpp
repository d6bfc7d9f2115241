#include "tiki/passsearch/search_io.hpp"

#include <algorithm>
#include <charconv>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::passsearch {

bool parse_shard(const std::string& text, Shard& shard) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  unsigned a = 0, b = 0;
  auto r1 = std::from_chars(text.data(), text.data() + slash, a);
  auto r2 = std::from_chars(text.data() + slash + 1, text.data() + text.size(), b);
  if (r1.ec != std::errc() || r1.ptr != text.data() + slash || r2.ec != std::errc() ||
      r2.ptr != text.data() + text.size() || b == 0 || b > 64 || a >= b) {
    return false;
  }
  shard = {static_cast<std::uint16_t>(a), static_cast<std::uint16_t>(b)};
  return true;
}

gpu_search::Grid shard_grid(gpu_search::Grid g, Shard s) {
  const int first = g.directions * s.index / s.count;
  const int last = g.directions * (s.index + 1) / s.count;
  const double step = g.dir_span / g.directions;
  g.dir_from += step * first;
  g.dir_span = step * (last - first);
  g.directions = last - first;
  return g;
}

bool make_input(const tiki_msg_WorldState& w, int our_goalie, int their_goalie,
                gpu_search::PassSearchInput& in) {
  const auto ours = view(w.ours);
  if (ours.empty() || w.ball.confidence <= 0) return false;
  in.origin = vec(w.ball.pos);
  in.ours.clear();
  in.theirs.clear();
  double nearest = 1e9;
  for (const auto& r : ours) {
    in.ours.push_back({r.id, vec(r.pos), vec(r.vel), r.id == our_goalie});
    const double d = (vec(r.pos) - in.origin).norm();
    if (d < nearest) {
      nearest = d;
      in.passer_id = r.id;
    }
  }
  for (const auto& r : view(w.theirs)) {
    in.theirs.push_back({r.id, vec(r.pos), vec(r.vel), r.id == their_goalie});
  }
  return true;
}

namespace {

tiki_msg_PassCandidate candidate(const gpu_search::Candidate& c) {
  tiki_msg_PassCandidate p{};
  p.kind = c.kind == gpu_search::Kind::flat ? tiki_msg_KICK_FLAT : tiki_msg_KICK_CHIP;
  p.direction = c.angle;
  p.kick_speed = c.kick_speed;
  p.receiver_id = static_cast<std::uint8_t>(c.mate_id);
  p.receive_point = msg(c.point);
  p.receive_time = c.t;
  p.opponent_time = c.opp_t;
  p.margin = c.opp_t - c.t;
  p.score = c.score;
  return p;
}

}  // namespace

PassMapSample to_pass_map(const gpu_search::PassSearchResult& r, const tiki_msg_WorldState& w,
                          Shard shard, const std::string& backend, std::size_t max_feasible) {
  PassMapSample m(&tiki_msg_PassMap_desc);
  m->shard = shard.index;
  m->shard_count = shard.count;
  m->frame_id = w.frame_id;
  m->t_state = w.t_state;
  m->t_capture = w.t_capture;
  m->compute_time = r.elapsed_ms * 1e-3;
  set_str(m->backend, backend);
  m->kick_origin = w.ball.pos;
  if (r.best_flat) {
    m->has_best_flat = true;
    m->best_flat = candidate(*r.best_flat);
  }
  if (r.best_chip) {
    m->has_best_chip = true;
    m->best_chip = candidate(*r.best_chip);
  }
  // The best ones when there are more than fit.
  std::vector<const gpu_search::Candidate*> order;
  order.reserve(r.feasible.size());
  for (const auto& c : r.feasible) order.push_back(&c);
  const std::size_t n = std::min(max_feasible, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(),
                    [](const auto* a, const auto* b) { return a->score > b->score; });
  for (std::size_t i = 0; i < n; ++i) push(m->feasible, candidate(*order[i]));
  return m;
}

}  // namespace tiki::passsearch
