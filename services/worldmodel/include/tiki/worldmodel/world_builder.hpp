// Camera frames -> one world state in our frame (we always attack +x). This first version fuses the
// cameras' newest frames without a filter: robots seen by several cameras are averaged, velocities
// are smoothed finite differences, and an object that vanishes is kept briefly.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>

#include "tiki/common/dds.hpp"

namespace tiki::worldmodel {

using WorldSample = dds::Sample<tiki_msg_WorldState>;

struct Settings {
  tiki_msg_TeamColor our_color = tiki_msg_TEAM_BLUE;
  bool default_defend_positive_x = false;  // until the referee says which half we defend
  double camera_timeout_s = 0.1;  // a camera's frame older than this (vs the newest) is left out
  double keep_lost_s = 0.5;       // a robot or ball not seen is kept this long, then dropped
  double velocity_smoothing = 0.3;  // weight of the newest finite difference
};

class WorldBuilder {
 public:
  explicit WorldBuilder(Settings s) : settings_(s) {}

  // Adds a camera frame. True when every live camera (one that sent within camera_timeout_s) has
  // sent a frame since the last build(): the moment to publish, once per vision cycle.
  bool add_frame(const tiki_msg_VisionFrame& f);
  void set_referee(const tiki_msg_RefereeState& r);
  void set_feedback(const tiki_msg_RobotFeedback& f);

  // The state from the newest frames, in our frame.
  WorldSample build();
  bool flipped() const;

 private:
  struct Track {
    tiki_msg_Vec2 pos{};
    double orientation = 0;
    tiki_msg_Vec2 vel{};
    double angular_vel = 0;
    double t_seen = -1e9;  // capture time it was last seen
    double confidence = 0;
    bool fresh = false;     // seen in the current frames
  };
  struct CameraFrame {
    double t_capture = 0;
    std::vector<tiki_msg_VisionBall> balls;
    std::vector<tiki_msg_VisionRobot> blue, yellow;
    bool used = false;  // sent since the last build()
  };
  void update_robots(bool blue, double t);
  void update_ball(double t);
  void update_track(Track& tr, tiki_msg_Vec2 pos, double orientation, double t, double confidence);

  Settings settings_;
  std::map<std::uint32_t, CameraFrame> cameras_;
  std::optional<bool> referee_defend_positive_x_;
  std::array<Track, 16> blue_{}, yellow_{};
  Track ball_{};
  std::array<bool, 16> ball_in_dribbler_{};
  double t_newest_ = -1e9;
  std::uint64_t frame_id_ = 0;
};

}  // namespace tiki::worldmodel
