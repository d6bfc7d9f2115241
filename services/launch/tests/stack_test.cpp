// Stack files and the supervision logic, with ordinary programs (sh, sleep) as the processes: no DDS.
#include <gtest/gtest.h>
#include <signal.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "files.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/launch/stack.hpp"
#include "tiki/launch/supervisor.hpp"

using namespace tiki;
using namespace tiki::launch;
namespace fs = std::filesystem;

using test::read_file;
using test::TempDir;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_stack(yaml, "test.yaml");
  } catch (const StackError& e) {
    return e.what();
  }
  return "";
}

// Captures the log lines the supervisor writes.
struct LogCapture {
  LogCapture() {
    auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
    previous = spdlog::default_logger();
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", sink));
  }
  ~LogCapture() { spdlog::set_default_logger(previous); }
  std::string text() const { return out.str(); }
  std::ostringstream out;
  std::shared_ptr<spdlog::logger> previous;
};

// A stack of sh -c scripts (the launcher appends --instance=NAME, which sh takes as $0).
Stack sh_stack(const std::vector<std::pair<std::string, std::string>>& scripts, bool restart = true) {
  Stack s;
  s.name = "unit";
  for (const auto& [name, script] : scripts) {
    ProcessSpec p;
    p.name = name;
    p.program = "/bin/sh";
    p.path = "/bin/sh";
    p.args = {"-c", script};
    p.restart = restart;
    s.processes.push_back(p);
  }
  return s;
}

// Ticks the supervisor until cond() holds (or timeout_s passes).
template <class Cond>
bool tick_until(Supervisor& sup, Cond cond, double timeout_s) {
  const double end = steady_s() + timeout_s;
  while (steady_s() < end) {
    sup.tick(steady_s());
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return cond();
}

bool alive(pid_t pid) { return pid > 0 && ::kill(pid, 0) == 0; }

}  // namespace

TEST(StackFile, GoodStackParses) {
  const Stack s = parse_stack(R"(
name: match
processes:
  - name: blue-vision          # a comment
    program: tiki-vision
    args: ["--domain=1", "--our_color=blue"]
  - name: yellow-skills
    program: tiki-skills
    args: ["--domain", "2"]
    restart: false
    env: {CUDA_VISIBLE_DEVICES: "1"}
  - name: recorder
    program: ./tools/recorder
    ends_stack: true
)");
  EXPECT_EQ(s.name, "match");
  ASSERT_EQ(s.processes.size(), 3u);
  EXPECT_EQ(s.processes[0].name, "blue-vision");
  EXPECT_EQ(s.processes[0].program, "tiki-vision");
  EXPECT_EQ(s.processes[0].args, (std::vector<std::string>{"--domain=1", "--our_color=blue"}));
  EXPECT_TRUE(s.processes[0].restart);
  EXPECT_EQ(s.processes[0].domain, 1u);
  EXPECT_FALSE(s.processes[1].restart);
  EXPECT_FALSE(s.processes[1].ends_stack);
  EXPECT_TRUE(s.processes[2].ends_stack);
  EXPECT_EQ(s.processes[1].domain, 2u);
  EXPECT_EQ(s.processes[1].env.at("CUDA_VISIBLE_DEVICES"), "1");
  EXPECT_EQ(s.processes[2].domain, 0u);
  EXPECT_EQ(s.domains(), (std::set<std::uint32_t>{0, 1, 2}));
}

TEST(StackFile, ErrorsNameTheProblemAndTheLine) {
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - name: a\n    args: []\n"),
            "test.yaml:3: processes[0] (a): missing 'program'");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x}\n  - {name: a, program: y}\n"),
            "test.yaml:4: duplicate process name 'a'");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {program: x}\n"), "test.yaml:3: processes[0]: missing 'name'");
  EXPECT_EQ(error_of("processes:\n  - {name: a, program: x}\n"),
            "test.yaml:1: missing 'name' (the stack's name)");
  EXPECT_EQ(error_of("name: s\n"), "test.yaml:1: missing 'processes' (a list)");
  EXPECT_EQ(error_of("name: s\nprocesses: []\n"), "test.yaml:2: 'processes' must be a non-empty list");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x, restrat: false}\n"),
            "test.yaml:3: processes[0]: unknown key 'restrat' (known: name, program, args, env, restart, "
            "ends_stack)");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x, restart: maybe}\n"),
            "test.yaml:3: processes[0].restart must be true or false, not 'maybe'");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x, args: --domain=1}\n"),
            "test.yaml:3: processes[0].args must be a list of strings");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x, args: [--domain=blue]}\n"),
            "test.yaml:3: processes[0] (a): --domain 'blue' is not a DDS domain id (0-232)");
  EXPECT_EQ(error_of("name: s\nprocesses:\n  - {name: a, program: x, args: [--instance=b]}\n"),
            "test.yaml:3: processes[0] (a): args must not set --instance: the process name is its instance");
  EXPECT_NE(error_of("name: s\nprocesses:\n  - {name: a/b, program: x}\n").find("name 'a/b' must be"),
            std::string::npos);
  // Bad YAML: the parser's complaint with its line.
  const std::string bad = error_of("name: s\nprocesses:\n  - name: a\n    program: [x\n");
  EXPECT_EQ(bad.rfind("test.yaml:", 0), 0u) << bad;
  EXPECT_NE(bad.find("not valid YAML"), std::string::npos) << bad;
  EXPECT_EQ(error_of("- just\n- a list\n"), "test.yaml:1: a stack file is a map with 'name' and 'processes'");
}

