// tiki-topic as a user runs it, against writers and readers in this test process: echo prints every
// topic of the table as JSON with the values written, hz measures a 100 Hz writer, list counts
// writers and readers, and an unknown topic is a clear error.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/json.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/topic/topics.hpp"

using namespace tiki;
using nlohmann::json;
using test::Proc;

namespace {

// Non-default values in every kind of field (numbers, enums, strings, nested structs, sequences).
void fill(tiki_msg_VisionFrame& m) {
  m.camera_id = 3;
  m.frame_number = 4242;
  m.t_capture = 1700000000.125;
  m.t_sent = 1700000000.25;
  m.t_received = 1700000000.5;
  set_str(m.source, "ssl-vision 1");
  tiki_msg_VisionBall b{};
  b.confidence = 0.875;
  b.pos = {1.5, -0.25};
  b.pixel_x = 320;
  push(m.balls, b);
  tiki_msg_VisionRobot r{};
  r.id = 7;
  r.pos = {-2.0, 1.0};
  r.orientation = 1.25;
  r.has_orientation = true;
  push(m.robots_yellow, r);
}
void fill(tiki_msg_FieldGeometry& m) {
  m.field_length = 12.0;
  m.field_width = 9.0;
  m.goal_width = 1.8;
  m.penalty_area_sent = true;
  tiki_msg_FieldLine l{};
  set_str(l.name, "TopTouchLine");
  l.p1 = {-6.0, 4.5};
  l.p2 = {6.0, 4.5};
  l.thickness = 0.01;
  push(m.lines, l);
  tiki_msg_CameraCalibration c{};
  c.camera_id = 2;
  c.has_derived_position = true;
  c.derived_z = 4.0;
  push(m.cameras, c);
  m.ball_models.has_straight_two_phase = true;
  m.ball_models.acc_slide = -3.5;
  m.ball_models.k_switch = 0.7;
}
void fill(tiki_msg_RefereeState& m) {
  m.our_color = tiki_msg_TEAM_YELLOW;
  m.command = tiki_msg_CMD_OUR_DIRECT_FREE;
  m.next_command = tiki_msg_CMD_NORMAL_START;
  m.command_counter = 17;
  m.stage = tiki_msg_STAGE_NORMAL_SECOND_HALF;
  m.stage_time_left = 123.5;
  set_str(m.ours.name, "tiki");
  m.ours.score = 2;
  push(m.ours.yellow_card_times_left, 61.5);
  m.theirs.goalie = 1;
  m.has_designated_position = true;
  m.designated_position = {1.25, -0.5};
  tiki_msg_GameEventInfo e{};
  e.type = 5;
  e.by_team = tiki_msg_TEAM_BLUE;
  set_str(e.text, "ball left the field");
  push(m.game_events, e);
  set_str(m.source, "game-controller");
}
void fill(tiki_msg_WorldState& m) {
  m.frame_id = 99;
  m.t_state = 1700000001.5;
  m.our_color = tiki_msg_TEAM_BLUE;
  m.flipped = true;
  m.ball.pos = {0.5, 0.25};
  m.ball.vel = {2.0, -1.0};
  m.ball.visible = true;
  m.ball.last_touched_by = -3;
  tiki_msg_RobotState r{};
  r.id = 2;
  r.pos = {1.0, 2.0};
  r.has_ball = true;
  push(m.ours, r);
  r.id = 5;
  push(m.theirs, r);
}
void fill(tiki_msg_PassMap& m) {
  m.shard = 1;
  m.shard_count = 4;
  m.frame_id = 77;
  m.compute_time = 0.004;
  set_str(m.backend, "cpu");
  m.has_best_flat = true;
  m.best_flat.kind = tiki_msg_KICK_FLAT;
  m.best_flat.kick_speed = 4.5;
  m.best_flat.receiver_id = 3;
  m.best_flat.receive_point = {2.0, 1.0};
  tiki_msg_PassCandidate c = m.best_flat;
  c.kind = tiki_msg_KICK_CHIP;
  push(m.feasible, c);
}
void fill(tiki_msg_ShotMap& m) {
  m.shard = 0;
  m.shard_count = 2;
  m.frame_id = 78;
  set_str(m.backend, "cpu");
  m.origin = {1.0, -0.5};
  m.kick_speed = 6.0;
  m.rays = 32;
  m.ray_first = 16;
  push(m.ray_margin, 0.25);
  push(m.ray_margin, -1e9);
}
void fill(tiki_msg_RunMap& m) {
  m.shard = 1;
  m.shard_count = 2;
  m.frame_id = 79;
  m.ball = {0.5, 0.5};
  tiki_msg_RunZone z{};
  z.index = 2;
  z.area = {{1.0, 0.0}, {3.0, 2.0}};
  z.nx = 2;
  z.ny = 1;
  z.step = 0.1;
  z.best = {1.5, 0.5};
  z.best_score = 0.75;
  push(z.scores, 0.5F);
  push(z.scores, 0.75F);
  push(m.zones, z);
}
void fill(tiki_msg_DecisionDebug& m) {
  set_str(m.decider, "decision");
  m.frame_id = 80;
  set_str(m.phase, "running");
  tiki_msg_RoleAssignment r{};
  r.robot_id = 4;
  r.role = tiki_msg_ROLE_RUNNER;
  r.zone = 3;
  r.target = {2.0, -1.0};
  push(m.roles, r);
  m.choice = tiki_msg_CHOICE_PASS;
  set_str(m.reason, "best flat pass, score 0.8");
  m.has_pass = true;
  m.pass.kind = tiki_msg_KICK_FLAT;
  m.pass.receiver_id = 4;
  m.pass_held_frames = 3;
  push(m.zones, tiki_msg_Rect{{1.0, 0.0}, {3.0, 2.0}});
  push(m.zone_best, tiki_msg_Vec2{1.5, 0.5});
  m.pass_map_fresh = true;
  m.degraded = 2;
}
void fill(tiki_msg_RobotIntent& m) {
  m.robot_id = 5;
  m.kind = tiki_msg_INTENT_KICK;
  m.target = {4.5, 0.0};
  m.kick_kind = tiki_msg_KICK_CHIP;
  m.kick_speed = 3.25;
  m.avoid_ball = true;
  m.frame_id = 1234;
  set_str(m.decider, "decision-main");
}
void fill(tiki_msg_SkillState& m) {
  m.robot_id = 5;
  m.kind = tiki_msg_INTENT_KICK;
  m.phase = tiki_msg_SKILL_KICKED;
  set_str(m.decider, "decision-main");
  m.frame_id = 1235;
}
void fill(tiki_msg_RobotCommand& m) {
  m.robot_id = 4;
  m.vel_forward = 1.5;
  m.vel_left = -0.5;
  m.vel_angular = 2.25;
  m.kick_kind = tiki_msg_KICK_FLAT;
  m.kick_speed = 6.0;
  m.dribbler = 0.5;
  m.frame_id = 55;
}
void fill(tiki_msg_RobotFeedback& m) {
  m.robot_id = 9;
  m.ball_in_dribbler = true;
  m.battery = 15.25;
  m.capacitor = -1.0;
  m.packets_lost = 12;
}
void fill(tiki_msg_ServiceStatus& m) {
  set_str(m.name, "vision");
  set_str(m.instance, "vision-b");
  m.state = tiki_msg_SERVICE_DEGRADED;
  m.pid = 4321;
  set_str(m.host, "gpu-box");
  m.loop_period = 0.016;
  m.cycles = 1000;
  m.errors = 3;
  set_str(m.message, "no packets for 2 s");
}
void fill(tiki_msg_SimTruth& m) {
  m.step = 777;
  m.t_sim = 3.885;
  m.ball.pos = {1.25, -0.5};
  m.ball.z = 0.08;
  tiki_msg_TruthRobot r{};
  r.team = tiki_msg_TEAM_YELLOW;
  r.id = 4;
  r.pos = {-2.0, 1.5};
  r.ball_contact = true;
  push(m.robots, r);
  m.kicks = 3;
  m.last_kick_team = tiki_msg_TEAM_BLUE;
  m.last_kick_speed = 5.5;
}
void fill(tiki_msg_ParameterUpdate& m) {
  set_str(m.service, "skills");
  set_str(m.name, "gain");
  set_str(m.value, "2.5");
  m.t = 1700000002.0;
  set_str(m.sender, "test");
}

std::vector<std::string> cmd(std::initializer_list<std::string> args) {
  std::vector<std::string> v{TIKI_TOPIC_BIN};
  v.insert(v.end(), args);
  return v;
}

}  // namespace

