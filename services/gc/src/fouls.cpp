#include "tiki/gc/fouls.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "league.hpp"

namespace tiki::gc {

namespace {

using R = ssl::Referee;
using E = ssl::GameEvent;
using model::Vec2;

double distance_to_rect(Vec2 p, const model::RectT<double>& r) {
  const double dx = std::max({r.min.x - p.x, 0.0, p.x - r.max.x});
  const double dy = std::max({r.min.y - p.y, 0.0, p.y - r.max.y});
  return std::hypot(dx, dy);
}

bool stopped(R::Command c) { return c == R::STOP; }

// m/s a robot must drive into another for a push (slower is leaning on it).
constexpr double kPushSpeed = 0.1;

// The opponents' kickoff or free kick before the ball is in play.
bool set_piece_waiting(const Situation& g) {
  if (g.in_play || g.set_piece == Team::Unknown) return false;
  switch (g.command) {
    case R::PREPARE_KICKOFF_BLUE: case R::PREPARE_KICKOFF_YELLOW:
    case R::DIRECT_FREE_BLUE: case R::DIRECT_FREE_YELLOW:
    case R::NORMAL_START:
      return true;
    default:
      return false;
  }
}

Foul make(E::Type type, Team offender, bool stops, Sanction sanction, Vec2 where) {
  Foul f;
  f.event.set_type(type);
  f.offender = offender;
  f.stops = stops;
  f.sanction = sanction;
  f.where = where;
  return f;
}

}  // namespace

model::RectT<double> AutoRef::defense_area(Team defender, bool blue_positive) const {
  // The field's "ours" is at -x: mirror it when this team defends +x.
  const bool positive = (defender == Team::Blue) == blue_positive;
  return positive ? s_.field.their_defense_area() : s_.field.our_defense_area();
}

int AutoRef::goalie_of(Team t, const Situation& g) const {
  return t == Team::Blue ? g.blue_goalie : g.yellow_goalie;
}

bool AutoRef::reported_once(int kind, Bot bot) {
  return !reported_.insert({kind, bot.first, bot.second}).second;
}

void AutoRef::new_phase() {
  reported_.clear();
  interfering_since_.clear();
  dribble_from_.clear();
  ball_in_area_since_.reset();
}

std::vector<Foul> AutoRef::check(const Truth& now, const Situation& g, double t) {
  std::vector<Foul> out;
  if (g.command != R::HALT) {
    check_stop(now, g, out);
    check_set_piece(now, g, out);
    check_placement(now, g, t, out);
    check_touches(now, g, t, out);
    if (have_prev_) {  // these compare with the sample before
      check_kick(now, g, out);
      check_contacts(now, g, out);
      check_ball_boundary(now, g, out);
    }
  }
  prev_ = now;
  have_prev_ = true;
  return out;
}

void AutoRef::check_kick(const Truth& now, const Situation& g, std::vector<Foul>& out) {
  (void)g;
  if (now.kicks <= prev_.kicks) return;
  // The kick's own speed where the source measured it (the simulator's, or the cameras' over the
  // kick's first tenth of a second), else the ball's now.
  const double speed = now.last_kick_speed > 0 ? now.last_kick_speed : std::hypot(now.ball_vel.norm(), now.ball_vz);
  if (speed <= s_.kick_speed_max) return;
  Foul f = make(E::BOT_KICKED_BALL_TOO_FAST, now.last_kick_team, true, Sanction::FreeKick, now.ball);
  auto* m = f.event.mutable_bot_kicked_ball_too_fast();
  m->set_by_team(league(now.last_kick_team));
  if (now.last_kick_id >= 0) m->set_by_bot(static_cast<std::uint32_t>(now.last_kick_id));
  set_vec(m->mutable_location(), now.ball);
  m->set_initial_ball_speed(static_cast<float>(speed));
  m->set_chipped(now.ball_vz > 0.0 || now.ball_z > s_.ball_radius);
  out.push_back(std::move(f));
}

// STOP (and the set pieces before play): speed, the ball's distance, the opponents' defense area.
void AutoRef::check_stop(const Truth& now, const Situation& g, std::vector<Foul>& out) {
  if (g.since_command_s < s_.grace_s) return;
  const bool stop = stopped(g.command);
  const bool before_play = stop || (set_piece_waiting(g) && g.command != R::PREPARE_KICKOFF_BLUE &&
                                    g.command != R::PREPARE_KICKOFF_YELLOW);
  for (const auto& r : now.robots) {
    if (r.team == Team::Unknown) continue;
    const Bot bot{r.team, r.id};
    if (stop && r.vel.norm() > s_.stop_speed_max && !reported_once(E::BOT_TOO_FAST_IN_STOP, bot)) {
      Foul f = make(E::BOT_TOO_FAST_IN_STOP, r.team, false, Sanction::None, now.ball);
      auto* m = f.event.mutable_bot_too_fast_in_stop();
      m->set_by_team(league(r.team));
      m->set_by_bot(static_cast<std::uint32_t>(r.id));
      set_vec(m->mutable_location(), r.pos);
      m->set_speed(static_cast<float>(r.vel.norm()));
      out.push_back(std::move(f));
    }
    // The rules leave STOP's distance to the referee's judgement (a rolling ball may come close):
    // only a ball at rest counts, and the event is the league's minor unsporting behaviour.
    const double d = model::distance(r.pos, now.ball);
    if (stop && d < s_.ball_distance && now.ball_vel.norm() < 0.1 &&
        !reported_once(E::UNSPORTING_BEHAVIOR_MINOR, bot)) {
      Foul f = make(E::UNSPORTING_BEHAVIOR_MINOR, r.team, false, Sanction::None, now.ball);
      auto* m = f.event.mutable_unsporting_behavior_minor();
      m->set_by_team(league(r.team));
      char reason[96];
      std::snprintf(reason, sizeof reason, "bot %d %.2f m from the ball in STOP", r.id, d);
      m->set_reason(reason);
      out.push_back(std::move(f));
    }
    if (before_play) {
      const double da =
          distance_to_rect(r.pos, defense_area(other(r.team), g.blue_positive)) - s_.robot_radius;
      if (da < rules::kDefenseAreaMargin &&
          !reported_once(E::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA, bot)) {
        Foul f = make(E::ATTACKER_TOO_CLOSE_TO_DEFENSE_AREA, r.team, false, Sanction::None, now.ball);
        auto* m = f.event.mutable_attacker_too_close_to_defense_area();
        m->set_by_team(league(r.team));
        m->set_by_bot(static_cast<std::uint32_t>(r.id));
        set_vec(m->mutable_location(), r.pos);
        m->set_distance(static_cast<float>(da));
        set_vec(m->mutable_ball_location(), now.ball);
        out.push_back(std::move(f));
      }
    }
  }
}

// The opponents' kickoff or free kick: every defender 0.5 m from the ball (centre to ball).
void AutoRef::check_set_piece(const Truth& now, const Situation& g, std::vector<Foul>& out) {
  if (!set_piece_waiting(g) || g.since_command_s < s_.grace_s) return;
  for (const auto& r : now.robots) {
    if (r.team != other(g.set_piece)) continue;
    const double d = model::distance(r.pos, now.ball);
    if (d >= s_.ball_distance || reported_once(E::DEFENDER_TOO_CLOSE_TO_KICK_POINT, {r.team, r.id})) {
      continue;
    }
    Foul f = make(E::DEFENDER_TOO_CLOSE_TO_KICK_POINT, r.team, false, Sanction::None, now.ball);
    auto* m = f.event.mutable_defender_too_close_to_kick_point();
    m->set_by_team(league(r.team));
    m->set_by_bot(static_cast<std::uint32_t>(r.id));
    set_vec(m->mutable_location(), r.pos);
    m->set_distance(static_cast<float>(d));
    out.push_back(std::move(f));
  }
}

// Ball placement: the other team keeps 0.5 m from the line ball - target, after the grace time.
void AutoRef::check_placement(const Truth& now, const Situation& g, double t, std::vector<Foul>& out) {
  const bool placing = g.command == R::BALL_PLACEMENT_BLUE || g.command == R::BALL_PLACEMENT_YELLOW;
  if (!placing || !g.placement_target) {
    interfering_since_.clear();
    return;
  }
  for (const auto& r : now.robots) {
    if (r.team != other(g.set_piece)) continue;
    const Bot bot{r.team, r.id};
    if (model::distance_to_segment(r.pos, now.ball, *g.placement_target) >= rules::kPlacementLineDistance) {
      interfering_since_.erase(bot);
      continue;
    }
    const double since = interfering_since_.emplace(bot, t).first->second;
    if (t - since <= s_.grace_s || reported_once(E::BOT_INTERFERED_PLACEMENT, bot)) continue;
    Foul f = make(E::BOT_INTERFERED_PLACEMENT, r.team, false, Sanction::None, now.ball);
    auto* m = f.event.mutable_bot_interfered_placement();
    m->set_by_team(league(r.team));
    m->set_by_bot(static_cast<std::uint32_t>(r.id));
    set_vec(m->mutable_location(), r.pos);
    out.push_back(std::move(f));
  }
}

// Who touches the ball in play: attackers in the opponents' area, defenders in their own, the
// kicker twice, a robot dribbling too far, the ball kept in a defense area.
void AutoRef::check_touches(const Truth& now, const Situation& g, double t, std::vector<Foul>& out) {
  if (!g.in_play) {
    dribble_from_.clear();
    ball_in_area_since_.reset();
    kicker_left_ = false;
    return;
  }
  if (g.kicker != kicker_) {
    kicker_ = g.kicker;
    kicker_left_ = false;
  }
  const bool kicker_known = g.kicker.has_value();
  for (const auto& r : now.robots) {
    if (r.team == Team::Unknown) continue;
    const Bot bot{r.team, r.id};
    if (kicker_known && bot == *g.kicker && !r.ball_contact) kicker_left_ = true;
    if (!r.ball_contact) {
      dribble_from_.erase(bot);
      continue;
    }
    // Partly inside: the robot's body overlaps the area.
    const double in_theirs = s_.robot_radius -
                             distance_to_rect(r.pos, defense_area(other(r.team), g.blue_positive));
    if (in_theirs > 0 && !reported_once(E::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA, bot)) {
      Foul f = make(E::ATTACKER_TOUCHED_BALL_IN_DEFENSE_AREA, r.team, true, Sanction::FreeKick, now.ball);
      auto* m = f.event.mutable_attacker_touched_ball_in_defense_area();
      m->set_by_team(league(r.team));
      m->set_by_bot(static_cast<std::uint32_t>(r.id));
      set_vec(m->mutable_location(), r.pos);
      m->set_distance(static_cast<float>(in_theirs));
      out.push_back(std::move(f));
    }
    const double in_ours =
        s_.robot_radius - distance_to_rect(r.pos, defense_area(r.team, g.blue_positive));
    if (in_ours > 0 && r.id != goalie_of(r.team, g) && !reported_once(E::DEFENDER_IN_DEFENSE_AREA, bot)) {
      Foul f = make(E::DEFENDER_IN_DEFENSE_AREA, r.team, true, Sanction::Penalty, now.ball);
      auto* m = f.event.mutable_defender_in_defense_area();
      m->set_by_team(league(r.team));
      m->set_by_bot(static_cast<std::uint32_t>(r.id));
      set_vec(m->mutable_location(), r.pos);
      m->set_distance(static_cast<float>(in_ours));
      out.push_back(std::move(f));
    }
    if (kicker_known && bot == *g.kicker && kicker_left_ &&
        !reported_once(E::ATTACKER_DOUBLE_TOUCHED_BALL, bot)) {
      Foul f = make(E::ATTACKER_DOUBLE_TOUCHED_BALL, r.team, true, Sanction::FreeKick, now.ball);
      auto* m = f.event.mutable_attacker_double_touched_ball();
      m->set_by_team(league(r.team));
      m->set_by_bot(static_cast<std::uint32_t>(r.id));
      set_vec(m->mutable_location(), now.ball);
      out.push_back(std::move(f));
    }
    const Vec2 start = dribble_from_.emplace(bot, now.ball).first->second;
    if (model::distance(start, now.ball) > rules::kMaxDribbleDistance &&
        !reported_once(E::BOT_DRIBBLED_BALL_TOO_FAR, bot)) {
      Foul f = make(E::BOT_DRIBBLED_BALL_TOO_FAR, r.team, true, Sanction::FreeKick, start);
      auto* m = f.event.mutable_bot_dribbled_ball_too_far();
      m->set_by_team(league(r.team));
      m->set_by_bot(static_cast<std::uint32_t>(r.id));
      set_vec(m->mutable_start(), start);
      set_vec(m->mutable_end(), now.ball);
      out.push_back(std::move(f));
    }
  }
  // The ball kept in a defense area (by its keeper) beyond the rules' time.
  std::optional<Team> area;
  for (Team team : {Team::Blue, Team::Yellow}) {
    if (defense_area(team, g.blue_positive).contains(now.ball)) area = team;
  }
  if (!area) {
    ball_in_area_since_.reset();
  } else if (!ball_in_area_since_ || ball_in_area_since_->first != *area) {
    ball_in_area_since_ = std::make_pair(*area, t);
  } else if (t - ball_in_area_since_->second > rules::kKeeperHoldS &&
             !reported_once(E::KEEPER_HELD_BALL, {*area, goalie_of(*area, g)})) {
    Foul f = make(E::KEEPER_HELD_BALL, *area, true, Sanction::FreeKick, now.ball);
    auto* m = f.event.mutable_keeper_held_ball();
    m->set_by_team(league(*area));
    set_vec(m->mutable_location(), now.ball);
    m->set_duration(static_cast<float>(t - ball_in_area_since_->second));
    out.push_back(std::move(f));
  }
}

// Robots of both teams that touch: a crash at the moment of contact (by the speeds just before),
// a push while the contact lasts.
void AutoRef::check_contacts(const Truth& now, const Situation& g, std::vector<Foul>& out) {
  (void)g;
  const double touch = 2 * s_.robot_radius + s_.contact_margin;
  auto before = [&](const TruthRobot& r) -> const TruthRobot* {
    for (const auto& p : prev_.robots) {
      if (p.team == r.team && p.id == r.id) return &p;
    }
    return nullptr;
  };
  std::map<std::pair<Bot, Bot>, std::pair<Vec2, Vec2>> still;
  for (const auto& b : now.robots) {
    if (b.team != Team::Blue) continue;
    for (const auto& y : now.robots) {
      if (y.team != Team::Yellow || model::distance(b.pos, y.pos) > touch) continue;
      const auto key = std::make_pair(Bot{b.team, b.id}, Bot{y.team, y.id});
      const TruthRobot* pb = before(b);
      const TruthRobot* py = before(y);
      if (pb == nullptr || py == nullptr) continue;
      const auto known = push_from_.find(key);
      if (known == push_from_.end()) {
        // New contact: the closing speed along the line between the centres, just before.
        const Vec2 n = (py->pos - pb->pos).unit();
        const double closing = (pb->vel - py->vel).dot(n);
        const double diff = std::abs(pb->vel.norm() - py->vel.norm());
        const double angle = std::acos(std::clamp(pb->vel.unit().dot(py->vel.unit()), -1.0, 1.0));
        const Vec2 at = (b.pos + y.pos) * 0.5;
        if (closing > rules::kCrashSpeed && diff < rules::kCrashDrawnDifference) {
          Foul f = make(E::BOT_CRASH_DRAWN, Team::Unknown, false, Sanction::None, at);
          auto* m = f.event.mutable_bot_crash_drawn();
          m->set_bot_blue(static_cast<std::uint32_t>(b.id));
          m->set_bot_yellow(static_cast<std::uint32_t>(y.id));
          set_vec(m->mutable_location(), at);
          m->set_crash_speed(static_cast<float>(closing));
          m->set_speed_diff(static_cast<float>(diff));
          m->set_crash_angle(static_cast<float>(angle));
          out.push_back(std::move(f));
        } else if (closing > rules::kCrashSpeed) {
          const bool blue_faster = pb->vel.norm() > py->vel.norm();
          const Team by = blue_faster ? Team::Blue : Team::Yellow;
          Foul f = make(E::BOT_CRASH_UNIQUE, by, false, Sanction::None, at);
          auto* m = f.event.mutable_bot_crash_unique();
          m->set_by_team(league(by));
          m->set_violator(static_cast<std::uint32_t>(blue_faster ? b.id : y.id));
          m->set_victim(static_cast<std::uint32_t>(blue_faster ? y.id : b.id));
          set_vec(m->mutable_location(), at);
          m->set_crash_speed(static_cast<float>(closing));
          m->set_speed_diff(static_cast<float>(diff));
          m->set_crash_angle(static_cast<float>(angle));
          out.push_back(std::move(f));
        }
        still[key] = {b.pos, y.pos};
        continue;
      }
      // A push: one robot drives on into the other, which goes back; the way is counted from where
      // that began (robots that touch while driving side by side or apart push nobody).
      const Vec2 n = (y.pos - b.pos).unit();  // blue towards yellow
      const bool blue_drives = b.vel.dot(n) > kPushSpeed && y.vel.dot(n) > 0;
      const bool yellow_drives = -y.vel.dot(n) > kPushSpeed && -b.vel.dot(n) > 0;
      if (!blue_drives && !yellow_drives) {
        still[key] = {b.pos, y.pos};
        continue;
      }
      still[key] = known->second;
      const double yellow_back = (y.pos - known->second.second).dot(n);
      const double blue_back = -(b.pos - known->second.first).dot(n);
      const bool yellow_pushed = blue_drives && yellow_back > rules::kPushDistance;
      const bool blue_pushed = yellow_drives && blue_back > rules::kPushDistance;
      if (!yellow_pushed && !blue_pushed) continue;
      const Team by = yellow_pushed ? Team::Blue : Team::Yellow;
      const Bot violator = yellow_pushed ? key.first : key.second;
      if (reported_once(E::BOT_PUSHED_BOT, violator)) continue;
      Foul f = make(E::BOT_PUSHED_BOT, by, false, Sanction::None, now.ball);
      auto* m = f.event.mutable_bot_pushed_bot();
      m->set_by_team(league(by));
      m->set_violator(static_cast<std::uint32_t>(violator.second));
      m->set_victim(static_cast<std::uint32_t>(yellow_pushed ? y.id : b.id));
      set_vec(m->mutable_location(), (b.pos + y.pos) * 0.5);
      m->set_pushed_distance(static_cast<float>(std::max(yellow_back, blue_back)));
      out.push_back(std::move(f));
    }
  }
  push_from_ = std::move(still);
}

// A ball that leaves the field's boundary (over the wall: chipped) is the last kicker's foul.
void AutoRef::check_ball_boundary(const Truth& now, const Situation& g, std::vector<Foul>& out) {
  (void)g;
  const double hx = s_.field.half_length() + s_.field.boundary;
  const double hy = s_.field.half_width() + s_.field.boundary;
  const bool out_now = std::abs(now.ball.x) > hx || std::abs(now.ball.y) > hy;
  const bool out_before = std::abs(prev_.ball.x) > hx || std::abs(prev_.ball.y) > hy;
  const Team by = now.last_touch_team;
  if (!out_now || out_before || by == Team::Unknown) return;
  if (reported_once(E::BOUNDARY_CROSSING, {by, now.last_touch_id})) return;
  Foul f = make(E::BOUNDARY_CROSSING, by, true, Sanction::FreeKick, prev_.ball);
  auto* m = f.event.mutable_boundary_crossing();
  m->set_by_team(league(by));
  set_vec(m->mutable_location(), now.ball);
  out.push_back(std::move(f));
}

}  // namespace tiki::gc
