#include "tiki/worldmodel/world_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "tiki/common/physics.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::worldmodel {

namespace {

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

constexpr std::size_t kControlsKept = 64;  // about a second of our commands per robot
constexpr double kFreeBall = 0.3;          // m from every robot: the ball's motion is its own
constexpr double kHiddenMax = 5.0;         // s a ball lost beside a robot is kept at most
constexpr double kBarNear = 0.015;         // m off its place at the bar a ball still touches it
constexpr double kBarSlip = 0.5;           // m/s: faster away from the robot, it is not held

// The ball lies against the robot's dribbler bar (the spec's) and moves with it.
bool at_bar(const tiki_msg_RobotState& r, const tiki_msg_BallState& b, const model::RobotParams& spec,
            double ball_radius) {
  const Vec2 rel = (vec(b.pos) - vec(r.pos)).rotated(-r.orientation);
  const double x = spec.ball_at_dribbler(ball_radius);
  return std::abs(rel.x - x) < kBarNear && std::abs(rel.y) < spec.dribbler_width / 2 && b.z < ball_radius &&
         (vec(b.vel) - vec(r.vel)).norm() < kBarSlip;
}

}  // namespace

std::span<const Control> WorldBuilder::controls(bool blue, std::size_t id) const {
  if (!ours(blue)) return {};
  return controls_[id];
}

RobotMotion WorldBuilder::motion(bool blue, std::size_t id, double t) const {
  const auto& track = (blue ? blue_ : yellow_)[id];
  return track.at(t, controls(blue, id), ours(blue) ? settings_.ours : settings_.theirs, settings_.filter);
}

void WorldBuilder::measure_robot(bool blue, const tiki_msg_VisionRobot& r, double t) {
  if (r.id >= model::kMaxRobotsPerTeam) return;
  auto& track = (blue ? blue_ : yellow_)[r.id];
  const double newest = std::max(t_newest_, t);
  track.prune(newest, settings_.keep_lost_s, settings_.filter);
  if (newest - t > settings_.filter.late_window_s) {
    ++late_dropped_;
    return;
  }
  track.measure({vec(r.pos), r.orientation, t}, controls(blue, r.id), ours(blue) ? settings_.ours : settings_.theirs,
                settings_.filter);
}

bool WorldBuilder::add_frame(const tiki_msg_VisionFrame& f) {
  // Our robots' starts, read on the stamps as they come.
  latency_.arrived(f.t_capture, f.t_received);
  const bool we_are_blue = settings_.our_color == tiki_msg_TEAM_BLUE;
  for (const auto& r : view(we_are_blue ? f.robots_blue : f.robots_yellow)) {
    if (r.id >= model::kMaxRobotsPerTeam) continue;
    latency_.add(f.camera_id, r.id, {vec(r.pos), r.orientation, f.t_capture}, controls_[r.id], settings_.ours,
                 settings_.filter);
  }
  const double target = settings_.measure_latency ? latency_.stamp_error() : 0.0;
  correction_ += std::clamp(target - correction_, -kCorrectionStep, kCorrectionStep);
  const double t = f.t_capture - correction_;
  Camera& c = cameras_[f.camera_id];
  c.t_capture = t;
  c.used = true;
  for (const auto& r : view(f.robots_blue)) measure_robot(true, r, t);
  for (const auto& r : view(f.robots_yellow)) measure_robot(false, r, t);
  t_newest_ = std::max(t_newest_, t);
  update_ball(f, t);
  for (const auto& [_, cam] : cameras_) {
    if (!cam.used && t_newest_ - cam.t_capture <= settings_.camera_timeout_s) return false;
  }
  return true;
}

bool WorldBuilder::set_command(const tiki_msg_RobotCommand& c) {
  if (c.robot_id >= model::kMaxRobotsPerTeam || !std::isfinite(c.t_issued) || !std::isfinite(c.vel_forward) ||
      !std::isfinite(c.vel_left) || !std::isfinite(c.vel_angular)) {
    return false;
  }
  auto& list = controls_[c.robot_id];
  const Control k{c.t_issued + settings_.filter.command_latency_s, c.vel_forward, c.vel_left, c.vel_angular};
  list.insert(std::upper_bound(list.begin(), list.end(), k.t, [](double t, const Control& x) { return t < x.t; }), k);
  if (list.size() > kControlsKept) list.erase(list.begin());
  return true;
}