TEST(StackFile, ExtraArgumentsFromTheCommandLineGoToTheirProcess) {
  Stack s = parse_stack("name: s\nprocesses:\n  - {name: gc, program: tiki-gc, args: [--summary=x]}\n"
                        "  - {name: sim, program: tiki-sim}\n");
  append_args(s, "gc:--half_s=60 --half_time_s=10; sim:--domain=3");
  EXPECT_EQ(s.processes[0].args, (std::vector<std::string>{"--summary=x", "--half_s=60", "--half_time_s=10"}));
  EXPECT_EQ(s.processes[1].args, (std::vector<std::string>{"--domain=3"}));
  EXPECT_EQ(s.processes[1].domain, 3u);
  append_args(s, "");  // nothing
  EXPECT_EQ(s.processes[0].args.size(), 3u);
  for (const char* bad : {"referee:--x=1", "gc --half_s=1", "gc:--instance=y"}) {
    try {
      append_args(s, bad);
      ADD_FAILURE() << bad;
    } catch (const StackError& e) {
      EXPECT_NE(std::string(e.what()).find("extra arguments"), std::string::npos) << e.what();
    }
  }
}

TEST(StackFile, ProcessesLeftOutForARunAreGoneAndUnknownNamesRefused) {
  Stack s = parse_stack("name: s\nprocesses:\n  - {name: gc, program: tiki-gc}\n  - {name: sim, program: tiki-sim}\n"
                        "  - {name: record, program: tiki-record}\n");
  leave_out(s, "");
  EXPECT_EQ(s.processes.size(), 3u);
  leave_out(s, "sim, record");
  ASSERT_EQ(s.processes.size(), 1u);
  EXPECT_EQ(s.processes[0].name, "gc");
  for (const char* bad : {"viewer", "gc"}) {
    try {
      leave_out(s, bad);
      ADD_FAILURE() << bad;
    } catch (const StackError& e) {
      EXPECT_NE(std::string(e.what()).find("leaving out"), std::string::npos) << e.what();
    }
  }
}

TEST(StackFile, MissingFileAndMissingProgramAreClear) {
  try {
    load_stack("/nonexistent/stack.yaml");
    FAIL();
  } catch (const StackError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/stack.yaml: cannot read the stack file");
  }
  TempDir dir;
  fs::create_directories(dir.path + "/bin");
  fs::copy_file("/bin/true", dir.path + "/bin/tiki-fake");
  const std::string file = dir.path + "/s.yaml";
  std::ofstream(file) << "name: s\nprocesses:\n"
                         "  - {name: a, program: tiki-fake}\n"
                         "  - {name: b, program: sh}\n"
                         "  - {name: c, program: bin/tiki-fake}\n"
                         "  - {name: d, program: tiki-nothing}\n"
                         "  - {name: e, program: /bin/nothing}\n";
  Stack s = load_stack(file);
  try {
    resolve_programs(s, dir.path + "/bin");
    FAIL();
  } catch (const StackError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("d: program 'tiki-nothing' not found (looked next to tiki-launch in " +
                       dir.path + "/bin and on PATH)"),
              std::string::npos)
        << msg;
    EXPECT_NE(msg.find("e: program '/bin/nothing' not found (no such executable)"), std::string::npos);
    EXPECT_EQ(msg.find("a: "), std::string::npos);
  }
  s.processes.resize(3);
  resolve_programs(s, dir.path + "/bin");
  EXPECT_EQ(s.processes[0].path, dir.path + "/bin/tiki-fake");  // next to the launcher first
  EXPECT_TRUE(s.processes[1].path == "/usr/bin/sh" || s.processes[1].path == "/bin/sh")
      << s.processes[1].path;
  EXPECT_EQ(s.processes[2].path, dir.path + "/bin/tiki-fake");  // relative to the stack file
}

