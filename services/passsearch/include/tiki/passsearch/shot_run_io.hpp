// Between the topics and gpu_search for the paper's two other searches: the shot search's rays and
// the running zones of shard K of N (shot/map: a contiguous block of the rays; run/map: the zones
// whose index % N == K), their inputs from the pass search's, and their maps.
#pragma once

#include <array>
#include <vector>

#include "tiki/gpu_search/running_points.hpp"
#include "tiki/gpu_search/shot_search.hpp"
#include "tiki/gpu_search/zones.hpp"
#include "tiki/passsearch/search_io.hpp"

namespace tiki::passsearch {

using ShotMapSample = dds::Sample<tiki_msg_ShotMap>;
using RunMapSample = dds::Sample<tiki_msg_RunMap>;

struct RayBlock {
  int first = 0;
  int count = 0;  // 0: this shard has no ray (more shards than rays)
};

// Shard K of N's rays of the mouth's `rays`: a contiguous block; the blocks tile the mouth.
RayBlock shard_rays(int rays, Shard shard);

// The zones (indices into zones_for's four) that shard K of N searches: index % N == K.
std::vector<int> shard_zones(Shard shard);

// The shot from the ball against their robots, as the pass search sees them (its origin, field,
// ball and their robots); the kick speed, rays and block are the caller's.
void make_shot_input(const gpu_search::PassSearchInput& pass, gpu_search::ShotInput& shot);

// The running points around the ball of the pass search, over the given zones.
void make_run_input(const gpu_search::PassSearchInput& pass, const std::vector<model::RectT<double>>& zones,
                    gpu_search::RunInput& run);

// The grid step for these zones: `step`, or coarser (by 10% at a time) until every zone fits in
// max_cells points (run/map's limit per zone).
double run_step_for(const std::vector<model::RectT<double>>& zones, double step,
                    std::size_t max_cells = tiki_msg_MAX_RUN_CELLS);

// shot/map of one shard: r holds the block's margins (in.ray_first on).
ShotMapSample to_shot_map(const gpu_search::ShotResult& r, const gpu_search::ShotInput& in,
                          const tiki_msg_WorldState& world, Shard shard, const std::string& backend,
                          double compute_s);

// run/map of one shard: zones[i] is the zone index[i] over areas[i], searched at `step`.
RunMapSample to_run_map(const std::vector<gpu_search::RunZone>& zones, const std::vector<int>& index,
                        const std::vector<model::RectT<double>>& areas, double step,
                        const tiki_msg_WorldState& world, Shard shard, const std::string& backend,
                        double compute_s);

}  // namespace tiki::passsearch
