// tiki-decision: world/state (+ game/referee, pass/map) -> decision/intent per robot, written with
// exclusive ownership: a standby started with a lower --strength takes over when this one dies.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/pass_merge.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/service.hpp"
#include "tiki/decision/simple_play.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("decision", "decides what every robot of ours does (a decider)");
  auto& strength = cfg.add("strength", 10, "-",
                           "ownership strength: the strongest live decider owns the robots");
  tiki::decision::Settings s;
  cfg.bind("play_without_referee", s.play_without_referee, "-",
           "before any referee packet: play (true) or keep the robots halted (false)");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Reader<tiki_msg_FieldGeometry> geometry(p, tiki::topics::vision_geometry);
    tiki::dds::Reader<tiki_msg_PassMap> passes(p, tiki::topics::pass_map);
    tiki::dds::WriterOptions wo;
    wo.ownership_strength = strength();
    tiki::dds::Writer<tiki_msg_RobotIntent> out(p, tiki::topics::decision_intent, wo);

    s.name = svc.instance();
    std::optional<tiki::dds::Sample<tiki_msg_RefereeState>> ref;
    spdlog::info("deciding with strength {}{}", strength(),
                 s.play_without_referee ? "; plays until a referee speaks" : "; halted until a referee speaks");
    svc.loop().on_data(referee, [&](auto& samples) {
      for (auto& r : samples) {
        if (r.valid()) ref = std::move(r);
      }
    });
    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (g.valid() && g->field_length > 0) s.field = tiki::field_from(*g);
      }
    });
    tiki::PassMapMerger pass_maps;  // the shards of the newest state's pass search
    svc.loop().on_data(passes, [&](auto& samples) {
      for (auto& m : samples) {
        if (m.valid()) pass_maps.add(*m);
      }
    });
    svc.loop().on_data(world, [&](auto& samples) {
      const tiki::dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      const auto merged = pass_maps.merged();
      const tiki_msg_PassCandidate* best =
          merged && merged->best_flat ? &*merged->best_flat
          : merged && merged->best_chip ? &*merged->best_chip
                                        : nullptr;
      for (const auto& in : tiki::decision::decide(**newest, ref ? ref->get() : nullptr, best, s,
                                                             tiki::now_s())) out.write(in);
      svc.cycle_done(tiki::now_s() - (*newest)->t_capture);
    });
    svc.run();
  });
}
