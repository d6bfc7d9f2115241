#include "tiki/stats/log_table.hpp"

#include "ssl_gc_referee_message.pb.h"
#include "tiki/model/rules.hpp"

namespace tiki::stats {

namespace {

using R = ssl::Referee;

// The team a command names (a kick-off, penalty or free kick's taker).
gc::Team taker(int c) {
  switch (c) {
    case R::PREPARE_KICKOFF_BLUE: case R::PREPARE_PENALTY_BLUE: case R::DIRECT_FREE_BLUE: case R::INDIRECT_FREE_BLUE:
      return gc::Team::Blue;
    case R::PREPARE_KICKOFF_YELLOW: case R::PREPARE_PENALTY_YELLOW: case R::DIRECT_FREE_YELLOW: case R::INDIRECT_FREE_YELLOW:
      return gc::Team::Yellow;
    default:
      return gc::Team::Unknown;
  }
}

}  // namespace

LogTable::LogTable(const Physics& physics, BadInput& bad) : physics_(physics), bad_(bad), world_(physics, bad) {}

void LogTable::add(const record::LogMessage& m) {
  const double t = static_cast<double>(m.t_ns) * 1e-9;
  if (m.type == record::MessageType::Vision2014) {
    ++vision_;
    if (auto truth = world_.add(m.data, t)) on_world(*truth, t);
  } else if (m.type == record::MessageType::Refbox2013) {
    ++referee_;
    on_referee(m.data, t);
  } else {
    ++other_;
  }
}

void LogTable::on_referee(std::span<const std::uint8_t> packet, double t) {
  R r;
  if (!r.ParseFromArray(packet.data(), static_cast<int>(packet.size()))) {
    bad_.drop("malformed referee packet", std::to_string(packet.size()) + " bytes at " + std::to_string(t));
    return;
  }
  stage_ = r.stage();
  if (r.has_blue_team_on_positive_half()) blue_positive_ = r.blue_team_on_positive_half();
  const R::TeamInfo* info[2] = {&r.blue(), &r.yellow()};
  for (int i = 0; i < 2; ++i) {
    const gc::Team team = i == 0 ? gc::Team::Blue : gc::Team::Yellow;
    names_[i] = info[i]->name().empty() ? gc::name_of(team) : info[i]->name();
    if (!have_referee_) {
      score_[i] = info[i]->score();
      fouls_[i] = info[i]->foul_counter();
      cards_[i] = info[i]->yellow_cards();
      continue;
    }
    if (!stats_) continue;
    for (; score_[i] < info[i]->score(); ++score_[i]) {
      const bool set_piece = origin_team_ == team && origin_team_only_;
      stats_->on_goal(team, set_piece && origin_ == Origin::Penalty    ? gc::GoalKind::Penalty
                            : set_piece && origin_ == Origin::FreeKick ? gc::GoalKind::FreeKick
                                                                       : gc::GoalKind::Regular);
    }
    score_[i] = info[i]->score();  // a revoked goal lowers it
    for (; fouls_[i] < info[i]->foul_counter(); ++fouls_[i]) stats_->on_foul(team);
    for (; cards_[i] < info[i]->yellow_cards(); ++cards_[i]) stats_->on_yellow_card(team);
  }
  const bool new_command = !have_referee_ || r.command_counter() != counter_;
  have_referee_ = true;
  if (!new_command) return;
  counter_ = r.command_counter();
  previous_command_ = command_;
  command_ = r.command();
  if (!gc::play_command(command_)) {
    in_play_ = false;
    set_piece_ball_.reset();
    if (stats_) stats_->on_stoppage();
    return;
  }
  if (command_ == R::FORCE_START) {
    in_play_ = true;
    set_piece_ball_.reset();
    origin_ = Origin::ForceStart;
    origin_team_ = gc::Team::Unknown;
    return;
  }
  // A kick-off, a penalty or a free kick: in play once the ball moved from where it lies now.
  const int by = command_ == R::NORMAL_START ? previous_command_ : command_;
  origin_ = by == R::PREPARE_PENALTY_BLUE || by == R::PREPARE_PENALTY_YELLOW ? Origin::Penalty
            : by == R::PREPARE_KICKOFF_BLUE || by == R::PREPARE_KICKOFF_YELLOW ? Origin::Kickoff
                                                                               : Origin::FreeKick;
  origin_team_ = taker(by);
  in_play_ = false;
  if (have_world_) set_piece_ball_ = last_.ball;
}

void LogTable::on_world(gc::Truth truth, double t) {
  if (truth.kicks > kicks_seen_ && !gc::play_command(command_)) kicks_left_out_ += truth.kicks - kicks_seen_;
  kicks_seen_ = truth.kicks;
  truth.kicks -= kicks_left_out_;
  if (!stats_) {
    gc::StatsSettings s;
    s.field = world_.field();
    s.ball = world_.ball();
    s.robot = physics_.ours;
    stats_.emplace(s);
  }
  if (gc::play_command(command_) && !in_play_ && !set_piece_ball_ && command_ != R::FORCE_START) {
    set_piece_ball_ = truth.ball;  // the command came before the first world
  }
  if (in_play_) {
    if (origin_team_ != gc::Team::Unknown && truth.last_touch_team != gc::Team::Unknown &&
        truth.last_touch_team != origin_team_) {
      origin_team_only_ = false;
    }
  } else if (set_piece_ball_ && model::distance(truth.ball, *set_piece_ball_) > model::rules::kInPlayDistance) {
    in_play_ = true;
    origin_team_only_ = true;
    set_piece_ball_.reset();
  }
  stats_->on_truth(truth, t, gc::table_counts_stage(stage_), in_play_, blue_positive_);
  last_ = truth;
  have_world_ = true;
}

nlohmann::json LogTable::summary() const {
  const gc::MatchStats empty{gc::StatsSettings{}};
  nlohmann::json j = (stats_ ? *stats_ : empty).summary(names_[0], names_[1]);
  j.update({{"source", "tiki-stats"},
            {"stage", stage_ >= 0 && R::Stage_IsValid(stage_) ? R::Stage_Name(static_cast<R::Stage>(stage_)) : "UNKNOWN"},
            {"log", {{"vision", vision_}, {"referee", referee_}, {"other", other_}}}});
  return j;
}

namespace {

// Adds every number of from into sum (same shape; sum starts as a copy of the first).
void add_numbers(nlohmann::json& sum, const nlohmann::json& from) {
  for (auto it = sum.begin(); it != sum.end(); ++it) {
    if (!from.contains(it.key())) continue;
    const auto& f = from[it.key()];
    if (it->is_object()) add_numbers(*it, f);
    else if (it->is_number() && f.is_number()) *it = it->get<double>() + f.get<double>();
  }
}

void divide_numbers(nlohmann::json& j, double n) {
  for (auto& v : j) {
    if (v.is_object()) divide_numbers(v, n);
    else if (v.is_number()) v = v.get<double>() / n;
  }
}

}  // namespace

nlohmann::json average(const std::vector<nlohmann::json>& summaries) {
  if (summaries.empty()) return {};
  nlohmann::json sum = summaries.front();
  for (std::size_t i = 1; i < summaries.size(); ++i) add_numbers(sum, summaries[i]);
  divide_numbers(sum, static_cast<double>(summaries.size()));
  sum["stage"] = "average of " + std::to_string(summaries.size());
  sum["matches"] = summaries.size();
  return sum;
}

}  // namespace tiki::stats
