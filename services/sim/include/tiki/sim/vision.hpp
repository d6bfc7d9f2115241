// What the simulated cameras see, as SSL-Vision wrapper packets (the league's units at this
// boundary: mm, rad, seconds). The cameras split the field into a grid of regions that overlap
// around the split lines; each camera reports what lies in its region. Times are simulation
// seconds since the start, as grSim sends them. Geometry (field, calibrations, ball models) rides
// in the first camera's wrapper of a frame, at the start and every geometry_period_s after.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include "ssl_vision_wrapper.pb.h"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

struct Camera {
  std::uint32_t id = 0;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  // m, the region it reports
  Vec2 position;                                      // m, above the region's centre
  double height = 4.0;                                // m
  double focal_length = 0;                            // pixel
  std::uint32_t image_width = 0, image_height = 0;    // pixel
  bool sees(Vec2 p) const { return p.x >= x_min && p.x <= x_max && p.y >= y_min && p.y <= y_max; }
  // Pinhole projection of a point at height z [m], camera looking straight down [pixel].
  Vec2 project(Vec2 p, double z) const;
};

struct VisionConfig {
  int camera_count = 4;             // 1..8: 1 whole field, 2 halves, 4 quadrants (grSim's order)...
  double overlap = 0.3;             // m, width of the band around a split line both cameras see
  double camera_height = 4.0;       // m
  std::uint32_t image_width = 780;  // pixel
  std::uint32_t image_height = 580;
  double position_noise = 0.0;     // m, standard deviation of Gaussian noise on every position
  double orientation_noise = 0.0;  // rad, on robot headings
  double geometry_period = 3.0;    // s (simulation time) between geometry packets
  // s (simulation time) from capture to sending: t_sent is t_capture plus this, and VisionDelay
  // holds the packets that long.
  double latency = 0.0;
  // Probability that an object (ball or robot) is missing from one camera's frame, each object
  // and camera drawn on its own; the ball's own probability is added for the ball.
  double missed_detection = 0.0;
  double missed_ball = 0.0;
  // s: t_capture says the frame was captured this much later than it was (a vision whose stamp
  // leaves out part of its delay; the ER-Force simulator's Realistic: 0.025).
  double stamp_late = 0.0;
  // m: each camera's detections are off by this much, in a direction drawn per camera (seeded):
  // the calibration's error, so two cameras disagree where they overlap.
  double camera_offset = 0.0;
  bool ball_occlusion = false;  // a ball hidden from a camera by a robot's body is not seen by it
  // False ball detections at the ends of robots' dribbler bars, per robot and second (simulated).
  double false_balls_per_robot_s = 0.0;
  std::uint64_t seed = 1;          // noise and miss generator seed (same seed, same frames)
};

// The camera layout: `count` cameras over the field up to its walls, `overlap` wide bands shared.
// Four cameras follow grSim: 0 (+x,+y), 1 (+x,-y), 2 (-x,-y), 3 (-x,+y); other counts are a grid
// numbered from -x, then -y.
std::vector<Camera> make_cameras(const Field& field, const VisionConfig& config);

class VisionBuilder {
 public:
  VisionBuilder(const WorldConfig& world, const VisionConfig& config);

  // One wrapper per camera for the world as it is now; frame numbers advance per camera.
  std::vector<ssl::SSL_WrapperPacket> frame(const World& world);
  // The geometry as sent (field in mm, its lines and the centre circle, calibrations, ball models).
  ssl::SSL_GeometryData geometry() const;
  const std::vector<Camera>& cameras() const { return cameras_; }
  void set_noise(double position_m, double orientation_rad);
  void set_missed_detection(double probability);

 private:
  double noise(double sigma);
  bool missed(double probability);
  // Whether a robot's body stands between camera `cam` and the ball.
  bool hidden(const Camera& cam, const World& world) const;

  WorldConfig world_;
  VisionConfig config_;
  std::vector<Camera> cameras_;
  std::vector<std::uint32_t> frame_numbers_;
  double next_geometry_ = 0.0;  // simulation time
  std::mt19937_64 rng_;
  std::mt19937_64 miss_rng_;  // its own stream, seeded from the seed too
  std::mt19937_64 false_rng_;  // and the false balls theirs
  std::vector<Vec2> camera_offsets_;  // m, per camera
  double last_frame_t_ = -1.0;        // simulation time of the last frame (false balls' rate)
};

// Vision latency: holds each frame's packets until their capture time plus the latency
// (simulation time), then hands them out in capture order.
class VisionDelay {
 public:
  explicit VisionDelay(double latency_s) : latency_(latency_s) {}
  void push(double t_capture, std::vector<ssl::SSL_WrapperPacket> packets);
  // The packets due at simulation time `now`, oldest first.
  std::vector<ssl::SSL_WrapperPacket> due(double now);
  std::size_t held() const { return held_.size(); }

 private:
  double latency_;
  std::deque<std::pair<double, std::vector<ssl::SSL_WrapperPacket>>> held_;
};

}  // namespace tiki::sim
