#include "tiki/worldmodel/world_builder.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "tiki/common/physics.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::worldmodel {

namespace {

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

}  // namespace

bool WorldBuilder::add_frame(const tiki_msg_VisionFrame& f) {
  Camera& c = cameras_[f.camera_id];
  c.t_capture = f.t_capture;
  c.used = true;
  t_newest_ = std::max(t_newest_, f.t_capture);
  const FilterSettings& fs = settings_.filter;
  for (const auto& r : view(f.robots_blue)) {
    if (r.id < model::kMaxRobotsPerTeam) blue_[r.id].measure(vec(r.pos), r.orientation, f.t_capture, fs);
  }
  for (const auto& r : view(f.robots_yellow)) {
    if (r.id < model::kMaxRobotsPerTeam) yellow_[r.id].measure(vec(r.pos), r.orientation, f.t_capture, fs);
  }
  update_ball(f);
  for (const auto& [_, cam] : cameras_) {
    if (!cam.used && t_newest_ - cam.t_capture <= settings_.camera_timeout_s) return false;
  }
  return true;
}

double WorldBuilder::nearest_robot(Vec2 p, double t, int* who) const {
  double best = 1e9;
  const bool we_are_blue = settings_.our_color == tiki_msg_TEAM_BLUE;
  for (int team = 0; team < 2; ++team) {
    const auto& tracks = team == 0 ? blue_ : yellow_;
    const bool ours = (team == 0) == we_are_blue;
    for (int id = 0; id < model::kMaxRobotsPerTeam; ++id) {
      const RobotTrack& r = tracks[static_cast<std::size_t>(id)];
      if (!r.initialised || t - r.t_seen > settings_.keep_lost_s) continue;
      const double d = (r.pos_at(t) - p).norm();
      if (d < best) {
        best = d;
        if (who != nullptr) *who = ours ? id : -(id + 1);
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
  const auto fields = [](const model::BallParams& p) {
    return std::array{p.acc_slide, p.acc_roll, p.k_switch, p.chip_damping_xy_first,
                      p.chip_damping_xy_others, p.chip_damping_z};
  };
  if (fields(b) == fields(ball_now_)) return false;
  ball_now_ = b;
  return true;
}

void WorldBuilder::update_ball(const tiki_msg_VisionFrame& f) {
  const auto balls = view(f.balls);
  if (balls.empty()) return;
  const model::BallParams& bp = ball_now_;
  // Several candidates: the one nearest the prediction while tracking, else the most confident.
  const bool tracking = ball_.initialised && f.t_capture - ball_.t_seen < settings_.keep_lost_s;
  const Vec2 predicted = tracking ? ball_.pos_at(f.t_capture, bp) : Vec2{};
  const tiki_msg_VisionBall* pick = nullptr;
  double best = 1e9;
  for (const auto& b : balls) {
    const double score = tracking ? (vec(b.pos) - predicted).norm() : -b.confidence;
    if (score < best) {
      best = score;
      pick = &b;
    }
  }
  if (!tracking) ball_.initialised = false;
  int kicker = -100;
  const double near = ball_.initialised ? nearest_robot(ball_.pos(), ball_.t, &kicker) : 1e9;
  if (auto kick = ball_.measure(vec(pick->pos), f.t_capture, near, bp, settings_.filter)) {
    kicks_++;
    last_touch_ = kicker;
    t_kick_ = kick->t;
    kick_speed_ = kick->speed;
    // The kick happened between the last detection before it and this one.
    fitting_ = true;
    since_kick_.clear();
    t_kick0_ = kick->t - 0.5 * (kick->t - ball_t_before_);
    p_kick0_ = kick->pos;
  }
  ball_t_before_ = f.t_capture;
  if (!fitting_) return;
  const Camera& cam = cameras_[f.camera_id];
  since_kick_.push_back({f.t_capture, vec(pick->pos), pick->z, cam.calibrated, cam.position, cam.height});
  // Fitted once there are enough detections to tell, and again with twice as many (a better flight).
  if (since_kick_.size() != kChipFrames && since_kick_.size() != 2 * kChipFrames) return;
  if (since_kick_.size() == 2 * kChipFrames) fitting_ = false;
  const KickFit fit = fit_kick(since_kick_, t_kick0_, p_kick0_, bp, settings_.filter.ball_sigma_pos);
  if (!fit.chip) {
    fitting_ = false;
    return;
  }
  if (!ball_.flight) chips_++;
  const double speed = std::hypot(fit.speed_xy, fit.speed_z);
  ball_.start_flight(model::ChipBall::kick(bp, p_kick0_, speed, std::atan2(fit.speed_z, fit.speed_xy),
                                           fit.direction),
                     t_kick0_);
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
    const bool ours = blue == we_are_blue;
    for (std::size_t id = 0; id < blue_.size(); ++id) {
      const RobotTrack& tr = tracks[id];
      if (!tr.initialised || t - tr.t_seen >= settings_.keep_lost_s) continue;
      tiki_msg_RobotState r{};
      r.id = static_cast<std::uint8_t>(id);
      r.pos = fpos(tr.pos_at(t));
      r.orientation = fang(tr.orientation_at(t));
      r.vel = fpos(tr.vel());
      r.angular_vel = tr.th.v;
      r.visible = t_newest_ - tr.t_seen < 0.05;
      r.confidence = 1.0;
      r.has_ball = ours && ball_in_dribbler_[id];
      push(ours ? w->ours : w->theirs, r);
    }
  }

  // A ball out of sight in one of our dribblers is held there.
  if (!ball_.initialised || t_newest_ - ball_.t_seen > 0.05) {
    const auto& mine = we_are_blue ? blue_ : yellow_;
    for (std::size_t id = 0; id < blue_.size(); ++id) {
      if (!ball_in_dribbler_[id] || !mine[id].initialised) continue;
      const double o = mine[id].orientation_at(t);
      ball_.hold(mine[id].pos_at(t) + Vec2{std::cos(o), std::sin(o)} * (settings_.ours.radius + bp.radius),
                 t);
      ball_.initialised = true;
      ball_.t_seen = t_newest_;
      last_touch_ = static_cast<int>(id);
      break;
    }
  }
  if (ball_.initialised && t - ball_.t_seen < settings_.keep_lost_s) {
    w->ball.pos = fpos(ball_.pos_at(t, bp));
    w->ball.vel = fpos(ball_.vel_at(t, bp));
    w->ball.z = ball_.height_at(t);
    if (ball_.flying_at(t)) {
      const double e = 1e-3;
      w->ball.vz = (ball_.height_at(t + e) - ball_.height_at(t - e)) / (2 * e);
    }
    w->ball.visible = t_newest_ - ball_.t_seen < 0.05;
    w->ball.confidence = 1.0;
  }
  w->ball.last_touched_by = static_cast<std::int16_t>(last_touch_);
  return w;
}

}  // namespace tiki::worldmodel
