#include "tiki/referee/decoder.hpp"

#include <cmath>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/reflection.h>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/common/seq.hpp"
#include "tiki/common/utf8.hpp"

namespace tiki::referee {

namespace {

constexpr double kUs = 1e-6;

tiki_msg_TeamColor team_color(int league_team) {
  switch (league_team) {
    case ssl::YELLOW: return tiki_msg_TEAM_YELLOW;
    case ssl::BLUE: return tiki_msg_TEAM_BLUE;
    default: return tiki_msg_TEAM_UNKNOWN;
  }
}

void fill_team(const ssl::Referee::TeamInfo& t, tiki_msg_TeamInfo& out) {
  set_wire_str(out.name, t.name());
  out.score = t.score();
  out.red_cards = t.red_cards();
  out.yellow_cards = t.yellow_cards();
  for (auto us : t.yellow_card_times()) {
    if (view(out.yellow_card_times_left).size() < tiki_msg_MAX_ROBOTS_PER_TEAM) push(out.yellow_card_times_left, us * kUs);
  }
  out.timeouts_left = t.timeouts();
  out.timeout_time_left = t.timeout_time() * kUs;
  out.goalie = static_cast<std::uint8_t>(t.goalkeeper() <= 15 ? t.goalkeeper() : 0);
  out.max_allowed_bots = t.has_max_allowed_bots() ? t.max_allowed_bots() : 11;
  out.foul_counter = t.foul_counter();
  out.can_place_ball = t.has_can_place_ball() ? t.can_place_ball() : true;
}

// The event's own message (the oneof member) names the team it concerns in `by_team`, if any.
tiki_msg_GameEventInfo event_info(const ssl::GameEvent& e) {
  tiki_msg_GameEventInfo info{};
  info.type = static_cast<std::uint32_t>(e.type());
  info.by_team = tiki_msg_TEAM_UNKNOWN;
  const auto* refl = e.GetReflection();
  const auto* oneof = e.GetDescriptor()->FindOneofByName("event");
  const auto* field = oneof != nullptr ? refl->GetOneofFieldDescriptor(e, oneof) : nullptr;
  std::string text = ssl::GameEvent::Type_Name(e.type());
  if (field != nullptr && field->type() == google::protobuf::FieldDescriptor::TYPE_MESSAGE) {
    const auto& m = refl->GetMessage(e, field);
    if (text.empty()) text = field->name();
    if (const auto* bt = m.GetDescriptor()->FindFieldByName("by_team");
        bt != nullptr && bt->type() == google::protobuf::FieldDescriptor::TYPE_ENUM) {
      info.by_team = team_color(m.GetReflection()->GetEnumValue(m, bt));
    }
  }
  set_wire_str(info.text, text.empty() ? "UNKNOWN_GAME_EVENT" : text);
  return info;
}

}  // namespace

tiki_msg_GameCommand command_for(int c, tiki_msg_TeamColor our_color) {
  const bool blue = our_color == tiki_msg_TEAM_BLUE;
  // For a command that names a team: ours when it names our colour.
  auto pick = [&](bool for_blue, tiki_msg_GameCommand ours, tiki_msg_GameCommand theirs) {
    return for_blue == blue ? ours : theirs;
  };
  using R = ssl::Referee;
  switch (c) {
    case R::HALT: return tiki_msg_CMD_HALT;
    case R::STOP: return tiki_msg_CMD_STOP;
    case R::NORMAL_START: return tiki_msg_CMD_NORMAL_START;
    case R::FORCE_START: return tiki_msg_CMD_FORCE_START;
    case R::PREPARE_KICKOFF_YELLOW:
    case R::PREPARE_KICKOFF_BLUE:
      return pick(c == R::PREPARE_KICKOFF_BLUE, tiki_msg_CMD_OUR_KICKOFF_PREPARE,
                  tiki_msg_CMD_THEIR_KICKOFF_PREPARE);
    case R::PREPARE_PENALTY_YELLOW:
    case R::PREPARE_PENALTY_BLUE:
      return pick(c == R::PREPARE_PENALTY_BLUE, tiki_msg_CMD_OUR_PENALTY_PREPARE,
                  tiki_msg_CMD_THEIR_PENALTY_PREPARE);
    case R::DIRECT_FREE_YELLOW:
    case R::DIRECT_FREE_BLUE:
      return pick(c == R::DIRECT_FREE_BLUE, tiki_msg_CMD_OUR_DIRECT_FREE,
                  tiki_msg_CMD_THEIR_DIRECT_FREE);
    case R::INDIRECT_FREE_YELLOW:
    case R::INDIRECT_FREE_BLUE:
      return pick(c == R::INDIRECT_FREE_BLUE, tiki_msg_CMD_OUR_INDIRECT_FREE,
                  tiki_msg_CMD_THEIR_INDIRECT_FREE);
    case R::TIMEOUT_YELLOW:
    case R::TIMEOUT_BLUE:
      return pick(c == R::TIMEOUT_BLUE, tiki_msg_CMD_OUR_TIMEOUT, tiki_msg_CMD_THEIR_TIMEOUT);
    case R::GOAL_YELLOW:
    case R::GOAL_BLUE:
      return pick(c == R::GOAL_BLUE, tiki_msg_CMD_OUR_GOAL, tiki_msg_CMD_THEIR_GOAL);
    case R::BALL_PLACEMENT_YELLOW:
    case R::BALL_PLACEMENT_BLUE:
      return pick(c == R::BALL_PLACEMENT_BLUE, tiki_msg_CMD_OUR_BALL_PLACEMENT,
                  tiki_msg_CMD_THEIR_BALL_PLACEMENT);
    default: return tiki_msg_CMD_UNKNOWN;
  }
}

std::optional<RefereeSample> Decoder::decode(std::span<const std::uint8_t> bytes, double t_received,
                                             const std::string& sender) {
  command_changed_ = false;
  ssl::Referee r;
  // Parsed partially so that protobuf does not log the missing fields itself.
  if (bytes.empty() || bytes.size() > 65000 ||
      !r.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !r.IsInitialized()) {
    bad_.drop("unparsable packet", std::to_string(bytes.size()) + " bytes from " + sender);
    return std::nullopt;
  }
  const std::string source = r.has_source_identifier() ? r.source_identifier() : sender;
  if (source != source_) {
    if (!source_.empty() && t_received - source_last_seen_ < settings_.source_timeout_s) {
      bad_.drop("second game controller", valid_utf8(source) + " while listening to " + valid_utf8(source_));
      return std::nullopt;
    }
    source_ = source;
    last_counter_.reset();
  }
  source_last_seen_ = t_received;

  RefereeSample s(&tiki_msg_RefereeState_desc);
  const bool blue = settings_.our_color == tiki_msg_TEAM_BLUE;
  s->our_color = settings_.our_color;
  s->command = command_for(r.command(), settings_.our_color);
  s->next_command =
      r.has_next_command() ? command_for(r.next_command(), settings_.our_color) : tiki_msg_CMD_UNKNOWN;
  s->command_counter = r.command_counter();
  s->t_command = static_cast<double>(r.command_timestamp()) * kUs;
  s->t_packet = static_cast<double>(r.packet_timestamp()) * kUs;
  s->t_received = t_received;
  s->stage = r.stage() <= ssl::Referee::POST_GAME ? static_cast<tiki_msg_GameStage>(r.stage())
                                                   : tiki_msg_STAGE_UNKNOWN;
  s->stage_time_left = static_cast<double>(r.stage_time_left()) * kUs;
  s->current_action_time_remaining = static_cast<double>(r.current_action_time_remaining()) * kUs;
  fill_team(blue ? r.blue() : r.yellow(), s->ours);
  fill_team(blue ? r.yellow() : r.blue(), s->theirs);
  s->we_defend_positive_x = r.has_blue_team_on_positive_half()
                                ? (r.blue_team_on_positive_half() == blue)
                                : settings_.default_we_defend_positive_x;
  if (r.has_designated_position()) {
    const double x = r.designated_position().x() * 1e-3, y = r.designated_position().y() * 1e-3;
    if (std::isfinite(x) && std::isfinite(y) && std::abs(x) < 20 && std::abs(y) < 20) {
      s->has_designated_position = true;
      s->designated_position = {x, y};
    } else {
      bad_.drop("designated position", "NaN or out of range from " + source);
    }
  }
  for (const auto& e : r.game_events()) {
    if (view(s->game_events).size() >= tiki_msg_MAX_GAME_EVENTS) break;
    push(s->game_events, event_info(e));
  }
  set_wire_str(s->source, source);
  command_changed_ = !last_counter_ || *last_counter_ != r.command_counter();
  last_counter_ = r.command_counter();
  return s;
}

}  // namespace tiki::referee
