#include "tiki/sim/vision.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tiki::sim {

namespace {

constexpr double kMm = 1000.0;  // m -> mm, the league's unit on this wire

float mm(double m) { return static_cast<float>(m * kMm); }

void set_point(ssl::Vector2f* v, double x_m, double y_m) {
  v->set_x(mm(x_m));
  v->set_y(mm(y_m));
}

void add_line(ssl::SSL_GeometryFieldSize* f, const char* name, ssl::SSL_FieldShapeType type,
              Vec2 p1, Vec2 p2, double thickness) {
  auto* l = f->add_field_lines();
  l->set_name(name);
  set_point(l->mutable_p1(), p1.x, p1.y);
  set_point(l->mutable_p2(), p2.x, p2.y);
  l->set_thickness(mm(thickness));
  l->set_type(type);
}

}  // namespace

Vec2 Camera::project(Vec2 p, double z) const {
  // Looking straight down, image x along field x, image y along field -y (see geometry()).
  const double depth = std::max(height - z, 1e-3);
  return {image_width / 2.0 + focal_length * (p.x - position.x) / depth,
          image_height / 2.0 - focal_length * (p.y - position.y) / depth};
}

std::vector<Camera> make_cameras(const Field& field, const VisionConfig& config) {
  const int n = config.camera_count;
  if (n < 1 || n > 8) throw std::invalid_argument("camera count must be 1..8");
  if (!(config.overlap >= 0)) throw std::invalid_argument("camera overlap must be >= 0");
  const int rows = (n >= 4 && n % 2 == 0) ? 2 : 1;
  const int cols = n / rows;
  const double hl = field.half_length(), hw = field.half_width();
  const double half_overlap = config.overlap / 2;
  std::vector<Camera> cams;
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      Camera cam;
      const double x0 = -hl + field.length * c / cols, x1 = -hl + field.length * (c + 1) / cols;
      const double y0 = -hw + field.width * r / rows, y1 = -hw + field.width * (r + 1) / rows;
      // Outer regions reach the walls, so a ball or robot in the boundary is still seen.
      cam.x_min = c == 0 ? -wall_x(field) : x0 - half_overlap;
      cam.x_max = c == cols - 1 ? wall_x(field) : x1 + half_overlap;
      cam.y_min = r == 0 ? -wall_y(field) : y0 - half_overlap;
      cam.y_max = r == rows - 1 ? wall_y(field) : y1 + half_overlap;
      cam.position = {(x0 + x1) / 2, (y0 + y1) / 2};
      cam.height = config.camera_height;
      cam.image_width = config.image_width;
      cam.image_height = config.image_height;
      // The whole region fits in the image.
      const double reach_x = std::max(cam.x_max - cam.position.x, cam.position.x - cam.x_min);
      const double reach_y = std::max(cam.y_max - cam.position.y, cam.position.y - cam.y_min);
      cam.focal_length =
          std::min(config.image_width / 2.0 / reach_x, config.image_height / 2.0 / reach_y) *
          cam.height;
      if (n == 4) {
        static constexpr std::uint32_t kGrSimId[2][2] = {{2, 3}, {1, 0}};  // [col][row]
        cam.id = kGrSimId[c][r];
      } else {
        cam.id = static_cast<std::uint32_t>(c * rows + r);
      }
      cams.push_back(cam);
    }
  }
  std::sort(cams.begin(), cams.end(), [](const Camera& a, const Camera& b) { return a.id < b.id; });
  return cams;
}

VisionBuilder::VisionBuilder(const WorldConfig& world, const VisionConfig& config)
    : world_(world),
      config_(config),
      cameras_(make_cameras(world.field, config)),
      frame_numbers_(cameras_.size(), 0),
      rng_(config.seed),
      miss_rng_(config.seed ^ 0x9e3779b97f4a7c15ULL),
      false_rng_(config.seed ^ 0x5851f42d4c957f2dULL) {
  if (!(config_.latency >= 0)) throw std::invalid_argument("vision latency must not be negative");
  set_missed_detection(config_.missed_detection);
  if (!(config_.missed_ball >= 0 && config_.missed_ball <= 1)) {
    throw std::invalid_argument("missed ball probability must be in [0, 1]");
  }
  for (double v : {config_.stamp_late, config_.camera_offset, config_.false_balls_per_robot_s}) {
    if (!(v >= 0) || !std::isfinite(v)) {
      throw std::invalid_argument("stamp delay, camera offset and false ball rate must not be negative");
    }
  }
  // Each camera's offset: its own direction, from the seed (the first draws of a stream of its own).
  std::mt19937_64 offsets(config.seed ^ 0x2545f4914f6cdd1dULL);
  for (std::size_t k = 0; k < cameras_.size(); ++k) {
    const double a = std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(offsets);
    camera_offsets_.push_back(Vec2::polar(config_.camera_offset, a));
  }
}

