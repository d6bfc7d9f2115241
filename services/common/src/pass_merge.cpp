#include "tiki/common/pass_merge.hpp"

#include <algorithm>

#include "tiki/common/seq.hpp"

namespace tiki {

void PassMapMerger::add(const tiki_msg_PassMap& m) {
  if (m.frame_id < frame_) return;
  if (m.frame_id > frame_) {
    frame_ = m.frame_id;
    shards_.clear();
  }
  Shard s{m, {}};
  s.map.feasible = {};  // the sequence's buffer belongs to the sample
  const auto f = view(m.feasible);
  s.feasible.assign(f.begin(), f.end());
  shards_[m.shard] = std::move(s);
}

std::optional<PassMapMerger::Merged> PassMapMerger::merged() const {
  if (shards_.empty()) return std::nullopt;
  Merged out;
  out.frame_id = frame_;
  for (const auto& [_, s] : shards_) {
    const tiki_msg_PassMap& m = s.map;
    out.shards++;
    out.shard_count = m.shard_count;
    if (m.has_best_flat && (!out.best_flat || m.best_flat.score > out.best_flat->score)) {
      out.best_flat = m.best_flat;
    }
    if (m.has_best_chip && (!out.best_chip || m.best_chip.score > out.best_chip->score)) {
      out.best_chip = m.best_chip;
    }
    out.feasible.insert(out.feasible.end(), s.feasible.begin(), s.feasible.end());
  }
  std::stable_sort(out.feasible.begin(), out.feasible.end(),
                   [](const auto& a, const auto& b) { return a.score > b.score; });
  if (out.feasible.size() > kMaxFeasible) out.feasible.resize(kMaxFeasible);
  return out;
}

}  // namespace tiki
