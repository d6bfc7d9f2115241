// The walking skeleton, in a private network namespace: tiki-launch starts the match stack (tiki-sim,
// tiki-gc, tiki-record, two teams of seven processes on DDS domains 1 and 2 and blue's tiki-viewer).
// What a user checks:
//  - every process reports system/status;
//  - once the game controller starts the game, a blue robot drives to within 0.2 m of the ball,
//    as the simulator sees it;
//  - a process killed is noticed (its status goes not-alive) and the launcher restarts it.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "files.hpp"
#include "proc.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;

namespace {

const std::vector<std::string> kTeamProcesses = {"vision", "referee", "worldmodel", "passsearch",
                                                 "decision", "skills", "radio"};

struct Status {
  std::uint32_t pid = 0;
  tiki_msg_ServiceState state = tiki_msg_SERVICE_STARTING;
  bool alive = true;
};

// The scene as the simulator sends it (its vision packets carry the truth: no noise by default).
struct Truth {
  std::optional<std::pair<double, double>> ball;
  std::map<int, std::pair<double, double>> blue;
};

}  // namespace

TEST(Skeleton, MatchStackWalksRestartsAndReports) {
  test::TempDir log_dir;
  test::Proc launch({std::string(TIKI_BIN_DIR) + "/tiki-launch", TIKI_MATCH_STACK, "--duration", "0",
                      "--log_dir", log_dir.path},
                     true);

  dds::Participant d0(0), d1(1), d2(2);
  dds::Reader<tiki_msg_ServiceStatus> s0(d0, topics::system_status), s1(d1, topics::system_status),
      s2(d2, topics::system_status);
  Loop loop(d0);
  std::map<std::string, Status> status;  // by instance
  auto on_status = [&](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
    for (auto& s : samples) {
      const std::string instance = str(s->instance);
      if (s.valid()) {
        status[instance] = {s->pid, s->state, true};
      } else if (s.info().instance_state != DDS_IST_ALIVE && status.count(instance) != 0) {
        status[instance].alive = false;  // its writer is gone: the process died or stopped
      }
    }
  };
  loop.on_data(s0, on_status);
  loop.on_data(s1, on_status);
  loop.on_data(s2, on_status);

  Truth truth;
  auto vision = UdpSocket::multicast_receiver("224.5.23.2", 10020, "lo");
  loop.on_datagram(vision.fd(), [&](std::span<const std::uint8_t> b, const sockaddr_in&) {
    ssl::SSL_WrapperPacket w;
    if (!w.ParseFromArray(b.data(), static_cast<int>(b.size())) || !w.has_detection()) return;
    for (const auto& ball : w.detection().balls()) truth.ball = {ball.x() / 1000, ball.y() / 1000};
    for (const auto& r : w.detection().robots_blue()) {
      truth.blue[static_cast<int>(r.robot_id())] = {r.x() / 1000, r.y() / 1000};
    }
  });

  std::vector<std::string> expected = {"sim", "gc", "record", "blue-viewer"};
  for (const char* team : {"blue", "yellow"}) {
    for (const auto& p : kTeamProcesses) expected.push_back(std::string(team) + "-" + p);
  }
  auto all_running = [&] {
    for (const auto& name : expected) {
      auto it = status.find(name);
      if (it == status.end() || !it->second.alive) return false;
    }
    return true;
  };
  ASSERT_TRUE(loop.run_until(all_running, 60)) << launch.output();
  for (const auto& name : expected) EXPECT_GT(status[name].pid, 0u) << name;

  // A blue robot goes to the ball once the game starts (blue kicks off), as the simulator sees it;
  // which one is the decider's choice (the kicker at the kickoff, then whoever is first there).
  ASSERT_TRUE(loop.run_until([&] { return truth.ball && truth.blue.size() >= 2; }, 10));
  auto nearest_to_ball = [&] {
    double best = 1e9;
    for (const auto& [id, p] : truth.blue) {
      best = std::min(best, std::hypot(p.first - truth.ball->first, p.second - truth.ball->second));
    }
    return best;
  };
  RecordProperty("start_distance_mm", static_cast<int>(nearest_to_ball() * 1000));
  const double t0 = steady_s();
  ASSERT_TRUE(loop.run_until([&] { return nearest_to_ball() < 0.2; }, 40))
      << "blue's nearest robot still " << nearest_to_ball() << " m from the ball";
  RecordProperty("reach_ms", static_cast<int>((steady_s() - t0) * 1000));

  // Kill one process: it is noticed (its status instance goes not-alive) and comes back.
  const std::string victim = "blue-skills";
  const std::uint32_t old_pid = status[victim].pid;
  ASSERT_EQ(::kill(static_cast<pid_t>(old_pid), SIGKILL), 0);
  const double t_kill = steady_s();
  ASSERT_TRUE(loop.run_until([&] { return !status[victim].alive || status[victim].pid != old_pid; }, 5));
  const double noticed = steady_s() - t_kill;
  RecordProperty("noticed_ms", static_cast<int>(noticed * 1000));
  EXPECT_LT(noticed, 2.0);
  ASSERT_TRUE(loop.run_until([&] { return status[victim].alive && status[victim].pid != old_pid; }, 20))
      << launch.output();
  EXPECT_TRUE(launch.wait_line(victim + " (pid " + std::to_string(old_pid) + ")", 5).has_value())
      << "the launcher did not report the death";

  // Ctrl-C stops the whole stack.
  launch.signal(SIGINT);
  const auto exit_status = launch.wait_exit(15);
  ASSERT_TRUE(exit_status.has_value()) << launch.output();
  EXPECT_TRUE(WIFEXITED(*exit_status) && WEXITSTATUS(*exit_status) == 0) << launch.output();
}
