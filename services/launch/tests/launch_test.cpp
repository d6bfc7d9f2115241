// tiki-launch end to end: a stack of test peers on two DDS domains; every process reports status, a
// killed process is restarted with a new pid, a silent one shows as silent, SIGTERM stops them all.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <thread>

#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/json.hpp"
#include "tiki/common/seq.hpp"

using namespace tiki;
using test::Proc;
namespace fs = std::filesystem;

using test::read_file;
using test::TempDir;

namespace {

// Runs tiki-launch with stderr (its log) merged into the pipe.
std::unique_ptr<Proc> launcher(const std::string& stack, const std::vector<std::string>& flags) {
  std::string cmd = "exec " TIKI_LAUNCH_BIN " " + stack;
  for (const auto& f : flags) cmd += " " + f;
  return std::make_unique<Proc>(std::vector<std::string>{"/bin/sh", "-c", cmd + " 2>&1"});
}

// The newest system/status of every instance, on every domain the test watches.
class StatusWatch {
 public:
  explicit StatusWatch(std::vector<std::uint32_t> domains) {
    for (auto d : domains) {
      parts_.push_back(std::make_unique<dds::Participant>(d));
      readers_.push_back(std::make_unique<dds::Reader<tiki_msg_ServiceStatus>>(*parts_.back(),
                                                                                topics::system_status));
    }
  }
  // Waits until pred(latest) holds; latest: instance -> (state, pid).
  template <class Pred>
  bool wait(Pred pred, double timeout_s) {
    const double end = steady_s() + timeout_s;
    for (;;) {
      for (auto& r : readers_) {
        for (auto& s : r->take(256)) {
          if (s.valid()) latest[str(s->instance)] = {name_of(s->state), static_cast<pid_t>(s->pid)};
        }
      }
      if (pred(latest)) return true;
      if (steady_s() > end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  std::map<std::string, std::pair<std::string, pid_t>> latest;

 private:
  std::vector<std::unique_ptr<dds::Participant>> parts_;
  std::vector<std::unique_ptr<dds::Reader<tiki_msg_ServiceStatus>>> readers_;
};

bool gone(pid_t pid, double timeout_s) {
  const double end = steady_s() + timeout_s;
  while (::kill(pid, 0) == 0) {
    if (steady_s() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return errno == ESRCH;
}

// The next table row of process `name` that shows `state`.
std::optional<std::string> wait_row(Proc& l, const std::string& name, const std::string& state,
                                    double timeout_s) {
  const double end = steady_s() + timeout_s;
  while (steady_s() < end) {
    auto line = l.wait_line("  " + name + " ", end - steady_s());
    if (!line) return std::nullopt;
    if (line->find(" " + state + " ") != std::string::npos) return line;
  }
  return std::nullopt;
}

pid_t pid_in(const std::string& line) {
  std::smatch m;
  if (!std::regex_search(line, m, std::regex(R"(\(pid (\d+))"))) return -1;
  return static_cast<pid_t>(std::stoi(m[1]));
}

}  // namespace

TEST(Launch, SupervisesAStackOnTwoDomains) {
  TempDir dir;
  const std::string stack = dir.path + "/e2e.yaml";
  std::ofstream(stack) << "name: e2e\n"
                          "processes:\n"
                          "  - name: alpha\n"
                          "    program: launch_peer   # found next to tiki-launch\n"
                          "  - name: beta\n"
                          "    program: launch_peer\n"
                          "    args: [\"--domain=0\"]\n"
                          "  - name: gamma\n"
                          "    program: launch_peer\n"
                          "    args: [\"--domain\", \"1\"]\n";
  StatusWatch watch({0, 1});
  auto l = launcher(stack, {"--log_dir=" + dir.path + "/logs", "--table_period_s=0.3"});

  // Every process reports status, seen both by a DDS reader and in the launcher's table.
  auto all_running = [](const auto& m) {
    for (const char* n : {"alpha", "beta", "gamma"}) {
      auto it = m.find(n);
      if (it == m.end() || it->second.first != "running") return false;
    }
    return true;
  };
  ASSERT_TRUE(watch.wait(all_running, 20)) << l->output();
  ASSERT_TRUE(l->wait_line("stack e2e: 3/3 processes healthy, 0 restarts", 10)) << l->output();
  auto row = wait_row(*l, "gamma", "running", 10);
  ASSERT_TRUE(row) << l->output();
  EXPECT_NE(row->find(std::to_string(watch.latest["gamma"].second)), std::string::npos) << *row;
  EXPECT_EQ(watch.latest["launch"].first, "running");  // the launcher is a tiki process too

  // A stopped (frozen) process goes silent, and comes back.
  const pid_t beta = watch.latest["beta"].second;
  ::kill(beta, SIGSTOP);
  ASSERT_TRUE(l->wait_line("2/3 processes healthy", 10)) << l->output();
  row = l->wait_line("  beta ", 5);
  ASSERT_TRUE(row);
  EXPECT_NE(row->find(" silent "), std::string::npos) << *row;
  ::kill(beta, SIGCONT);
  ASSERT_TRUE(l->wait_line("3/3 processes healthy", 10)) << l->output();

  // kill -9: logged with its pid and signal, restarted, the new pid reports.
  const pid_t alpha = watch.latest["alpha"].second;
  ::kill(alpha, SIGKILL);
  auto death = l->wait_line("alpha (pid " + std::to_string(alpha) + ") killed by signal 9", 10);
  ASSERT_TRUE(death) << l->output();
  EXPECT_NE(death->find("restart #1 in 0.5 s"), std::string::npos) << *death;
  ASSERT_TRUE(watch.wait(
      [&](const auto& m) {
        auto it = m.find("alpha");
        return it != m.end() && it->second.second != alpha && it->second.first == "running";
      },
      20))
      << l->output();
  const pid_t alpha2 = watch.latest["alpha"].second;
  EXPECT_FALSE(gone(alpha2, 0));
  ASSERT_TRUE(l->wait_line("3/3 processes healthy, 1 restart", 10)) << l->output();

  // SIGTERM to the launcher: every child goes, a final line, exit 0.
  l->signal(SIGTERM);
  auto status = l->wait_exit(10);
  ASSERT_TRUE(status) << l->output();
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << *status;
  EXPECT_NE(l->output().find("stack e2e stopped: 3 processes, 1 restart, 0 had to be killed"), std::string::npos)
      << l->output();
  for (pid_t p : {alpha2, beta, watch.latest["gamma"].second}) EXPECT_TRUE(gone(p, 5)) << p;
  // Each process's output went to its own log file; alpha's holds both runs.
  const std::string alpha_log = read_file(dir.path + "/logs/alpha.log");
  EXPECT_NE(alpha_log.find("start #2 of alpha"), std::string::npos) << alpha_log;
  EXPECT_NE(alpha_log.find("started on DDS domain 0 as alpha"), std::string::npos) << alpha_log;
  EXPECT_NE(read_file(dir.path + "/logs/gamma.log").find("started on DDS domain 1 as gamma"),
            std::string::npos);
}

TEST(Launch, CrashLoopNoRestartSlowStopAndDuration) {
  TempDir dir;
  const std::string stack = dir.path + "/crash.yaml";
  std::ofstream(stack) << "name: crash\n"
                          "processes:\n"
                          "  - {name: crashy, program: launch_peer, args: [--exit_after=0.2, --exit_code=3]}\n"
                          "  - {name: once, program: launch_peer, args: [--exit_after=0.2], restart: false}\n"
                          "  - {name: slow, program: launch_peer, args: [--linger_s=30]}\n";
  auto l = launcher(stack, {"--log_dir=" + dir.path, "--duration=3.5", "--stop_grace_s=1"});
  auto first = l->wait_line("crashy (pid", 10);
  ASSERT_TRUE(first) << l->output();
  EXPECT_NE(first->find("exited with code 3; restart #1 in 0.5 s"), std::string::npos) << *first;
  ASSERT_TRUE(l->wait_line("exited with code 3; restart #2 in 1 s", 10)) << l->output();
  EXPECT_NE(l->output().find("exited with code 0; not restarted (restart: false)"), std::string::npos)
      << l->output();
  auto kill_line = l->wait_line("did not stop within 1 s: SIGKILL", 10);
  ASSERT_TRUE(kill_line) << l->output();
  EXPECT_NE(kill_line->find("slow (pid"), std::string::npos);
  const pid_t slow = pid_in(*kill_line);
  auto status = l->wait_exit(10);
  ASSERT_TRUE(status) << l->output();
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << *status;
  EXPECT_NE(l->output().find("--duration 3.5 s reached"), std::string::npos);
  EXPECT_NE(l->output().find("stack crash stopped: 3 processes, 2 restarts, 1 had to be killed"),
            std::string::npos)
      << l->output();
  EXPECT_TRUE(gone(slow, 5));
}

TEST(Launch, BadStackIsAClearErrorWithExitCode2) {
  TempDir dir;
  const std::string stack = dir.path + "/bad.yaml";
  std::ofstream(stack) << "name: bad\nprocesses:\n  - {name: a, program: tiki-no-such-program}\n";
  auto l = launcher(stack, {});
  auto status = l->wait_exit(10);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
  EXPECT_NE(l->output().find("a: program 'tiki-no-such-program' not found"), std::string::npos)
      << l->output();
  auto none = launcher("", {});
  status = none->wait_exit(10);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 2);
  EXPECT_NE(none->output().find("expected one stack file"), std::string::npos) << none->output();
}
