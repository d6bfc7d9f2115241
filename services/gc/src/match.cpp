#include "tiki/gc/match.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

namespace tiki::gc {

namespace {

using R = ssl::Referee;

std::uint64_t us(double t) { return t > 0 ? static_cast<std::uint64_t>(std::llround(t * 1e6)) : 0; }

ssl::Team league(Team t) {
  switch (t) {
    case Team::Blue: return ssl::BLUE;
    case Team::Yellow: return ssl::YELLOW;
    default: return ssl::UNKNOWN;
  }
}

void set_vec(ssl::Vector2* v, model::Vec2 p) {
  v->set_x(static_cast<float>(p.x));
  v->set_y(static_cast<float>(p.y));
}

double sign(double v) { return v < 0 ? -1.0 : 1.0; }

}  // namespace

Team other(Team t) {
  switch (t) {
    case Team::Blue: return Team::Yellow;
    case Team::Yellow: return Team::Blue;
    default: return Team::Unknown;
  }
}

const char* name_of(Team t) {
  switch (t) {
    case Team::Blue: return "blue";
    case Team::Yellow: return "yellow";
    default: return "unknown";
  }
}

Match::Match(Settings settings, double t_start)
    : s_(std::move(settings)),
      t_start_(t_start),
      t_(t_start),
      stage_start_(t_start),
      command_time_(t_start),
      blue_positive_(s_.blue_on_positive_half) {
  const auto& f = s_.field;
  if (!(f.length > 0 && f.width > 0 && f.goal_width > 0 && f.goal_width < f.width)) {
    throw std::invalid_argument("field: length, width and goal width must be > 0, the goal narrower");
  }
  if (!(s_.ball_radius > 0 && s_.goal_height > 0)) {
    throw std::invalid_argument("ball radius and goal height must be > 0");
  }
  if (!(s_.half_s > 0 && s_.half_time_s >= 0 && s_.halt_s >= 0 && s_.stop_s >= 0 &&
        s_.kickoff_delay_s >= 0 && s_.stop_grace_s >= 0 && s_.placement_retry_s > 0)) {
    throw std::invalid_argument(
        "half_s and placement_retry_s must be > 0; half_time_s, halt_s, stop_s, kickoff_delay_s and "
        "stop_grace_s >= 0");
  }
  if (!(s_.placement_offset >= 0 && s_.placement_offset < f.half_width() &&
        s_.placement_tolerance > 0 && s_.placement_attempts >= 0)) {
    throw std::invalid_argument("placement offset must lie inside the field, its tolerance be > 0");
  }
  if (!(s_.stop_speed_max > 0 && s_.kick_speed_max > 0)) {
    throw std::invalid_argument("speed limits must be > 0");
  }
  if (s_.first_kickoff == Team::Unknown) throw std::invalid_argument("first kickoff: blue or yellow");
  if (s_.max_events == 0) s_.max_events = 1;
  next_command_ = R::STOP;
  schedule(Step::FirstStop, t_start + s_.halt_s);
}

bool Match::running() const {
  switch (command_) {
    case R::NORMAL_START:
    case R::FORCE_START:
    case R::DIRECT_FREE_BLUE:
    case R::DIRECT_FREE_YELLOW:
      return true;
    default:
      return false;
  }
}

Team Match::defender_of(bool positive_x) const {
  return positive_x == blue_positive_ ? Team::Blue : Team::Yellow;
}

Match::Command Match::kickoff_of(Team t) const {
  return t == Team::Yellow ? R::PREPARE_KICKOFF_YELLOW : R::PREPARE_KICKOFF_BLUE;
}

Match::Command Match::free_kick_of(Team t) const {
  return t == Team::Yellow ? R::DIRECT_FREE_YELLOW : R::DIRECT_FREE_BLUE;
}

void Match::set_command(Command c, double t, std::optional<Command> next) {
  command_ = c;
  next_command_ = next;
  ++counter_;
  command_time_ = t;
  changed_ = true;
  if (c == R::STOP) too_fast_reported_.clear();
  if (next) {
    spdlog::info("command {} #{} (next {})", R::Command_Name(c), counter_, R::Command_Name(*next));
  } else {
    spdlog::info("command {} #{}", R::Command_Name(c), counter_);
  }
}

void Match::set_stage(Stage s, double t) {
  stage_ = s;
  stage_start_ = t;
  changed_ = true;
  spdlog::info("stage {} (blue on the {} half, score blue {} : {} yellow)", R::Stage_Name(s),
               blue_positive_ ? "+x" : "-x", blue_.goals, yellow_.goals);
}

double Match::stage_time_left(double t) const {
  double length = 0;
  if (stage_ == R::NORMAL_FIRST_HALF || stage_ == R::NORMAL_SECOND_HALF) length = s_.half_s;
  else if (stage_ == R::NORMAL_HALF_TIME) length = s_.half_time_s;
  else return 0;
  return std::max(0.0, length - (t - stage_start_));
}

void Match::update(double t) {
  t_ = std::max(t_, t);
  if ((stage_ == R::NORMAL_FIRST_HALF || stage_ == R::NORMAL_SECOND_HALF) &&
      t_ - stage_start_ >= s_.half_s) {
    designated_.reset();
    pending_kick_.reset();
    if (stage_ == R::NORMAL_FIRST_HALF) {
      blue_positive_ = !blue_positive_;  // the teams change ends at half time
      set_stage(R::NORMAL_HALF_TIME, t_);
      set_command(R::HALT, t_);
      schedule(Step::SecondHalf, t_ + s_.half_time_s);
    } else {
      set_stage(R::POST_GAME, t_);
      set_command(R::HALT, t_);
      schedule(Step::None, 0);
      spdlog::info("final score: blue {} : {} yellow", blue_.goals, yellow_.goals);
    }
  }
  // Each step schedules the next one later (or retries later), so this ends.
  while (step_ != Step::None && t_ >= step_at_) do_step(t_);
}

void Match::do_step(double t) {
  const Step step = step_;
  step_ = Step::None;
  switch (step) {
    case Step::None:
      break;
    case Step::FirstStop:
      restart_team_ = stage_ == R::NORMAL_SECOND_HALF_PRE ? other(s_.first_kickoff) : s_.first_kickoff;
      restart_spot_ = {0, 0};
      placement_tries_ = 0;
      teleport(restart_spot_);
      set_command(R::STOP, t, kickoff_of(restart_team_));
      schedule(Step::Kickoff, t + s_.stop_s);
      break;
    case Step::Kickoff:
      if (!placed(Step::Kickoff, t)) break;
      set_command(kickoff_of(restart_team_), t, R::NORMAL_START);
      schedule(Step::KickoffStart, t + s_.kickoff_delay_s);
      break;
    case Step::KickoffStart:
      // A half begins with its kickoff's NORMAL_START (its stage time runs from here).
      if (stage_ == R::NORMAL_FIRST_HALF_PRE) set_stage(R::NORMAL_FIRST_HALF, t);
      else if (stage_ == R::NORMAL_SECOND_HALF_PRE) set_stage(R::NORMAL_SECOND_HALF, t);
      set_command(R::NORMAL_START, t);
      break;
    case Step::FreeKick:
      if (!placed(Step::FreeKick, t)) break;
      set_command(free_kick_of(restart_team_), t);
      break;
    case Step::SecondHalf:
      set_stage(R::NORMAL_SECOND_HALF_PRE, t);
      next_command_ = R::STOP;  // still HALT, as during the break
      schedule(Step::FirstStop, t + s_.halt_s);
      break;
  }
}

// Before a restart: the ball must lie at its spot (when the truth shows it); if not, the teleport is
// sent again and the restart waits, a few times, then goes ahead anyway.
bool Match::placed(Step retry, double t) {
  if (!have_truth_) return true;
  const double off = model::distance(last_.ball, restart_spot_);
  if (off <= s_.placement_tolerance) return true;
  if (placement_tries_ >= s_.placement_attempts) {
    spdlog::warn("ball still {:.2f} m from its spot ({:.2f}, {:.2f}) after {} teleports: restarting",
                 off, restart_spot_.x, restart_spot_.y, placement_tries_);
    return true;
  }
  ++placement_tries_;
  teleport(restart_spot_);
  schedule(retry, t + s_.placement_retry_s);
  return false;
}

void Match::teleport(model::Vec2 p) { teleports_.push_back({p}); }

void Match::raise(ssl::GameEvent e, double t, bool stoppage) {
  e.set_created_timestamp(us(t));
  e.set_id("tiki-gc-" + std::to_string(++event_id_));
  const std::string type = ssl::GameEvent::Type_Name(e.type());
  ++event_counts_[type];
  spdlog::info("game event {}", e.ShortDebugString());
  // A stoppage starts a new list: the packet names what led to the current command.
  if (stoppage) events_.clear();
  events_.push_back(std::move(e));
  if (events_.size() > s_.max_events) events_.erase(events_.begin());
  changed_ = true;
}

void Match::on_truth(const Truth& truth, double t) {
  update(t);
  if (have_truth_) {
    // Possession over the interval belongs to the last touch at its start; a gap in the truth
    // (the simulator paused) is not counted beyond half a second.
    if (running()) {
      const double dt = std::clamp(t_ - last_truth_t_, 0.0, 0.5);
      if (last_.last_touch_team == Team::Unknown) unknown_possession_s_ += dt;
      else stats_mut(last_.last_touch_team).possession_s += dt;
    }
    check_kicks(truth, t_);
    track_touches(truth);
  } else {
    first_t_sim_ = truth.t_sim;
  }
  check_stop_speed(truth, t_);
  check_ball(truth, t_);
  last_ = truth;
  have_truth_ = true;
  last_truth_t_ = t_;
  ++truth_samples_;
}

void Match::check_kicks(const Truth& truth, double t) {
  if (truth.kicks <= last_.kicks) return;  // none, or the simulator restarted (a new baseline)
  const std::uint32_t n = truth.kicks - last_.kicks;
  const Team k = truth.last_kick_team;
  if (k == Team::Unknown) unknown_kicks_ += n;
  else stats_mut(k).kicks += n;
  pending_kick_ = std::make_pair(k, truth.last_kick_id);
  kick_location_ = truth.ball;
  const double ball_speed = std::hypot(truth.ball_vel.norm(), truth.ball_vz);
  const double speed = std::max(truth.last_kick_speed, ball_speed);
  if (command_ != R::HALT && speed > s_.kick_speed_max) {
    ssl::GameEvent e;
    e.set_type(ssl::GameEvent::BOT_KICKED_BALL_TOO_FAST);
    auto* m = e.mutable_bot_kicked_ball_too_fast();
    m->set_by_team(league(k));
    if (truth.last_kick_id >= 0) m->set_by_bot(static_cast<std::uint32_t>(truth.last_kick_id));
    set_vec(m->mutable_location(), truth.ball);
    m->set_initial_ball_speed(static_cast<float>(speed));
    m->set_chipped(truth.ball_vz > 0.0 || truth.ball_z > s_.ball_radius);
    raise(std::move(e), t, false);
  }
}

// A kick is a pass when the next robot to touch the ball, other than the kicker, is a teammate.
void Match::track_touches(const Truth& truth) {
  if (!pending_kick_) return;
  if (truth.last_touch_team == last_.last_touch_team && truth.last_touch_id == last_.last_touch_id) {
    return;
  }
  const auto [team, id] = *pending_kick_;
  if (truth.last_touch_team == team && truth.last_touch_id == id) return;  // the kicker itself
  if (team != Team::Unknown && truth.last_touch_team == team) ++stats_mut(team).passes;
  pending_kick_.reset();
}

void Match::check_stop_speed(const Truth& truth, double t) {
  if (command_ != R::STOP || t - command_time_ < s_.stop_grace_s) return;
  for (const auto& r : truth.robots) {
    const double speed = r.vel.norm();
    if (r.team == Team::Unknown || speed <= s_.stop_speed_max) continue;
    if (!too_fast_reported_.insert({r.team, r.id}).second) continue;  // once per robot per STOP
    ssl::GameEvent e;
    e.set_type(ssl::GameEvent::BOT_TOO_FAST_IN_STOP);
    auto* m = e.mutable_bot_too_fast_in_stop();
    m->set_by_team(league(r.team));
    m->set_by_bot(static_cast<std::uint32_t>(r.id));
    set_vec(m->mutable_location(), r.pos);
    m->set_speed(static_cast<float>(speed));
    raise(std::move(e), t, false);
  }
}

void Match::check_ball(const Truth& truth, double t) {
  const double hl = s_.field.half_length(), hw = s_.field.half_width(), r = s_.ball_radius;
  const model::Vec2 b = truth.ball;
  if (std::abs(b.x) <= hl && std::abs(b.y) <= hw) {
    last_inside_ = std::make_pair(b, truth.ball_z);
    // A free kick's ball is in play once it moved: its spot is no longer news.
    if (designated_ && running() && model::distance(b, *designated_) > 0.05) {
      designated_.reset();
      changed_ = true;
    }
    return;
  }
  // Only a ball seen in the field since the last stoppage can leave it (one whose placement never
  // landed does not stop the game again and again).
  if (!running() || !last_inside_) return;
  // Out only when the whole ball is over a line.
  const bool over_goal_line = std::abs(b.x) > hl + r, over_touch_line = std::abs(b.y) > hw + r;
  if (!over_goal_line && !over_touch_line) return;

  // Where the centre crossed the line, along the way from its last position inside the field.
  const auto [a, za] = *last_inside_;
  auto crossing = [](double from, double to, double line) {
    return to != from ? std::clamp((line - from) / (to - from), 0.0, 1.0) : 0.0;
  };
  const double ux = std::abs(b.x) > hl ? crossing(a.x, b.x, sign(b.x) * hl) : 2.0;
  const double uy = std::abs(b.y) > hw ? crossing(a.y, b.y, sign(b.y) * hw) : 2.0;
  const bool via_goal_line = over_goal_line && (!over_touch_line || ux <= uy);
  const double u = via_goal_line ? ux : uy;
  const model::Vec2 p = a + (b - a) * u;
  const double z = za + (truth.ball_z - za) * u;
  pending_kick_.reset();
  last_inside_.reset();

  // A goal: the centre crossed between the posts with the whole ball under the crossbar (z is the
  // ball's lowest point above the ground).
  if (via_goal_line && std::abs(p.y) < s_.field.goal_width * 0.5 && z + 2 * r < s_.goal_height) {
    const Team defender = defender_of(b.x > 0), scorer = other(defender);
    ++stats_mut(scorer).goals;
    ssl::GameEvent e;
    e.set_type(ssl::GameEvent::GOAL);
    auto* g = e.mutable_goal();
    g->set_by_team(league(scorer));
    if (truth.last_kick_team != Team::Unknown) {
      g->set_kicking_team(league(truth.last_kick_team));
      if (truth.last_kick_id >= 0) g->set_kicking_bot(static_cast<std::uint32_t>(truth.last_kick_id));
      set_vec(g->mutable_kick_location(), kick_location_);
    }
    set_vec(g->mutable_location(), p);
    raise(std::move(e), t, true);
    spdlog::info("goal for {}: blue {} : {} yellow", name_of(scorer), blue_.goals, yellow_.goals);
    // The team that conceded kicks off, from the centre.
    restart_team_ = defender;
    restart_spot_ = {0, 0};
    placement_tries_ = 0;
    designated_.reset();
    teleport(restart_spot_);
    set_command(R::STOP, t, kickoff_of(restart_team_));
    schedule(Step::Kickoff, t + s_.stop_s);
    return;
  }

  // Ball out: a free kick for the team that did not touch it last (unknown: the defender of that
  // half), placed placement_offset inside the lines: at the crossing for the touch line, in the
  // corner on the side it left for the goal line.
  const double off = s_.placement_offset;
  const double x_max = hl - off, y_max = hw - off;
  model::Vec2 spot;
  if (via_goal_line) spot = {sign(p.x) * x_max, sign(p.y) * y_max};
  else spot = {std::clamp(p.x, -x_max, x_max), sign(p.y) * y_max};
  const Team toucher = truth.last_touch_team;
  const Team taker = toucher != Team::Unknown ? other(toucher) : defender_of(p.x >= 0);
  ssl::GameEvent e;
  e.set_type(via_goal_line ? ssl::GameEvent::BALL_LEFT_FIELD_GOAL_LINE
                           : ssl::GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  auto* m = via_goal_line ? e.mutable_ball_left_field_goal_line() : e.mutable_ball_left_field_touch_line();
  m->set_by_team(league(toucher));
  if (toucher != Team::Unknown && truth.last_touch_id >= 0) {
    m->set_by_bot(static_cast<std::uint32_t>(truth.last_touch_id));
  }
  set_vec(m->mutable_location(), p);
  raise(std::move(e), t, true);
  restart_team_ = taker;
  restart_spot_ = spot;
  placement_tries_ = 0;
  designated_ = spot;
  teleport(spot);
  set_command(R::STOP, t, free_kick_of(taker));
  schedule(Step::FreeKick, t + s_.stop_s);
}

ssl::Referee Match::referee(double t) const {
  ssl::Referee r;
  r.set_source_identifier("tiki-gc");
  r.set_match_type(ssl::FRIENDLY);
  r.set_packet_timestamp(us(t));
  r.set_stage(stage_);
  r.set_stage_time_left(std::llround(stage_time_left(t) * 1e6));
  r.set_command(command_);
  r.set_command_counter(counter_);
  r.set_command_timestamp(us(command_time_));
  auto team = [&](ssl::Referee::TeamInfo* info, Team which) {
    const bool blue = which == Team::Blue;
    info->set_name(blue ? s_.blue_name : s_.yellow_name);
    info->set_score(stats(which).goals);
    info->set_red_cards(0);
    info->set_yellow_cards(0);
    info->set_timeouts(static_cast<std::uint32_t>(std::max(0, s_.timeouts)));
    info->set_timeout_time(static_cast<std::uint32_t>(us(s_.timeout_time_s)));
    info->set_goalkeeper(static_cast<std::uint32_t>(blue ? s_.blue_goalkeeper : s_.yellow_goalkeeper));
    info->set_foul_counter(0);
    info->set_ball_placement_failures(0);
    info->set_can_place_ball(false);  // the rig places the ball itself (teleport)
    info->set_max_allowed_bots(static_cast<std::uint32_t>(std::max(0, s_.max_allowed_bots)));
  };
  team(r.mutable_blue(), Team::Blue);
  team(r.mutable_yellow(), Team::Yellow);
  if (designated_) {
    r.mutable_designated_position()->set_x(static_cast<float>(designated_->x * 1e3));
    r.mutable_designated_position()->set_y(static_cast<float>(designated_->y * 1e3));
  }
  r.set_blue_team_on_positive_half(blue_positive_);
  if (next_command_) r.set_next_command(*next_command_);
  for (const auto& e : events_) *r.add_game_events() = e;
  return r;
}

bool Match::take_changed() { return std::exchange(changed_, false); }

std::vector<Teleport> Match::take_teleports() { return std::exchange(teleports_, {}); }

nlohmann::json Match::summary(double t) const {
  const double known = blue_.possession_s + yellow_.possession_s;
  auto share = [&](const TeamStats& s) { return known > 0 ? s.possession_s / known : 0.0; };
  auto team = [&](Team which) {
    const TeamStats& s = stats(which);
    return nlohmann::json{{"name", which == Team::Blue ? s_.blue_name : s_.yellow_name},
                          {"goals", s.goals},
                          {"kicks", s.kicks},
                          {"passes", s.passes},
                          {"possession", share(s)},
                          {"possession_s", s.possession_s}};
  };
  nlohmann::json events = nlohmann::json::object();
  for (const auto& [type, n] : event_counts_) events[type] = n;
  return {{"source", "tiki-gc"},
          {"run_time_s", t - t_start_},
          {"sim_time_s", have_truth_ ? last_.t_sim - first_t_sim_ : 0.0},
          {"truth_samples", truth_samples_},
          {"stage", R::Stage_Name(stage_)},
          {"command", R::Command_Name(command_)},
          {"command_counter", counter_},
          {"score", {{"blue", blue_.goals}, {"yellow", yellow_.goals}}},
          {"goals", blue_.goals + yellow_.goals},
          {"kicks", blue_.kicks + yellow_.kicks + unknown_kicks_},
          {"passes", blue_.passes + yellow_.passes},
          {"possession", {{"blue", share(blue_)}, {"yellow", share(yellow_)}}},
          {"possession_unknown_s", unknown_possession_s_},
          {"teams", {{"blue", team(Team::Blue)}, {"yellow", team(Team::Yellow)}}},
          {"events", events}};
}

}  // namespace tiki::gc
