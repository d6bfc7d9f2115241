// tiki-skills: decision/intent + world/state (+ vision/geometry) -> control/command and
// skills/state for every robot, as soon as each world state arrives (with the newest intents),
// stamped with that state's frame.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/skills/frame_commands.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("skills", "turns every robot's intent into velocity commands");
  tiki::skills::Settings s;
  cfg.bind("max_angular", s.max_angular, "rad/s", "turn rate limit", true);
  cfg.bind("command_latency", s.command_latency, "s",
           "from sending a command to its effect on the robot: motion plans from where the robot will be then", true);
  cfg.bind("intent_timeout", s.intent_timeout, "s",
           "an intent older than this is not followed: the robot stops");
  cfg.bind("world_timeout", s.world_timeout, "s",
           "a world state captured longer ago than this stops every robot");
  cfg.bind("stop_distance", s.stop_distance, "m",
           "the rules' distance to the ball when an intent keeps off it without a radius");
  cfg.bind("defense_margin", s.defense_margin, "m",
           "kept between a robot's body and their defense area (the rules')");
  cfg.bind("kick_approach", s.kick_approach, "m", "behind the ball, where a kick lines up", true);
  cfg.bind("align_tolerance", s.align_tolerance, "rad",
           "heading error on the kick line at which the kicker arms", true);
  cfg.bind("kick_push_speed", s.kick_push_speed, "m/s",
           "speed onto the ball while the kicker is armed", true);
  cfg.bind("kick_speed_margin", s.kick_speed_margin, "m/s",
           "a kick stays this far below the rules' ball speed limit (the robot's own speed adds to it)");
  cfg.bind("dribble_speed", s.dribble_speed, "m/s", "speed with the ball at the dribbler", true);
  cfg.bind("place_clearance", s.place_clearance, "m",
           "between a placed ball and the robot's front once it backed off (the rules ask 0.05)", true);
  cfg.bind("place_backoff_speed", s.place_backoff_speed, "m/s", "backing off a placed ball", true);
  cfg.bind("plan_horizon", s.plan_horizon, "s",
           "motion rolled out and checked against every robot's predicted position", true);
  cfg.bind("plan_step", s.plan_step, "s", "between two checks of a rolled-out way", true);
  cfg.bind("robot_margin", s.robot_margin, "m", "kept between two robots' bodies on a planned way", true);
  cfg.bind("speed_margin", s.speed_margin, "s",
           "the margin between robots grows by this times their relative speed", true);
  cfg.bind("crash_margin", s.crash_margin, "m/s",
           "the closing speed on another robot at contact stays this far below the rules' crash speed", true);
  auto& physics = tiki::add_physics_param(cfg);
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    const tiki::Physics phys = tiki::load_physics(physics());
    s.robot = phys.ours;
    for (const auto& [id, spec] : phys.ours_by_id) s.robots[id] = spec;
    s.ball = phys.ball;
    tiki::skills::FrameCommands frame(s);
    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_WorldState> world(p, tiki::topics::world_state);
    tiki::dds::Reader<tiki_msg_RobotIntent> intents(p, tiki::topics::decision_intent);
    tiki::dds::Reader<tiki_msg_FieldGeometry> geometry(p, tiki::topics::vision_geometry);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Writer<tiki_msg_RobotCommand> out(p, tiki::topics::control_command);
    tiki::dds::Writer<tiki_msg_SkillState> states(p, tiki::topics::skills_state);

    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (g.valid() && g->field_length > 0) frame.set_field(tiki::field_from(*g));
      }
    });
    svc.loop().on_data(referee, [&](auto& samples) {
      for (auto& r : samples) {
        if (r.valid()) frame.set_keeper(r->ours.goalie);
      }
    });
    svc.loop().on_data(intents, [&](auto& samples) {
      for (auto& i : samples) {
        if (!i.valid()) continue;
        const std::string before = frame.decider();
        frame.set_intent(*i);  // a refused one is counted and logged there
        if (frame.decider() != before) spdlog::info("following decider {}", frame.decider());
      }
    });
    svc.loop().on_data(world, [&](auto& samples) {
      const tiki::dds::Sample<tiki_msg_WorldState>* newest = nullptr;
      for (auto& w : samples) {
        if (w.valid()) newest = &w;
      }
      if (newest == nullptr) return;
      const double now = tiki::now_s();
      const auto o = frame.on_world(**newest, now);
      for (const auto& c : o.commands) out.write(c);
      for (const auto& st : o.states) states.write(st);
      svc.cycle_done(now - (*newest)->t_capture);
    });
    svc.run();
  });
}
