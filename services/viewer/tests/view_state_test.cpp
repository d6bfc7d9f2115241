// The viewer's state: the newest sample per topic, per key for keyed topics, and the pages' reports.
#include <gtest/gtest.h>

#include "tiki/viewer/view_state.hpp"

using tiki::viewer::ViewState;

TEST(ViewState, KeepsTheNewestSampleOfATopicAndOnePerKeyOfAKeyedTopic) {
  ViewState v;
  v.on("world/state", {{"frame_id", 1}}, 10.0);
  v.on("world/state", {{"frame_id", 2}}, 10.1);
  v.on("system/status", {{"instance", "blue-vision"}, {"state", "running"}}, 10.0);
  v.on("system/status", {{"instance", "blue-skills"}, {"state", "degraded"}}, 10.2);
  v.on("pass/map", {{"shard", 1}, {"feasible", nlohmann::json::array()}}, 10.2);
  v.on("skills/state", {{"kind", "kick"}}, 10.2);  // no robot_id: not kept
  const auto s = v.snapshot(10.5);
  EXPECT_EQ(s["topics"]["world/state"]["frame_id"], 2);
  EXPECT_EQ(s["topics"]["system/status"].size(), 2u);
  EXPECT_EQ(s["topics"]["system/status"]["blue-skills"]["state"], "degraded");
  EXPECT_TRUE(s["topics"]["pass/map"].contains("1"));
  EXPECT_FALSE(s["topics"].contains("skills/state"));
  EXPECT_NEAR(s["age"]["world/state"].get<double>(), 0.4, 1e-9);
  EXPECT_EQ(s["updates"], 5);
}

TEST(ViewState, StreamsAreWantedOnlyWhileAPageWatches) {
  ViewState v;
  EXPECT_TRUE(v.wanted("game/referee", 5.0));
  EXPECT_FALSE(v.wanted("world/state", 5.0));
  v.snapshot(5.0);
  EXPECT_TRUE(v.wanted("world/state", 6.0));
  EXPECT_FALSE(v.wanted("run/map", 7.5));
}

TEST(ViewState, APagesReportIsKeptWhileItIsFreshAndABadOneRefused) {
  ViewState v;
  EXPECT_FALSE(v.report(nlohmann::json::array(), 1.0));
  EXPECT_FALSE(v.report({{"fps", 60}}, 1.0));
  EXPECT_TRUE(v.report({{"page", "a"}, {"fps", 60}}, 1.0));
  EXPECT_TRUE(v.report({{"page", "b"}, {"fps", 30}}, 2.5));
  EXPECT_EQ(v.pages(3.0).size(), 2u);
  EXPECT_EQ(v.pages(3.5).size(), 1u);  // a's report older than 2 s
}