TEST(TopicEcho, EveryTopicOfTheTablePrintsItsValuesAsOneJsonLine) {
  dds::Participant p(0);
  int topics_checked = 0;
  topic::for_each_topic([&](const auto& t) {
    using T = typename std::decay_t<decltype(t)>::type;
    SCOPED_TRACE(t.name);
    dds::Sample<T> sample(t.descriptor);
    fill(*sample);
    const json expected = to_json(*sample);
    dds::Writer<T> writer(p, t);
    Proc echo(cmd({"echo", t.name, "--count", "1", "--json", "--timeout", "20"}));
    // Streams are volatile: keep writing until the child has matched and printed.
    std::optional<std::string> line;
    const double end = steady_s() + 20;
    while (!line && steady_s() < end) {
      writer.write(*sample);
      line = echo.next_line(0.05);
    }
    ASSERT_TRUE(line) << echo.output();
    json got;
    ASSERT_NO_THROW(got = json::parse(*line)) << *line;
    EXPECT_EQ(got, expected) << *line;
    auto status = echo.wait_exit(5);
    ASSERT_TRUE(status);
    EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
    EXPECT_EQ(echo.next_line(0), std::nullopt) << "one sample, one line";
    topics_checked++;
  });
  EXPECT_EQ(topics_checked, static_cast<int>(std::tuple_size_v<decltype(topics::all)>));
}