void VisionBuilder::set_missed_detection(double probability) {
  if (!(probability >= 0 && probability <= 1)) {
    throw std::invalid_argument("missed detection probability must be in [0, 1]");
  }
  config_.missed_detection = probability;
}

bool VisionBuilder::missed(double probability) {
  // No draw when off, so a sim without misses sees the same frames as before.
  if (probability <= 0) return false;
  return std::bernoulli_distribution(std::min(1.0, probability))(miss_rng_);
}

bool VisionBuilder::hidden(const Camera& cam, const World& world) const {
  const Ball& b = world.ball();
  const double ball_z = b.z + world_.ball.radius;  // the ball's centre above the ground
  for (const Robot& r : world.robots()) {
    // The line of sight from the camera to the ball's centre, where it runs below the robot's top.
    if (ball_z >= r.spec.height || cam.height <= r.spec.height) continue;
    const double s_top = (r.spec.height - ball_z) / (cam.height - ball_z);
    const Vec2 from = b.pos, to = b.pos + (cam.position - b.pos) * s_top;
    const Vec2 d = to - from;
    const double len2 = d.dot(d);
    const double s = len2 > 0 ? std::clamp((r.pos - from).dot(d) / len2, 0.0, 1.0) : 0.0;
    if ((from + d * s - r.pos).norm() < r.spec.radius) return true;
  }
  return false;
}

void VisionDelay::push(double t_capture, std::vector<ssl::SSL_WrapperPacket> packets) {
  held_.emplace_back(t_capture + latency_, std::move(packets));
}

std::vector<ssl::SSL_WrapperPacket> VisionDelay::due(double now) {
  std::vector<ssl::SSL_WrapperPacket> out;
  while (!held_.empty() && held_.front().first <= now + 1e-9) {
    for (auto& p : held_.front().second) out.push_back(std::move(p));
    held_.pop_front();
  }
  return out;
}

void VisionBuilder::set_noise(double position_m, double orientation_rad) {
  config_.position_noise = std::max(0.0, position_m);
  config_.orientation_noise = std::max(0.0, orientation_rad);
}

double VisionBuilder::noise(double sigma) {
  if (sigma <= 0) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng_);
}

