// A stack on a recorded game (inside the test's private network namespace): tiki-record writes two
// seconds of tiki-sim's vision (11 robots a side, four cameras) into a league log; later, with the
// simulator gone, tiki-replay plays that log to tiki-vision and tiki-worldmodel, and world/state
// holds all 22 robots and the ball where the log last put them.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <optional>
#include <string>

#include "files.hpp"
#include "proc.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/record/log_file.hpp"

using namespace tiki;

namespace {

const std::string kBin = TIKI_BIN_DIR;

}  // namespace

TEST(ReplayStack, AStackRunsOnARecordedGame) {
  test::TempDir dir;
  const std::string log = dir.path + "/sim.log";
  {
    test::Proc sim({kBin + "/tiki-sim", "--robots_per_team=11"}, true);
    test::Proc rec({kBin + "/tiki-record", "--file=" + log}, true);
    ASSERT_TRUE(rec.wait_line("recording", 20.0));
    // Two seconds of the simulator's vision, as the recorder's status says (once a second).
    dds::Participant p0(0);
    dds::Reader<tiki_msg_ServiceStatus> status(p0, topics::system_status);
    Loop loop(p0);
    std::uint64_t recorded = 0;
    loop.on_data(status, [&](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
      for (auto& s : samples) {
        if (s.valid() && str(s->name) == "record") recorded = std::strtoull(str(s->message).c_str(), nullptr, 10);
      }
    });
    ASSERT_TRUE(loop.run_until([&] { return recorded >= 240; }, 30.0)) << "recorded " << recorded;
    rec.signal(SIGTERM);
    ASSERT_TRUE(rec.wait_line("closed", 10.0));
  }
  // Where the log last puts the ball and how many robots each team's last frames show.
  record::LogReader reader(log);
  std::optional<std::pair<double, double>> ball;
  std::size_t messages = 0;
  while (auto m = reader.next()) {
    ++messages;
    ssl::SSL_WrapperPacket w;
    if (!w.ParseFromArray(m->data.data(), static_cast<int>(m->data.size())) || !w.has_detection()) continue;
    for (const auto& b : w.detection().balls()) ball = {b.x() / 1000, b.y() / 1000};
  }
  ASSERT_FALSE(reader.damaged());
  ASSERT_TRUE(ball) << messages << " messages, no ball";

  test::Proc vision({kBin + "/tiki-vision", "--domain=1"}, true);
  test::Proc world({kBin + "/tiki-worldmodel", "--domain=1", "--our_color=blue"}, true);
  dds::Participant p1(1);
  dds::Reader<tiki_msg_WorldState> state(p1, topics::world_state);
  Loop loop(p1);
  std::size_t ours = 0, theirs = 0;
  std::optional<std::pair<double, double>> seen;
  loop.on_data(state, [&](std::vector<dds::Sample<tiki_msg_WorldState>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      ours = view(s->ours).size();
      theirs = view(s->theirs).size();
      if (s->ball.visible) seen = {s->ball.pos.x, s->ball.pos.y};
    }
  });
  ASSERT_TRUE(vision.wait_line("listening", 20.0)) << "tiki-vision started";
  test::Proc replay({kBin + "/tiki-replay", log}, true);
  ASSERT_TRUE(replay.wait_line("messages sent", 30.0)) << "the log played to its end";
  ASSERT_TRUE(loop.run_until([&] { return ours == 11 && theirs == 11 && seen.has_value(); }, 5.0))
      << "world/state: " << ours << " of ours, " << theirs << " of theirs, ball " << seen.has_value();
  // The world model's frame is the league's for blue defending -x (the default): the same numbers.
  EXPECT_NEAR(seen->first, ball->first, 0.05);
  EXPECT_NEAR(seen->second, ball->second, 0.05);
}
