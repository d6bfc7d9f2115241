// The real tiki-radio with its serial backend against a pseudo-terminal: the test holds the pty's
// master side and plays the dongle and the robots, decoding every frame with firmware/protocol as
// a robot does and answering with feedback frames. Commands arrive intact at the rate, feedback
// comes back as radio/feedback, silence becomes a stop within 100 ms of the timeout, HALT stops
// every robot at once, and a NaN command never reaches the line.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/protocol/cobs.hpp"
#include "tiki/protocol/frame.hpp"
#include "commands.hpp"

using namespace tiki;
using test::Proc;
namespace protocol = tiki::protocol;

namespace {

struct Heard {
  double t;  // steady s when the test read it
  protocol::CommandFrame frame;
  const protocol::Command* robot(std::uint8_t id) const {
    for (int i = 0; i < frame.count; ++i) {
      if (frame.robots[i].id == id) return &frame.robots[i];
    }
    return nullptr;
  }
};

class PtyRig {
 public:
  PtyRig()
      : commands_(participant_, topics::control_command),
        referee_(participant_, topics::game_referee),
        feedback_(participant_, topics::radio_feedback),
        loop_(participant_) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) return;
    char name[128];
    if (ptsname_r(master_, name, sizeof name) != 0) return;
    slave_path = name;
    // Raw before tiki-radio opens it (no echo, no newline translation in between), and held open
    // so the master never sees a hang-up.
    slave_ = open(name, O_RDWR | O_NOCTTY);
    termios t{};
    tcgetattr(slave_, &t);
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);

    loop_.every(0.002, [this] { read_master(); });
    loop_.on_data(feedback_, [this](std::vector<dds::Sample<tiki_msg_RobotFeedback>>& samples) {
      for (auto& s : samples) {
        if (s.valid()) feedback.push_back(*s);
      }
    });
    loop_.every(0.01, [this] {
      if (!writing) return;
      for (auto& c : current) {
        c.t_issued = now_s();
        commands_.write(c);
      }
      t_last_write = steady_s();
    });
  }
  ~PtyRig() {
    if (slave_ >= 0) close(slave_);
    if (master_ >= 0) close(master_);
  }

  bool run_until(const std::function<bool()>& done, double timeout_s) {
    return loop_.run_until(done, timeout_s);
  }
  void run_for(double s) { loop_.run_for(s); }
  void referee(tiki_msg_GameCommand command) {
    tiki_msg_RefereeState r{};
    r.command = command;
    r.next_command = tiki_msg_CMD_UNKNOWN;
    r.t_received = now_s();
    referee_.write(r);
  }
  // The first frame from index `from` on for which pred holds.
  std::optional<std::size_t> find(std::size_t from, const std::function<bool(const Heard&)>& pred) const {
    for (std::size_t i = from; i < heard.size(); ++i) {
      if (pred(heard[i])) return i;
    }
    return std::nullopt;
  }

  std::string slave_path;
  std::vector<tiki_msg_RobotCommand> current;
  bool writing = false;
  bool answer = true;
  double t_last_write = 0;
  std::vector<Heard> heard;
  std::vector<tiki_msg_RobotFeedback> feedback;
  int bad_frames = 0;

 private:
  void read_master() {
    std::uint8_t buf[4096];
    for (;;) {
      const ssize_t n = read(master_, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t i = 0; i < n; ++i) {
        if (!rx_.push(buf[i])) continue;
        Heard h{steady_s(), {}};
        if (protocol::decode(rx_.data(), rx_.size(), h.frame) != protocol::DecodeError::None) {
          bad_frames++;
          continue;
        }
        // Robot 3 answers each frame that carries it, as its firmware does.
        if (answer && h.robot(3) != nullptr) reply(h.frame.sequence);
        heard.push_back(h);
      }
    }
  }
  void reply(std::uint8_t sequence) {
    protocol::FeedbackFrame f;
    f.sequence = feedback_sequence_++;
    f.count = 1;
    f.robots[0] = {3, true, false, 15.2F, 180.0F, 2, sequence, protocol::KickerState::Ready,
                   protocol::Fault::None};
    const protocol::Frame bytes = protocol::encode(f);
    std::uint8_t out[protocol::cobs_max_encoded(protocol::kFrameSize) + 1];
    const std::size_t n = protocol::cobs_encode(bytes.data(), bytes.size(), out);
    out[n] = protocol::kDelimiter;
    if (write(master_, out, n + 1) != static_cast<ssize_t>(n + 1)) bad_frames++;
  }

  int master_ = -1;
  int slave_ = -1;
  dds::Participant participant_{0};
  dds::Writer<tiki_msg_RobotCommand> commands_;
  dds::Writer<tiki_msg_RefereeState> referee_;
  dds::Reader<tiki_msg_RobotFeedback> feedback_;
  Loop loop_;
  protocol::CobsReceiver<protocol::kFrameSize> rx_;
  std::uint8_t feedback_sequence_ = 0;
};

tiki_msg_RobotCommand command(std::uint8_t id) { return radio::test::robot_command(id, 1.5, -0.5, 2.0, 0.2); }

}  // namespace