ssl::SSL_GeometryData VisionBuilder::geometry() const {
  const Field& f = world_.field;
  const FieldMarkings& marks = world_.markings;
  ssl::SSL_GeometryData g;
  auto* fs = g.mutable_field();
  fs->set_field_length(static_cast<std::int32_t>(std::lround(f.length * kMm)));
  fs->set_field_width(static_cast<std::int32_t>(std::lround(f.width * kMm)));
  fs->set_goal_width(static_cast<std::int32_t>(std::lround(f.goal_width * kMm)));
  fs->set_goal_depth(static_cast<std::int32_t>(std::lround(f.goal_depth * kMm)));
  fs->set_boundary_width(static_cast<std::int32_t>(std::lround(f.boundary * kMm)));
  fs->set_penalty_area_depth(static_cast<std::int32_t>(std::lround(f.defense_depth * kMm)));
  fs->set_penalty_area_width(static_cast<std::int32_t>(std::lround(f.defense_width * kMm)));
  fs->set_center_circle_radius(
      static_cast<std::int32_t>(std::lround(marks.center_circle_radius * kMm)));
  fs->set_line_thickness(static_cast<std::int32_t>(std::lround(marks.line_thickness * kMm)));
  fs->set_goal_center_to_penalty_mark(
      static_cast<std::int32_t>(std::lround(marks.penalty_mark_distance * kMm)));
  fs->set_ball_radius(mm(world_.ball.radius));
  fs->set_max_robot_radius(mm(world_.robot.radius));

  // Lines are given along their centres, with the outer edge on the field's edge (as SSL-Vision).
  const double t = marks.line_thickness;
  const double lx = f.half_length() - t / 2, ly = f.half_width() - t / 2;
  const double px = lx - f.defense_depth, py = f.defense_width / 2;
  using ssl::SSL_FieldShapeType;
  add_line(fs, "TopTouchLine", ssl::TopTouchLine, {-lx, ly}, {lx, ly}, t);
  add_line(fs, "BottomTouchLine", ssl::BottomTouchLine, {-lx, -ly}, {lx, -ly}, t);
  add_line(fs, "LeftGoalLine", ssl::LeftGoalLine, {-lx, -ly}, {-lx, ly}, t);
  add_line(fs, "RightGoalLine", ssl::RightGoalLine, {lx, -ly}, {lx, ly}, t);
  add_line(fs, "HalfwayLine", ssl::HalfwayLine, {0, -ly}, {0, ly}, t);
  add_line(fs, "CenterLine", ssl::CenterLine, {-lx, 0}, {lx, 0}, t);
  add_line(fs, "LeftPenaltyStretch", ssl::LeftPenaltyStretch, {-px, -py}, {-px, py}, t);
  add_line(fs, "RightPenaltyStretch", ssl::RightPenaltyStretch, {px, -py}, {px, py}, t);
  add_line(fs, "LeftFieldLeftPenaltyStretch", ssl::LeftFieldLeftPenaltyStretch, {-lx, py},
           {-px, py}, t);
  add_line(fs, "LeftFieldRightPenaltyStretch", ssl::LeftFieldRightPenaltyStretch, {-lx, -py},
           {-px, -py}, t);
  add_line(fs, "RightFieldLeftPenaltyStretch", ssl::RightFieldLeftPenaltyStretch, {lx, -py},
           {px, -py}, t);
  add_line(fs, "RightFieldRightPenaltyStretch", ssl::RightFieldRightPenaltyStretch, {lx, py},
           {px, py}, t);
  auto* arc = fs->add_field_arcs();
  arc->set_name("CenterCircle");
  set_point(arc->mutable_center(), 0, 0);
  arc->set_radius(mm(marks.center_circle_radius - t / 2));
  arc->set_a1(0.0F);
  arc->set_a2(static_cast<float>(2 * std::numbers::pi));
  arc->set_thickness(mm(t));
  arc->set_type(ssl::CenterCircle);

  for (const Camera& cam : cameras_) {
    auto* c = g.add_calib();
    c->set_camera_id(cam.id);
    c->set_focal_length(static_cast<float>(cam.focal_length));
    c->set_principal_point_x(static_cast<float>(cam.image_width / 2.0));
    c->set_principal_point_y(static_cast<float>(cam.image_height / 2.0));
    c->set_distortion(0.0F);
    // Field to camera: half a turn about x (looking down), as SSL-Vision's (x, y, z, w) quaternion;
    // translation t = -R * position.
    c->set_q0(1.0F);
    c->set_q1(0.0F);
    c->set_q2(0.0F);
    c->set_q3(0.0F);
    c->set_tx(mm(-cam.position.x));
    c->set_ty(mm(cam.position.y));
    c->set_tz(mm(cam.height));
    c->set_derived_camera_world_tx(mm(cam.position.x));
    c->set_derived_camera_world_ty(mm(cam.position.y));
    c->set_derived_camera_world_tz(mm(cam.height));
    c->set_pixel_image_width(cam.image_width);
    c->set_pixel_image_height(cam.image_height);
  }

  // The ball models are the very parameters the world moves the ball with (model::BallParams, from
  // the physics file); the league sends decelerations negative.
  const model::BallParams& b = world_.ball;
  auto* two_phase = g.mutable_models()->mutable_straight_two_phase();
  two_phase->set_acc_slide(-b.acc_slide);
  two_phase->set_acc_roll(-b.acc_roll);
  two_phase->set_k_switch(b.k_switch);
  auto* chip = g.mutable_models()->mutable_chip_fixed_loss();
  chip->set_damping_xy_first_hop(b.chip_damping_xy_first);
  chip->set_damping_xy_other_hops(b.chip_damping_xy_others);
  chip->set_damping_z(b.chip_damping_z);
  return g;
}

