#include "tiki/worldmodel/world_builder.hpp"

#include <cmath>
#include <numbers>

#include "tiki/common/clock.hpp"
#include "tiki/common/seq.hpp"

namespace tiki::worldmodel {

namespace {

double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }

double dist(tiki_msg_Vec2 a, tiki_msg_Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

bool WorldBuilder::add_frame(const tiki_msg_VisionFrame& f) {
  CameraFrame& c = cameras_[f.camera_id];
  c.t_capture = f.t_capture;
  c.balls.assign(view(f.balls).begin(), view(f.balls).end());
  c.blue.assign(view(f.robots_blue).begin(), view(f.robots_blue).end());
  c.yellow.assign(view(f.robots_yellow).begin(), view(f.robots_yellow).end());
  c.used = true;
  t_newest_ = std::max(t_newest_, f.t_capture);
  for (const auto& [_, cam] : cameras_) {
    if (!cam.used && t_newest_ - cam.t_capture <= settings_.camera_timeout_s) return false;
  }
  return true;
}

void WorldBuilder::set_referee(const tiki_msg_RefereeState& r) {
  referee_defend_positive_x_ = r.we_defend_positive_x;
}

void WorldBuilder::set_feedback(const tiki_msg_RobotFeedback& f) {
  if (f.robot_id < 16) ball_in_dribbler_[f.robot_id] = f.ball_in_dribbler;
}

bool WorldBuilder::flipped() const {
  return referee_defend_positive_x_.value_or(settings_.default_defend_positive_x);
}

void WorldBuilder::update_track(Track& tr, tiki_msg_Vec2 pos, double orientation, double t,
                                double confidence) {
  const double dt = t - tr.t_seen;
  if (dt > 1e-4 && dt < settings_.keep_lost_s) {
    const double a = settings_.velocity_smoothing;
    tr.vel.x = (1 - a) * tr.vel.x + a * (pos.x - tr.pos.x) / dt;
    tr.vel.y = (1 - a) * tr.vel.y + a * (pos.y - tr.pos.y) / dt;
    tr.angular_vel = (1 - a) * tr.angular_vel + a * wrap(orientation - tr.orientation) / dt;
  } else if (dt >= settings_.keep_lost_s) {
    tr.vel = {0, 0};
    tr.angular_vel = 0;
  }
  if (dt > 1e-4 || tr.t_seen < -1e8) {
    tr.pos = pos;
    tr.orientation = orientation;
    tr.t_seen = t;
  }
  tr.confidence = confidence;
  tr.fresh = true;
}

void WorldBuilder::update_robots(bool blue, double t) {
  auto& tracks = blue ? blue_ : yellow_;
  for (auto& tr : tracks) tr.fresh = false;
  // Average each id over the cameras that see it now (orientation as a circular mean).
  struct Acc {
    double x = 0, y = 0, s = 0, c = 0, conf = 0;
    int n = 0;
  };
  std::array<Acc, 16> acc{};
  for (const auto& [_, cam] : cameras_) {
    if (t_newest_ - cam.t_capture > settings_.camera_timeout_s) continue;
    for (const auto& r : blue ? cam.blue : cam.yellow) {
      if (r.id >= 16) continue;
      Acc& a = acc[r.id];
      a.x += r.pos.x;
      a.y += r.pos.y;
      a.s += std::sin(r.orientation);
      a.c += std::cos(r.orientation);
      a.conf = std::max(a.conf, r.confidence);
      a.n++;
    }
  }
  for (std::size_t id = 0; id < 16; ++id) {
    if (acc[id].n == 0) continue;
    const Acc& a = acc[id];
    update_track(tracks[id], {a.x / a.n, a.y / a.n}, std::atan2(a.s, a.c), t, a.conf);
  }
}

void WorldBuilder::update_ball(double t) {
  ball_.fresh = false;
  // The candidate closest to where the ball was; the most confident one when it was lost.
  const tiki_msg_VisionBall* best = nullptr;
  double best_score = -1e9;
  const bool tracking = t - ball_.t_seen < settings_.keep_lost_s;
  for (const auto& [_, cam] : cameras_) {
    if (t_newest_ - cam.t_capture > settings_.camera_timeout_s) continue;
    for (const auto& b : cam.balls) {
      const double score = tracking ? -dist(b.pos, ball_.pos) : b.confidence;
      if (score > best_score) {
        best_score = score;
        best = &b;
      }
    }
  }
  if (best == nullptr) return;
  // Average the detections of that same ball from overlapping cameras.
  double x = 0, y = 0, conf = 0;
  int n = 0;
  for (const auto& [_, cam] : cameras_) {
    if (t_newest_ - cam.t_capture > settings_.camera_timeout_s) continue;
    for (const auto& b : cam.balls) {
      if (dist(b.pos, best->pos) < 0.1) {
        x += b.pos.x;
        y += b.pos.y;
        conf = std::max(conf, b.confidence);
        n++;
      }
    }
  }
  update_track(ball_, {x / n, y / n}, 0.0, t, conf);
}

WorldSample WorldBuilder::build() {
  const double t = t_newest_;
  update_robots(true, t);
  update_robots(false, t);
  update_ball(t);
  for (auto& [_, cam] : cameras_) cam.used = false;

  WorldSample w(&tiki_msg_WorldState_desc);
  w->frame_id = ++frame_id_;
  w->t_capture = t;
  w->t_state = t;  // no prediction yet
  w->our_color = settings_.our_color;
  const bool flip = flipped();
  w->flipped = flip;
  const double sign = flip ? -1.0 : 1.0;
  auto fpos = [&](tiki_msg_Vec2 p) { return tiki_msg_Vec2{sign * p.x, sign * p.y}; };
  auto fang = [&](double a) { return flip ? wrap(a + std::numbers::pi) : a; };

  if (t - ball_.t_seen < settings_.keep_lost_s) {
    w->ball.pos = fpos(ball_.pos);
    w->ball.vel = fpos(ball_.vel);
    w->ball.visible = ball_.fresh;
    w->ball.confidence = ball_.confidence;
  }
  w->ball.last_touched_by = -100;

  const bool we_are_blue = settings_.our_color == tiki_msg_TEAM_BLUE;
  for (bool blue : {true, false}) {
    const auto& tracks = blue ? blue_ : yellow_;
    const bool ours = blue == we_are_blue;
    for (std::size_t id = 0; id < 16; ++id) {
      const Track& tr = tracks[id];
      if (t - tr.t_seen >= settings_.keep_lost_s) continue;
      tiki_msg_RobotState r{};
      r.id = static_cast<std::uint8_t>(id);
      r.pos = fpos(tr.pos);
      r.orientation = fang(tr.orientation);
      r.vel = fpos(tr.vel);
      r.angular_vel = tr.angular_vel;
      r.visible = tr.fresh;
      r.confidence = tr.confidence;
      r.has_ball = ours && ball_in_dribbler_[id];
      push(ours ? w->ours : w->theirs, r);
    }
  }
  return w;
}

}  // namespace tiki::worldmodel
