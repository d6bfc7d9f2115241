// Replay's pacing: the log's own time, divided by the speed; stepwise one vision frame at a time.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "files.hpp"
#include "tiki/record/replay.hpp"

using namespace tiki::record;

namespace {

// A log of vision frames every 10 ms with a referee packet before every tenth.
std::string make_log(const std::string& dir) {
  const std::string path = dir + "/r.log";
  LogWriter w(path);
  const std::vector<std::uint8_t> data{1, 2, 3};
  for (int i = 0; i < 50; ++i) {
    const std::int64_t t = 5'000'000'000 + i * 10'000'000LL;
    if (i % 10 == 0) w.write(t, MessageType::Refbox2013, data);
    w.write(t, MessageType::Vision2014, data);
  }
  w.close();
  return path;
}

}  // namespace

TEST(Replay, MessagesAreDueInTheLogsTimeOverTheSpeed) {
  tiki::test::TempDir dir;
  LogReader r(make_log(dir.path));
  Replay replay(r, 2.0);
  EXPECT_EQ(replay.due(100.0).size(), 2u) << "the first referee packet and frame at once";
  EXPECT_EQ(replay.due(100.004).size(), 0u) << "8 ms of log: the next frame is at 10";
  EXPECT_EQ(replay.due(100.005).size(), 1u) << "10 ms of log at twice the speed";
  EXPECT_EQ(replay.due(100.05).size(), 10u) << "up to 100 ms of log: 9 frames and a referee packet";
  EXPECT_EQ(replay.log_time(), 5'100'000'000);
  std::size_t rest = replay.due(1000.0).size();
  EXPECT_EQ(rest, 55u - 13u);
  EXPECT_TRUE(replay.done());
}

TEST(Replay, StepwiseReleasesOneVisionFrameAndWhatPrecedesIt) {
  tiki::test::TempDir dir;
  LogReader r(make_log(dir.path));
  Replay replay(r, 0.0);
  auto first = replay.step();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].type, MessageType::Refbox2013);
  EXPECT_EQ(first[1].type, MessageType::Vision2014);
  EXPECT_EQ(replay.step().size(), 1u);
  int steps = 2;
  while (!replay.done()) {
    replay.step();
    ++steps;
  }
  EXPECT_EQ(steps, 50);
}
