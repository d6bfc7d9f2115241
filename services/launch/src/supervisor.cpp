#include "tiki/launch/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"

extern char** environ;

namespace tiki::launch {

namespace fs = std::filesystem;

double Backoff::on_exit(double lifetime_s) {
  if (lifetime_s >= policy_.reset_after_s) next_ = policy_.first_s;
  const double delay = next_;
  next_ = std::min(policy_.max_s, next_ * 2);
  return delay;
}

std::string describe_exit(int st) {
  if (WIFEXITED(st)) return fmt::format("exited with code {}", WEXITSTATUS(st));
  if (WIFSIGNALED(st)) {
    const char* abbrev = sigabbrev_np(WTERMSIG(st));
    return fmt::format("killed by signal {} ({})", WTERMSIG(st), abbrev != nullptr ? abbrev : "?");
  }
  return fmt::format("ended with wait status {}", st);
}

namespace {

std::string hostname() {
  char h[65] = {};
  gethostname(h, sizeof h - 1);
  return h;
}

std::string local_time() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", &tm);
  return b;
}

std::string fmt_s(double s) { return fmt::format("{:g}", s); }

}  // namespace

Supervisor::Supervisor(Stack stack, std::string log_dir, BackoffPolicy backoff, double silent_after_s)
    : stack_(std::move(stack)),
      log_dir_(std::move(log_dir)),
      stack_dir_((stack_.file.empty() ? fs::current_path() : fs::absolute(stack_.file).parent_path())
                     .lexically_normal()),
      policy_(backoff),
      silent_after_s_(silent_after_s), host_(hostname()) {
  procs_.reserve(stack_.processes.size());
  for (const auto& spec : stack_.processes) {
    Proc p;
    p.spec = &spec;
    p.backoff = Backoff(policy_);
    procs_.push_back(std::move(p));
  }
}

Supervisor::~Supervisor() {
  for (auto& p : procs_) {
    if (p.phase == Phase::Running && p.pid > 0) {
      ::kill(-p.pid, SIGKILL);
      int st = 0;
      waitpid(p.pid, &st, 0);
    }
  }
}

std::string Supervisor::log_file(const std::string& name) const { return log_dir_ + "/" + name + ".log"; }

bool Supervisor::spawn(Proc& p, double now) {
  const ProcessSpec& s = *p.spec;
  std::vector<std::string> args;
  args.push_back(s.path);
  // "{log_dir}" in an argument names the launcher's log folder (e.g. for a match summary),
  // "{stack_dir}" the stack file's folder (e.g. for a DDS configuration beside it).
  for (std::string a : s.args) {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{log_dir}", log_dir_},
                                     {"{stack_dir}", stack_dir_}}) {
      for (auto at = a.find(key); at != std::string::npos; at = a.find(key, at)) {
        a.replace(at, key.size(), value);
        at += value.size();
      }
    }
    args.push_back(std::move(a));
  }
  args.push_back("--instance=" + s.name);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string kv = *e;
    const std::string key = kv.substr(0, kv.find('='));
    if (!s.env.contains(key)) env_text.push_back(std::move(kv));
  }
  for (const auto& [k, v] : s.env) env_text.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  const std::string log = log_file(s.name);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    spdlog::error("{}: cannot open its log {}: {}", s.name, log, strerror(errno));
    return false;
  }
  std::string cmdline;
  for (const auto& a : args) cmdline += (cmdline.empty() ? "" : " ") + a;
  const std::string header = fmt::format("=== tiki-launch {}: start #{} of {}: {}\n", local_time(),
                                         p.restarts + 1, s.name, cmdline);
  if (write(fd, header.data(), header.size()) < 0) { /* the log line is a courtesy */ }

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fd, 1);
  posix_spawn_file_actions_adddup2(&fa, fd, 2);
  // The launcher's DDS sockets must not leak into its children.
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Own process group: Ctrl-C reaches only the launcher, which then stops the children in order.
  // The launcher blocks SIGINT/SIGTERM in all its threads; a child must start with them unblocked.
  sigset_t empty, defaults;
  sigemptyset(&empty);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGCHLD, SIGUSR1, SIGUSR2}) {
    sigaddset(&defaults, sig);
  }
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK |
                                      POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, s.path.c_str(), &fa, &attr, argv.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  close(fd);
  if (rc != 0) {
    spdlog::error("{}: cannot start {}: {}", s.name, s.path, strerror(rc));
    return false;
  }
  p.pid = pid;
  p.phase = Phase::Running;
  p.started_at = now;
  p.status.reset();
  if (p.restarts == 0) spdlog::info("{} started (pid {}): {}", s.name, pid, cmdline);
  else spdlog::info("{} restarted (pid {}, restart #{})", s.name, pid, p.restarts);
  return true;
}

void Supervisor::start_all(double now) {
  for (auto& p : procs_) {
    if (!spawn(p, now)) exited(p, -1, now);
  }
}

