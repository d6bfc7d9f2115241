// tiki-skills: decision/intent + world/state -> control/command for every robot, as soon as each
// world state arrives (with the newest intents), stamped with that state's frame.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/skills/frame_commands.hpp"

int main(int argc, char** argv) {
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
    tiki::skills::FrameCommands frame(motion);
    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RobotIntent> intents(p, tiki::topics::decision_intent);
    tiki::dds::Writer<tiki_msg_RobotCommand> out(p, tiki::topics::control_command);

    svc.loop().on_data(intents, [&](auto& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        const std::string before = frame.decider();
        if (frame.set_intent(*s) && frame.decider() != before) {
          spdlog::info("following decider {}", frame.decider());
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
      for (const auto& c : frame.on_world(**newest, now)) out.write(c);
      svc.cycle_done(now - (*newest)->t_capture);
    });
    svc.run();
  });
}
