// tiki-topic's logic without DDS: topic dispatch, QoS summaries, the rate window, the command line.
#include <gtest/gtest.h>

#include "tiki/topic/cli.hpp"
#include "tiki/topic/rate.hpp"
#include "tiki/topic/topics.hpp"

using namespace tiki;
using namespace tiki::topic;

TEST(Dispatch, EveryTopicOfTheTableIsReachableByName) {
  const auto names = topic_names();
  EXPECT_EQ(names.size(), std::tuple_size_v<decltype(topics::all)>);
  for (const auto& n : names) {
    std::string seen;
    EXPECT_TRUE(with_topic(n, [&](const auto& t) { seen = t.name; })) << n;
    EXPECT_EQ(seen, n);
  }
  std::string type;
  EXPECT_TRUE(with_topic("/world/state", [&](const auto& t) { type = type_name(t.descriptor); }));
  EXPECT_EQ(type, "tiki::msg::WorldState");
  EXPECT_FALSE(with_topic("world/stat", [](const auto&) { FAIL(); }));
  EXPECT_FALSE(with_topic("", [](const auto&) { FAIL(); }));
}

TEST(Qos, SummariesSayWhatDiffers) {
  EXPECT_EQ(qos_summary(topics::vision_frame.qos), "best-effort, volatile, keep-last 4");
  EXPECT_EQ(qos_summary(topics::game_referee.qos), "reliable, transient-local, keep-last 1");
  EXPECT_EQ(qos_summary(topics::control_command.qos), "best-effort, volatile, keep-last 1, deadline 100 ms");
  EXPECT_EQ(qos_summary(topics::decision_intent.qos),
            "reliable, volatile, keep-last 1, exclusive, manual liveliness 50 ms");
}

TEST(Rate, SteadyStreamBeforeAndAfterTheWindowFills) {
  RateWindow w(2.0);
  EXPECT_EQ(w.stats(0.0).samples, 0u);
  for (int i = 0; i <= 100; ++i) w.add(10.0 + i * 0.01);  // 100 Hz for 1 s
  auto s = w.stats(11.0);
  EXPECT_EQ(s.samples, 101u);
  EXPECT_NEAR(s.rate_hz, 100.0, 1e-6);
  EXPECT_NEAR(s.span_s, 1.0, 1e-9);
  EXPECT_NEAR(s.min_interval_s, 0.01, 1e-9);
  EXPECT_NEAR(s.max_interval_s, 0.01, 1e-9);
  for (int i = 101; i <= 300; ++i) w.add(10.0 + i * 0.01);
  w.add(13.05);  // one late sample: a 50 ms gap
  s = w.stats(13.05);
  EXPECT_NEAR(s.rate_hz, 98.0, 1.0);  // 196 samples in the last 2 s
  EXPECT_NEAR(s.max_interval_s, 0.05, 1e-9);
  // The writer stopped: the rate falls as the window empties.
  EXPECT_NEAR(w.stats(14.05).rate_hz, 48.0, 1.0);
  EXPECT_EQ(w.stats(15.1).samples, 0u);
  EXPECT_EQ(w.stats(15.1).rate_hz, 0.0);
}

TEST(Rate, DescriptionIsOneLine) {
  RateWindow w(10.0);
  EXPECT_EQ(describe("world/state", w.stats(1.0), 10.0, 0), "world/state: no samples in the last 10 s, 0 writers");
  w.add(0.0);
  w.add(0.01);
  w.add(0.03);
  EXPECT_EQ(describe("world/state", w.stats(0.03), 10.0, 1),
            "world/state: 66.7 Hz over 0.0 s (3 samples), interval min 10.0 ms max 20.0 ms, 1 writer");
}

TEST(CommandLine, WordsAndFlagsApart) {
  const char* argv[] = {"tiki-topic", "echo", "--json", "world/state", "--count", "3", "--domain=1", "--help"};
  const auto c = split_command_line(8, argv, {"json"});
  EXPECT_EQ(c.words, (std::vector<std::string>{"echo", "world/state"}));
  EXPECT_EQ(c.flags, (std::vector<std::string>{"--json", "--count", "3", "--domain=1"}));
  EXPECT_TRUE(c.help);
  const char* argv2[] = {"tiki-topic", "hz", "--window", "2", "vision/frame"};
  const auto d = split_command_line(5, argv2, {"json"});
  EXPECT_EQ(d.words, (std::vector<std::string>{"hz", "vision/frame"}));
  EXPECT_FALSE(d.help);
}