void Supervisor::exited(Proc& p, int wait_status, double now) {
  const ProcessSpec& s = *p.spec;
  const pid_t pid = p.pid;
  if (pid > 0) {
    p.old_pids.insert(static_cast<std::uint32_t>(pid));
    ::kill(-pid, SIGKILL);  // what the process left behind in its group must not outlive it
  }
  p.pid = -1;
  p.status.reset();
  const std::string how = wait_status == -1 ? "could not be started" : describe_exit(wait_status);
  const std::string who = pid > 0 ? fmt::format("{} (pid {})", s.name, pid) : s.name;
  if (stopping_) {
    p.phase = Phase::Dead;
    spdlog::info("{} {}", who, how);
    return;
  }
  if (s.ends_stack && WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0) {
    p.phase = Phase::Dead;
    finished_ = true;
    spdlog::info("{} {}: its work is done, the stack ends", who, how);
    return;
  }
  if (!s.restart) {
    p.phase = Phase::Dead;
    spdlog::warn("{} {}; not restarted (restart: false)", who, how);
    return;
  }
  const double lifetime = pid > 0 ? now - p.started_at : 0.0;
  const double delay = p.backoff.on_exit(lifetime);
  p.phase = Phase::Waiting;
  p.restart_at = now + delay;
  spdlog::warn("{} {}; restart #{} in {} s", who, how, p.restarts + 1, fmt_s(delay));
}

void Supervisor::tick(double now) {
  for (auto& p : procs_) {
    if (p.phase == Phase::Running && p.pid > 0) {
      int st = 0;
      const pid_t r = waitpid(p.pid, &st, WNOHANG);
      if (r == p.pid) exited(p, st, now);
    }
    if (!stopping_ && p.phase == Phase::Waiting && now >= p.restart_at) {
      p.restarts++;
      if (!spawn(p, now)) exited(p, -1, now);
    }
  }
}

void Supervisor::on_status(const StatusReport& r, double now) {
  for (auto& p : procs_) {
    if (p.spec->name != r.instance) continue;
    if (p.phase != Phase::Running || p.old_pids.contains(r.pid)) return;  // an earlier run's last word
    if (r.host == host_ && p.pid > 0 && r.pid != static_cast<std::uint32_t>(p.pid) &&
        p.foreign_pids.insert(r.pid).second) {
      spdlog::warn("{}: another process (pid {} on {}) reports with the same instance name; "
                   "its status is mixed into this one's",
                   r.instance, r.pid, r.host);
    }
    p.status = r;
    p.status_at = now;
    return;
  }
}

std::string Supervisor::state_of(const Proc& p, double now) const {
  if (p.phase != Phase::Running) return "dead";
  if (p.status && now - p.status_at <= silent_after_s_) return p.status->state;
  if (!p.status && now - p.started_at <= silent_after_s_) return "starting";
  return "silent";
}

std::vector<Row> Supervisor::rows(double now) const {
  std::vector<Row> out;
  for (const auto& p : procs_) {
    out.push_back({p.spec->name, state_of(p, now), p.pid, p.status, p.restarts});
  }
  return out;
}

std::size_t Supervisor::healthy(double now) const {
  std::size_t n = 0;
  for (const auto& p : procs_) {
    const std::string st = state_of(p, now);
    if (st != "dead" && st != "silent") n++;
  }
  return n;
}

int Supervisor::total_restarts() const {
  int n = 0;
  for (const auto& p : procs_) n += p.restarts;
  return n;
}

std::string Supervisor::table(double now) const {
  const auto rs = rows(now);
  std::size_t w = 4;
  for (const auto& r : rs) w = std::max(w, r.name.size());
  const int n = total_restarts();
  std::string t = fmt::format("stack {}: {}/{} processes healthy, {} restart{}\n", stack_.name,
                              healthy(now), rs.size(), n, n == 1 ? "" : "s");
  t += fmt::format("  {:<{}}  {:<9} {:>8} {:>10} {:>11} {:>7} {:>8}", "name", w, "state", "pid",
                   "period_ms", "latency_ms", "errors", "restarts");
  for (const auto& r : rs) {
    const bool has = r.status.has_value() && r.state != "dead";
    t += fmt::format("\n  {:<{}}  {:<9} {:>8} {:>10} {:>11} {:>7} {:>8}", r.name, w, r.state,
                     r.pid > 0 ? std::to_string(r.pid) : "-",
                     has ? fmt::format("{:.1f}", r.status->loop_period_s * 1e3) : "-",
                     has ? fmt::format("{:.2f}", r.status->latency_s * 1e3) : "-",
                     has ? std::to_string(r.status->errors) : "-", r.restarts);
    if (has && !r.status->message.empty()) t += "  " + r.status->message;
  }
  return t;
}

int Supervisor::stop_all(double grace_s) {
  stopping_ = true;
  for (auto& p : procs_) {
    if (p.phase == Phase::Running && p.pid > 0) ::kill(-p.pid, SIGTERM);
    else p.phase = Phase::Dead;  // a pending restart is cancelled
  }
  const double end = steady_s() + grace_s;
  auto running = [&] {
    return std::any_of(procs_.begin(), procs_.end(),
                       [](const Proc& p) { return p.phase == Phase::Running; });
  };
  while (running() && steady_s() < end) {
    tick(steady_s());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  int killed = 0;
  for (auto& p : procs_) {
    if (p.phase != Phase::Running || p.pid <= 0) continue;
    spdlog::warn("{} (pid {}) did not stop within {} s: SIGKILL", p.spec->name, p.pid, fmt_s(grace_s));
    ::kill(-p.pid, SIGKILL);
    int st = 0;
    waitpid(p.pid, &st, 0);
    exited(p, st, steady_s());
    killed++;
  }
  return killed;
}

}  // namespace tiki::launch
