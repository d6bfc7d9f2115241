// Robots as bodies with mass and a moment of inertia. A command is a velocity set point (as the
// simulation protocol gives it); the robot's own controller drives the wheels towards it, and
// what the motors can push with (drive force while speeding up, the larger brake force while
// slowing down, a torque for turning) limits how fast the body gets there: acceleration is
// force over mass. The top speed is the robot's spec's (physics file). Contacts act afterwards,
// as impulses (collisions.cpp), and the controller works against them in the next step.
#include <algorithm>

#include "tiki/sim/world.hpp"

namespace tiki::sim {

void World::move_robots() {
  const SimRobotParams& ps = config_.robot_sim;
  for (auto& r : robots_) {
    const model::RobotParams& p = r.spec;
    const RobotCommand& c = r.command;
    // A local command is in the robot's frame as it turns, so rotate it by the current heading.
    Vec2 target = c.frame == RobotCommand::Frame::Local ? Vec2{c.v1, c.v2}.rotated(r.heading)
                                                        : Vec2{c.v1, c.v2};
    const double speed = target.norm();
    if (speed > p.max_speed) target = target * (p.max_speed / speed);
    const double force = target.norm() < r.vel.norm() ? ps.brake_force : ps.drive_force;
    const Vec2 dv = target - r.vel;
    const double dv_max = force / ps.mass * dt_;
    const double dv_norm = dv.norm();
    r.vel += dv_norm > dv_max ? dv * (dv_max / dv_norm) : dv;

    const double w_target = std::clamp(c.angular, -ps.angular_speed_max, ps.angular_speed_max);
    const double dw_max = ps.drive_torque / ps.inertia * dt_;
    r.angular += std::clamp(w_target - r.angular, -dw_max, dw_max);

    // Semi-implicit Euler: the new velocity moves the body.
    r.pos += r.vel * dt_;
    r.heading = wrap_angle(r.heading + r.angular * dt_);
    keep_inside(r);
  }
}

}  // namespace tiki::sim