double WorldBuilder::nearest_robot(Vec2 p, double t, int* who) const {
  double best = 1e9;
  for (bool blue : {true, false}) {
    for (std::size_t id = 0; id < blue_.size(); ++id) {
      if (!(blue ? blue_ : yellow_)[id].alive(t, settings_.keep_lost_s)) continue;
      const double d = (motion(blue, id, t).pos - p).norm();
      if (d < best) {
        best = d;
        if (who != nullptr) *who = ours(blue) ? static_cast<int>(id) : -(static_cast<int>(id) + 1);
      }
    }
  }
  return best;
}

bool WorldBuilder::set_geometry(const tiki_msg_FieldGeometry& g) {
  for (const auto& c : view(g.cameras)) {
    if (!c.has_derived_position || c.derived_z <= 0) continue;
    Camera& cam = cameras_[c.camera_id];
    cam.calibrated = true;
    cam.position = {c.derived_x, c.derived_y};
    cam.height = c.derived_z;
  }
  model::BallParams b = settings_.ball;
  apply_ball_models(b, g.ball_models);
  vision_ball_model_ = g.ball_models.has_straight_two_phase;
  if (!vision_ball_model_) {
    const model::BallParams e = estimator_.estimate();
    b.acc_roll = e.acc_roll;
    b.acc_slide = e.acc_slide;
  }
  const auto fields = [](const model::BallParams& p) {
    return std::array{p.acc_slide, p.acc_roll, p.k_switch, p.chip_damping_xy_first,
                      p.chip_damping_xy_others, p.chip_damping_z};
  };
  if (fields(b) == fields(ball_now_)) return false;
  ball_now_ = b;
  return true;
}

void WorldBuilder::update_ball(const tiki_msg_VisionFrame& f, double t_capture) {
  const auto balls = view(f.balls);
  if (balls.empty()) return;
  const model::BallParams& bp = ball_now_;
  // Several candidates: the one nearest the prediction while tracking, else the most confident.
  const bool tracking = ball_.initialised && t_capture - ball_.t_seen < settings_.keep_lost_s;
  const Vec2 predicted = tracking ? ball_.at(t_capture, bp, settings_.filter).pos : Vec2{};
  const tiki_msg_VisionBall* pick = nullptr;
  double best = 1e9;
  for (const auto& b : balls) {
    const double score = tracking ? (vec(b.pos) - predicted).norm() : -b.confidence;
    if (score < best) {
      best = score;
      pick = &b;
    }
  }
  if (!tracking) {
    ball_.initialised = false;
    ++ball_segment_;
  }
  const Camera& cam = cameras_[f.camera_id];
  const Observation o{t_capture, vec(pick->pos), pick->z, cam.calibrated, cam.position, cam.height};
  int kicker = -100;
  const double near = ball_.initialised ? nearest_robot(ball_.pos(), ball_.t(), &kicker) : 1e9;
  if (auto kick = ball_.measure(o, near, bp, settings_.filter)) {
    kicks_++;
    last_touch_ = kicker;
    fitting_ = true;
    since_kick_.clear();
    t_kick0_ = kick->t0;
    p_kick0_ = kick->pos;
  }
  // The ball's own motion, for its decelerations: on the ground, away from every robot, not placed.
  if (near < kFreeBall || ball_.flying() || pick->z > 0) {
    ++ball_segment_;
  } else if (!vision_ball_model_ && estimator_.add(t_capture, o.seen, ball_segment_, ball_.sliding())) {
    const model::BallParams e = estimator_.estimate();
    ball_now_.acc_roll = e.acc_roll;
    ball_now_.acc_slide = e.acc_slide;
  }
  if (!fitting_) return;
  since_kick_.push_back(o);
  // Fitted once there are enough detections to tell, and again with twice as many (a better start
  // for the flight filter, which follows it from then: the height is seen only through the camera).
  if (since_kick_.size() != kChipFrames && since_kick_.size() != 2 * kChipFrames) return;
  if (since_kick_.size() == 2 * kChipFrames) fitting_ = false;
  const KickFit fit = fit_kick(since_kick_, t_kick0_, p_kick0_, bp, settings_.filter.ball_sigma_pos);
  if (!fit.chip) {
    fitting_ = false;
    ball_.end_flight();
    return;
  }
  if (!ball_.flying()) chips_++;
  // The flight from the kick, through every detection since.
  FlightFilter flight(p_kick0_, t_kick0_, fit);
  for (const Observation& seen : since_kick_) {
    flight.predict_to(seen.t, bp, settings_.filter);
    flight.update(seen, settings_.filter);
  }
  ball_.start_flight(flight);
}

void WorldBuilder::set_referee(const tiki_msg_RefereeState& r) {
  referee_defend_positive_x_ = r.we_defend_positive_x;
}

