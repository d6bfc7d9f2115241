#include "tiki/decision/service.hpp"

#include <spdlog/spdlog.h>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/pass_merge.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"

namespace tiki::decision {

int run_decider(int argc, char** argv, const char* name, const char* what, const MakeDecider& make) {
  return run_decider(argc, argv, name, what, [&](Config&) { return make; });
}

int run_decider(int argc, char** argv, const char* name, const char* what,
                const std::function<MakeDecider(Config&)>& declare) {
  Config cfg(name, what);
  auto& strength = cfg.add("strength", 10, "-",
                           "ownership strength: the strongest live decider owns the robots");
  Settings s;
  cfg.bind("play_without_referee", s.play_without_referee, "-",
           "before any referee packet: play (true) or keep the robots halted (false)");
  const MakeDecider make = declare(cfg);
  return run_service(cfg, argc, argv, [&](Service& svc) {
    auto& p = svc.participant();
    dds::Reader<tiki_msg_WorldState> world(p, topics::world_state);
    dds::Reader<tiki_msg_RefereeState> referee(p, topics::game_referee);
    dds::Reader<tiki_msg_FieldGeometry> geometry(p, topics::vision_geometry);
    dds::Reader<tiki_msg_PassMap> passes(p, topics::pass_map);
    dds::Reader<tiki_msg_ShotMap> shots(p, topics::shot_map);
    dds::Reader<tiki_msg_RunMap> runs(p, topics::run_map);
    dds::WriterOptions wo;
    wo.ownership_strength = strength();
    dds::Writer<tiki_msg_RobotIntent> out(p, topics::decision_intent, wo);
    dds::Writer<tiki_msg_DecisionDebug> debug_out(p, topics::decision_debug);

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
    // The searches' shards of the newest state: merged when a world state comes, never waited for.
    PassMapMerger pass_maps;
    ShotMapMerger shot_maps;
    RunMapMerger run_maps;
    BadInput bad_maps("decision maps");
    svc.loop().on_data(passes, [&](auto& samples) {
      for (auto& m : samples) {
        if (m.valid()) pass_maps.add(*m);
      }
    });
    svc.loop().on_data(shots, [&](auto& samples) {
      for (auto& m : samples) {
        if (m.valid() && !shot_maps.add(*m)) bad_maps.drop("shot/map", "frame " + std::to_string(m->frame_id));
      }
    });
    svc.loop().on_data(runs, [&](auto& samples) {
      for (auto& m : samples) {
        if (m.valid() && !run_maps.add(*m)) bad_maps.drop("run/map", "frame " + std::to_string(m->frame_id));
      }
    });
    dds::Sample<tiki_msg_DecisionDebug> dbg(&tiki_msg_DecisionDebug_desc);
    Phase phase = Phase::Halted;
    svc.loop().on_data(world, [&](auto& samples) {
      const dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      const auto pm = pass_maps.merged();
      const auto sm = shot_maps.merged();
      const auto rm = run_maps.merged();
      const Maps maps{pm ? &*pm : nullptr, sm ? &*sm : nullptr, rm ? &*rm : nullptr};
      for (const auto& in : decider.decide(**newest, ref ? ref->get() : nullptr, maps, now_s())) {
        out.write(in);
      }
      to_msg(decider.debug(), s.name, **newest, now_s(), *dbg);
      debug_out.write(*dbg);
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
