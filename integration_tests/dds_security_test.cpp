// Nobody else drives our robots: tiki-radio runs with DDS Security (deploy/security/make-certs.sh's
// identities, governance and permissions; the AI laptop's identity), in a private network
// namespace. A participant without our certificates can neither write a command that reaches the
// radio nor read the commands our skills write; the GPU box's identity, whose permissions do not
// allow robot commands, cannot even make the writer; the AI laptop's commands reach the robots and
// the vision host's identity reads them. Each participant is a process of its own (a process's
// first participant of a domain sets its configuration): forked helpers, the radio itself.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>

#include "files.hpp"
#include "proc.hpp"
#include "ssl_simulation_robot_control.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;

namespace {

constexpr int kDomain = 9;
constexpr std::uint16_t kSimPort = 10301;  // where the radio sends blue's robot commands
const std::string kPlain = std::string(TIKI_DEPLOY_DIR) + "/cyclonedds/loopback.xml";

// Runs fn in a child process; its return value becomes the exit code.
pid_t fork_helper(const std::function<int()>& fn) {
  const pid_t pid = fork();
  if (pid == 0) {
    int rc = 99;
    try {
      rc = fn();
    } catch (...) {
      rc = 98;
    }
    _exit(rc);
  }
  return pid;
}
int exit_code(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

constexpr int kRefused = 3;  // a helper's exit code: DDS refused the writer
// Writes robot 4's command at 100 Hz for `seconds` with the given configuration.
int write_commands(const std::string& config, double speed, double seconds) {
  dds::Participant p(kDomain, config);
  std::optional<dds::Writer<tiki_msg_RobotCommand>> w;
  try {
    w.emplace(p, topics::control_command);
  } catch (const std::exception&) {
    return kRefused;
  }
  tiki_msg_RobotCommand c{};
  c.robot_id = 4;
  c.vel_forward = speed;
  c.set_size = 1;
  for (const double end = now_s() + seconds; now_s() < end;) {
    c.t_issued = now_s();
    ++c.frame_id;
    w->write(c);
    usleep(10000);
  }
  return 0;
}
// Reads control/command for `seconds`; the exit code is how many samples came (at most 200).
int read_commands(const std::string& config, double seconds) {
  dds::Participant p(kDomain, config);
  dds::Reader<tiki_msg_RobotCommand> r(p, topics::control_command);
  int n = 0;
  for (const double end = now_s() + seconds; now_s() < end;) {
    for (auto& s : r.take(64)) n += s.valid() ? 1 : 0;
    usleep(10000);
  }
  return std::min(n, 200);
}

// Robot 4's forward speeds in the radio's packets over the next `seconds`.
std::vector<float> radio_packets(UdpSocket& sim, double seconds) {
  std::vector<float> speeds;
  for (const double end = now_s() + seconds; now_s() < end;) {
    pollfd p{sim.fd(), POLLIN, 0};
    if (poll(&p, 1, 20) <= 0) continue;
    std::uint8_t b[2048];
    const ssize_t n = recv(sim.fd(), b, sizeof b, 0);
    ssl::RobotControl rc;
    if (n <= 0 || !rc.ParseFromArray(b, static_cast<int>(n))) continue;
    for (const auto& c : rc.robot_commands()) {
      if (c.id() == 4) speeds.push_back(c.move_command().local_velocity().forward());
    }
  }
  return speeds;
}

}  // namespace

TEST(DdsSecurity, OnlyOurIdentitiesReadAndWriteTheRobotsCommands) {
  test::TempDir dir;
  ASSERT_EQ(std::system((std::string(TIKI_DEPLOY_DIR) + "/security/make-certs.sh " + dir.path + " >/dev/null").c_str()), 0);
  const auto secure = [&](const std::string& host) { return kPlain + "," + dir.path + "/" + host + ".xml"; };

  auto sim = UdpSocket::bound("127.0.0.1", kSimPort);
  test::Proc radio({std::string(TIKI_BIN_DIR) + "/tiki-radio", "--domain=" + std::to_string(kDomain), "--backend=sim",
                    "--response_timeout_s=0", "--dds_config=" + secure("ai")},
                   true);
  ASSERT_TRUE(radio.wait_line("backend", 20).has_value()) << radio.output();

  // Outsiders: no certificates at all, and our GPU box's (it may not write robot commands).
  const pid_t intruder = fork_helper([&] { return write_commands(kPlain, 1.5, 3.0); });
  const pid_t gpu = fork_helper([&] { return write_commands(secure("gpu"), 1.5, 3.0); });
  const auto heard = radio_packets(sim, 3.5);
  EXPECT_EQ(exit_code(intruder), 0) << "it wrote, into its own unsecured world";
  EXPECT_EQ(exit_code(gpu), kRefused) << "the GPU box's permissions do not allow control/command";
  EXPECT_TRUE(heard.empty()) << heard.size() << " commands reached the robots";

  // Ours: the AI laptop's commands reach the robots; our vision host reads them, the outsider not.
  const pid_t skills = fork_helper([&] { return write_commands(secure("ai"), 1.0, 5.0); });
  const pid_t ours = fork_helper([&] { return read_commands(secure("vision"), 4.0); });
  const pid_t theirs = fork_helper([&] { return read_commands(kPlain, 4.0); });
  const auto driven = radio_packets(sim, 4.5);
  EXPECT_EQ(exit_code(skills), 0);
  EXPECT_GT(exit_code(ours), 50) << "our vision host's identity reads the commands";
  EXPECT_EQ(exit_code(theirs), 0) << "a participant without our certificates read our commands";
  EXPECT_GT(std::count(driven.begin(), driven.end(), 1.0F), 50) << driven.size() << " packets for robot 4";
  radio.signal(SIGTERM);
  EXPECT_TRUE(radio.wait_exit(10).has_value());
}
