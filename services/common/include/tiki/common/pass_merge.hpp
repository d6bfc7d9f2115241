// Merging pass/map shards: N pass-search processes each answer a share of the directions for the
// same world state; a reader keeps the newest frame's shards and merges what it has. A missing
// shard only removes its share.
#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include "tiki/common/dds.hpp"

namespace tiki {

class PassMapMerger {
 public:
  // Takes one shard's map; shards of older frames than the newest seen are dropped.
  void add(const tiki_msg_PassMap& m);

  struct Merged {
    std::uint64_t frame_id = 0;
    std::uint16_t shards = 0;       // how many answered ...
    std::uint16_t shard_count = 0;  // ... of how many
    std::optional<tiki_msg_PassCandidate> best_flat, best_chip;
  };
  // The newest frame's merge (nothing before the first map).
  std::optional<Merged> merged() const;

 private:
  std::uint64_t frame_ = 0;
  std::map<std::uint16_t, tiki_msg_PassMap> shards_;  // plain fields only: sequences are not kept
};

}  // namespace tiki