TEST(RadioSerial, CommandsFeedbackStopsAndHaltOverAPseudoTerminal) {
  PtyRig rig;
  ASSERT_FALSE(rig.slave_path.empty()) << "no pseudo-terminal";
  Proc radio({TIKI_RADIO_BIN, "--backend=serial", "--serial_device=" + rig.slave_path,
              "--serial_baud=460800"});
  auto nan = command(5);
  nan.vel_left = std::nan("");
  rig.current = {command(3), nan};
  rig.writing = true;

  // Robot 3's command arrives as sent (within the wire's quantization), charging allowed.
  ASSERT_TRUE(rig.run_until([&] { return !rig.heard.empty(); }, 15)) << "no frame on the pty";
  const auto* c = rig.heard.front().robot(3);
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->stop);
  EXPECT_TRUE(c->charge);
  EXPECT_NEAR(c->forward_mps, 1.5, 0.0005);
  EXPECT_NEAR(c->left_mps, -0.5, 0.0005);
  EXPECT_NEAR(c->turn_radps, 2.0, 0.0005);
  EXPECT_NEAR(c->dribbler, 0.2, 0.002);
  EXPECT_EQ(c->kick, protocol::KickKind::None);

  // The rate: frames over one second, each with robot 3, sequence numbers without gaps.
  rig.run_for(0.2);
  const std::size_t n0 = rig.heard.size();
  const double t0 = steady_s();
  rig.run_for(1.0);
  const double window = steady_s() - t0;
  const double per_s = static_cast<double>(rig.heard.size() - n0) / window;
  std::printf("measured: %.1f frames/s on the pty over %.3f s\n", per_s, window);
  EXPECT_GE(per_s, 90.0);
  EXPECT_LE(per_s, 110.0);
  for (std::size_t i = n0; i < rig.heard.size(); ++i) {
    ASSERT_NE(rig.heard[i].robot(3), nullptr);
    EXPECT_FALSE(rig.heard[i].robot(3)->stop) << "a fresh command was stopped";
    EXPECT_EQ(rig.heard[i].robot(5), nullptr) << "a NaN command reached the line";
    EXPECT_EQ(static_cast<std::uint8_t>(rig.heard[i].frame.sequence -
                                        rig.heard[i - 1].frame.sequence),
              1);
  }
  EXPECT_EQ(rig.bad_frames, 0);

  // Feedback: robot 3's answers come back as radio/feedback.
  ASSERT_TRUE(rig.run_until([&] { return !rig.feedback.empty(); }, 5)) << "no radio/feedback";
  const auto& f = rig.feedback.back();
  EXPECT_EQ(f.robot_id, 3);
  EXPECT_TRUE(f.ball_in_dribbler);
  EXPECT_NEAR(f.battery, 15.2, 0.001);
  EXPECT_NEAR(f.capacitor, 180.0, 0.05);
  EXPECT_EQ(f.packets_lost, 2u);

  // HALT: the next frame carries the HALT flag and stops, well before the next tick would.
  std::size_t mark = rig.heard.size();
  const double t_halt = steady_s();
  rig.referee(tiki_msg_CMD_HALT);
  ASSERT_TRUE(rig.run_until([&] {
    return rig.find(mark, [](const Heard& h) { return h.frame.halt; }).has_value();
  }, 2)) << "no HALT frame";
  const Heard& halted = rig.heard[*rig.find(mark, [](const Heard& h) { return h.frame.halt; })];
  std::printf("measured: HALT on the line %.1f ms after game/referee was written\n",
              (halted.t - t_halt) * 1e3);
  EXPECT_LT(halted.t - t_halt, 0.05);
  ASSERT_NE(halted.robot(3), nullptr);
  EXPECT_TRUE(halted.robot(3)->stop);
  EXPECT_FALSE(halted.robot(3)->charge);
  rig.run_for(0.2);
  for (std::size_t i = mark; i < rig.heard.size(); ++i) {
    if (rig.heard[i].t >= halted.t) {
      EXPECT_TRUE(rig.heard[i].frame.halt);
      EXPECT_TRUE(rig.heard[i].robot(3)->stop);
    }
  }
  // The game goes on: so does robot 3.
  mark = rig.heard.size();
  rig.referee(tiki_msg_CMD_FORCE_START);
  ASSERT_TRUE(rig.run_until([&] {
    return rig.find(mark, [](const Heard& h) {
      return !h.frame.halt && h.robot(3) != nullptr && !h.robot(3)->stop;
    }).has_value();
  }, 2)) << "robot 3 not driving after the HALT";

  // Silence: robot 3 gets a stop within 100 ms of its last command, once that is 80 ms old (the
  // radio's command_timeout_s).
  rig.run_for(0.2);
  rig.writing = false;
  const double t_last = rig.t_last_write;
  mark = rig.heard.size();
  ASSERT_TRUE(rig.run_until([&] {
    return rig.find(mark, [](const Heard& h) { return h.robot(3) != nullptr && h.robot(3)->stop; })
        .has_value();
  }, 2)) << "robot 3 was never stopped";
  const double t_stop =
      rig.heard[*rig.find(mark, [](const Heard& h) { return h.robot(3) != nullptr && h.robot(3)->stop; })].t;
  std::printf("measured: stop on the line %.1f ms after the last command\n", (t_stop - t_last) * 1e3);
  EXPECT_GE(t_stop - t_last, 0.08 - 0.005) << "stopped before the command was stale";
  EXPECT_LE(t_stop - t_last, 0.1);
  EXPECT_EQ(rig.bad_frames, 0);
}
