#include "tiki/sim/truth.hpp"

#include "tiki/common/seq.hpp"

namespace tiki::sim {

namespace {
tiki_msg_TeamColor color(Team t) { return t == Team::Blue ? tiki_msg_TEAM_BLUE : tiki_msg_TEAM_YELLOW; }
tiki_msg_TeamColor color(const World::Touch& t) {
  return t.id < 0 ? tiki_msg_TEAM_UNKNOWN : color(t.team);
}
std::uint8_t id_of(const World::Touch& t) { return static_cast<std::uint8_t>(t.id < 0 ? 0 : t.id); }
}  // namespace

dds::Sample<tiki_msg_SimTruth> ground_truth(const World& world, double t_host) {
  dds::Sample<tiki_msg_SimTruth> s(&tiki_msg_SimTruth_desc);
  s->step = world.steps();
  s->t_sim = world.time();
  s->t = t_host;
  const Ball& b = world.ball();
  s->ball = {{b.pos.x, b.pos.y}, b.z, {b.vel.x, b.vel.y}, b.vz};
  for (const Robot& r : world.robots()) {
    tiki_msg_TruthRobot t{};
    t.team = color(r.team);
    t.id = static_cast<std::uint8_t>(r.id);
    t.pos = {r.pos.x, r.pos.y};
    t.orientation = r.heading;
    t.vel = {r.vel.x, r.vel.y};
    t.angular_vel = r.angular;
    t.ball_contact = r.ball_contact;
    const RobotCommand& c = r.command;
    t.commanded_stop = c.v1 == 0 && c.v2 == 0 && c.angular == 0 && c.kick_speed == 0 && c.dribbler == 0;
    push(s->robots, t);
  }
  s->kicks = static_cast<std::uint32_t>(world.kicks());
  s->last_kick_team = color(world.last_kick());
  s->last_kick_id = id_of(world.last_kick());
  s->last_kick_speed = world.last_kick_speed();
  s->last_touch_team = color(world.last_touch());
  s->last_touch_id = id_of(world.last_touch());
  return s;
}

}  // namespace tiki::sim
