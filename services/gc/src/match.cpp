#include "tiki/gc/match.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "league.hpp"

namespace tiki::gc {

namespace {

using R = ssl::Referee;
using E = ssl::GameEvent;
using model::Vec2;

std::uint64_t us(double t) { return t > 0 ? static_cast<std::uint64_t>(std::llround(t * 1e6)) : 0; }

double sign(double v) { return v < 0 ? -1.0 : 1.0; }

bool placing(R::Command c) { return c == R::BALL_PLACEMENT_BLUE || c == R::BALL_PLACEMENT_YELLOW; }

bool preparing(R::Command c) {
  return c == R::PREPARE_KICKOFF_BLUE || c == R::PREPARE_KICKOFF_YELLOW ||
         c == R::PREPARE_PENALTY_BLUE || c == R::PREPARE_PENALTY_YELLOW;
}

}  // namespace

Match::Match(Settings settings, double t_start)
    : s_(std::move(settings)),
      t_start_(t_start),
      t_(t_start),
      command_time_(t_start),
      blue_positive_(s_.blue_on_positive_half),
      auto_ref_(FoulSettings{.field = s_.field,
                             .ball_radius = s_.ball.radius,
                             .robot_radius = s_.robot.radius,
                             .kick_speed_max = s_.kick_speed_max,
                             .stop_speed_max = s_.stop_speed_max}),
      stats_(StatsSettings{.field = s_.field, .ball = s_.ball, .robot = s_.robot}) {
  const auto& f = s_.field;
  if (!(f.length > 0 && f.width > 0 && f.goal_width > 0 && f.goal_width < f.width)) {
    throw std::invalid_argument("field: length, width and goal width must be > 0, the goal narrower");
  }
  if (!(s_.ball.radius > 0 && s_.robot.radius > 0 && s_.goal_height > 0)) {
    throw std::invalid_argument("ball radius, robot radius and goal height must be > 0");
  }
  if (!(s_.half_s > 0 && s_.half_time_s >= 0 && s_.halt_s >= 0 && s_.stop_s >= 0 &&
        s_.kickoff_delay_s >= 0 && s_.prepare_timeout_s >= s_.kickoff_delay_s &&
        s_.free_kick_time_s > 0 && s_.no_progress_s > 0 && s_.penalty_time_s > 0 &&
        s_.placement_time_s > 0 && s_.placement_retry_s > 0)) {
    throw std::invalid_argument(
        "half_s, the free kick, no-progress, penalty and placement times and placement_retry_s must "
        "be > 0; half_time_s, halt_s, stop_s and kickoff_delay_s >= 0; prepare_timeout_s >= "
        "kickoff_delay_s");
  }
  if (!(s_.placement_tolerance > 0 && s_.placement_attempts >= 0)) {
    throw std::invalid_argument("placement tolerance must be > 0, attempts >= 0");
  }
  if (!(s_.stop_speed_max > 0 && s_.kick_speed_max > 0)) {
    throw std::invalid_argument("speed limits must be > 0");
  }
  if (s_.first_kickoff == Team::Unknown) throw std::invalid_argument("first kickoff: blue or yellow");
  if (s_.max_events == 0) s_.max_events = 1;
  if (!(s_.timeout_length_s > 0)) throw std::invalid_argument("timeout_length_s must be > 0");
  for (Side* sd : {&blue_, &yellow_}) {
    sd->timeouts_left = std::max(0, s_.timeouts);
    sd->timeout_time_left = std::max(0.0, s_.timeout_time_s);
  }
  next_command_ = R::STOP;
  schedule(Step::FirstStop, t_start + s_.halt_s);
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
Match::Command Match::penalty_of(Team t) const {
  return t == Team::Yellow ? R::PREPARE_PENALTY_YELLOW : R::PREPARE_PENALTY_BLUE;
}
Match::Command Match::placement_of(Team t) const {
  return t == Team::Yellow ? R::BALL_PLACEMENT_YELLOW : R::BALL_PLACEMENT_BLUE;
}
Match::Command Match::timeout_of(Team t) const {
  return t == Team::Yellow ? R::TIMEOUT_YELLOW : R::TIMEOUT_BLUE;
}
Match::Command Match::command_of(Restart r, Team t) const {
  switch (r) {
    case Restart::Kickoff: return kickoff_of(t);
    case Restart::Penalty: return penalty_of(t);
    case Restart::FreeKick: return free_kick_of(t);
    case Restart::ForceStart: break;
  }
  return R::FORCE_START;
}

bool Match::can_place(Team t) const {
  if (t == Team::Unknown || side(t).placement_failures >= rules::kPlacementFailures) return false;
  return t == Team::Blue ? s_.blue_can_place : s_.yellow_can_place;
}

int Match::allowed_bots(Team t) const {
  return std::max(0, s_.max_allowed_bots - static_cast<int>(side(t).card_left.size()));
}

void Match::set_command(Command c, double t, std::optional<Command> next) {
  command_ = c;
  next_command_ = next;
  ++counter_;
  command_time_ = t;
  changed_ = true;
  if (next) {
    spdlog::info("command {} #{} (next {})", R::Command_Name(c), counter_, R::Command_Name(*next));
  } else {
    spdlog::info("command {} #{}", R::Command_Name(c), counter_);
  }
}

void Match::set_stage(Stage s, double t) {
  (void)t;
  stage_ = s;
  stage_game_s_ = 0;
  changed_ = true;
  spdlog::info("stage {} (blue on the {} half, score blue {} : {} yellow)", R::Stage_Name(s),
               blue_positive_ ? "+x" : "-x", score(Team::Blue), score(Team::Yellow));
}

// The rules pause the game's time in HALT, STOP and ball placement; the break runs on.
bool Match::game_time_runs() const {
  if (stage_ == R::NORMAL_HALF_TIME) return true;
  if (stage_ != R::NORMAL_FIRST_HALF && stage_ != R::NORMAL_SECOND_HALF) return false;
  return command_ != R::HALT && command_ != R::STOP && !placing(command_) &&
         command_ != R::TIMEOUT_BLUE && command_ != R::TIMEOUT_YELLOW;
}

void Match::request_timeout(Team t) {
  if (t == Team::Unknown) return;
  Side& sd = side(t);
  if (sd.timeouts_left <= 0 || sd.timeout_time_left <= 0) {
    spdlog::warn("{} asked for a timeout but has none left", name_of(t));
    return;
  }
  sd.timeout_asked = true;
  spdlog::info("{} asked for a timeout: it begins at the next stoppage", name_of(t));
}

// A timeout is taken in a stoppage; the clock stands, the team's timeout time runs; then HALT and
// STOP, and the restart that was due goes on.
bool Match::begin_timeout(double t) {
  for (Team team : {Team::Blue, Team::Yellow}) {
    Side& sd = side(team);
    if (!sd.timeout_asked) continue;
    sd.timeout_asked = false;
    --sd.timeouts_left;
    in_timeout_ = team;
    set_command(timeout_of(team), t);
    schedule(Step::TimeoutEnd, t + std::min(s_.timeout_length_s, sd.timeout_time_left));
    return true;
  }
  return false;
}

double Match::stage_time_left() const {
  double length = 0;
  if (stage_ == R::NORMAL_FIRST_HALF || stage_ == R::NORMAL_SECOND_HALF) length = s_.half_s;
  else if (stage_ == R::NORMAL_HALF_TIME) length = s_.half_time_s;
  else return 0;
  return std::max(0.0, length - stage_game_s_);
}

void Match::update(double t) {
  const double dt = std::max(0.0, t - t_);
  t_ = std::max(t_, t);
  if (in_timeout_ != Team::Unknown) {
    Side& sd = side(in_timeout_);
    sd.timeout_time_left = std::max(0.0, sd.timeout_time_left - dt);
  }
  if (game_time_runs()) {
    stage_game_s_ += dt;
    if (stage_ != R::NORMAL_HALF_TIME) {
      for (Side* sd : {&blue_, &yellow_}) {
        for (double& left : sd->card_left) left -= dt;
        std::erase_if(sd->card_left, [](double left) { return left <= 0; });
      }
    }
  }
  if ((stage_ == R::NORMAL_FIRST_HALF || stage_ == R::NORMAL_SECOND_HALF) && stage_game_s_ >= s_.half_s) {
    designated_.reset();
    in_play_ = false;
    set_piece_ball_.reset();
    stats_.on_stoppage();
    if (stage_ == R::NORMAL_FIRST_HALF) {
      blue_positive_ = !blue_positive_;  // the teams change ends at half time
      blue_.placement_failures = yellow_.placement_failures = 0;
      set_stage(R::NORMAL_HALF_TIME, t_);
      set_command(R::HALT, t_);
      schedule(Step::None, 0);
    } else {
      set_stage(R::POST_GAME, t_);
      set_command(R::HALT, t_);
      schedule(Step::None, 0);
      spdlog::info("final score: blue {} : {} yellow", score(Team::Blue), score(Team::Yellow));
    }
  }
  if (stage_ == R::NORMAL_HALF_TIME && stage_game_s_ >= s_.half_time_s && step_ == Step::None) {
    schedule(Step::SecondHalf, t_);
  }
  // A set piece not brought into play in time goes on with a force start.
  if (set_piece_ball_ && !in_play_ && play_command(command_) && set_piece_ != Restart::Penalty &&
      t_ - command_time_ > s_.free_kick_time_s) {
    E e;
    e.set_type(E::NO_PROGRESS_IN_GAME);
    set_vec(e.mutable_no_progress_in_game()->mutable_location(), *set_piece_ball_);
    e.mutable_no_progress_in_game()->set_time(static_cast<float>(t_ - command_time_));
    raise(std::move(e), t_, true);
    force_start(t_);
  }
  // A penalty must be scored in its time; after that the defenders get a free kick.
  if (set_piece_ == Restart::Penalty && (set_piece_ball_ || play_origin_ == Restart::Penalty) &&
      command_ == R::NORMAL_START && t_ - command_time_ > s_.penalty_time_s) {
    E e;
    e.set_type(E::PENALTY_KICK_FAILED);
    auto* m = e.mutable_penalty_kick_failed();
    m->set_by_team(league(set_piece_team_));
    set_vec(m->mutable_location(), last_.ball);
    m->set_reason("not scored in time");
    raise(std::move(e), t_, true);
    const Team defender = other(set_piece_team_);
    set_piece_ = Restart::FreeKick;
    stoppage(Restart::FreeKick, defender, free_kick_spot(last_.ball), t_);
  }
  if (placing(command_)) check_placement(t_);
  // Each step schedules the next one later (or retries later), so this ends.
  while (step_ != Step::None && t_ >= step_at_) do_step(t_);
}

void Match::do_step(double t) {
  const Step step = step_;
  step_ = Step::None;
  switch (step) {
    case Step::None:
      break;
    case Step::FirstStop: {
      const Team team =
          stage_ == R::NORMAL_SECOND_HALF_PRE ? other(s_.first_kickoff) : s_.first_kickoff;
      stoppage(Restart::Kickoff, team, {0, 0}, t);
      break;
    }
    case Step::AfterStop:
      if (begin_timeout(t)) break;
      if (restart_ == Restart::Kickoff || restart_ == Restart::Penalty || !can_place(placing_) ||
          (have_truth_ && !placeable(last_.ball))) {
        if (!teleported(Step::AfterStop, t)) break;
        begin_restart(t);
      } else if (have_truth_ && model::distance(last_.ball, restart_spot_) <= s_.placement_tolerance &&
                 last_.ball_vel.norm() < 0.1) {
        begin_restart(t);  // already where it must be
      } else {
        start_placement(placing_, t);
      }
      break;
    case Step::AfterPlacement:
      begin_restart(t);
      break;
    case Step::Prepared: {
      std::string why;
      const bool ready = !have_truth_ || positions_ready(last_, &why);
      if (!ready && t - command_time_ < s_.prepare_timeout_s) {
        schedule(Step::Prepared, t + 0.1);
        break;
      }
      if (!ready) spdlog::warn("{}: going on after {:.0f} s, {}", R::Command_Name(command_), t - command_time_, why);
      // A half begins with its kickoff's NORMAL_START (its stage time runs from here).
      if (stage_ == R::NORMAL_FIRST_HALF_PRE) set_stage(R::NORMAL_FIRST_HALF, t);
      else if (stage_ == R::NORMAL_SECOND_HALF_PRE) set_stage(R::NORMAL_SECOND_HALF, t);
      set_command(R::NORMAL_START, t);
      set_piece_ball_ = have_truth_ ? last_.ball : restart_spot_;
      set_piece_team_ = restart_team_;
      set_piece_ = restart_;
      break;
    }
    case Step::TimeoutEnd:
      in_timeout_ = Team::Unknown;
      set_command(R::HALT, t, R::STOP);
      schedule(Step::TimeoutHalt, t + s_.halt_s);
      break;
    case Step::TimeoutHalt:
      set_command(R::STOP, t, command_of(restart_, restart_team_));
      schedule(Step::AfterStop, t + s_.stop_s);
      break;
    case Step::SecondHalf:
      set_stage(R::NORMAL_SECOND_HALF_PRE, t);
      next_command_ = R::STOP;  // still HALT, as during the break
      schedule(Step::FirstStop, t + s_.halt_s);
      break;
  }
}

void Match::stoppage(Restart r, Team team, Vec2 spot, double t) {
  in_play_ = false;
  set_piece_ball_.reset();
  kicker_.reset();
  designated_.reset();
  restart_ = r;
  restart_team_ = team;
  restart_spot_ = spot;
  placement_tries_ = 0;
  tried_other_placer_ = false;
  auto_ref_.new_phase();
  stats_.on_stoppage();
  // The referee places the ball for kickoffs and penalties; for a free kick the team that takes it
  // places it (for a force start, the teams in turn); when it cannot, the referee does.
  if (r == Restart::ForceStart) placing_ = (++force_starts_ % 2) ? Team::Blue : Team::Yellow;
  else placing_ = team;
  if (!can_place(placing_) && r == Restart::ForceStart) placing_ = other(placing_);
  Command next = command_of(r, team);
  if (r == Restart::Kickoff || r == Restart::Penalty || !can_place(placing_)) {
    teleport(spot);
  } else {
    designated_ = spot;
    if (!have_truth_ || model::distance(last_.ball, spot) > s_.placement_tolerance) next = placement_of(placing_);
  }
  if (r == Restart::FreeKick) designated_ = spot;
  set_command(R::STOP, t, next);
  schedule(Step::AfterStop, t + s_.stop_s);
}

void Match::begin_restart(double t) {
  switch (restart_) {
    case Restart::Kickoff:
    case Restart::Penalty:
      set_command(command_of(restart_, restart_team_), t, R::NORMAL_START);
      schedule(Step::Prepared, t + s_.kickoff_delay_s);
      return;
    case Restart::FreeKick:
      set_command(free_kick_of(restart_team_), t);
      set_piece_ball_ = have_truth_ ? last_.ball : restart_spot_;
      set_piece_team_ = restart_team_;
      set_piece_ = Restart::FreeKick;
      designated_ = restart_spot_;
      return;
    case Restart::ForceStart:
      force_start(t);
      return;
  }
}

// Both teams may play the ball, in play at once.
void Match::force_start(double t) {
  set_piece_ball_.reset();
  designated_.reset();
  set_command(R::FORCE_START, t);
  in_play_ = true;
  play_origin_ = Restart::ForceStart;
  play_origin_team_ = Team::Unknown;
  progress_t_ = t;
  progress_ball_ = last_.ball;
}

void Match::start_placement(Team team, double t) {
  placing_ = team;
  placement_start_ = t;
  placement_from_ = have_truth_ ? last_.ball : restart_spot_;
  designated_ = restart_spot_;
  set_command(placement_of(team), t, command_of(restart_, restart_team_));
}

// The rules' success: in 30 s, within 0.15 m of the spot, at rest, every robot 0.05 m away (0.5 m
// before a force start). A failure gives the free kick to the other team, which places in turn;
// when it fails too, the referee places the ball.
void Match::check_placement(double t) {
  if (!have_truth_) return;
  const double off = model::distance(last_.ball, restart_spot_);
  const double keep = (restart_ == Restart::ForceStart ? rules::kStopBallDistance
                                                       : rules::kPlacementRobotDistance) +
                      s_.robot.radius + s_.ball.radius;
  double nearest = 1e9;
  double nearest_own = 1e9;
  for (const auto& r : last_.robots) {
    const double d = model::distance(r.pos, last_.ball);
    nearest = std::min(nearest, d);
    if (r.team == placing_) nearest_own = std::min(nearest_own, d);
  }
  const bool done = off <= s_.placement_tolerance && last_.ball_vel.norm() < 0.1 && nearest >= keep;
  if (done) {
    E e;
    e.set_type(E::PLACEMENT_SUCCEEDED);
    auto* m = e.mutable_placement_succeeded();
    m->set_by_team(league(placing_));
    m->set_time_taken(static_cast<float>(t - placement_start_));
    m->set_precision(static_cast<float>(off));
    m->set_distance(static_cast<float>(model::distance(placement_from_, restart_spot_)));
    raise(std::move(e), t, false);
    side(placing_).placement_failures = 0;
    set_command(R::STOP, t, command_of(restart_, restart_team_));
    schedule(Step::AfterPlacement, t + s_.kickoff_delay_s);
    return;
  }
  if (t - placement_start_ <= s_.placement_time_s) return;
  E e;
  e.set_type(E::PLACEMENT_FAILED);
  auto* m = e.mutable_placement_failed();
  m->set_by_team(league(placing_));
  m->set_remaining_distance(static_cast<float>(off));
  m->set_nearest_own_bot_distance(static_cast<float>(nearest_own));
  raise(std::move(e), t, false);
  ++side(placing_).placement_failures;
  const Team next = other(placing_);
  if (restart_ == Restart::FreeKick && !tried_other_placer_ && can_place(next)) {
    tried_other_placer_ = true;
    restart_team_ = next;
    start_placement(next, t);
    return;
  }
  // The referee places it.
  placement_tries_ = 0;
  teleport(restart_spot_);
  set_command(R::STOP, t, command_of(restart_, restart_team_));
  placing_ = Team::Unknown;
  schedule(Step::AfterStop, t + s_.placement_retry_s);
}

// Before a restart the referee places: the ball must lie at its spot (when the truth shows it); if
// not, the teleport is sent again and the restart waits, a few times, then goes ahead anyway.
bool Match::teleported(Step retry, double t) {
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

void Match::teleport(Vec2 p) { teleports_.push_back({p}); }

void Match::raise(E e, double t, bool stoppage) {
  e.set_created_timestamp(us(t));
  e.set_id("tiki-gc-" + std::to_string(++event_id_));
  const std::string type = E::Type_Name(e.type());
  ++event_counts_[type];
  spdlog::info("game event {}", e.ShortDebugString());
  // A stoppage starts a new list: the packet names what led to the current command.
  if (stoppage) events_.clear();
  events_.push_back(std::move(e));
  if (events_.size() > s_.max_events) events_.erase(events_.begin());
  changed_ = true;
}

void Match::on_foul(const Foul& f, double t) {
  const bool stops = f.stops && play_command(command_) && stage_ != R::POST_GAME;
  raise(f.event, t, stops);
  const std::vector<Team> offenders =
      f.offender == Team::Unknown ? std::vector<Team>{Team::Blue, Team::Yellow}
                                  : std::vector<Team>{f.offender};
  for (Team o : offenders) {
    Side& sd = side(o);
    ++sd.fouls;
    stats_.on_foul(o);
    if (sd.fouls % rules::kFoulsPerCard == 0) {
      E e;
      e.set_type(E::MULTIPLE_FOULS);
      e.mutable_multiple_fouls()->set_by_team(league(o));
      *e.mutable_multiple_fouls()->add_caused_game_events() = f.event;
      raise(std::move(e), t, false);
      yellow_card(o, t);
    }
  }
  if (!stops || f.offender == Team::Unknown) return;
  const Team to = other(f.offender);
  if (f.sanction == Sanction::Penalty) stoppage(Restart::Penalty, to, penalty_mark(to), t);
  else if (f.sanction == Sanction::FreeKick) stoppage(Restart::FreeKick, to, free_kick_spot(f.where), t);
}

// A card takes a robot off for its time; every third card gives the other team a penalty.
void Match::yellow_card(Team team, double t) {
  Side& sd = side(team);
  ++sd.cards;
  sd.card_left.push_back(rules::kYellowCardS);
  stats_.on_yellow_card(team);
  spdlog::info("yellow card for {} ({} so far): {} robots allowed", name_of(team), sd.cards,
               allowed_bots(team));
  if (sd.cards % rules::kCardsPerPenalty != 0) return;
  E e;
  e.set_type(E::MULTIPLE_CARDS);
  e.mutable_multiple_cards()->set_by_team(league(team));
  raise(std::move(e), t, true);
  stoppage(Restart::Penalty, other(team), penalty_mark(other(team)), t);
}

void Match::on_truth(const Truth& truth, double t) {
  update(t);
  if (!have_truth_) {
    first_t_sim_ = truth.t_sim;
    progress_ball_ = truth.ball;
    progress_t_ = t_;
  } else if (truth.kicks > last_.kicks) {
    kick_location_ = truth.ball;
  }
  check_in_play(truth, t_);
  if (have_truth_) {
    for (const auto& f : auto_ref_.check(truth, situation(t_), t_)) on_foul(f, t_);
  } else {
    auto_ref_.check(truth, situation(t_), t_);
  }
  check_progress(truth, t_);
  check_team_sizes(truth, t_);
  check_ball(truth, t_);
  const bool in_half = table_counts_stage(stage_);
  stats_.on_truth(truth, t_, in_half, in_play_, blue_positive_);
  last_ = truth;
  have_truth_ = true;
  last_truth_t_ = t_;
  ++truth_samples_;
  if (placing(command_)) check_placement(t_);
}

Situation Match::situation(double t) const {
  Situation g;
  g.command = command_;
  g.in_play = in_play_;
  g.since_command_s = t - command_time_;
  if (placing(command_)) g.set_piece = placing_;
  else if (!in_play_ && (preparing(command_) || set_piece_ball_)) g.set_piece = restart_team_;
  if (placing(command_)) g.placement_target = restart_spot_;
  g.kicker = kicker_;
  g.blue_positive = blue_positive_;
  g.blue_goalie = s_.blue_goalkeeper;
  g.yellow_goalie = s_.yellow_goalkeeper;
  return g;
}

// The ball is in play once it moved 0.05 m from where it lay at the set piece's command; its
// kicker may not touch it again before another robot did.
void Match::check_in_play(const Truth& truth, double t) {
  if (in_play_) {
    const bool someone = truth.last_touch_team != Team::Unknown;
    if (kicker_ && someone && std::make_pair(truth.last_touch_team, truth.last_touch_id) != *kicker_) {
      kicker_.reset();
    }
    if (someone && play_origin_team_ != Team::Unknown && truth.last_touch_team != play_origin_team_) {
      origin_team_only_ = false;
    }
    return;
  }
  if (!set_piece_ball_ || !play_command(command_)) return;
  if (model::distance(truth.ball, *set_piece_ball_) <= rules::kInPlayDistance) return;
  in_play_ = true;
  if (truth.last_touch_team != Team::Unknown) kicker_ = std::make_pair(truth.last_touch_team, truth.last_touch_id);
  play_origin_ = set_piece_;
  play_origin_team_ = set_piece_team_;
  origin_team_only_ = true;
  set_piece_ball_.reset();
  progress_ball_ = truth.ball;
  progress_t_ = t;
  if (designated_) {
    designated_.reset();
    changed_ = true;
  }
}

// Nothing happens with the ball for the rules' time: a force start where it lies.
void Match::check_progress(const Truth& truth, double t) {
  if (!in_play_) return;
  if (model::distance(truth.ball, progress_ball_) > rules::kInPlayDistance) {
    progress_ball_ = truth.ball;
    progress_t_ = t;
    return;
  }
  if (t - progress_t_ <= s_.no_progress_s) return;
  E e;
  e.set_type(E::NO_PROGRESS_IN_GAME);
  set_vec(e.mutable_no_progress_in_game()->mutable_location(), truth.ball);
  e.mutable_no_progress_in_game()->set_time(static_cast<float>(t - progress_t_));
  raise(std::move(e), t, true);
  stoppage(Restart::ForceStart, Team::Unknown, free_kick_spot(truth.ball), t);
}

// More robots on the field than allowed (a card's robot not taken out) beyond the removal time.
void Match::check_team_sizes(const Truth& truth, double t) {
  const double hl = s_.field.half_length() + s_.robot.radius;
  const double hw = s_.field.half_width() + s_.robot.radius;
  for (Team team : {Team::Blue, Team::Yellow}) {
    int on_field = 0;
    for (const auto& r : truth.robots) {
      if (r.team == team && std::abs(r.pos.x) < hl && std::abs(r.pos.y) < hw) ++on_field;
    }
    Side& sd = side(team);
    if (on_field <= allowed_bots(team)) {
      sd.too_many_since = -1;
      continue;
    }
    if (sd.too_many_since < 0) sd.too_many_since = t;
    if (t - sd.too_many_since <= rules::kCardRemovalS) continue;
    sd.too_many_since = t;  // again after another removal time
    Foul f;
    f.event.set_type(E::TOO_MANY_ROBOTS);
    auto* m = f.event.mutable_too_many_robots();
    m->set_by_team(league(team));
    m->set_num_robots_allowed(allowed_bots(team));
    m->set_num_robots_on_field(on_field);
    set_vec(m->mutable_ball_location(), truth.ball);
    f.offender = team;
    on_foul(f, t);
  }
}

bool Match::positions_ready(const Truth& truth, std::string* why) const {
  auto no = [&](const TruthRobot& b, const char* what) {
    if (why != nullptr) *why = std::string(name_of(b.team)) + " " + std::to_string(b.id) + " " + what;
    return false;
  };
  const Team attacker = restart_team_;
  const double r = s_.robot.radius;
  if (restart_ == Restart::Kickoff) {
    bool kicker_seen = false;
    for (const auto& b : truth.robots) {
      const bool positive = defender_of(true) == b.team;  // this team's half is +x
      if ((positive ? b.pos.x : -b.pos.x) < -r) return no(b, "is in the other half");
      if (b.pos.norm() < 0.5 + r) {
        if (b.team != attacker || kicker_seen) return no(b, "is in the centre circle");
        kicker_seen = true;
      }
    }
    return true;
  }
  if (restart_ == Restart::Penalty) {
    const Vec2 mark = restart_spot_;
    const double toward = defender_of(true) == other(attacker) ? 1.0 : -1.0;  // the attacked goal
    const double goal_x = toward * s_.field.half_length();
    const Vec2* kicker = nullptr;
    double kicker_d = 1e9;
    for (const auto& b : truth.robots) {
      if (b.team == attacker && model::distance(b.pos, mark) < kicker_d) {
        kicker_d = model::distance(b.pos, mark);
        kicker = &b.pos;
      }
    }
    const int keeper = other(attacker) == Team::Blue ? s_.blue_goalkeeper : s_.yellow_goalkeeper;
    for (const auto& b : truth.robots) {
      if (&b.pos == kicker) continue;
      if (b.team == other(attacker) && b.id == keeper) {
        if (std::abs(b.pos.x - goal_x) > r + 0.05) return no(b, "(the keeper) is off its goal line");
        continue;
      }
      if ((b.pos.x - mark.x) * toward > -rules::kPenaltyBehindDistance) {
        return no(b, "is not 1 m behind the penalty mark");
      }
    }
    return true;
  }
  return true;
}

Vec2 Match::free_kick_spot(Vec2 p) const {
  const double x_max = s_.field.half_length() - rules::kLineDistance;
  const double y_max = s_.field.half_width() - rules::kLineDistance;
  p = {std::clamp(p.x, -x_max, x_max), std::clamp(p.y, -y_max, y_max)};
  for (const auto& area : {s_.field.our_defense_area(), s_.field.their_defense_area()}) {
    const Vec2 q{std::clamp(p.x, area.min.x, area.max.x), std::clamp(p.y, area.min.y, area.max.y)};
    const double d = model::distance(p, q);
    if (d >= rules::kDefenseAreaDistance) continue;
    if (d > 1e-9) {
      p = q + (p - q) * (rules::kDefenseAreaDistance / d);
    } else {  // inside: straight out into the field
      const double inner = area.min.x < 0 && area.max.x > 0 ? 0.0 : (area.min.x < 0 ? area.max.x : area.min.x);
      p.x = inner + sign(-inner) * rules::kDefenseAreaDistance;
    }
  }
  return {std::clamp(p.x, -x_max, x_max), std::clamp(p.y, -y_max, y_max)};
}

// The rules leave a ball behind the goal to the referee; a ball in a defense area is one too (the
// placing team may not enter the other's area, and only the keeper its own).
bool Match::placeable(Vec2 ball) const {
  const double hl = s_.field.half_length();
  if (std::abs(ball.x) > hl && std::abs(ball.y) < 0.5 * s_.field.goal_width + rules::kLineDistance) {
    return false;
  }
  return !s_.field.our_defense_area().contains(ball) && !s_.field.their_defense_area().contains(ball);
}

Vec2 Match::penalty_mark(Team attacker) const {
  const double toward = defender_of(true) == other(attacker) ? 1.0 : -1.0;
  const double x_max = s_.field.half_length() - rules::kLineDistance;
  const double x = toward * (s_.field.half_length() - rules::kPenaltyMarkDistance);
  return {std::clamp(x, -x_max, x_max), 0.0};
}

void Match::check_ball(const Truth& truth, double t) {
  const double hl = s_.field.half_length(), hw = s_.field.half_width(), r = s_.ball.radius;
  const Vec2 b = truth.ball;
  if (std::abs(b.x) <= hl && std::abs(b.y) <= hw) {
    last_inside_ = std::make_pair(b, truth.ball_z);
    return;
  }
  // Only a ball in play, seen in the field since, can leave it.
  if (!in_play_ || !last_inside_) return;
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
  const Vec2 p = a + (b - a) * u;
  const double z = za + (truth.ball_z - za) * u;
  last_inside_.reset();

  // A goal: the centre crossed between the posts with the whole ball under the crossbar (z is the
  // ball's lowest point above the ground).
  if (via_goal_line && std::abs(p.y) < s_.field.goal_width * 0.5 && z + 2 * r < s_.goal_height) {
    const Team defender = defender_of(b.x > 0), scorer = other(defender);
    const bool set_piece_goal = play_origin_team_ == scorer && origin_team_only_;
    const GoalKind kind = set_piece_goal && play_origin_ == Restart::Penalty    ? GoalKind::Penalty
                          : set_piece_goal && play_origin_ == Restart::FreeKick ? GoalKind::FreeKick
                                                                                : GoalKind::Regular;
    stats_.on_goal(scorer, kind);
    E e;
    e.set_type(E::GOAL);
    auto* g = e.mutable_goal();
    g->set_by_team(league(scorer));
    if (truth.last_kick_team != Team::Unknown) {
      g->set_kicking_team(league(truth.last_kick_team));
      if (truth.last_kick_id >= 0) g->set_kicking_bot(static_cast<std::uint32_t>(truth.last_kick_id));
      set_vec(g->mutable_kick_location(), kick_location_);
    }
    set_vec(g->mutable_location(), p);
    raise(std::move(e), t, true);
    spdlog::info("goal for {} ({}): blue {} : {} yellow", name_of(scorer),
                 kind == GoalKind::Penalty ? "penalty" : kind == GoalKind::FreeKick ? "free kick" : "play",
                 score(Team::Blue), score(Team::Yellow));
    // The team that conceded kicks off, from the centre.
    stoppage(Restart::Kickoff, defender, {0, 0}, t);
    return;
  }

  // Ball out: a free kick for the team that did not touch it last (unknown: the defender of that
  // half). Over the touch line: at the crossing; over the goal line: a corner kick when the
  // defenders touched it last, else a goal kick 1 m from the goal line, on the side it left.
  const Team toucher = truth.last_touch_team;
  const Team taker = toucher != Team::Unknown ? other(toucher) : defender_of(p.x >= 0);
  const double x_line = hl - rules::kLineDistance, y_line = hw - rules::kLineDistance;
  Vec2 spot;
  if (!via_goal_line) spot = {p.x, sign(p.y) * y_line};
  else if (taker == defender_of(p.x >= 0)) spot = {sign(p.x) * (hl - rules::kGoalKickDistance), sign(p.y) * y_line};
  else spot = {sign(p.x) * x_line, sign(p.y) * y_line};
  E e;
  e.set_type(via_goal_line ? E::BALL_LEFT_FIELD_GOAL_LINE : E::BALL_LEFT_FIELD_TOUCH_LINE);
  auto* m = via_goal_line ? e.mutable_ball_left_field_goal_line() : e.mutable_ball_left_field_touch_line();
  m->set_by_team(league(toucher));
  if (toucher != Team::Unknown && truth.last_touch_id >= 0) {
    m->set_by_bot(static_cast<std::uint32_t>(truth.last_touch_id));
  }
  set_vec(m->mutable_location(), p);
  raise(std::move(e), t, true);
  stoppage(Restart::FreeKick, taker, free_kick_spot(spot), t);
}

ssl::Referee Match::referee(double t, std::optional<double> wall) const {
  const double now = wall.value_or(t);
  ssl::Referee r;
  r.set_source_identifier("tiki-gc");
  r.set_match_type(ssl::FRIENDLY);
  r.set_packet_timestamp(us(now));
  r.set_stage(stage_);
  r.set_stage_time_left(std::llround(stage_time_left() * 1e6));
  r.set_command(command_);
  r.set_command_counter(counter_);
  r.set_command_timestamp(us(now - (t - command_time_)));
  auto team = [&](ssl::Referee::TeamInfo* info, Team which) {
    const bool blue = which == Team::Blue;
    const Side& sd = side(which);
    info->set_name(blue ? s_.blue_name : s_.yellow_name);
    info->set_score(score(which));
    info->set_red_cards(0);
    info->set_yellow_cards(sd.cards);
    for (double left : sd.card_left) info->add_yellow_card_times(static_cast<std::uint32_t>(us(left)));
    info->set_timeouts(static_cast<std::uint32_t>(sd.timeouts_left));
    info->set_timeout_time(static_cast<std::uint32_t>(us(sd.timeout_time_left)));
    info->set_goalkeeper(static_cast<std::uint32_t>(blue ? s_.blue_goalkeeper : s_.yellow_goalkeeper));
    info->set_foul_counter(sd.fouls);
    info->set_ball_placement_failures(static_cast<std::uint32_t>(sd.placement_failures));
    info->set_can_place_ball(can_place(which));
    info->set_max_allowed_bots(static_cast<std::uint32_t>(allowed_bots(which)));
  };
  team(r.mutable_blue(), Team::Blue);
  team(r.mutable_yellow(), Team::Yellow);
  if (designated_) {
    r.mutable_designated_position()->set_x(static_cast<float>(designated_->x * 1e3));
    r.mutable_designated_position()->set_y(static_cast<float>(designated_->y * 1e3));
  }
  // The time left for what is under way: a placement, bringing a set piece into play, preparing.
  double action_left = -1;
  if (placing(command_)) action_left = s_.placement_time_s - (t - placement_start_);
  else if (set_piece_ball_ && !in_play_ && set_piece_ != Restart::Penalty) action_left = s_.free_kick_time_s - (t - command_time_);
  else if (preparing(command_)) action_left = s_.prepare_timeout_s - (t - command_time_);
  if (action_left >= 0) r.set_current_action_time_remaining(std::llround(action_left * 1e6));
  r.set_blue_team_on_positive_half(blue_positive_);
  if (next_command_) r.set_next_command(*next_command_);
  for (const auto& e : events_) *r.add_game_events() = e;
  return r;
}

bool Match::take_changed() { return std::exchange(changed_, false); }

std::vector<Teleport> Match::take_teleports() { return std::exchange(teleports_, {}); }

nlohmann::json Match::summary(double t) const {
  nlohmann::json events = nlohmann::json::object();
  for (const auto& [type, n] : event_counts_) events[type] = n;
  nlohmann::json j = stats_.summary(s_.blue_name, s_.yellow_name);
  j.update({{"source", "tiki-gc"},
            {"run_time_s", t - t_start_},
            {"sim_time_s", have_truth_ ? last_.t_sim - first_t_sim_ : 0.0},
            {"truth_samples", truth_samples_},
            {"stage", R::Stage_Name(stage_)},
            {"command", R::Command_Name(command_)},
            {"command_counter", counter_},
            {"events", events}});
  return j;
}

}  // namespace tiki::gc
