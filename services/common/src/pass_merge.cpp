#include "tiki/common/pass_merge.hpp"

namespace tiki {

void PassMapMerger::add(const tiki_msg_PassMap& m) {
  if (m.frame_id < frame_) return;
  if (m.frame_id > frame_) {
    frame_ = m.frame_id;
    shards_.clear();
  }
  tiki_msg_PassMap copy = m;
  copy.feasible = {};  // the sequence's buffer belongs to the sample
  shards_[m.shard] = copy;
}

std::optional<PassMapMerger::Merged> PassMapMerger::merged() const {
  if (shards_.empty()) return std::nullopt;
  Merged out;
  out.frame_id = frame_;
  for (const auto& [_, m] : shards_) {
    out.shards++;
    out.shard_count = m.shard_count;
    if (m.has_best_flat && (!out.best_flat || m.best_flat.score > out.best_flat->score)) {
      out.best_flat = m.best_flat;
    }
    if (m.has_best_chip && (!out.best_chip || m.best_chip.score > out.best_chip->score)) {
      out.best_chip = m.best_chip;
    }
  }
  return out;
}

}  // namespace tiki
