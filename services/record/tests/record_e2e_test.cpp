// tiki-replay and tiki-record as a team runs them (inside the test's private network namespace):
// a log of ten seconds of four cameras at 60 Hz and the referee at 10 Hz, made from a real grSim
// capture, is played at four times real time onto the league's multicast; tiki-record, stopped
// with SIGTERM afterwards, leaves a clean log holding every message in order, and nothing of the
// malformed datagrams sent beside them.
#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "files.hpp"
#include "proc.hpp"
#include "camera_log.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/record/log_file.hpp"

using namespace tiki;
using record::MessageType;

namespace {

constexpr int kFrames = 600;  // per camera: 10 s at 60 Hz

}  // namespace

TEST(RecordEndToEnd, AReplayedLogIsRecordedWholeAndClosedCleanlyOnSigterm) {
  test::TempDir dir;
  const std::string played = dir.path + "/played.log", recorded = dir.path + "/recorded.log";
  const test::CameraLog w = test::make_camera_log(played, TIKI_FIXTURES_DIR, kFrames);

  test::Proc rec({TIKI_RECORD_BINARY, "--file=" + recorded}, true);
  ASSERT_TRUE(rec.wait_line("recording", 20.0)) << "tiki-record started";
  // Not the league's: random bytes on both ports, dropped and counted.
  UdpSocket junk = UdpSocket::multicast_sender("lo");
  const std::vector<std::uint8_t> noise{0xff, 0x01, 0x99, 0x42, 0x00, 0x13};
  for (int i = 0; i < 5; ++i) {
    junk.send_to(noise, Endpoint{"224.5.23.2", 10020});
    junk.send_to(noise, Endpoint{"224.5.23.1", 10003});
  }
  ASSERT_TRUE(rec.wait_line("malformed", 10.0)) << "the noise is logged as dropped";

  test::Proc rep({TIKI_REPLAY_BINARY, played, "--speed=4"}, true);
  const auto done = rep.wait_line("messages sent", 30.0);
  ASSERT_TRUE(done);
  EXPECT_NE(done->find(std::to_string(w.vision.size() + w.referee.size()) + " messages sent"), std::string::npos) << *done;
  ASSERT_EQ(rep.wait_exit(10.0), 0);

  rec.signal(SIGTERM);
  const auto closed = rec.wait_line("closed", 10.0);
  ASSERT_TRUE(closed);
  EXPECT_EQ(rec.wait_exit(10.0), 0);

  record::LogReader r(recorded);
  std::vector<std::vector<std::uint8_t>> vision, referee;
  std::int64_t last = 0;
  bool ordered = true;
  while (auto m = r.next()) {
    (m->type == MessageType::Vision2014 ? vision : referee).push_back(m->data);
    ordered = ordered && m->t_ns >= last;
    last = m->t_ns;
  }
  EXPECT_FALSE(r.damaged()) << "closed cleanly";
  EXPECT_TRUE(ordered) << "receive times never go back";
  EXPECT_EQ(vision.size(), w.vision.size()) << "no vision packet lost";
  EXPECT_EQ(referee.size(), w.referee.size()) << "no referee packet lost";
  EXPECT_TRUE(vision == w.vision) << "the same packets, in order";
  EXPECT_TRUE(referee == w.referee);
}

TEST(RecordEndToEnd, TikisTopicsAreRecordedBesideAsJsonSamples) {
  // A world model's output on domain 1 while tiki-record listens to that domain's world/state:
  // from the first sample it hears to its stop, every one is in the topics file, in order, as JSON.
  test::TempDir dir;
  const std::string topics = dir.path + "/topics.log";
  test::Proc rec({TIKI_RECORD_BINARY, "--file=" + dir.path + "/match.log", "--topics_file=" + topics,
                  "--topic_domains=1", "--topics=world/state"}, true);
  ASSERT_TRUE(rec.wait_line("recording 1 topics", 20.0));
  dds::Participant p(1);
  dds::Writer<tiki_msg_WorldState> out(p, topics::world_state);
  constexpr int kStates = 150;
  int written = 0;
  Loop loop(p);
  loop.every(1.0 / 60, [&] {  // a world model's rate
    dds::Sample<tiki_msg_WorldState> w{&tiki_msg_WorldState_desc};
    w->frame_id = static_cast<std::uint64_t>(++written);
    w->ball.pos = {0.5, -0.25};
    out.write(*w);
  });
  ASSERT_TRUE(loop.run_until([&] { return written >= kStates; }, 10.0));
  // Stopped while the world model goes on writing (a sample written just before the signal may
  // still be on its way): everything up to where it stopped is in the file.
  rec.signal(SIGTERM);
  bool closed = false;  // its last line read once (the check runs more than once)
  ASSERT_TRUE(loop.run_until([&] { return closed = closed || rec.wait_line("samples", 0.001).has_value(); }, 10.0))
      << rec.output();
  EXPECT_EQ(rec.wait_exit(10.0), 0);

  record::LogReader r(topics);
  std::vector<std::uint64_t> frames;
  while (auto m = r.next()) {
    ASSERT_EQ(m->type, MessageType::TikiTopicJson);
    const auto j = nlohmann::json::parse(std::string(m->data.begin(), m->data.end()));
    EXPECT_EQ(j["domain"], 1);
    EXPECT_EQ(j["topic"], "world/state");
    EXPECT_DOUBLE_EQ(j["sample"]["ball"]["pos"][0].get<double>(), 0.5);
    frames.push_back(j["sample"]["frame_id"].get<std::uint64_t>());
  }
  EXPECT_FALSE(r.damaged());
  ASSERT_GT(frames.size(), kStates / 2u) << "recorded from early on";
  EXPECT_GE(frames.back(), static_cast<std::uint64_t>(kStates)) << "to the signal";
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_EQ(frames[i], frames[i - 1] + 1) << "none lost";
}