void WorldBuilder::set_feedback(const tiki_msg_RobotFeedback& f) {
  if (f.robot_id < model::kMaxRobotsPerTeam) ball_in_dribbler_[f.robot_id] = f.ball_in_dribbler;
}

bool WorldBuilder::flipped() const {
  return referee_defend_positive_x_.value_or(settings_.default_defend_positive_x);
}

WorldSample WorldBuilder::build(double t_now) {
  for (auto& [_, cam] : cameras_) cam.used = false;
  const double t = std::clamp(t_now, t_newest_, t_newest_ + settings_.max_prediction_s);
  const model::BallParams& bp = ball_now_;

  WorldSample w(&tiki_msg_WorldState_desc);
  w->frame_id = ++frame_id_;
  w->t_capture = t_newest_;
  w->t_state = t;
  w->our_color = settings_.our_color;
  const bool flip = flipped();
  w->flipped = flip;
  const double sign = flip ? -1.0 : 1.0;
  auto fpos = [&](Vec2 p) { return tiki_msg_Vec2{sign * p.x, sign * p.y}; };
  auto fang = [&](double a) { return flip ? wrap(a + std::numbers::pi) : a; };

  const bool we_are_blue = settings_.our_color == tiki_msg_TEAM_BLUE;
  for (bool blue : {true, false}) {
    const auto& tracks = blue ? blue_ : yellow_;
    for (std::size_t id = 0; id < blue_.size(); ++id) {
      const RobotTrack& tr = tracks[id];
      if (!tr.alive(t, settings_.keep_lost_s)) continue;
      const RobotMotion m = motion(blue, id, t);
      tiki_msg_RobotState r{};
      r.id = static_cast<std::uint8_t>(id);
      r.pos = fpos(m.pos);
      r.orientation = fang(m.orientation);
      r.vel = fpos(m.vel);
      r.angular_vel = m.angular_vel;
      r.visible = t_newest_ - tr.t_seen() < 0.05;
      r.confidence = 1.0;
      r.has_ball = ours(blue) && ball_in_dribbler_[id];
      push(ours(blue) ? w->ours : w->theirs, r);
    }
  }

  // A ball out of sight in one of our dribblers is held there.
  if (!ball_.initialised || t_newest_ - ball_.t_seen > 0.05) {
    for (std::size_t id = 0; id < blue_.size(); ++id) {
      if (!ball_in_dribbler_[id] || !(we_are_blue ? blue_ : yellow_)[id].alive(t, settings_.keep_lost_s)) continue;
      const RobotMotion m = motion(we_are_blue, id, t);
      ball_.hold(m.pos + Vec2{std::cos(m.orientation), std::sin(m.orientation)} *
                             settings_.ours.ball_at_dribbler(bp.radius),
                 t);
      ball_.initialised = true;
      ball_.t_seen = t_newest_;
      last_touch_ = static_cast<int>(id);
      break;
    }
  }
  // A ball lost beside a robot is most likely hidden by it from the cameras (a robot on the ball
  // stands between it and the camera above): kept where it was going, unseen, while a robot stays
  // that near, up to kHiddenMax.
  const double lost_for = t - ball_.t_seen;
  const bool hidden = ball_.initialised && lost_for >= settings_.keep_lost_s && lost_for < kHiddenMax &&
                      nearest_robot(ball_.at(t, bp, settings_.filter).pos, t, nullptr) < kFreeBall;
  if (ball_.initialised && (lost_for < settings_.keep_lost_s || hidden)) {
    const Flight b = ball_.at(t, bp, settings_.filter);
    w->ball.pos = fpos(b.pos);
    w->ball.vel = fpos(b.vel);
    w->ball.z = b.z;
    w->ball.vz = b.vz;
    w->ball.visible = t_newest_ - ball_.t_seen < 0.05;
    w->ball.confidence = 1.0;
    // A robot of ours whose bar the ball touches, moving with it, has it (also when its radio
    // does not say so).
    for (auto& r : view_mut(w->ours)) {
      if (!r.has_ball) r.has_ball = at_bar(r, w->ball, settings_.ours, bp.radius);
    }
  }
  w->ball.last_touched_by = static_cast<std::int16_t>(last_touch_);
  w->latency.vision = latency_.vision_delay();
  w->latency.loop = latency_.loop_delay(settings_.filter);
  w->latency.stamp_error = correction_;
  w->latency.starts = static_cast<std::uint32_t>(latency_.starts());
  return w;
}

}  // namespace tiki::worldmodel
