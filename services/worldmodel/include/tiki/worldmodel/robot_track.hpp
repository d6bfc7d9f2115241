// A robot's track: a full-state Kalman filter per hypothesis (position, heading, their velocities)
// and up to a few hypotheses per id. Our robots' prediction follows the set points we sent them
// (control/command, from their effect time on), within their class's acceleration and braking;
// theirs, ours without a recent command and ours not following it (bumped: their position NIS
// stays high) keep their velocity under the class's largest acceleration as process noise (a
// manoeuvre may come at any moment). Camera frames are fused by
// capture time: a late frame rolls the filter back to where it belongs and replays what came after.
// A detection far from every hypothesis starts a new one (an id swap, a robot put back, a camera
// seeing it elsewhere); the one whose detections keep being likely wins, not the first.
#pragma once

#include <span>
#include <vector>

#include "tiki/model/robot.hpp"
#include "tiki/model/vec2.hpp"
#include "tiki/worldmodel/filter_settings.hpp"
#include "tiki/worldmodel/kalman.hpp"

namespace tiki::worldmodel {

using model::Vec2;

// A set point we sent: velocity in the robot's frame, in effect from t (issue time plus latency).
struct Control {
  double t;
  double forward, left, angular;  // m/s, m/s, rad/s
};

struct RobotMotion {
  Vec2 pos, vel;
  double orientation = 0, angular_vel = 0;
};

// The set point in effect at t: the newest in effect by then, unless older than timeout_s.
const Control* in_effect(std::span<const Control> controls, double t, double timeout_s);

// One step of h seconds of a robot following a set point (nullptr: none) within its class's
// acceleration, braking and turning: its velocity and turn rate after the step (heading: where it
// faces, which turns the set point's robot frame into the field's).
struct Follow {
  Vec2 vel;
  double angular_vel;
};
Follow follow(Vec2 vel, double angular_vel, double heading, const Control* c, const model::RobotParams& limits,
              double h);

struct RobotDetection {
  Vec2 pos;
  double orientation;
  double t;  // capture time
};

// One hypothesis: state [x, y, heading, vx, vy, turn rate].
class RobotFilter {
 public:
  using KF = Kalman<6, 3>;
  RobotFilter(const RobotDetection& d, const FilterSettings& s);

  double t() const { return t_; }
  struct Fit {
    double nis;       // position NIS (2 dof), from the state predicted to the detection's time
    double distance;  // m from the predicted position
  };
  // How well a detection fits (late ones against the state just before them).
  Fit fit(const RobotDetection& d, std::span<const Control> controls, const model::RobotParams& limits,
          const FilterSettings& s) const;
  // Fuses a detection; false when it is older than the late window and was dropped.
  bool update(const RobotDetection& d, std::span<const Control> controls, const model::RobotParams& limits,
              const FilterSettings& s);
  // The state at t_to (>= the filter's time: predicted without changing the filter).
  RobotMotion at(double t_to, std::span<const Control> controls, const model::RobotParams& limits,
                 const FilterSettings& s) const;

 private:
  struct Step {  // a fused detection and the filter just before it, for replaying after a late one
    RobotDetection d;
    KF before;
    double t_before;
    double nis_before;
  };
  static void predict(KF& kf, double& t, double& nis_avg, double t_to, std::span<const Control> controls,
                      const model::RobotParams& limits, const FilterSettings& s);
  void fuse(const RobotDetection& d, std::span<const Control> controls, const model::RobotParams& limits,
            const FilterSettings& s);
  // The filter as it was just before time t_m (rolled back over later detections); false when t_m
  // is before every kept step.
  bool state_before(double t_m, KF& kf, double& t, double& nis_avg, std::size_t& from) const;

  KF kf_;
  double t_;
  double nis_avg_ = 0;  // fading mean of the position NIS: high while the robot manoeuvres
  std::vector<Step> steps_;  // within the late window, in capture-time order
};

class RobotTrack {
 public:
  // limits: the robot's class (ours or theirs); controls: our set points for it (empty for theirs).
  void measure(const RobotDetection& d, std::span<const Control> controls, const model::RobotParams& limits,
               const FilterSettings& s);
  bool alive(double t, double keep_lost_s) const { return best_ >= 0 && t - t_seen() < keep_lost_s; }
  double t_seen() const { return best_ >= 0 ? hyps_[static_cast<std::size_t>(best_)].t_seen : -1e9; }
  RobotMotion at(double t_to, std::span<const Control> controls, const model::RobotParams& limits,
                 const FilterSettings& s) const;
  // Drops hypotheses not seen for keep_lost_s.
  void prune(double t, double keep_lost_s, const FilterSettings& s);

 private:
  struct Hypothesis {
    RobotFilter filter;
    double weight;    // sum of its detections' likelihoods, fading with hypothesis_tau_s
    double t_weight;  // the time weight refers to
    double t_seen;
    double weight_at(double t, double tau) const;
  };
  void choose(double t, const FilterSettings& s);
  std::vector<Hypothesis> hyps_;
  int best_ = -1;  // the hypothesis published
};

}  // namespace tiki::worldmodel