TEST(Backoff, DoublesUpToFiveAndResetsAfterALongLife) {
  Backoff b;
  EXPECT_DOUBLE_EQ(b.on_exit(0.1), 0.5);
  EXPECT_DOUBLE_EQ(b.on_exit(0.1), 1.0);
  EXPECT_DOUBLE_EQ(b.on_exit(3.0), 2.0);
  EXPECT_DOUBLE_EQ(b.on_exit(0.1), 4.0);
  EXPECT_DOUBLE_EQ(b.on_exit(0.1), 5.0);
  EXPECT_DOUBLE_EQ(b.on_exit(9.9), 5.0);
  EXPECT_DOUBLE_EQ(b.on_exit(10.0), 0.5);
  EXPECT_DOUBLE_EQ(b.on_exit(0.1), 1.0);
}

TEST(Supervisor, DescribesExits) {
  EXPECT_EQ(describe_exit(3 << 8), "exited with code 3");
  EXPECT_EQ(describe_exit(SIGKILL), "killed by signal 9 (KILL)");
}

TEST(Supervisor, RestartsADeadProcessWithBackoffAndLogsIt) {
  TempDir dir;
  LogCapture log;
  Supervisor sup(sh_stack({{"crashy", "echo out; echo err >&2; exit 3"}}), dir.path,
                 BackoffPolicy{0.05, 0.2, 10.0});
  sup.start_all(steady_s());
  ASSERT_TRUE(tick_until(sup, [&] { return sup.total_restarts() >= 3; }, 10));
  const std::string text = log.text();
  EXPECT_NE(text.find("exited with code 3; restart #1 in 0.05 s"), std::string::npos) << text;
  EXPECT_NE(text.find("exited with code 3; restart #2 in 0.1 s"), std::string::npos) << text;
  EXPECT_NE(text.find("exited with code 3; restart #3 in 0.2 s"), std::string::npos) << text;
  // Both output streams of every run land in the process's log, after a header per start.
  const std::string file = read_file(dir.path + "/crashy.log");
  EXPECT_NE(file.find("start #1 of crashy: /bin/sh -c"), std::string::npos) << file;
  EXPECT_NE(file.find("start #3 of crashy"), std::string::npos) << file;
  EXPECT_NE(file.find("out\nerr\n"), std::string::npos) << file;
  sup.stop_all(1.0);
}

TEST(Supervisor, KilledProcessIsReplacedAndStatusIsMatchedByInstance) {
  TempDir dir;
  LogCapture log;
  Supervisor sup(sh_stack({{"worker", "exec sleep 30"}, {"other", "exec sleep 30"}}), dir.path,
                 BackoffPolicy{0.05, 0.2, 10.0}, 2.0);
  const double t0 = steady_s();
  sup.start_all(t0);
  auto rows = sup.rows(t0);
  ASSERT_EQ(rows.size(), 2u);
  const pid_t first = rows[0].pid;
  ASSERT_TRUE(alive(first));
  EXPECT_EQ(rows[0].state, "starting");

  StatusReport st;
  st.instance = "worker";
  st.state = "running";
  st.pid = static_cast<std::uint32_t>(first);
  st.loop_period_s = 0.01;
  st.latency_s = 0.002;
  sup.on_status(st, t0 + 0.5);
  rows = sup.rows(t0 + 1.0);
  EXPECT_EQ(rows[0].state, "running");
  ASSERT_TRUE(rows[0].status.has_value());
  EXPECT_DOUBLE_EQ(rows[0].status->loop_period_s, 0.01);
  EXPECT_EQ(rows[1].state, "starting");   // no status yet, but young
  EXPECT_EQ(sup.rows(t0 + 2.6)[0].state, "silent");  // no status for 2 s
  EXPECT_EQ(sup.rows(t0 + 2.6)[1].state, "silent");
  const std::string table = sup.table(t0 + 1.0);
  EXPECT_NE(table.find("stack unit: 2/2 processes healthy, 0 restarts"), std::string::npos) << table;
  EXPECT_NE(table.find("worker  running"), std::string::npos) << table;
  EXPECT_NE(table.find("10.0"), std::string::npos) << table;

  ::kill(first, SIGKILL);
  ASSERT_TRUE(tick_until(sup, [&] { return sup.rows(steady_s())[0].state == "dead"; }, 5));
  EXPECT_NE(log.text().find("worker (pid " + std::to_string(first) +
                            ") killed by signal 9 (KILL); restart #1 in 0.05 s"),
            std::string::npos)
      << log.text();
  ASSERT_TRUE(tick_until(sup, [&] { return sup.rows(steady_s())[0].pid > 0; }, 5));
  const pid_t second = sup.rows(steady_s())[0].pid;
  EXPECT_NE(second, first);
  EXPECT_TRUE(alive(second));
  EXPECT_EQ(sup.rows(steady_s())[0].restarts, 1);
  // The dead run's last status (same instance, old pid) does not count for the new run.
  sup.on_status(st, steady_s());
  EXPECT_FALSE(sup.rows(steady_s())[0].status.has_value());
  st.pid = static_cast<std::uint32_t>(second);
  sup.on_status(st, steady_s());
  EXPECT_EQ(sup.rows(steady_s())[0].state, "running");

  const pid_t other = sup.rows(steady_s())[1].pid;
  EXPECT_EQ(sup.stop_all(2.0), 0);
  EXPECT_FALSE(alive(second));
  EXPECT_FALSE(alive(other));
  EXPECT_EQ(sup.rows(steady_s())[0].state, "dead");
}

