// tiki-launch STACK.yaml: starts a stack of tiki processes, shows their status, restarts those that
// die, stops them all on Ctrl-C (or after --duration).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/json.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/service.hpp"
#include "tiki/launch/stack.hpp"
#include "tiki/launch/supervisor.hpp"

namespace fs = std::filesystem;
using namespace tiki;

namespace {

constexpr double kTickPeriodS = 0.05;  // how often deaths are reaped and status is read

std::string self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

// build/logs/<stack> when tiki-launch runs from a build folder, else logs/<stack> here.
std::string default_log_dir(const std::string& self, const std::string& stack) {
  std::error_code ec;
  const fs::path build = fs::path(self).parent_path();
  if (!self.empty() && fs::exists(build / "CMakeCache.txt", ec)) return (build / "logs" / stack).string();
  return (fs::current_path() / "logs" / stack).string();
}

launch::StatusReport report_of(const tiki_msg_ServiceStatus& s) {
  launch::StatusReport r;
  r.instance = str(s.instance);
  r.state = name_of(s.state);
  r.pid = s.pid;
  r.host = str(s.host);
  r.loop_period_s = s.loop_period;
  r.latency_s = s.latency;
  r.errors = s.errors;
  r.message = str(s.message);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  // The stack file is the one word that is neither a flag nor a flag's value.
  std::vector<char*> flags{argv[0]};
  std::vector<std::string> positional;
  bool help = false, no_stack = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h" || a == "--print_config" || a == "--print-config" ||
        a == "--print_defaults" || a == "--print-defaults") {
      no_stack = true;  // run_service answers these without running the body
      help = help || a == "--help" || a == "-h";
      flags.push_back(argv[i]);
    } else if (a.rfind("--", 0) == 0) {
      flags.push_back(argv[i]);
      if (a.find('=') == std::string::npos && i + 1 < argc &&
          std::string(argv[i + 1]).rfind("--", 0) != 0) {
        flags.push_back(argv[++i]);
      }
    } else {
      positional.push_back(a);
    }
  }
  Config cfg("launch", "starts a stack of tiki processes, shows their status, restarts those that die");
  auto& log_dir = cfg.add("log_dir", "", "path",
                          "folder for <process>.log files; empty: build/logs/<stack name>");
  auto& table_period = cfg.add("table_period_s", 5.0, "s", "how often the status table is printed");
  auto& duration = cfg.add("duration", 0.0, "s", "stop the stack after this long; 0: run until Ctrl-C");
  auto& grace = cfg.add("stop_grace_s", 3.0, "s",
                        "how long processes get to exit after SIGTERM before SIGKILL");
  auto& extra_args = cfg.add("extra_args", "", "-",
                             "arguments added to processes for this run: NAME:ARG ARG...[;NAME:ARG...]");
  auto& without = cfg.add("without", "", "-",
                          "processes of the stack left out for this run, comma-separated names (e.g. sim: "
                          "another simulator stands in for tiki-sim)");
  if (no_stack) {
    if (help) std::puts("Usage: tiki-launch STACK.yaml [--name=value ...]   (stack format: deploy/stacks/README.md)\n");
    flags.push_back(nullptr);
    return run_service(cfg, static_cast<int>(flags.size()) - 1, flags.data(), [](Service&) {});
  }
  if (positional.size() != 1) {
    std::fprintf(stderr, "tiki-launch: expected one stack file (tiki-launch STACK.yaml [--flags]), got %zu; "
                         "see --help\n", positional.size());
    return 2;
  }
  const std::string self = self_dir();
  launch::Stack stack;
  try {
    stack = launch::load_stack(positional[0]);
    launch::resolve_programs(stack, self);
  } catch (const launch::StackError& e) {
    std::fprintf(stderr, "tiki-launch: %s\n", e.what());
    return 2;
  }
  flags.push_back(nullptr);
  return run_service(cfg, static_cast<int>(flags.size()) - 1, flags.data(), [&](Service& svc) {
    if (table_period() <= 0 || duration() < 0 || grace() < 0) {
      throw ConfigError("table_period_s must be > 0, duration and stop_grace_s >= 0");
    }
    try {
      launch::leave_out(stack, without());
      launch::append_args(stack, extra_args());
    } catch (const launch::StackError& e) {
      throw ConfigError(e.what());
    }
    const std::string dir = log_dir().empty() ? default_log_dir(self, stack.name) : log_dir();
    fs::create_directories(dir);

    const std::string& dds_config = svc.participant().config_path();
    // system/status of every domain the stack uses: one participant per domain (ours included).
    std::vector<std::unique_ptr<dds::Participant>> extra;
    std::vector<std::unique_ptr<dds::Reader<tiki_msg_ServiceStatus>>> readers;
    for (const std::uint32_t d : stack.domains()) {
      dds::Participant* p = &svc.participant();
      if (d != svc.participant().domain_id()) {
        extra.push_back(std::make_unique<dds::Participant>(d, dds_config));
        p = extra.back().get();
      }
      readers.push_back(std::make_unique<dds::Reader<tiki_msg_ServiceStatus>>(*p, topics::system_status));
    }

    std::string domains;
    for (const auto d : stack.domains()) domains += (domains.empty() ? "" : ", ") + std::to_string(d);
    spdlog::info("stack {} ({}): {} processes on DDS domain(s) {}; logs in {}", stack.name,
                 stack.file, stack.processes.size(), domains, dir);

    launch::Supervisor sup(stack, dir);
    sup.start_all(steady_s());
    svc.loop().every(kTickPeriodS, [&] {
      const double now = steady_s();
      for (auto& r : readers) {
        for (auto& s : r->take(256)) {
          if (s.valid()) sup.on_status(report_of(*s), now);
        }
      }
      sup.tick(now);
      if (sup.finished()) {
        spdlog::info("stopping the stack: a process that ends it finished");
        svc.loop().stop();
        return;
      }
      std::string unhealthy;
      for (const auto& row : sup.rows(now)) {
        if (row.state == "dead" || row.state == "silent") {
          unhealthy += (unhealthy.empty() ? "" : ", ") + row.name;
        }
      }
      svc.set_degraded(unhealthy.empty() ? "" : "silent or dead: " + unhealthy);
      svc.cycle_done();
    });
    svc.loop().every(table_period(), [&] { spdlog::info("{}", sup.table(steady_s())); });
    if (duration() > 0) {
      svc.loop().after(duration(), [&] {
        spdlog::info("--duration {} s reached: stopping the stack", duration());
        svc.loop().stop();
      });
    }
    svc.run();
    spdlog::info("stopping {} processes", stack.processes.size());
    const int killed = sup.stop_all(grace());
    const int restarts = sup.total_restarts();
    spdlog::info("stack {} stopped: {} processes, {} restart{}, {} had to be killed", stack.name,
                 stack.processes.size(), restarts, restarts == 1 ? "" : "s", killed);
  });
}