TEST(TopicEcho, PrettyByDefault) {
  dds::Participant p(0);
  dds::Writer<tiki_msg_RobotFeedback> writer(p, topics::radio_feedback);
  tiki_msg_RobotFeedback fb{};
  fill(fb);
  Proc echo(cmd({"echo", "/radio/feedback", "--count=1"}));
  while (!echo.wait_exit(0.05)) writer.write(fb);
  const json got = json::parse(echo.output());
  EXPECT_EQ(got["robot_id"], 9);
  EXPECT_EQ(got["battery"], 15.25);
  EXPECT_NE(echo.output().find("\n  \"battery\": 15.25,\n"), std::string::npos) << echo.output();
}

// A writer that did not clean its strings (bytes off the wire that are not UTF-8): printed anyway.
TEST(TopicEcho, PrintsStringsThatAreNotUtf8) {
  dds::Participant p(0);
  dds::Writer<tiki_msg_FieldGeometry> writer(p, topics::vision_geometry);
  dds::Sample<tiki_msg_FieldGeometry> g(&tiki_msg_FieldGeometry_desc);
  fill(*g);
  set_str(view_mut(g->lines)[0].name, "Top\xFFTouch\xC3");
  writer.write(*g);  // transient local: the late reader gets it
  Proc echo(cmd({"echo", "vision/geometry", "--count", "1", "--json", "--timeout", "20"}));
  const auto status = echo.wait_exit(25);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << echo.output();
  const json got = json::parse(echo.output());
  EXPECT_EQ(got["lines"][0]["name"], "Top\\xFFTouch\\xC3");
}

