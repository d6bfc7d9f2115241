// tiki-skills: decision/intent + world/state -> control/command for every robot, once per world state.
#include <spdlog/spdlog.h>

#include <array>

#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/service.hpp"
#include "tiki/skills/motion.hpp"

int main(int argc, char** argv) {
  constexpr int kRobots = tiki::model::kMaxRobotsPerTeam;
  tiki::Config cfg("skills", "turns every robot's intent into velocity commands");
  tiki::skills::Motion motion;
  auto& lim = motion.limits();
  cfg.bind("max_angular", lim.max_angular, "rad/s", "turn rate limit", true);
  cfg.bind("intent_timeout", lim.intent_timeout, "s",
           "an intent older than this is not followed: the robot stops");
  auto& physics = tiki::add_physics_param(cfg);
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    const tiki::Physics phys = tiki::load_physics(physics());
    lim.robot = phys.ours;
    lim.ball = phys.ball;
    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RobotIntent> intents(p, tiki::topics::decision_intent);
    tiki::dds::Writer<tiki_msg_RobotCommand> out(p, tiki::topics::control_command);

    std::array<std::optional<tiki_msg_RobotIntent>, kRobots> intent{};
    std::array<double, kRobots> last_sent{};
    std::string owner;
    svc.loop().on_data(intents, [&](auto& samples) {
      for (auto& s : samples) {
        if (!s.valid() || s->robot_id >= kRobots) continue;
        intent[s->robot_id] = *s;  // plain struct: no sequences inside
        if (tiki::str(s->decider) != owner) {
          owner = tiki::str(s->decider);
          spdlog::info("following decider {}", owner);
        }
      }
    });
    svc.loop().on_data(world, [&](auto& samples) {
      const tiki::dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      const double now = tiki::now_s();
      for (const auto& r : tiki::view((*newest)->ours)) {
        if (r.id >= kRobots) continue;
        const double dt = last_sent[r.id] > 0 ? now - last_sent[r.id] : 0.0;
        last_sent[r.id] = now;
        out.write(intent[r.id] ? motion.command(r, *intent[r.id], (*newest)->ball, now, dt)
                               : tiki::skills::Motion::stop(r.id, now));
      }
      svc.cycle_done(now - (*newest)->t_capture);
    });
    svc.run();
  });
}
