// Merging pass/map shards: N pass-search processes each answer a share of the directions for the
// same world state; a reader keeps the newest frame's shards and merges what it has. A missing
// shard only removes its share.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "tiki/common/dds.hpp"

namespace tiki {

class PassMapMerger {
 public:
  // As many feasible passes as one shard's map holds (pass.idl's MAX_FEASIBLE).
  static constexpr std::size_t kMaxFeasible = tiki_msg_MAX_FEASIBLE;

  // Takes one shard's map; shards of older frames than the newest seen are dropped.
  void add(const tiki_msg_PassMap& m);

  struct Merged {
    std::uint64_t frame_id = 0;
    std::uint16_t shards = 0;       // how many answered ...
    std::uint16_t shard_count = 0;  // ... of how many
    std::optional<tiki_msg_PassCandidate> best_flat, best_chip;
    // Every answering shard's feasible passes, best score first (ties in shard order), at most
    // kMaxFeasible: the whole search's best ones that the shards sent.
    std::vector<tiki_msg_PassCandidate> feasible;
  };
  // The newest frame's merge (nothing before the first map).
  std::optional<Merged> merged() const;

 private:
  struct Shard {
    tiki_msg_PassMap map;  // plain fields only: the sample's sequence is not kept ...
    std::vector<tiki_msg_PassCandidate> feasible;  // ... its elements are, here
  };
  std::uint64_t frame_ = 0;
  std::map<std::uint16_t, Shard> shards_;
};

}  // namespace tiki
