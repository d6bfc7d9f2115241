// The game controller's match on scripted ground truth: time passes in 10 ms steps, the ball and the
// robots move as the script says, and teleports are carried out as the simulator would.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "tiki/gc/match.hpp"

namespace tiki::gc::test {

using R = ssl::Referee;


struct Change {
  R::Command command;
  std::uint32_t counter;
  double t;  // s since the start
};

class Rig {
 public:
  static constexpr double kStart = 1000.0;

  explicit Rig(Settings s = fast()) : settings(s), match(s, kStart) {
    truth.robots = {{Team::Blue, 0, {-5.7, 0}, {}}, {Team::Blue, 1, {-1, 1}, {}},
                    {Team::Yellow, 0, {5.7, 0}, {}}, {Team::Yellow, 1, {1, -1}, {}}};
    if (s.blue_on_positive_half) {
      for (auto& r : truth.robots) r.pos.x = -r.pos.x;  // each team in its own half
    }
    changes.push_back({match.command(), match.command_counter(), 0});
  }
  // Short phases, so that scripts stay short; the rules' speeds.
  static Settings fast() {
    Settings s;
    s.half_s = 60;
    s.half_time_s = 10;
    s.halt_s = 1;
    s.stop_s = 3;
    s.kickoff_delay_s = 2;
    s.blue_can_place = s.yellow_can_place = false;  // the rig places: the ball is teleported
    s.no_progress_s = 1000;  // scripts whose ball rests (no progress has its own tests)
    return s;
  }

  double elapsed() const { return t - kStart; }
  // One 10 ms step of the script (time from a step count, so that it does not drift).
  void step() {
    constexpr double dt = 0.01;
    t = kStart + static_cast<double>(++steps) * dt;
    truth.t_sim += dt;
    truth.ball += truth.ball_vel * dt;
    truth.ball_z = std::max(0.0, truth.ball_z + truth.ball_vz * dt);
    for (auto& r : truth.robots) r.pos += r.vel * dt;
    match.on_truth(truth, t);
    seen_ball = truth.ball;
    for (const auto& tp : match.take_teleports()) {
      teleports.push_back({tp.pos, elapsed()});
      if (apply_teleports) {
        truth.ball = tp.pos;
        truth.ball_vel = {};
        truth.ball_z = truth.ball_vz = 0;
      }
    }
    if (match.take_changed()) ++packets_at_once;
    if (match.command_counter() != changes.back().counter) {
      changes.push_back({match.command(), match.command_counter(), elapsed()});
    }
  }
  bool run_until(const std::function<bool()>& done, double max_s) {
    const double end = t + max_s;
    while (t < end) {
      step();
      if (done()) return true;
    }
    return false;
  }
  void run_for(double s) { run_until([] { return false; }, s); }
  bool until_command(R::Command c, double max_s) {
    return run_until([&] { return match.command() == c; }, max_s);
  }
  // A kick by (team, id) at speed, sending the ball along dir.
  void kick(Team team, int id, model::Vec2 dir, double speed) {
    ++truth.kicks;
    truth.last_kick_team = truth.last_touch_team = team;
    truth.last_kick_id = truth.last_touch_id = id;
    truth.last_kick_speed = speed;
    truth.ball_vel = dir.unit() * speed;
  }
  void touch(Team team, int id) {
    truth.last_touch_team = team;
    truth.last_touch_id = id;
  }
  ssl::Referee packet() const { return match.referee(t); }

  Settings settings;
  Match match;
  Truth truth;
  model::Vec2 seen_ball;  // the ball as the match last saw it (before a teleport)
  double t = kStart;
  long steps = 0;
  bool apply_teleports = true;
  struct Placed {
    model::Vec2 pos;
    double t;
  };
  std::vector<Placed> teleports;
  std::vector<Change> changes;
  int packets_at_once = 0;
};

// The events of one type in the current packet.
inline std::vector<ssl::GameEvent> events_of(const Rig& rig, ssl::GameEvent::Type type) {
  std::vector<ssl::GameEvent> out;
  const auto p = rig.packet();
  for (const auto& e : p.game_events()) {
    if (e.type() == type) out.push_back(e);
  }
  return out;
}


}  // namespace tiki::gc::test