TEST(TopicHz, MeasuresA100HzWriter) {
  dds::Participant p(0);
  dds::Writer<tiki_msg_WorldState> writer(p, topics::world_state);
  std::atomic<bool> stop{false};
  std::thread pub([&] {
    tiki_msg_WorldState s{};
    auto next = std::chrono::steady_clock::now();
    while (!stop) {
      s.frame_id++;
      writer.write(s);
      next += std::chrono::milliseconds(10);
      std::this_thread::sleep_until(next);
    }
  });
  Proc hz(cmd({"hz", "world/state", "--window", "2", "--count", "4"}));
  std::vector<std::string> lines;
  for (int i = 0; i < 4; ++i) {
    auto l = hz.next_line(10);
    if (!l) break;
    lines.push_back(*l);
  }
  stop = true;
  pub.join();
  ASSERT_EQ(lines.size(), 4u) << hz.output();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(lines.back(), m, std::regex(R"(^world/state: ([0-9.]+) Hz over)")))
      << lines.back();
  EXPECT_NEAR(std::stod(m[1]), 100.0, 15.0) << lines.back();
  EXPECT_NE(lines.back().find(", 1 writer"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("interval min"), std::string::npos) << lines.back();
  auto status = hz.wait_exit(5);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
}

TEST(TopicList, CountsWritersAndReaders) {
  dds::Participant p(0);
  dds::Writer<tiki_msg_RefereeState> referee(p, topics::game_referee);
  dds::Reader<tiki_msg_WorldState> world(p, topics::world_state);
  dds::Reader<tiki_msg_WorldState> world2(p, topics::world_state);
  Proc list(cmd({"list"}));
  ASSERT_TRUE(list.wait_exit(10));
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(list.output());
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (!w.empty()) rows[w[0]] = w;
  }
  ASSERT_TRUE(rows.contains("TOPIC")) << list.output();
  EXPECT_EQ(rows.size(), std::tuple_size_v<decltype(topics::all)> + 1) << list.output();
  auto count = [&](const std::string& topic, std::size_t from_end) {
    const auto& w = rows.at(topic);
    return w[w.size() - from_end];
  };
  EXPECT_EQ(rows["game/referee"][1], "tiki::msg::RefereeState");
  EXPECT_EQ(count("game/referee", 2), "1");  // writers
  EXPECT_EQ(count("game/referee", 1), "0");  // readers
  EXPECT_EQ(count("world/state", 2), "0");
  EXPECT_EQ(count("world/state", 1), "2");
  EXPECT_EQ(count("control/command", 2), "0");
  EXPECT_NE(list.output().find("best-effort, volatile, keep-last 1, deadline 100 ms"), std::string::npos);

  Proc list_json(cmd({"list", "--json"}));
  ASSERT_TRUE(list_json.wait_exit(10));
  const json all = json::parse(list_json.output());
  ASSERT_TRUE(all.is_array());
  bool seen = false;
  for (const auto& e : all) {
    if (e["topic"] == "game/referee") {
      seen = true;
      EXPECT_EQ(e["writers"], 1);
      EXPECT_EQ(e["qos"], "reliable, transient-local, keep-last 1");
    }
  }
  EXPECT_TRUE(seen);
}

TEST(TopicCli, UnknownTopicListsTheTopicsAndExits2) {
  Proc p({TIKI_TOPIC_BIN, "echo", "world/stat"}, true);
  auto status = p.wait_exit(10);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
  EXPECT_NE(p.output().find("unknown topic 'world/stat'; the topics are:"), std::string::npos) << p.output();
  for (const auto& n : topic::topic_names()) EXPECT_NE(p.output().find("\n  " + n), std::string::npos) << n;

  Proc bad({TIKI_TOPIC_BIN, "echo"}, true);
  status = bad.wait_exit(10);
  EXPECT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
  Proc flag({TIKI_TOPIC_BIN, "hz", "world/state", "--windw", "2"}, true);
  status = flag.wait_exit(10);
  EXPECT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
  EXPECT_NE(flag.output().find("unknown flag --windw"), std::string::npos) << flag.output();
  Proc help({TIKI_TOPIC_BIN, "--help"});
  status = help.wait_exit(10);
  EXPECT_TRUE(status && WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
  EXPECT_NE(help.output().find("tiki-topic echo TOPIC"), std::string::npos);
  EXPECT_NE(help.output().find("--dds_config"), std::string::npos);
}
