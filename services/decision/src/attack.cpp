// The paper's decision for the robot at the ball: shoot when the open angle is wide enough and
// the shot search says no opponent (keeper included) gets the ball first (the aim held while it
// stays safe); else the best pass of the pass map (a chip only when it outscores the flat pass by
// a margin), held as chosen until it has looked invalid for several frames; else keep the ball:
// dribble towards the best option, within the rules' metre, and after keep_max_s take the best
// kick there is. The keeper's clearance of a ball in our defense area lives here too.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "geometry.hpp"
#include "paper.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/gpu_search/shot_search.hpp"

namespace tiki::decision::paper {

namespace {

constexpr double kAtBall = 0.35;  // m from the ball: the attacker has it at its feet
constexpr double kClearX = 0.25;   // of the half length behind the centre line: where the keeper clears to ...
constexpr double kClearY = 0.6;    // ... and of the half width out towards the ball's wing
constexpr double kAimHold = 0.15;  // m along the goal line the safe target may move before the aim follows
constexpr double kOpenHold = 0.5;  // of shot_open_angle: a shot under way goes on while this much stays open
constexpr double kHopeless = -0.3;  // s: a forced shot the opponents reach this much sooner is a pass instead

gpu_search::ShotInput shot_input(const Ctx& c) {
  gpu_search::ShotInput in;
  in.origin = c.ball;
  in.kick_speed = gpu_search::kShotKickSpeed;  // as tiki-passsearch's
  in.ball = c.ph.ball;
  in.their_params = c.ph.theirs;
  in.field = c.f.s.field;
  in.margin_threshold = c.t.shot_margin;
  return in;
}

std::string fmt(const char* f, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

tiki_msg_RobotIntent kick_at(const Ctx& c, const Robot& r, Vec2 target, tiki_msg_KickKind kind, double speed) {
  tiki_msg_RobotIntent in = c.f.intent(r, tiki_msg_INTENT_KICK);
  in.target = msg(target);
  in.kick_kind = kind == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
  in.kick_speed = speed;
  return in;
}

// The held pass still stands: its receiver is on the field, is not the robot at the ball, and a
// fresh pass map still has a pass to it along nearly the same lane. The held pass itself stays as
// it was chosen: a kick line and a receive point that moved every frame would never be lined up.
bool still_valid(const Ctx& c, const Robot& attacker) {
  const Cand& h = *c.st.held;
  if (c.player(h.receiver_id) == nullptr || h.receiver_id == attacker.id) return false;
  if (c.st.pass == nullptr) return false;  // nothing says the lane is open
  for (const Cand& p : c.st.pass->feasible) {
    if (p.receiver_id == h.receiver_id && p.kind == h.kind &&
        std::fabs(model::wrap_angle(p.direction - h.direction)) < c.t.lane_tolerance) {
      return true;
    }
  }
  return false;
}

}  // namespace

PaperPlay::Shot judge_shot(const Ctx& c) {
  gpu_search::ShotInput in = shot_input(c);
  gpu_search::ShotResult r;
  try {
    if (c.st.shot_rays != nullptr) {
      in.kick_speed = c.st.shot_rays->kick_speed;
      r = gpu_search::shot_from_rays(in, c.st.shot_rays->margin);
    } else {
      // Their keeper: the opponent inside their defense area nearest their goal.
      const auto area = c.f.s.field.their_defense_area();
      int keeper = -1;
      double best = 1e9;
      for (const auto& o : view(c.f.world.theirs)) {
        const double d = model::distance(vec(o.pos), c.f.s.field.their_goal());
        if (area.contains(vec(o.pos)) && d < best) {
          best = d;
          keeper = o.id;
        }
      }
      for (const auto& o : view(c.f.world.theirs)) in.theirs.push_back({o.id, vec(o.pos), vec(o.vel), o.id == keeper});
      in.rays = c.t.fallback_shot_rays;
      r = gpu_search::shot_search(in);
    }
  } catch (const std::invalid_argument&) {
    return {};
  }
  PaperPlay::Shot s;
  s.found = r.found;
  s.target = r.target;
  s.open_angle = r.open_angle;
  s.margin = r.margin;
  s.latest_target = r.latest_target;
  s.latest_margin = r.latest_margin;
  s.ok = r.found && r.open_angle >= c.t.shot_open_angle && r.margin >= c.t.shot_margin;
  return s;
}

std::optional<Cand> best_pass(const Ctx& c, int passer, bool stay_in_shot_zone) {
  if (c.st.pass == nullptr) return std::nullopt;
  std::optional<Cand> flat, chip;
  auto take = [&](const Cand& p) {
    if (p.receiver_id == passer || c.player(p.receiver_id) == nullptr) return;
    if (stay_in_shot_zone && backwards_from_shot_zone(c, p)) return;
    if (model::distance(vec(p.receive_point), c.ball) < c.t.pass_min_distance) return;
    if (!std::isfinite(p.receive_point.x) || !std::isfinite(p.receive_point.y) || !std::isfinite(p.score) ||
        !std::isfinite(p.margin) || !std::isfinite(p.kick_speed) || !std::isfinite(p.direction)) {
      return;  // no search sends these: the guard would stop the robots anyway
    }
    auto& slot = p.kind == tiki_msg_KICK_CHIP ? chip : flat;
    if (!slot || p.score > slot->score) slot = p;
  };
  if (c.st.pass->best_flat) take(*c.st.pass->best_flat);
  if (c.st.pass->best_chip) take(*c.st.pass->best_chip);
  for (const Cand& p : c.st.pass->feasible) take(p);
  if (chip && (!flat || chip->score > flat->score + c.t.chip_margin)) return chip;
  return flat;
}

bool pass_good(const Ctx& c, const Cand& p) {
  return p.score >= c.t.pass_min_score && p.margin >= c.t.pass_min_margin;
}

bool in_shot_zone(const Ctx& c, Vec2 p) { return model::distance(p, c.f.s.field.their_goal()) < c.t.shot_zone; }

bool backwards_from_shot_zone(const Ctx& c, const Cand& p) {
  return in_shot_zone(c, c.ball) && !in_shot_zone(c, vec(p.receive_point));
}

double refraction(Vec2 from, Vec2 at, Vec2 to) {
  const Vec2 a = from - at, b = to - at;
  if (a.norm() < 1e-6 || b.norm() < 1e-6) return 0;
  return std::acos(std::clamp(a.unit().dot(b.unit()), -1.0, 1.0));
}

tiki_msg_RobotIntent receive(const Ctx& c, const Robot& r, const Cand& p, double ball_arrival) {
  tiki_msg_RobotIntent in = c.f.intent(r, tiki_msg_INTENT_RECEIVE);
  const Vec2 at = vec(p.receive_point);
  in.target = p.receive_point;
  in.ball_arrival_time = ball_arrival;
  // One touch at the goal when the ball comes from near enough the goal's side for the front to
  // meet it (the kicker sends it along the heading): the goal's half away from their keeper.
  const Vec2 from = c.st.in_flight ? at - c.ball_vel : c.ball;
  const model::Field& field = c.f.s.field;
  double keeper_y = 0, nearest = 1e9;
  for (const auto& o : view(c.f.world.theirs)) {
    const double d = model::distance(vec(o.pos), field.their_goal());
    if (d < nearest) {
      nearest = d;
      keeper_y = o.pos.y;
    }
  }
  const Vec2 goal{field.half_length(), (keeper_y > 0 ? -0.25 : 0.25) * field.goal_width};
  if (refraction(from, at, goal) <= c.t.redirect_max_angle && at.x > 0) {
    in.has_redirect = true;
    in.redirect_target = msg(goal);
  }
  return in;
}

tiki_msg_RobotIntent clear(const Ctx& c, const Robot& keeper, Debug& dbg) {
  const model::Field& field = c.f.s.field;
  const auto cand = best_pass(c, keeper.id);
  const Vec2 wing{-field.half_length() * kClearX, (c.ball.y >= 0 ? 1.0 : -1.0) * field.half_width() * kClearY};
  const Vec2 to = cand ? vec(cand->receive_point) : wing;
  dbg.choice = tiki_msg_CHOICE_PASS;
  dbg.reason = cand ? fmt("keeper clears: chip to the best pass's point (%.1f, %.1f)", to.x, to.y)
                    : fmt("keeper clears: chip to the wing (%.1f, %.1f)", to.x, to.y);
  return kick_at(c, keeper, to, tiki_msg_KICK_CHIP, 0);
}

void attack(Ctx& c, const Robot& attacker, Intents& out, Debug& dbg) {
  auto& st = c.st;
  const model::Field& field = c.f.s.field;
  const bool at_ball = model::distance(vec(attacker.pos), c.ball) < kAtBall;

  if (st.held) {
    if (still_valid(c, attacker)) {
      st.held_invalid = 0;
    } else if (++st.held_invalid >= c.t.hold_invalid_frames || c.player(st.held->receiver_id) == nullptr ||
               st.held->receiver_id == attacker.id) {
      st.held.reset();
      st.held_invalid = 0;
    }
  }
  // Shooting: the aim is held while it stays near the safe target (a kick lines up on a fixed
  // line), and the shot goes on while part of the open angle stays.
  const PaperPlay::Shot& shot = st.shot;
  const bool shooting = shot.ok || (st.aim && shot.found && shot.margin >= c.t.shot_margin &&
                                    shot.open_angle >= kOpenHold * c.t.shot_open_angle);
  if (!shooting) st.aim.reset();
  if (shooting) {
    if (!st.aim || model::distance(*st.aim, shot.target) > kAimHold) st.aim = shot.target;
    st.held.reset();
    st.keeping = false;
    out.push_back(kick_at(c, attacker, *st.aim, tiki_msg_KICK_FLAT, 0));
    dbg.choice = tiki_msg_CHOICE_SHOOT;
    dbg.reason = fmt("shoot: open %.2f rad, margin %.2f s", shot.open_angle, shot.margin);
    return;
  }
  if (!st.held) {
    const auto cand = best_pass(c, attacker.id, true);
    if (cand && pass_good(c, *cand)) {
      st.held = cand;
      st.held_frames = 0;
    }
  }
  // After keep_max_s at the ball, the best kick there is, whatever its score: in the shot zone
  // the shot the opponents reach latest, elsewhere the best pass.
  const bool forced = st.keeping && at_ball && c.f.now - st.keep_since > c.t.keep_max_s;
  if (!st.held && forced && in_shot_zone(c, c.ball) && shot.latest_margin > kHopeless) {
    st.keeping = false;
    out.push_back(kick_at(c, attacker, shot.latest_target, tiki_msg_KICK_FLAT, 0));
    dbg.choice = tiki_msg_CHOICE_SHOOT;
    dbg.reason = fmt("kept too long in the shot zone: shot where they are latest, margin %.2f s, open %.2f rad",
                     shot.latest_margin, shot.open_angle);
    return;
  }
  if (!st.held && forced) {
    const auto cand = best_pass(c, attacker.id);
    if (cand) {
      st.held = cand;
      st.held_frames = 0;
    }
  }
  if (st.held) {
    const Cand& p = *st.held;
    const Robot* receiver = c.player(p.receiver_id);
    const Timing tm = time_pass(c, p, &attacker, receiver, false);
    out.push_back(kick_at(c, attacker, vec(p.receive_point), p.kind, tm.speed));
    if (receiver != nullptr) out.push_back(receive(c, *receiver, p, tm.ball_arrival));
    ++st.held_frames;
    st.keeping = false;
    dbg.choice = tiki_msg_CHOICE_PASS;
    dbg.reason = fmt(p.kind == tiki_msg_KICK_CHIP ? "chip pass: score %.2f, margin %.2f s"
                                                  : "flat pass: score %.2f, margin %.2f s",
                     p.score, p.margin);
    if (forced) dbg.reason = "kept too long: " + dbg.reason;
    return;
  }
  if (forced) {  // nothing to pass to: at the goal anyway
    st.keeping = false;
    out.push_back(kick_at(c, attacker, shot.found ? shot.target : field.their_goal(), tiki_msg_KICK_FLAT, 0));
    dbg.choice = tiki_msg_CHOICE_SHOOT;
    dbg.reason = fmt("kept too long: shot, open %.2f rad, margin %.2f s", shot.open_angle, shot.margin);
    return;
  }
  // Keep: dribble from where the ball was taken towards the best pass's point (or their goal).
  if (!st.keeping || model::distance(c.ball, st.keep_from) > c.t.dribble_distance + kAtBall) {
    st.keeping = true;
    st.keep_from = c.ball;
    st.keep_since = c.f.now;
  }
  if (!at_ball) st.keep_since = c.f.now;  // the clock runs at the ball only
  const auto cand = best_pass(c, attacker.id, true);
  const Vec2 toward = cand ? vec(cand->receive_point) : field.their_goal();
  const Vec2 d = toward - st.keep_from;
  Vec2 target = st.keep_from + (d.norm() > 1e-6 ? d.unit() : Vec2{1, 0}) * c.t.dribble_distance;
  target = on_floor(field.out_of_defense_area(field.their_defense_area().grown(rules::kDefenseAreaMargin + 0.15), target), field);
  tiki_msg_RobotIntent in = c.f.intent(attacker, tiki_msg_INTENT_DRIBBLE_TO);
  in.target = msg(target);
  out.push_back(in);
  dbg.choice = tiki_msg_CHOICE_KEEP;
  dbg.reason = cand ? fmt("keep: best pass scores %.2f, margin %.2f s", cand->score, cand->margin)
                    : fmt("keep: no pass; shot open %.2f rad, margin %.2f s", shot.open_angle, shot.margin);
}

}  // namespace tiki::decision::paper
