// tiki-passsearch: world/state -> pass/map, shot/map and run/map for this shard's share of the
// paper's three searches (the kick directions, the rays across their goal mouth, the running
// zones), always on the newest state (gpu_search/: CUDA where built and present, else the CPU).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/passsearch/search_io.hpp"
#include "tiki/passsearch/shot_run_io.hpp"

int main(int argc, char** argv) {
  namespace gs = tiki::gpu_search;
  tiki::Config cfg("passsearch", "finds the passes a teammate wins, the open shot and the running points, "
                                 "for every world state");
  gs::Grid grid;            // the whole search's; this shard takes its share of the directions
  gs::PassSearchInput in;   // what every search is given: the grid, the margin, the weights, ...
  auto& shard = cfg.add("shard", "0/1", "K/N",
                        "this process's share out of N: directions and rays in blocks, zones with index % N == K");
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
  gs::ShotInput shot;       // the shot search from the ball (shot/map)
  shot.kick_speed = gs::kShotKickSpeed;
  cfg.bind("shot_rays", shot.rays, "-", "rays across their goal mouth, all shards together (at most 64)", true);
  cfg.bind("shot_speed", shot.kick_speed, "m/s",
           "the shot's flat kick speed judged (at most what the skills kick: the rule's 6.5 less their margin)", true);
  gs::RunInput run;         // the off-the-ball running points (run/map)
  cfg.bind("run_step", run.step, "m",
           "running grid step (the paper's 0.1; coarser where a zone would pass 4096 points)", true);
  cfg.bind("run_ball_distance", run.preferred_ball_distance, "m", "preferred distance of a runner to the ball", true);
  cfg.bind("run_pass_speed", run.pass_speed, "m/s", "speed of the pass judged for the danger criterion", true);
  auto& rw = run.weights;
  cfg.bind("run_w_goal_distance", rw.goal_distance, "-", "running: weight of the distance to their goal", true);
  cfg.bind("run_w_ball_distance", rw.ball_distance, "-", "running: weight of the distance to the ball", true);
  cfg.bind("run_w_shot_angle", rw.shot_angle, "-", "running: weight of the open angle to their goal", true);
  cfg.bind("run_w_guard_time", rw.guard_time, "1/s", "running: weight of their guards' time to P and Q", true);
  cfg.bind("run_w_pass_danger", rw.pass_danger, "-", "running: penalty where an opponent takes the pass first", true);
  gs::ZoneLayout layout;    // the four zones (gpu_search/zones.hpp), published in run/map
  cfg.bind("zone_ahead", layout.ahead, "m", "zones I and II start this far ahead of the ball", true);
  cfg.bind("zone_near_depth", layout.near_depth, "m", "depth of zones I and II (the near row)", true);
  cfg.bind("zone_far_depth", layout.far_depth, "m", "depth of zones III and IV (before their defense area)", true);
  cfg.bind("zone_min_depth", layout.min_depth, "m", "least depth of a row with the ball deep in their half", true);
  cfg.bind("zone_margin", layout.margin, "m", "zones keep this far from the touch lines and defense areas", true);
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
    tiki::dds::Writer<tiki_msg_ShotMap> shot_out(p, tiki::topics::shot_map);
    tiki::dds::Writer<tiki_msg_RunMap> run_out(p, tiki::topics::run_map);
    const std::vector<int> my_zones = tiki::passsearch::shard_zones(sh);
    std::vector<gs::RunZone> run_result;
    std::vector<tiki::model::RectT<double>> areas;
    double coarsened_to = 0;  // the last step the zones forced (logged once per change)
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
      for (auto& ws : samples) {
        if (ws.valid()) newest = &ws;
      }
      if (newest == nullptr || !tiki::passsearch::make_input(**newest, our_goalie, their_goalie, in)) return;
      gs::Grid g = grid;
      g.directions = std::max(1, g.directions);
      g.speeds = std::max(1, g.speeds);
      g.speed_max = std::min(g.speed_max, phys.ball.max_speed);
      g.chip_elevation = phys.ours.chip_elevation;
      in.grid = tiki::passsearch::shard_grid(g, sh);
      in.want_cells = false;  // pass/map carries the feasible candidates and the bests only
      const tiki_msg_WorldState& state = **newest;
      const std::string frame = "frame " + std::to_string(state.frame_id) + ": ";
      // One search on the backend; false when it could not run (the frame's maps are dropped).
      const auto guarded = [&](const auto& search) {
        try {
          search();
          return true;
        } catch (const std::invalid_argument& e) {
          // A state (or a live parameter) no search can take: a NaN, more than kMaxRobotsPerTeam robots a team.
          bad_state.drop("unsearchable", frame + e.what());
        } catch (const std::exception& e) {
          // A GPU that fails mid-match (device lost, driver reset): drop this frame, go on on the CPU.
          spdlog::error("search failed on {} ({} so far): {}", backend->name(), ++failures, e.what());
          if (backend->name().rfind("cpu", 0) != 0) {
            backend = gs::make_backend(gs::Preference::cpu, threads());
            spdlog::warn("going on with the {} backend", backend->name());
          }
        }
        return false;
      };
      if (!guarded([&] { backend->search(in, result); })) return;
      out.write(*tiki::passsearch::to_pass_map(result, state, sh, backend->name()));

      // The shot from the ball: this shard's block of the rays.
      gs::ShotInput s = shot;
      tiki::passsearch::make_shot_input(in, s);
      s.rays = std::clamp(s.rays, 1, static_cast<int>(tiki_msg_MAX_SHOT_RAYS));
      s.kick_speed = std::min(s.kick_speed, phys.ball.max_speed);
      const auto block = tiki::passsearch::shard_rays(s.rays, sh);
      s.ray_first = block.first;
      s.ray_count = block.count;
      gs::ShotResult shot_result;
      double t0 = tiki::steady_s();
      if (block.count > 0 && !guarded([&] { shot_result = backend->shot_search(s); })) return;
      shot_out.write(*tiki::passsearch::to_shot_map(shot_result, s, state, sh, backend->name(), tiki::steady_s() - t0));

      // The running points of this shard's zones around the ball.
      const auto all = gs::zones_for(in.origin, in.field, layout);
      areas.clear();
      for (int z : my_zones) areas.push_back(all[static_cast<std::size_t>(z)]);
      gs::RunInput r = run;
      tiki::passsearch::make_run_input(in, areas, r);
      r.step = tiki::passsearch::run_step_for(areas, run.step);
      if (r.step != run.step && r.step != coarsened_to) {
        spdlog::warn("running grid coarsened from {} m to {:.3f} m: a zone would pass {} points", run.step, r.step,
                     tiki_msg_MAX_RUN_CELLS);
      }
      coarsened_to = r.step;
      run_result.clear();
      t0 = tiki::steady_s();
      if (!areas.empty() && !guarded([&] { run_result = backend->running_points(r); })) return;
      run_out.write(*tiki::passsearch::to_run_map(run_result, my_zones, areas, r.step, state, sh, backend->name(),
                                                 tiki::steady_s() - t0));
      svc.cycle_done(tiki::now_s() - state.t_capture);
    });
    svc.run();
  });
}