TEST(Supervisor, NoRestartWhenAskedAndSigkillAfterTheGrace) {
  TempDir dir;
  LogCapture log;
  Stack s = sh_stack({{"once", "exit 0"}}, false);
  // Ignores SIGTERM, and so does the sleep it starts: only SIGKILL to the group ends both.
  Stack stubborn = sh_stack({{"stubborn", "trap '' TERM; sleep 30; exit 0"}});
  s.processes.push_back(stubborn.processes[0]);
  Supervisor sup(s, dir.path, BackoffPolicy{0.05, 0.2, 10.0});
  sup.start_all(steady_s());
  ASSERT_TRUE(tick_until(sup, [&] { return sup.rows(steady_s())[0].state == "dead"; }, 5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  sup.tick(steady_s());
  EXPECT_EQ(sup.rows(steady_s())[0].state, "dead");
  EXPECT_EQ(sup.total_restarts(), 0);
  EXPECT_NE(log.text().find("exited with code 0; not restarted (restart: false)"), std::string::npos);

  const pid_t pid = sup.rows(steady_s())[1].pid;
  const double t = steady_s();
  EXPECT_EQ(sup.stop_all(0.5), 1);
  EXPECT_GE(steady_s() - t, 0.45);
  EXPECT_FALSE(alive(pid));
  EXPECT_NE(log.text().find("stubborn (pid " + std::to_string(pid) + ") did not stop within 0.5 s: SIGKILL"),
            std::string::npos)
      << log.text();
  // The group went with it: no sleep of ours is left (once init has reaped it).
  EXPECT_TRUE(tick_until(sup, [&] { return ::kill(-pid, 0) != 0; }, 5));
}

TEST(Supervisor, AProcessThatEndsTheStackFinishesItOnlyByANormalExit) {
  TempDir dir;
  LogCapture log;
  Stack s = sh_stack({{"crash", "exit 3"}});
  s.processes[0].ends_stack = true;
  Supervisor crash(s, dir.path, BackoffPolicy{0.05, 0.2, 10.0});
  crash.start_all(steady_s());
  ASSERT_TRUE(tick_until(crash, [&] { return crash.total_restarts() > 0; }, 5));  // restarted
  EXPECT_FALSE(crash.finished());
  crash.stop_all(1.0);

  Stack done = sh_stack({{"match", "exit 0"}});
  done.processes[0].ends_stack = true;
  Supervisor sup(done, dir.path);
  sup.start_all(steady_s());
  ASSERT_TRUE(tick_until(sup, [&] { return sup.finished(); }, 5));
  EXPECT_EQ(sup.total_restarts(), 0);
  EXPECT_NE(log.text().find("its work is done, the stack ends"), std::string::npos);
  sup.stop_all(1.0);
}

TEST(Supervisor, EnvironmentIsPassed) {
  TempDir dir;
  Stack s = sh_stack({{"env", "echo \"FOO=$FOO\"; exec sleep 30"}});
  s.processes[0].env["FOO"] = "bar baz";
  Supervisor sup(s, dir.path);
  sup.start_all(steady_s());
  ASSERT_TRUE(tick_until(
      sup, [&] { return read_file(dir.path + "/env.log").find("FOO=bar baz\n") != std::string::npos; },
      5));
  sup.stop_all(1.0);
}

// "{log_dir}" becomes the launcher's log folder and "{stack_dir}" the stack file's folder.
TEST(Supervisor, LogDirAndStackDirAreSubstitutedInArguments) {
  TempDir dir;
  // sh -c SCRIPT ARG0 ARG1: the arguments after the script become $0 and $1.
  Stack s = sh_stack({{"where", "echo \"summary at $0, config at $1\"; exec sleep 30"}});
  s.file = dir.path + "/stacks/../stacks/venue.yaml";  // the folder need not exist to be named
  s.processes[0].args.push_back("{log_dir}/summary.json");
  s.processes[0].args.push_back("--dds_config={stack_dir}/venue.xml");
  Supervisor with_args(s, dir.path);
  with_args.start_all(steady_s());
  ASSERT_TRUE(tick_until(with_args, [&] {
    return read_file(dir.path + "/where.log")
               .find("summary at " + dir.path + "/summary.json, config at --dds_config=" + dir.path +
                     "/stacks/venue.xml") != std::string::npos;
  }, 5));
  with_args.stop_all(1.0);
}
