// tiki-passsearch: world/state -> pass/map for this shard's share of the kick directions, always on
// the newest state (the paper's DPPS, gpu_search/: CUDA where built and present, else the CPU).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/passsearch/search_io.hpp"

int main(int argc, char** argv) {
  namespace gs = tiki::gpu_search;
  tiki::Config cfg("passsearch", "finds the passes a teammate wins, for every world state");
  gs::Grid grid;            // the whole search's; this shard takes its share of the directions
  gs::PassSearchInput in;   // what every search is given: the grid, the margin, the weights, ...
  auto& shard = cfg.add("shard", "0/1", "K/N", "this process's share of the directions out of N");
  auto& backend_pref = cfg.add("backend", "auto", "-", "auto (CUDA when present), cpu or cuda");
  auto& threads = cfg.add("threads", 0, "-", "CPU backend threads; 0: every core");
  auto& physics = tiki::add_physics_param(cfg);
  cfg.bind("directions", grid.directions, "-", "kick directions over the full circle", true);
  cfg.bind("speeds", grid.speeds, "-", "kick speeds searched", true);
  cfg.bind("speed_min", grid.speed_min, "m/s", "slowest kick searched", true);
  cfg.bind("speed_max", grid.speed_max, "m/s",
           "fastest kick searched (never above the physics file's ball.max_speed)", true);
  cfg.bind("flat", grid.flat, "-", "search flat kicks", true);
  cfg.bind("chip", grid.chip, "-", "search chip kicks", true);
  cfg.bind("margin", in.margin_threshold, "s", "a teammate must be first by more than this", true);
  auto& w = in.weights;
  cfg.bind("w_time", w.time, "1/s", "weight of the receiving time", true);
  cfg.bind("w_shot_angle", w.shot_angle, "-", "weight of the open shot angle", true);
  cfg.bind("w_goal_distance", w.goal_distance, "-", "weight of the distance to goal", true);
  cfg.bind("w_refraction", w.refraction, "-", "weight of the refraction angle", true);
  cfg.bind("w_margin", w.margin, "1/s", "weight of the time margin", true);
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::passsearch::Shard sh;
    if (!tiki::passsearch::parse_shard(shard(), sh)) {
      throw tiki::ConfigError("--shard must be K/N with 0 <= K < N <= 64, not '" + shard() + "'");
    }
    const auto pref = backend_pref() == "cpu"    ? gs::Preference::cpu
                      : backend_pref() == "cuda" ? gs::Preference::cuda
                      : backend_pref() == "auto" ? gs::Preference::automatic
                                                 : throw tiki::ConfigError("backend: auto, cpu or cuda");
    auto backend = gs::make_backend(pref, threads());
    const tiki::Physics phys = tiki::load_physics(physics());
    in.ball = phys.ball;
    in.our_params = phys.ours;
    in.their_params = phys.theirs;
    gs::PassSearchResult result;

    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Reader<tiki_msg_FieldGeometry> geometry(p, tiki::topics::vision_geometry);
    tiki::dds::Writer<tiki_msg_PassMap> out(p, tiki::topics::pass_map);
    int our_goalie = -1, their_goalie = -1;
    int failures = 0;
    tiki::BadInput bad_state("passsearch world/state");
    spdlog::info("shard {}/{} on {}", sh.index, sh.count, backend->name());
    svc.loop().on_data(referee, [&](auto& samples) {
      for (auto& r : samples) {
        if (!r.valid()) continue;
        our_goalie = r->ours.goalie;
        their_goalie = r->theirs.goalie;
      }
    });
    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (!g.valid()) continue;
        in.field = tiki::field_from(*g);
        in.ball = phys.ball;
        tiki::apply_ball_models(in.ball, g->ball_models);
      }
    });
    svc.loop().on_data(world, [&](auto& samples) {
      // Behind? Only the newest state matters.
      const tiki::dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr || !tiki::passsearch::make_input(**newest, our_goalie, their_goalie, in)) return;
      gs::Grid g = grid;
      g.directions = std::max(1, g.directions);
      g.speeds = std::max(1, g.speeds);
      g.speed_max = std::min(g.speed_max, phys.ball.max_speed);
      g.chip_elevation = phys.ours.chip_elevation;
      in.grid = tiki::passsearch::shard_grid(g, sh);
      in.want_cells = false;  // pass/map carries the feasible candidates and the bests only
      try {
        backend->search(in, result);
      } catch (const std::invalid_argument& e) {
        // A state (or a live parameter) no search can take: a NaN, more than kMaxRobotsPerTeam robots a team.
        bad_state.drop("unsearchable", "frame " + std::to_string((*newest)->frame_id) + ": " + e.what());
        return;
      } catch (const std::exception& e) {
        // A GPU that fails mid-match (device lost, driver reset): drop this frame, go on on the CPU.
        spdlog::error("search failed on {} ({} so far): {}", backend->name(), ++failures, e.what());
        if (backend->name().rfind("cpu", 0) != 0) {
          backend = gs::make_backend(gs::Preference::cpu, threads());
          spdlog::warn("going on with the {} backend", backend->name());
        }
        return;
      }
      out.write(*tiki::passsearch::to_pass_map(result, **newest, sh, backend->name()));
      svc.cycle_done(tiki::now_s() - (*newest)->t_capture);
    });
    svc.run();
  });
}
