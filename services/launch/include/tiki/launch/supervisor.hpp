// Supervision of a stack's processes: spawn (own process group, output to <log_dir>/<name>.log),
// notice deaths, restart with backoff, match system/status reports to processes, stop them all.
// Driven by the caller's clock (steady seconds) so the logic runs the same in tests and in tiki-launch.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tiki/launch/stack.hpp"

namespace tiki::launch {

// Restart delays: first_s after a death, doubling up to max_s while the process keeps dying young;
// back to first_s once it had lived reset_after_s.
struct BackoffPolicy {
  double first_s = 0.5;
  double max_s = 5.0;
  double reset_after_s = 10.0;
};

class Backoff {
 public:
  explicit Backoff(BackoffPolicy p = {}) : policy_(p), next_(p.first_s) {}
  // The delay before the next start of a process that just died after lifetime_s.
  double on_exit(double lifetime_s);

 private:
  BackoffPolicy policy_;
  double next_;
};

// What a process said about itself in system/status (the launcher's view of ServiceStatus).
struct StatusReport {
  std::string instance;
  std::string state;  // starting, running, degraded, stopping
  std::uint32_t pid = 0;
  std::string host;
  double loop_period_s = 0;
  double latency_s = 0;
  std::uint64_t errors = 0;
  std::string message;
};

// One line of the status table.
struct Row {
  std::string name;
  std::string state;  // starting/running/degraded/stopping from its status; silent; dead
  pid_t pid = -1;     // -1 while not running
  std::optional<StatusReport> status;
  int restarts = 0;
};

// How a wait status reads: "exited with code 1", "killed by signal 9 (KILL)".
std::string describe_exit(int wait_status);

class Supervisor {
 public:
  // The stack's programs must be resolved (resolve_programs). log_dir must exist.
  Supervisor(Stack stack, std::string log_dir, BackoffPolicy backoff = {},
             double silent_after_s = 2.0);
  ~Supervisor();  // kills what still runs (stop_all should have been called)
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  void start_all(double now);
  // Reaps the processes that died (one warn line each), schedules and performs restarts.
  void tick(double now);
  // A system/status sample; reports of other instances are ignored.
  void on_status(const StatusReport& report, double now);
  // SIGTERM to every process group, up to grace_s for them to exit, SIGKILL for the rest. Blocks.
  // Returns how many had to be killed.
  int stop_all(double grace_s);

  std::vector<Row> rows(double now) const;
  // The status table: a summary line, a header and one line per process.
  std::string table(double now) const;
  int total_restarts() const;
  // A process marked ends_stack finished normally: the stack's work is done.
  bool finished() const { return finished_; }
  std::size_t healthy(double now) const;  // processes that run and report (not silent, not dead)
  const Stack& stack() const { return stack_; }
  std::string log_file(const std::string& name) const;

 private:
  enum class Phase { Running, Waiting, Dead };
  struct Proc {
    const ProcessSpec* spec = nullptr;
    Phase phase = Phase::Dead;
    pid_t pid = -1;
    double started_at = 0;
    double restart_at = 0;
    Backoff backoff;
    int restarts = 0;
    std::optional<StatusReport> status;
    double status_at = 0;
    std::set<std::uint32_t> old_pids;     // reports of an earlier run are stale
    std::set<std::uint32_t> foreign_pids; // warned about once each
  };
  bool spawn(Proc& p, double now);
  void exited(Proc& p, int wait_status, double now);
  std::string state_of(const Proc& p, double now) const;

  Stack stack_;
  std::string log_dir_;
  std::string stack_dir_;  // the stack file's folder, for "{stack_dir}" in arguments
  BackoffPolicy policy_;
  double silent_after_s_;
  std::string host_;
  bool stopping_ = false;
  bool finished_ = false;
  std::vector<Proc> procs_;
};

}  // namespace tiki::launch
