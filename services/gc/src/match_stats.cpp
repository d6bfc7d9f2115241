#include "tiki/gc/match_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/model/ball_flat.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gc {

namespace {

// A gap in the truth (a paused simulation) counts no longer than this.
constexpr double kMaxGapS = 0.5;

}  // namespace

void MatchStats::on_truth(const Truth& truth, double t, bool in_half, bool in_play,
                          bool blue_positive) {
  if (have_last_) {
    const double dt = std::clamp(t - last_t_, 0.0, kMaxGapS);
    if (in_half) match_s_ += dt;
    if (in_half && in_play) {
      in_play_s_ += dt;
      since_sample_ += dt;
      if (since_sample_ >= s_.period_s) {
        const Team first = first_at_ball(truth);
        if (first != Team::Unknown) mut(first).possession_s += since_sample_;
        since_sample_ = 0;
      }
    } else {
      since_sample_ = 0;
    }
    if (truth.kicks > last_.kicks) count_kick(truth, blue_positive);
    else count_touch(truth);
  }
  last_ = truth;
  last_t_ = t;
  have_last_ = true;
}

Team MatchStats::first_at_ball(const Truth& truth) const {
  using model::FlatBall;
  const FlatBall ball = FlatBall::from_state(s_.ball, truth.ball, truth.ball_vel, truth.ball_vel.norm());
  model::SbipLimitsT<double> lim;
  lim.field = s_.field;
  lim.respect_field = false;   // a ball on its way out still belongs to whoever gets there first
  lim.respect_defense = false;
  double best[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
  double nearest[3] = {best[0], best[1], best[2]};
  for (const auto& r : truth.robots) {
    if (r.team == Team::Unknown) continue;
    const auto k = static_cast<int>(r.team);
    model::Interceptor who{s_.robot, r.pos, r.vel};
    const auto hit = model::sbip(ball, s_.ball, who, lim);
    if (hit.found) best[k] = std::min(best[k], hit.t);
    nearest[k] = std::min(nearest[k], model::distance(r.pos, truth.ball));
  }
  const int b = static_cast<int>(Team::Blue), y = static_cast<int>(Team::Yellow);
  if (std::isfinite(best[b]) || std::isfinite(best[y])) return best[b] <= best[y] ? Team::Blue : Team::Yellow;
  // Neither can reach it within the horizon: the nearer team.
  if (std::isfinite(nearest[b]) || std::isfinite(nearest[y])) {
    return nearest[b] <= nearest[y] ? Team::Blue : Team::Yellow;
  }
  return Team::Unknown;
}

// A kick toward the goal the kicker attacks is a shot; any other is a pass tried.
void MatchStats::count_kick(const Truth& truth, bool blue_positive) {
  const Team k = truth.last_kick_team;
  if (k == Team::Unknown) return;
  ++mut(k).kicks;
  const bool attacks_positive = (k == Team::Blue) != blue_positive;
  const double goal_x = (attacks_positive ? 1.0 : -1.0) * s_.field.half_length();
  const model::Vec2 v = truth.ball_vel;
  bool shot = false;
  if (v.x != 0 && (goal_x - truth.ball.x) / v.x > 0) {
    const double y = truth.ball.y + v.y * (goal_x - truth.ball.x) / v.x;
    shot = std::abs(y) < 0.5 * s_.field.goal_width + s_.shot_margin;
  }
  if (shot) {
    ++mut(k).shots;
    pending_.reset();
  } else {
    ++mut(k).passes_tried;
    pending_ = Pending{k, truth.last_kick_id};
  }
}

// The first robot other than the kicker to touch the ball ends a pass: completed by a teammate.
void MatchStats::count_touch(const Truth& truth) {
  if (!pending_ || truth.last_touch_team == Team::Unknown) return;
  if (truth.last_touch_team == last_.last_touch_team && truth.last_touch_id == last_.last_touch_id) return;
  if (truth.last_touch_team == pending_->team && truth.last_touch_id == pending_->id) return;
  if (truth.last_touch_team == pending_->team) ++mut(pending_->team).passes_completed;
  pending_.reset();
}

void MatchStats::on_goal(Team scorer, GoalKind kind) {
  if (scorer == Team::Unknown) return;
  auto& t = mut(scorer);
  (kind == GoalKind::Penalty    ? t.goals_penalty
   : kind == GoalKind::FreeKick ? t.goals_free_kick
                                : t.goals_regular)++;
  pending_.reset();
}

void MatchStats::on_foul(Team offender) {
  if (offender != Team::Unknown) ++mut(offender).fouls;
}

void MatchStats::on_yellow_card(Team team) {
  if (team != Team::Unknown) ++mut(team).yellow_cards;
}

nlohmann::json MatchStats::json() const {
  auto side = [&](Team which) {
    const TeamTable& t = team(which);
    return nlohmann::json{
        {"goals", t.goals()},
        {"goals_by", {{"regular", t.goals_regular}, {"free_kick", t.goals_free_kick}, {"penalty", t.goals_penalty}}},
        {"shots", t.shots},
        {"kicks", t.kicks},
        {"passes_tried", t.passes_tried},
        {"passes_completed", t.passes_completed},
        {"possession", possession_rate(which)},
        {"possession_s", t.possession_s},
        {"fouls", t.fouls},
        {"yellow_cards", t.yellow_cards},
        {"red_cards", t.red_cards}};
  };
  return {{"match_s", match_s_},
          {"in_play_s", in_play_s_},
          {"in_play_share", match_s_ > 0 ? in_play_s_ / match_s_ : 0.0},
          {"blue", side(Team::Blue)},
          {"yellow", side(Team::Yellow)}};
}

nlohmann::json MatchStats::summary(const std::string& blue_name, const std::string& yellow_name) const {
  nlohmann::json j = json();
  j["blue"]["name"] = blue_name;
  j["yellow"]["name"] = yellow_name;
  const TeamTable& b = blue_;
  const TeamTable& y = yellow_;
  return {{"score", {{"blue", b.goals()}, {"yellow", y.goals()}}},
          {"goals", b.goals() + y.goals()},
          {"kicks", b.kicks + y.kicks},
          {"shots", b.shots + y.shots},
          {"passes", b.passes_completed + y.passes_completed},
          {"passes_tried", b.passes_tried + y.passes_tried},
          {"fouls", b.fouls + y.fouls},
          {"possession", {{"blue", possession_rate(Team::Blue)}, {"yellow", possession_rate(Team::Yellow)}}},
          {"match_s", match_s_},
          {"in_play_s", in_play_s_},
          {"teams", {{"blue", j["blue"]}, {"yellow", j["yellow"]}}}};
}

bool table_counts_stage(int s) {
  using R = ssl::Referee;
  return s == R::NORMAL_FIRST_HALF || s == R::NORMAL_SECOND_HALF || s == R::EXTRA_FIRST_HALF ||
         s == R::EXTRA_SECOND_HALF;
}

bool play_command(int c) {
  using R = ssl::Referee;
  return c == R::NORMAL_START || c == R::FORCE_START || c == R::DIRECT_FREE_BLUE || c == R::DIRECT_FREE_YELLOW ||
         c == R::INDIRECT_FREE_BLUE || c == R::INDIRECT_FREE_YELLOW;
}

std::string table_text(const nlohmann::json& j, int decimals) {
  auto num = [&](const char* team, const char* key) { return j["teams"][team][key].get<double>(); };
  auto line = [&](const char* label, double blue, double yellow) {
    char text[128];
    std::snprintf(text, sizeof text, "  %-24s %10.*f  %10.*f\n", label, decimals, blue, decimals, yellow);
    return std::string(text);
  };
  auto row = [&](const char* label, const char* key) { return line(label, num("blue", key), num("yellow", key)); };
  auto goals_by = [&](const char* label, const char* kind) {
    return line(label, j["teams"]["blue"]["goals_by"][kind].get<double>(),
                j["teams"]["yellow"]["goals_by"][kind].get<double>());
  };
  char head[256];
  std::snprintf(head, sizeof head,
                "match table (%s, %.0f s of match, ball in play %.0f%%)\n  %-24s %11s %11s\n",
                j["stage"].get<std::string>().c_str(), j["match_s"].get<double>(),
                j["match_s"].get<double>() > 0 ? 100 * j["in_play_s"].get<double>() / j["match_s"].get<double>() : 0.0,
                "", j["teams"]["blue"]["name"].get<std::string>().c_str(),
                j["teams"]["yellow"]["name"].get<std::string>().c_str());
  char possession[128];
  std::snprintf(possession, sizeof possession, "  %-24s %10.1f%% %10.1f%%\n", "possession",
                100 * num("blue", "possession"), 100 * num("yellow", "possession"));
  return std::string(head) + possession + row("goals", "goals") + goals_by("  by regular play", "regular") +
         goals_by("  by free kick", "free_kick") + goals_by("  by penalty", "penalty") +
         row("shots", "shots") + row("passes tried", "passes_tried") +
         row("passes completed", "passes_completed") + row("kicks", "kicks") + row("fouls", "fouls") +
         row("yellow cards", "yellow_cards");
}

}  // namespace tiki::gc