std::vector<ssl::SSL_WrapperPacket> VisionBuilder::frame(const World& world) {
  const double t = world.time();
  const bool with_geometry = t >= next_geometry_;
  if (with_geometry) next_geometry_ = t + config_.geometry_period;
  const Ball& ball = world.ball();
  const double pattern_height = world.config().robot.height;
  const double since = last_frame_t_ >= 0 ? std::max(0.0, t - last_frame_t_) : 0.0;
  last_frame_t_ = t;
  // The false balls of this frame: at one end of a robot's bar, where its edge catches the light.
  std::vector<Vec2> false_balls;
  if (config_.false_balls_per_robot_s > 0) {
    const double p = std::min(1.0, config_.false_balls_per_robot_s * since);
    for (const Robot& r : world.robots()) {
      if (!std::bernoulli_distribution(p)(false_rng_)) continue;
      const double side = std::bernoulli_distribution(0.5)(false_rng_) ? 1.0 : -1.0;
      const Vec2 end{r.spec.ball_at_dribbler(world_.ball.radius), side * r.spec.dribbler_width / 2};
      false_balls.push_back(r.pos + end.rotated(r.heading));
    }
  }

  std::vector<ssl::SSL_WrapperPacket> packets(cameras_.size());
  for (std::size_t k = 0; k < cameras_.size(); ++k) {
    const Camera& cam = cameras_[k];
    auto* d = packets[k].mutable_detection();
    d->set_frame_number(frame_numbers_[k]++);
    d->set_t_capture(t + config_.stamp_late);
    d->set_t_sent(t + config_.latency);
    d->set_camera_id(cam.id);
    const Vec2 off = camera_offsets_[k];
    if (cam.sees(ball.pos) && !missed(config_.missed_detection + config_.missed_ball) &&
        !(config_.ball_occlusion && hidden(cam, world))) {
      const Vec2 p = ball.pos + off + Vec2{noise(config_.position_noise), noise(config_.position_noise)};
      auto* b = d->add_balls();
      b->set_confidence(1.0F);
      b->set_x(mm(p.x));
      b->set_y(mm(p.y));
      if (ball.z > 0) b->set_z(mm(ball.z));
      const Vec2 px = cam.project(p, ball.z);
      b->set_pixel_x(static_cast<float>(px.x));
      b->set_pixel_y(static_cast<float>(px.y));
    }
    for (const Vec2& q : false_balls) {
      if (!cam.sees(q)) continue;
      const Vec2 p = q + off + Vec2{noise(config_.position_noise), noise(config_.position_noise)};
      auto* b = d->add_balls();
      b->set_confidence(1.0F);
      b->set_x(mm(p.x));
      b->set_y(mm(p.y));
      const Vec2 px = cam.project(p, 0.0);
      b->set_pixel_x(static_cast<float>(px.x));
      b->set_pixel_y(static_cast<float>(px.y));
    }
    for (const Robot& r : world.robots()) {
      if (!cam.sees(r.pos) || missed(config_.missed_detection)) continue;
      auto* out = r.team == Team::Blue ? d->add_robots_blue() : d->add_robots_yellow();
      const Vec2 p = r.pos + off + Vec2{noise(config_.position_noise), noise(config_.position_noise)};
      out->set_confidence(1.0F);
      out->set_robot_id(static_cast<std::uint32_t>(r.id));
      out->set_x(mm(p.x));
      out->set_y(mm(p.y));
      out->set_orientation(
          static_cast<float>(wrap_angle(r.heading + noise(config_.orientation_noise))));
      const Vec2 px = cam.project(p, pattern_height);
      out->set_pixel_x(static_cast<float>(px.x));
      out->set_pixel_y(static_cast<float>(px.y));
      out->set_height(mm(pattern_height));
    }
  }
  if (with_geometry && !packets.empty()) *packets.front().mutable_geometry() = geometry();
  return packets;
}

}  // namespace tiki::sim
