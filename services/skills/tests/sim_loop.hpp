// Closed loop in process: tiki-sim's World (no network) seen as world states, tiki-skills'
// FrameCommands answering each at 60 Hz, its commands applied to the simulated robots of blue
// (ours). The host clock is the simulation's (offset), so stale checks see real ages.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/sim/world.hpp"
#include "tiki/skills/frame_commands.hpp"

namespace tiki::skills::testing {

class SimLoop {
 public:
  static constexpr double kFrame = 1.0 / 60;  // s between world states
  static constexpr double kClock = 1000.0;    // s: host time at the simulation's start

  // command_latency: s (simulated) from a command to its effect on the robot; the skills are
  // told the same unless a test changes settings.command_latency.
  explicit SimLoop(double command_latency = 0.0, const model::RobotParams& robot = {})
      : world_(config(command_latency, robot)), frame_(settings) {
    settings.command_latency = command_latency;
    settings.robot = robot;  // the skills plan for the robot the simulator builds
  }
  static sim::WorldConfig config(double command_latency = 0.0, const model::RobotParams& robot = {}) {
    auto c = sim::WorldConfig::division(sim::Division::A);
    c.robots_per_team = 0;
    c.command_latency = command_latency;
    c.robot = robot;
    return c;
  }

  sim::World& world() { return world_; }
  FrameCommands& frame() { return frame_; }
  double now() const { return kClock + world_.time(); }
  const FrameCommands::Out& last() const { return last_; }

  dds::Sample<tiki_msg_WorldState> state() const {
    dds::Sample<tiki_msg_WorldState> w{&tiki_msg_WorldState_desc};
    w->frame_id = ++frames_;
    w->t_capture = w->t_state = now();
    const auto& b = world_.ball();
    w->ball.pos = {b.pos.x, b.pos.y};
    w->ball.vel = {b.vel.x, b.vel.y};
    w->ball.z = b.z;
    w->ball.visible = true;
    for (const auto& r : world_.robots()) {
      tiki_msg_RobotState s{};
      s.id = static_cast<std::uint8_t>(r.id);
      s.pos = {r.pos.x, r.pos.y};
      s.orientation = r.heading;
      s.vel = {r.vel.x, r.vel.y};
      s.angular_vel = r.angular;
      s.visible = true;
      s.has_ball = r.ball_contact;
      push(r.team == sim::Team::Blue ? w->ours : w->theirs, s);
    }
    return w;
  }

  // Runs for `seconds`: before each frame `intents` may set intents (t_issued is stamped now);
  // after each simulation step `watch` sees the world (return false to stop early).
  void run(double seconds, const std::function<void(FrameCommands&, double now)>& intents,
           const std::function<bool(const sim::World&)>& watch = {}) {
    const double end = world_.time() + seconds;
    while (world_.time() < end) {
      if (intents) intents(frame_, now());
      last_ = frame_.on_world(*state(), now());
      for (const auto& c : last_.commands) apply(c);
      const double next = world_.time() + kFrame;
      while (world_.time() < next) {
        world_.step();
        if (watch && !watch(world_)) return;
      }
    }
  }

  Settings settings;  // model/'s defaults, the sim's too

 private:
  void apply(const tiki_msg_RobotCommand& c) {
    sim::Robot* r = world_.find(sim::Team::Blue, c.robot_id);
    if (r == nullptr) return;
    sim::RobotCommand rc;
    rc.v1 = c.vel_forward;
    rc.v2 = c.vel_left;
    rc.angular = c.vel_angular;
    rc.kick_speed = c.kick_speed;
    rc.kick_angle = c.kick_kind == tiki_msg_KICK_CHIP ? settings.robot.chip_elevation : 0.0;
    rc.dribbler = c.dribbler > 0 ? 500.0 : 0.0;
    world_.command(*r, rc);
  }

  sim::World world_;
  FrameCommands frame_;
  FrameCommands::Out last_;
  mutable std::uint64_t frames_ = 0;
};

inline tiki_msg_RobotIntent intent(int id, tiki_msg_IntentKind kind, double x, double y, double now) {
  tiki_msg_RobotIntent i{};
  i.robot_id = static_cast<std::uint8_t>(id);
  i.kind = kind;
  i.target = {x, y};
  i.t_issued = now;
  i.t_capture = now;
  set_str(i.decider, "test");
  return i;
}

// GO_TO a pose facing `heading` until robot `id` of ours is within 2 cm and 2 degrees of it: the
// simulated time when it was (from the world's start), -1 when not within `timeout` seconds.
inline double time_to_pose(SimLoop& loop, int id, model::Vec2 target, double heading, double timeout) {
  constexpr double kPosTol = 0.02;                            // m
  constexpr double kAngleTol = 2.0 * std::numbers::pi / 180;  // rad
  double reached = -1;
  loop.run(timeout, [&](FrameCommands& f, double now) {
    auto in = intent(id, tiki_msg_INTENT_GO_TO, target.x, target.y, now);
    in.face_target = true;
    in.target_orientation = heading;
    f.set_intent(in);
  }, [&](const sim::World& w) {
    const sim::Robot* r = w.find(sim::Team::Blue, id);
    if (model::distance(r->pos, target) < kPosTol && std::fabs(model::wrap_angle(r->heading - heading)) < kAngleTol) {
      reached = w.time();
    }
    return reached < 0;
  });
  return reached;
}

// m from p to rectangle r (-1 inside it).
inline double to_rect(model::Vec2 p, const model::RectT<double>& r) {
  const double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
  const double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
  return r.contains(p) ? -1.0 : std::hypot(dx, dy);
}

// The ball at rest at p.
inline void place_ball(sim::World& w, model::Vec2 p) {
  sim::Ball b;
  b.pos = p;
  w.set_ball(b);
}

// The ball rolling from p with velocity v.
inline void roll_ball(sim::World& w, model::Vec2 p, model::Vec2 v) {
  sim::Ball b;
  b.pos = p;
  b.vel = v;
  w.set_ball(b);
}

// Robot `id`'s skill state in the loop's last frame.
inline const tiki_msg_SkillState& state_of(const SimLoop& loop, int id) {
  for (const auto& s : loop.last().states) {
    if (s.robot_id == id) return s;
  }
  throw std::runtime_error("no state");
}

}  // namespace tiki::skills::testing
