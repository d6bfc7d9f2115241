// The viewer on a log: the topics file's samples shown as they were at the chosen time, and the
// replay's clock (pause, seek, speed, kept within the log).
#include <gtest/gtest.h>

#include <string>

#include "files.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/record/log_file.hpp"
#include "tiki/viewer/log_view.hpp"

using namespace tiki;

namespace {

void put(record::LogWriter& log, double t, const nlohmann::json& j) {
  const std::string text = j.dump();
  log.write(static_cast<std::int64_t>(t * 1e9), record::MessageType::TikiTopicJson,
            {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

}  // namespace

TEST(LogView, ShowsEachTopicAsItWasAtTheChosenTime) {
  test::TempDir dir;
  { record::LogWriter empty(dir.path + "/match.log"); }
  {
    record::LogWriter topics(dir.path + "/topics.log");
    put(topics, 100.0, {{"domain", 1}, {"topic", "decision/debug"}, {"sample", {{"choice", "pass"}}}});
    put(topics, 101.5, {{"domain", 1}, {"topic", "skills/state"}, {"sample", {{"robot_id", 1}, {"phase", "kicked"}}}});
    put(topics, 102.0, {{"domain", 1}, {"topic", "decision/debug"}, {"sample", {{"choice", "shoot"}}}});
    const std::string junk = "not json";
    topics.write(102500000000, record::MessageType::TikiTopicJson,
                 {reinterpret_cast<const std::uint8_t*>(junk.data()), junk.size()});
  }
  viewer::LogView view(dir.path + "/match.log", dir.path + "/topics.log", tiki_msg_TEAM_BLUE, load_physics());
  EXPECT_EQ(view.samples(), 3u);
  EXPECT_FALSE(view.snapshot(99.0)["topics"].contains("decision/debug"));
  auto s = view.snapshot(101.7);
  EXPECT_EQ(s["topics"]["decision/debug"]["choice"], "pass");
  EXPECT_EQ(s["topics"]["skills/state"]["1"]["phase"], "kicked");
  EXPECT_NEAR(s["age"]["decision/debug"].get<double>(), 1.7, 1e-9);
  s = view.snapshot(103.0);
  EXPECT_EQ(s["topics"]["decision/debug"]["choice"], "shoot");
  EXPECT_FALSE(s["topics"].contains("skills/state"));  // a robot's state over a second old
}

TEST(Playback, RunsPausesSeeksAndStaysWithinTheLog) {
  viewer::Playback p(100.0, 110.0, 0.0);
  EXPECT_DOUBLE_EQ(p.at(2.0), 102.0);
  EXPECT_TRUE(p.control({{"pause", true}}, 2.0));
  EXPECT_DOUBLE_EQ(p.at(5.0), 102.0);
  EXPECT_TRUE(p.control({{"t", 107.5}}, 5.0));
  EXPECT_DOUBLE_EQ(p.at(9.0), 107.5);
  EXPECT_TRUE(p.control({{"pause", false}, {"speed", 4.0}}, 9.0));
  EXPECT_DOUBLE_EQ(p.at(9.5), 109.5);
  EXPECT_DOUBLE_EQ(p.at(20.0), 110.0);  // the log's end
  EXPECT_TRUE(p.control({{"t", -5.0}}, 20.0));
  EXPECT_DOUBLE_EQ(p.at(20.0), 100.0);  // its beginning
  EXPECT_FALSE(p.control(nlohmann::json::array(), 20.0));
  EXPECT_EQ(p.state(20.0)["speed"], 4.0);
}
