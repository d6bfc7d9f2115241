// tiki-passsearch: world/state -> pass/map (this shard's share), always on the newest state.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/passsearch/direct_pass.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("passsearch", "finds the passes a teammate wins, for every world state");
  auto& shard = cfg.add("shard", "0/1", "K/N", "this process's share of the search out of N");
  auto& physics = cfg.add("physics", tiki::default_physics_path(), "path",
                          "the shared physics parameters (ball, robot classes)");
  auto& arrival = cfg.add("arrival_speed", 1.5, "m/s", "ball speed wanted at the receiver", true);
  auto& margin = cfg.add("min_margin", 0.2, "s", "how much earlier a teammate must be", true);
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::passsearch::Settings s;
    const tiki::Physics phys = tiki::load_physics(physics());
    s.ball_deceleration = phys.ball.acc_roll;
    s.robot_speed = phys.theirs.max_speed;
    if (!tiki::passsearch::parse_shard(shard(), s.shard, s.shard_count)) {
      throw tiki::ConfigError("--shard must be K/N with 0 <= K < N <= 64, not '" + shard() + "'");
    }
    tiki::dds::Reader<tiki_msg_WorldState> world(svc.participant(), tiki::topics::world_state);
    tiki::dds::Writer<tiki_msg_PassMap> out(svc.participant(), tiki::topics::pass_map);
    spdlog::info("shard {}/{}", s.shard, s.shard_count);
    svc.loop().on_data(world, [&](auto& samples) {
      // Behind? Only the newest state matters.
      const tiki::dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      s.arrival_speed = arrival();
      s.min_margin = margin();
      const double t0 = tiki::steady_s();
      auto map = tiki::passsearch::search(**newest, s);
      map->compute_time = tiki::steady_s() - t0;
      out.write(*map);
      svc.cycle_done(tiki::now_s() - (*newest)->t_capture);
    });
    svc.run();
  });
}
