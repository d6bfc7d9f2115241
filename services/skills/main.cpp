// tiki-skills: decision/intent + world/state -> control/command for every robot, once per world state.
#include <spdlog/spdlog.h>

#include <array>

#include "tiki/common/clock.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/service.hpp"
#include "tiki/skills/motion.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("skills", "turns every robot's intent into velocity commands");
  tiki::skills::Limits lim;
  auto& max_speed = cfg.add("max_speed", lim.max_speed, "m/s", "robot speed limit", true);
  auto& max_accel = cfg.add("max_accel", lim.max_accel, "m/s^2", "acceleration limit", true);
  auto& max_brake = cfg.add("max_brake", lim.max_brake, "m/s^2", "braking deceleration", true);
  auto& max_angular = cfg.add("max_angular", lim.max_angular, "rad/s", "turn rate limit", true);
  auto& intent_timeout = cfg.add("intent_timeout", lim.intent_timeout, "s",
                                 "an intent older than this is not followed: the robot stops");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    lim.max_speed = max_speed();
    lim.max_accel = max_accel();
    lim.max_brake = max_brake();
    lim.max_angular = max_angular();
    lim.intent_timeout = intent_timeout();
    tiki::skills::Motion motion(lim);
    for (const char* key : {"max_speed", "max_accel", "max_brake", "max_angular"}) {
      cfg.on_change(key, [&] {
        motion.limits().max_speed = max_speed();
        motion.limits().max_accel = max_accel();
        motion.limits().max_brake = max_brake();
        motion.limits().max_angular = max_angular();
      });
    }
    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RobotIntent> intents(p, tiki::topics::decision_intent);
    tiki::dds::Writer<tiki_msg_RobotCommand> out(p, tiki::topics::control_command);

    std::array<std::optional<tiki_msg_RobotIntent>, 16> intent{};
    std::array<double, 16> last_sent{};
    std::string owner;
    svc.loop().on_data(intents, [&](auto& samples) {
      for (auto& s : samples) {
        if (!s.valid() || s->robot_id >= 16) continue;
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
        if (r.id >= 16) continue;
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
