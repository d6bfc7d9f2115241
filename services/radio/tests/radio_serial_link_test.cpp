// The dongle's serial line kept open (SerialLink) against a pseudo-terminal the test holds, with
// the test's time: opened at the first tick, tried again only every retry_s while the device is
// missing, frames in and out, bad frames counted, and a device that goes away closed and reopened.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tiki/common/config.hpp"
#include "tiki/protocol/cobs.hpp"
#include "tiki/protocol/frame.hpp"
#include "tiki/radio/serial_link.hpp"

using namespace tiki;
using namespace tiki::radio;
namespace protocol = tiki::protocol;

namespace {

// A pty pair: the test writes and reads the master, the link opens the slave through a symlink the
// test can make and remove (the device plugged in and out).
class Pty {
 public:
  Pty() {
    master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    char name[128];
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0 ||
        ptsname_r(master_, name, sizeof name) != 0) {
      return;
    }
    slave_path_ = name;
    slave_ = open(name, O_RDWR | O_NOCTTY);  // held: the master never sees a hang-up
    termios t{};
    tcgetattr(slave_, &t);
    cfmakeraw(&t);
    tcsetattr(slave_, TCSANOW, &t);
    link_path = std::filesystem::temp_directory_path() / ("tiki_dongle_" + std::to_string(getpid()));
    std::filesystem::remove(link_path);
  }
  ~Pty() {
    unplug();
    close_master();
  }
  bool ok() const { return slave_ >= 0; }
  void plug_in() { std::filesystem::create_symlink(slave_path_, link_path); }
  void unplug() { std::filesystem::remove(link_path); }
  // The device goes away: reads of the slave side fail from now on.
  void close_master() {
    if (slave_ >= 0) close(slave_);
    if (master_ >= 0) close(master_);
    slave_ = master_ = -1;
  }
  void write_bytes(const std::vector<std::uint8_t>& b) {
    ASSERT_EQ(write(master_, b.data(), b.size()), static_cast<ssize_t>(b.size()));
  }
  std::vector<std::uint8_t> read_bytes() {
    std::vector<std::uint8_t> out;
    std::uint8_t buf[512];
    for (int tries = 0; tries < 50 && out.empty(); ++tries) {
      ssize_t n;
      while ((n = read(master_, buf, sizeof buf)) > 0) out.insert(out.end(), buf, buf + n);
      if (out.empty()) usleep(1000);
    }
    return out;
  }
  std::string link_path;

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_;
};

std::vector<std::uint8_t> feedback_frame_on_the_line() {
  protocol::FeedbackFrame f;
  f.count = 1;
  f.robots[0].id = 3;
  const protocol::Frame bytes = protocol::encode(f);
  std::vector<std::uint8_t> out(protocol::cobs_max_encoded(protocol::kFrameSize) + 1);
  const std::size_t n = protocol::cobs_encode(bytes.data(), bytes.size(), out.data());
  out.resize(n);
  out.push_back(protocol::kDelimiter);
  return out;
}

// What one receive() hands out.
std::vector<std::vector<std::uint8_t>> receive(SerialLink& link, double now) {
  std::vector<std::vector<std::uint8_t>> frames;
  link.receive(now, [&](std::span<const std::uint8_t> f) { frames.emplace_back(f.begin(), f.end()); });
  return frames;
}

}  // namespace

TEST(SerialLink, MissingDeviceIsTriedAgainEveryRetryPeriod) {
  Pty pty;
  ASSERT_TRUE(pty.ok()) << "no pseudo-terminal";
  SerialLink link(pty.link_path, 460800, 1.0);
  receive(link, 0.0);
  EXPECT_FALSE(link.is_open());
  pty.plug_in();
  receive(link, 0.5);
  EXPECT_FALSE(link.is_open()) << "tried again before serial_retry_s";
  receive(link, 1.0);
  EXPECT_TRUE(link.is_open());
  EXPECT_EQ(link.name(), pty.link_path);
}

TEST(SerialLink, FramesGoOutAndComeBackBadOnesAreCounted) {
  Pty pty;
  ASSERT_TRUE(pty.ok());
  pty.plug_in();
  SerialLink link(pty.link_path, 460800, 1.0);
  receive(link, 0.0);
  ASSERT_TRUE(link.is_open());

  const std::vector<std::uint8_t> out{0x00, 0x11, 0x22, 0x00};
  EXPECT_TRUE(link.send(out, 0.0));
  EXPECT_EQ(pty.read_bytes(), out);

  auto line = feedback_frame_on_the_line();
  const std::vector<std::uint8_t> garbage{0x05, 0x01, 0x00};  // decodes to a frame of the wrong size
  line.insert(line.end(), garbage.begin(), garbage.end());
  pty.write_bytes(line);
  usleep(20000);
  const auto frames = receive(link, 0.01);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].size(), protocol::kFrameSize);
  protocol::FeedbackFrame f;
  EXPECT_EQ(protocol::decode(frames[0].data(), frames[0].size(), f), protocol::DecodeError::None);
  EXPECT_EQ(link.bad_frames().count("bad_serial_frame"), 1u);
}

TEST(SerialLink, DeviceThatWentAwayIsClosedAndReopenedOnceBack) {
  Pty first;
  ASSERT_TRUE(first.ok());
  first.plug_in();
  SerialLink link(first.link_path, 460800, 1.0);
  receive(link, 0.0);
  ASSERT_TRUE(link.is_open());
  first.unplug();
  first.close_master();
  // A hung-up line reads as empty (no data, VMIN 0); the next write fails: closed, tried again
  // from 1.1 on.
  receive(link, 0.1);
  EXPECT_FALSE(link.send(std::vector<std::uint8_t>{0x00}, 0.1));
  EXPECT_FALSE(link.is_open());
  EXPECT_FALSE(link.send(std::vector<std::uint8_t>{0x00}, 0.2));

  Pty second;  // plugged in again, at the same path
  ASSERT_TRUE(second.ok());
  second.link_path = first.link_path;
  second.plug_in();
  receive(link, 0.5);
  EXPECT_FALSE(link.is_open());
  receive(link, 1.1);
  EXPECT_TRUE(link.is_open());
  EXPECT_TRUE(link.send(std::vector<std::uint8_t>{0x00, 0x42}, 1.1));
  EXPECT_EQ(second.read_bytes(), (std::vector<std::uint8_t>{0x00, 0x42}));
}

TEST(SerialLink, UnsupportedBaudRateIsAConfigError) {
  EXPECT_THROW(SerialLink("/dev/null", 12345, 1.0), ConfigError);
}
