#include "tiki/decision/service.hpp"

#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/pass_merge.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"

namespace tiki::decision {

int run_decider(int argc, char** argv, const char* name, const char* what,
                const std::function<Decider(Settings)>& make) {
  Config cfg(name, what);
  auto& strength = cfg.add("strength", 10, "-",
                           "ownership strength: the strongest live decider owns the robots");
  Settings s;
  cfg.bind("play_without_referee", s.play_without_referee, "-",
           "before any referee packet: play (true) or keep the robots halted (false)");
  return run_service(cfg, argc, argv, [&](Service& svc) {
    auto& p = svc.participant();
    dds::Reader<tiki_msg_WorldState> world(p, topics::world_state);
    dds::Reader<tiki_msg_RefereeState> referee(p, topics::game_referee);
    dds::Reader<tiki_msg_FieldGeometry> geometry(p, topics::vision_geometry);
    dds::Reader<tiki_msg_PassMap> passes(p, topics::pass_map);
    dds::WriterOptions wo;
    wo.ownership_strength = strength();
    dds::Writer<tiki_msg_RobotIntent> out(p, topics::decision_intent, wo);

    s.name = svc.instance();
    Decider decider = make(s);
    std::optional<dds::Sample<tiki_msg_RefereeState>> ref;
    spdlog::info("deciding with strength {}{}", strength(),
                 s.play_without_referee ? "; plays until a referee speaks" : "; halted until a referee speaks");
    svc.loop().on_data(referee, [&](auto& samples) {
      for (auto& r : samples) {
        if (r.valid()) ref = std::move(r);
      }
    });
    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (g.valid() && g->field_length > 0) decider.settings().field = field_from(*g);
      }
    });
    PassMapMerger pass_maps;  // the shards of the newest state's pass search
    svc.loop().on_data(passes, [&](auto& samples) {
      for (auto& m : samples) {
        if (m.valid()) pass_maps.add(*m);
      }
    });
    Phase phase = Phase::Halted;
    svc.loop().on_data(world, [&](auto& samples) {
      const dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      const auto merged = pass_maps.merged();
      const tiki_msg_PassCandidate* best = merged && merged->best_flat ? &*merged->best_flat
                                           : merged && merged->best_chip ? &*merged->best_chip
                                                                         : nullptr;
      for (const auto& in : decider.decide(**newest, ref ? ref->get() : nullptr, best, now_s())) {
        out.write(in);
      }
      if (decider.game().phase != phase) {
        phase = decider.game().phase;
        spdlog::info("{} (we may field {})", decision::name(phase), decider.game().max_robots);
      }
      svc.cycle_done(now_s() - (*newest)->t_capture);
    });
    svc.run();
  });
}

}  // namespace tiki::decision
