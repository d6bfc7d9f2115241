// Between the topics and gpu_search: a world state (our frame) becomes a pass-search input for this
// shard's share of the directions, and the result becomes a pass/map.
#pragma once

#include <cstdint>
#include <string>

#include "tiki/common/dds.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::passsearch {

using PassMapSample = dds::Sample<tiki_msg_PassMap>;

struct Shard {
  std::uint16_t index = 0;  // this process's share ...
  std::uint16_t count = 1;  // ... out of this many
};

// Parses "K/N" (0 <= K < N <= 64); false when malformed.
bool parse_shard(const std::string& text, Shard& shard);

// The directions of shard K of N: a contiguous share of the full circle's `directions`.
gpu_search::Grid shard_grid(gpu_search::Grid full, Shard shard);

// The search from the ball, the passer being our robot nearest to it; goalies (-1: unknown) may
// receive inside the defense areas. Nothing to search (no ball, no robot of ours): false.
bool make_input(const tiki_msg_WorldState& world, int our_goalie, int their_goalie,
                gpu_search::PassSearchInput& in);

// The pass/map of one shard: the bests and the max_feasible best feasible candidates.
PassMapSample to_pass_map(const gpu_search::PassSearchResult& r, const tiki_msg_WorldState& world,
                          Shard shard, const std::string& backend, std::size_t max_feasible = tiki_msg_MAX_FEASIBLE);

}  // namespace tiki::passsearch
