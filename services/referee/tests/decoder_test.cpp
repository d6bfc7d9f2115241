// The referee decoder: our point of view, units, sources, repeats and bad packets.
#include <gtest/gtest.h>

#include "ssl_gc_referee_message.pb.h"
#include "tiki/common/seq.hpp"
#include "tiki/referee/decoder.hpp"

using namespace tiki;

namespace {

ssl::Referee packet(ssl::Referee::Command c, std::uint32_t counter) {
  ssl::Referee r;
  r.set_packet_timestamp(1'700'000'000'000'000ULL);
  r.set_stage(ssl::Referee::NORMAL_FIRST_HALF);
  r.set_stage_time_left(250'000'000);
  r.set_command(c);
  r.set_command_counter(counter);
  r.set_command_timestamp(1'699'999'999'000'000ULL);
  for (auto* t : {r.mutable_yellow(), r.mutable_blue()}) {
    t->set_name(t == r.mutable_blue() ? "Blues" : "Yellows");
    t->set_score(t == r.mutable_blue() ? 2 : 1);
    t->set_red_cards(0);
    t->set_yellow_cards(0);
    t->set_timeouts(4);
    t->set_timeout_time(300'000'000);
    t->set_goalkeeper(t == r.mutable_blue() ? 3 : 5);
  }
  return r;
}

std::vector<std::uint8_t> bytes(const ssl::Referee& r) {
  const std::string s = r.SerializeAsString();
  return {s.begin(), s.end()};
}

}  // namespace

TEST(RefereeDecoder, CommandsAndTeamsFromOurPointOfView) {
  BadInput bad("test");
  referee::Decoder yellow({tiki_msg_TEAM_YELLOW, false, 5.0}, bad);
  auto r = packet(ssl::Referee::DIRECT_FREE_YELLOW, 7);
  r.set_blue_team_on_positive_half(true);
  r.mutable_designated_position()->set_x(-1500);
  r.mutable_designated_position()->set_y(250);
  r.set_next_command(ssl::Referee::PREPARE_KICKOFF_BLUE);
  auto s = yellow.decode(bytes(r), 10.0, "10.0.0.1:10003");
  ASSERT_TRUE(s);
  EXPECT_EQ((*s)->command, tiki_msg_CMD_OUR_DIRECT_FREE);
  EXPECT_EQ((*s)->next_command, tiki_msg_CMD_THEIR_KICKOFF_PREPARE);
  EXPECT_EQ(str((*s)->ours.name), "Yellows");
  EXPECT_EQ((*s)->ours.score, 1u);
  EXPECT_EQ((*s)->theirs.score, 2u);
  EXPECT_EQ((*s)->ours.goalie, 5);
  EXPECT_EQ((*s)->theirs.goalie, 3);
  EXPECT_FALSE((*s)->we_defend_positive_x);  // blue is on the positive half
  EXPECT_TRUE((*s)->has_designated_position);
  EXPECT_DOUBLE_EQ((*s)->designated_position.x, -1.5);
  EXPECT_DOUBLE_EQ((*s)->stage_time_left, 250.0);
  EXPECT_EQ((*s)->stage, tiki_msg_STAGE_NORMAL_FIRST_HALF);
  EXPECT_EQ((*s)->ours.max_allowed_bots, 11u);  // not sent: the rule's maximum
  EXPECT_EQ(referee::command_for(ssl::Referee::DIRECT_FREE_YELLOW, tiki_msg_TEAM_BLUE),
            tiki_msg_CMD_THEIR_DIRECT_FREE);
  EXPECT_EQ(referee::command_for(ssl::Referee::BALL_PLACEMENT_BLUE, tiki_msg_TEAM_BLUE),
            tiki_msg_CMD_OUR_BALL_PLACEMENT);
}

TEST(RefereeDecoder, RepeatedPacketsAreNotNewCommands) {
  BadInput bad("test");
  referee::Decoder d({tiki_msg_TEAM_BLUE, false, 5.0}, bad);
  ASSERT_TRUE(d.decode(bytes(packet(ssl::Referee::STOP, 1)), 1.0, "gc"));
  EXPECT_TRUE(d.command_changed());
  ASSERT_TRUE(d.decode(bytes(packet(ssl::Referee::STOP, 1)), 1.1, "gc"));
  EXPECT_FALSE(d.command_changed());
  ASSERT_TRUE(d.decode(bytes(packet(ssl::Referee::FORCE_START, 2)), 1.2, "gc"));
  EXPECT_TRUE(d.command_changed());
}

TEST(RefereeDecoder, OneSourceAtATime) {
  BadInput bad("test");
  referee::Decoder d({tiki_msg_TEAM_BLUE, false, 5.0}, bad);
  auto a = packet(ssl::Referee::STOP, 1);
  a.set_source_identifier("gc-main");
  auto b = packet(ssl::Referee::HALT, 9);
  b.set_source_identifier("gc-test");
  ASSERT_TRUE(d.decode(bytes(a), 1.0, "x"));
  EXPECT_FALSE(d.decode(bytes(b), 1.5, "y"));
  EXPECT_EQ(bad.count("second game controller"), 1u);
  // When ours falls silent, the other one takes over.
  auto s = d.decode(bytes(b), 7.0, "y");
  ASSERT_TRUE(s);
  EXPECT_EQ((*s)->command, tiki_msg_CMD_HALT);
  EXPECT_EQ(d.source(), "gc-test");
}

TEST(RefereeDecoder, GameEventsNameTheirTeam) {
  BadInput bad("test");
  referee::Decoder d({tiki_msg_TEAM_BLUE, false, 5.0}, bad);
  auto r = packet(ssl::Referee::STOP, 3);
  auto* e = r.add_game_events();
  e->set_type(ssl::GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  e->mutable_ball_left_field_touch_line()->set_by_team(ssl::YELLOW);
  auto s = d.decode(bytes(r), 1.0, "gc");
  ASSERT_TRUE(s);
  ASSERT_EQ(view((*s)->game_events).size(), 1u);
  EXPECT_EQ(view((*s)->game_events)[0].by_team, tiki_msg_TEAM_YELLOW);
  EXPECT_EQ(str(view((*s)->game_events)[0].text), "BALL_LEFT_FIELD_TOUCH_LINE");
}

TEST(RefereeDecoder, MalformedPacketsAreCountedAndDropped) {
  BadInput bad("test");
  referee::Decoder d({tiki_msg_TEAM_BLUE, false, 5.0}, bad);
  const auto good = bytes(packet(ssl::Referee::STOP, 1));
  std::vector<std::uint8_t> cut(good.begin(), good.begin() + 5);
  EXPECT_FALSE(d.decode(cut, 1.0, "gc"));
  std::vector<std::uint8_t> junk = {0xff, 0xff, 0xff, 0xff, 0x0f};
  EXPECT_FALSE(d.decode(junk, 1.0, "gc"));
  ssl::Referee partial;  // required fields missing
  partial.set_command(ssl::Referee::HALT);
  const std::string p = partial.SerializePartialAsString();
  EXPECT_FALSE(d.decode(std::vector<std::uint8_t>(p.begin(), p.end()), 1.0, "gc"));
  EXPECT_EQ(bad.count("unparsable packet"), 3u);
  EXPECT_TRUE(d.decode(good, 1.0, "gc"));
}

TEST(RefereeDecoder, BothColoursOnBothSides) {
  BadInput bad("test");
  for (bool blue_positive : {false, true}) {
    for (auto color : {tiki_msg_TEAM_BLUE, tiki_msg_TEAM_YELLOW}) {
      referee::Decoder d({color, false, 5.0}, bad);
      auto r = packet(ssl::Referee::PREPARE_KICKOFF_BLUE, 1);
      r.set_blue_team_on_positive_half(blue_positive);
      auto s = d.decode(bytes(r), 1.0, "gc");
      ASSERT_TRUE(s);
      const bool blue = color == tiki_msg_TEAM_BLUE;
      EXPECT_EQ((*s)->we_defend_positive_x, blue == blue_positive);
      EXPECT_EQ((*s)->command, blue ? tiki_msg_CMD_OUR_KICKOFF_PREPARE : tiki_msg_CMD_THEIR_KICKOFF_PREPARE);
      EXPECT_EQ(str((*s)->ours.name), blue ? "Blues" : "Yellows");
      EXPECT_EQ((*s)->our_color, color);
    }
  }
  // Without the field, the configured half holds.
  referee::Decoder d({tiki_msg_TEAM_BLUE, true, 5.0}, bad);
  EXPECT_TRUE((*d.decode(bytes(packet(ssl::Referee::STOP, 1)), 1.0, "gc"))->we_defend_positive_x);
}

TEST(RefereeDecoder, WireStringsAreValidUtf8AndMissingFieldsQuiet) {
  BadInput bad("test");
  referee::Decoder d({}, bad);
  auto r = packet(ssl::Referee::HALT, 1);
  r.mutable_blue()->set_name("Bl\xFFues");
  r.set_source_identifier("gc\xC3");
  auto s = d.decode(bytes(r), 1.0, "127.0.0.1:1");
  ASSERT_TRUE(s);
  EXPECT_EQ(str((*s)->ours.name), "Bl\\xFFues");
  EXPECT_EQ(str((*s)->source), "gc\\xC3");
  // A packet missing required fields: counted here, not printed by protobuf.
  ssl::Referee partial;
  partial.set_command(ssl::Referee::STOP);
  const std::string p = partial.SerializePartialAsString();
  testing::internal::CaptureStderr();
  EXPECT_FALSE(d.decode(std::vector<std::uint8_t>(p.begin(), p.end()), 1.1, "127.0.0.1:1"));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(bad.count("unparsable packet"), 1u);
}
