// The paper's Table 1 from a league log (blue and yellow): the world from the vision packets
// (gc/vision_truth.hpp), the game's course from the referee packets (stages, commands, score, fouls and
// cards as the game controller counts them), both counted by the game controller's MatchStats,
// the code of a live match's summary, so that the two agree. When the ball is in play follows the
// rules as the game controller applies them: at once after FORCE_START, after a kick-off, a
// penalty or a free kick once the ball moved kInPlayDistance; a goal counts as a free kick's or a
// penalty's when only the team that took it touched the ball since. Kicks count only under a
// command that lets the ball be played (the game controller's kicks come from the kicker, which
// fires only then; the cameras take a placement's ball let go for a kick).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiki/common/bad_input.hpp"
#include "tiki/gc/match_stats.hpp"
#include "tiki/record/log_file.hpp"
#include "tiki/gc/vision_truth.hpp"

namespace tiki::stats {

class LogTable {
 public:
  LogTable(const Physics& physics, BadInput& bad);
  void add(const record::LogMessage& m);
  // The table in the shape of the game controller's summary (Match::summary's keys that
  // gc::table_text reads), with what was read: "log" {vision, referee, other}.
  nlohmann::json summary() const;

 private:
  enum class Origin { None, Kickoff, FreeKick, Penalty, ForceStart };
  void on_referee(std::span<const std::uint8_t> packet, double t);
  void on_world(gc::Truth truth, double t);

  Physics physics_;
  BadInput& bad_;
  gc::VisionTruth world_;
  std::optional<gc::MatchStats> stats_;  // made at the first world, with the vision's field
  gc::Truth last_;
  bool have_world_ = false;
  // The referee's course.
  bool have_referee_ = false;
  int stage_ = -1, command_ = -1, previous_command_ = -1;
  std::uint32_t counter_ = 0;
  bool blue_positive_ = false;
  std::uint32_t score_[2]{}, fouls_[2]{}, cards_[2]{};
  std::string names_[2]{"blue", "yellow"};
  // When the ball comes into play, and who brought it.
  bool in_play_ = false;
  std::optional<model::Vec2> set_piece_ball_;
  Origin origin_ = Origin::None;
  gc::Team origin_team_ = gc::Team::Unknown;
  bool origin_team_only_ = false;
  std::uint32_t kicks_seen_ = 0, kicks_left_out_ = 0;  // the world's kicks, those under no play command
  std::uint64_t vision_ = 0, referee_ = 0, other_ = 0;
};

// Several summaries as one: every number their mean (the names and the stage of the first; the
// stage says "average of N").
nlohmann::json average(const std::vector<nlohmann::json>& summaries);

}  // namespace tiki::stats
