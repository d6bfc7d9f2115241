// Camera frames -> one world state in our frame (we always attack +x). Every camera's frame feeds
// the filters (robot_track.hpp, ball_track.hpp) by capture time, late ones included, less the
// stamps' error measured from our robots' starts (latency_estimator.hpp); our robots'
// commands feed their prediction; a state is published once per vision cycle, predicted to the
// moment of publishing. Robots and the ball not seen are kept briefly, then dropped. Without a ball
// model from the vision, the ball's decelerations are estimated from the vision (ball_estimator.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "tiki/common/dds.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/model/ball.hpp"
#include "tiki/model/robot.hpp"
#include "tiki/worldmodel/ball_estimator.hpp"
#include "tiki/worldmodel/ball_track.hpp"
#include "tiki/worldmodel/chip.hpp"
#include "tiki/worldmodel/latency_estimator.hpp"
#include "tiki/worldmodel/robot_track.hpp"

namespace tiki::worldmodel {

using WorldSample = dds::Sample<tiki_msg_WorldState>;

struct Settings {
  tiki_msg_TeamColor our_color = tiki_msg_TEAM_BLUE;
  bool default_defend_positive_x = false;  // until the referee says which half we defend
  double camera_timeout_s = 0.1;  // a camera silent this long no longer holds a cycle back
  double keep_lost_s = 0.5;       // a robot or ball not seen is kept this long, then dropped
  double max_prediction_s = 0.1;  // the state is predicted at most this far past the newest frame
  bool measure_latency = true;    // capture times less the stamps' error measured from our robots
  FilterSettings filter;
  model::BallParams ball;    // the physics file's ball, until the vision sends its ball models
  model::RobotParams ours;   // the physics file's robot classes: their limits bound the filters
  model::RobotParams theirs;

  // The physics file's ball and robot classes.
  void set_physics(const Physics& p) {
    ball = p.ball;
    ours = p.ours;
    theirs = p.theirs;
  }
};

class WorldBuilder {
 public:
  explicit WorldBuilder(Settings s) : settings_(s), ball_now_(s.ball), estimator_(s.ball) {}

  // Adds a camera frame. True when every live camera has sent a frame since the last build():
  // the moment to publish, once per vision cycle.
  bool add_frame(const tiki_msg_VisionFrame& f);
  void set_referee(const tiki_msg_RefereeState& r);
  void set_feedback(const tiki_msg_RobotFeedback& f);
  // A command we sent one of our robots: its set point predicts the robot from its effect on.
  // False (and dropped) for an unknown robot id or a value that is not a number.
  bool set_command(const tiki_msg_RobotCommand& c);
  // The cameras' positions (calibration), for seeing a ball in the air as the cameras do, and the
  // ball models the vision sends (they replace the configured ball's, flat and chip alike). True
  // when the ball model in use changed.
  bool set_geometry(const tiki_msg_FieldGeometry& g);
  const model::BallParams& ball_params() const { return ball_now_; }
  // The ball's decelerations as estimated from the vision (used while it sends no ball model).
  const BallEstimator& ball_estimator() const { return estimator_; }
  // The delays measured from our robots' starts, and the part of them taken off the capture times
  // now (it follows the estimate by at most kCorrectionStep a frame).
  const LatencyEstimator& latency() const { return latency_; }
  double stamp_correction() const { return correction_; }
  // Detections dropped as older than the late window.
  std::uint64_t late_dropped() const { return late_dropped_; }

  // The state, in our frame, predicted to t_now (host clock; at most max_prediction_s past the
  // newest frame).
  WorldSample build(double t_now);
  bool flipped() const;
  // Kicks detected since the start, and how many of them were chips.
  std::uint64_t kicks() const { return kicks_; }
  std::uint64_t chips() const { return chips_; }

 private:
  struct Camera {
    double t_capture = -1e9;
    bool used = false;  // sent since the last build()
    bool calibrated = false;
    Vec2 position;      // m, from the calibration
    double height = 0;  // m
  };
  void update_ball(const tiki_msg_VisionFrame& f, double t_capture);
  void measure_robot(bool blue, const tiki_msg_VisionRobot& r, double t);
  double nearest_robot(Vec2 p, double t, int* team_id) const;
  bool ours(bool blue) const { return blue == (settings_.our_color == tiki_msg_TEAM_BLUE); }
  std::span<const Control> controls(bool blue, std::size_t id) const;
  RobotMotion motion(bool blue, std::size_t id, double t) const;

  Settings settings_;
  model::BallParams ball_now_;  // settings_.ball with the vision's ball models or the estimate applied
  BallEstimator estimator_;
  LatencyEstimator latency_;
  double correction_ = 0;  // s taken off every capture time
  static constexpr double kCorrectionStep = 0.0005;  // s a frame: the filters' time stays in order
  bool vision_ball_model_ = false;  // the vision sends the ball's decelerations
  std::uint64_t ball_segment_ = 0;  // changes whenever the ball's free motion was disturbed
  std::uint64_t late_dropped_ = 0;
  std::map<std::uint32_t, Camera> cameras_;
  std::optional<bool> referee_defend_positive_x_;
  std::array<RobotTrack, model::kMaxRobotsPerTeam> blue_{}, yellow_{};
  BallTrack ball_;
  std::array<bool, model::kMaxRobotsPerTeam> ball_in_dribbler_{};
  std::array<std::vector<Control>, model::kMaxRobotsPerTeam> controls_;  // ours, by effect time
  double t_newest_ = -1e9;
  std::uint64_t frame_id_ = 0;
  std::uint64_t kicks_ = 0, chips_ = 0;
  // Detections since the last kick, until they tell a chip from a flat kick.
  std::vector<Observation> since_kick_;
  bool fitting_ = false;
  static constexpr std::size_t kChipFrames = 8;  // detections fitted after a kick
  double t_kick0_ = 0;
  Vec2 p_kick0_;
  int last_touch_ = -100;     // our id, -(their id + 1), -100 unknown (as BallState says)
};

}  // namespace tiki::worldmodel
