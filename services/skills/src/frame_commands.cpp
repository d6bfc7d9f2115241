#include "tiki/skills/frame_commands.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/skills/check.hpp"

namespace tiki::skills {

bool FrameCommands::set_intent(const tiki_msg_RobotIntent& intent) {
  tiki_msg_RobotIntent in = intent;  // plain struct: no sequences inside
  const Checked c = check_intent(in, field_, s_, bad_);
  if (in.robot_id >= model::kMaxRobotsPerTeam) return false;
  decider_ = str(in.decider);
  PerRobot& r = robots_[in.robot_id];
  r.intent = in;
  r.refused = c.ok ? "" : c.note;
  return c.ok;
}

tiki_msg_RobotCommand FrameCommands::safe(tiki_msg_RobotCommand c) {
  bool ok = true;
  for (double v : {c.vel_forward, c.vel_left, c.vel_angular, c.kick_speed, c.dribbler}) ok = ok && std::isfinite(v);
  ok = ok && std::hypot(c.vel_forward, c.vel_left) <= s_.robot.max_speed + 1e-9 &&
       std::fabs(c.vel_angular) <= s_.max_angular + 1e-9 && c.kick_speed >= 0 &&
       c.kick_speed <= std::min(s_.ball.max_speed, std::max(s_.robot_spec(c.robot_id).kick_flat_max,
                                                            s_.robot_spec(c.robot_id).kick_chip_max)) &&
       c.dribbler >= 0 && c.dribbler <= 1;
  if (ok) return c;
  bad_.drop("unsafe_command", "robot " + std::to_string(c.robot_id) + ": a command out of limits, stopped");
  motion_.reset(c.robot_id);
  return Motion::stop(c.robot_id, c.t_issued);
}

FrameCommands::Out FrameCommands::on_world(const tiki_msg_WorldState& world, double now) {
  Out out;
  const bool world_stale = now - world.t_capture > s_.world_timeout;
  motion_.see(world, now);
  for (const auto& r : view(world.ours)) {
    if (r.id >= model::kMaxRobotsPerTeam) continue;
    PerRobot& pr = robots_[r.id];
    const double dt = pr.last_sent > 0 ? now - pr.last_sent : 0.0;
    pr.last_sent = now;
    const Scene sc{world, r, field_, s_, now, r.id == keeper_};
    Step st;
    if (world_stale) {
      st = pr.skill.idle(tiki_msg_INTENT_STOP, "world state stale", tiki_msg_SKILL_STOPPED, now);
    } else if (!pr.intent) {
      st = pr.skill.idle(tiki_msg_INTENT_STOP, "no intent", tiki_msg_SKILL_STOPPED, now);
    } else if (!pr.refused.empty()) {
      st = pr.skill.idle(pr.intent->kind, pr.refused, tiki_msg_SKILL_REFUSED, now);
    } else if (now - pr.intent->t_issued > s_.intent_timeout) {
      st = pr.skill.idle(tiki_msg_INTENT_STOP, "intent stale", tiki_msg_SKILL_STOPPED, now);
    } else {
      st = pr.skill.step(*pr.intent, sc);
    }
    if (st.stop) motion_.reset(r.id);
    out.commands.push_back(st.stop ? Motion::stop(r.id, now)
                                   : safe(motion_.drive(r, st.drive, sc.ball(), field_, now, dt)));
    tiki_msg_SkillState ss{};
    ss.robot_id = r.id;
    ss.kind = pr.skill.kind();
    ss.phase = st.phase;
    set_str(ss.note, st.note);
    if (pr.intent) {
      set_str(ss.decider, str(pr.intent->decider));
      ss.intent_frame_id = pr.intent->frame_id;
    }
    ss.frame_id = world.frame_id;
    ss.t_capture = world.t_capture;
    ss.t_phase = pr.skill.t_phase();
    ss.t = now;
    ss.moving = !st.stop;
    if (ss.moving) {
      ss.way = {motion_.plan(r.id).way.x, motion_.plan(r.id).way.y};
      ss.goal = {st.drive.target.x, st.drive.target.y};
    }
    out.states.push_back(ss);
  }
  for (auto& c : out.commands) {
    c.frame_id = world.frame_id;
    c.t_capture = world.t_capture;
    c.set_size = static_cast<std::uint8_t>(out.commands.size());
  }
  return out;
}

}  // namespace tiki::skills
