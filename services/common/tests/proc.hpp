// A child process for tests that read what it prints: stdout (and stderr, when merged) through a
// pipe, read line by line with a cursor, so that the same text can be waited for twice; its exit
// status can be waited for. Killed and reaped on destruction.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace tiki::test {

class Proc {
 public:
  explicit Proc(std::vector<std::string> args, bool merge_stderr = false) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    if (merge_stderr) posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    out_ = fds[0];
  }
  ~Proc() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      int st = 0;
      waitpid(pid_, &st, 0);
    }
    if (out_ >= 0) close(out_);
  }
  Proc(const Proc&) = delete;
  Proc& operator=(const Proc&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const {
    if (pid_ > 0 && !status_) ::kill(pid_, sig);
  }

  // The next complete line after the cursor that contains text (the cursor moves past it).
  std::optional<std::string> wait_line(const std::string& text, double timeout_s) {
    const auto end = deadline(timeout_s);
    for (;;) {
      std::size_t nl;
      while ((nl = buffer_.find('\n', cursor_)) != std::string::npos) {
        std::string line = buffer_.substr(cursor_, nl - cursor_);
        cursor_ = nl + 1;
        if (line.find(text) != std::string::npos) return line;
      }
      if (!read_some(end)) return std::nullopt;
    }
  }
  std::optional<std::string> next_line(double timeout_s) { return wait_line("", timeout_s); }

  // The wait status once the process ended (its output is read meanwhile), or nullopt on timeout.
  std::optional<int> wait_exit(double timeout_s) {
    const auto end = deadline(timeout_s);
    while (!status_) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        status_ = st;
        break;
      }
      if (std::chrono::steady_clock::now() >= end) return std::nullopt;
      read_some(std::min(end, deadline(0.01)));
    }
    while (read_some(deadline(0.05))) {
    }
    return status_;
  }

  const std::string& output() const { return buffer_; }

 private:
  static std::chrono::steady_clock::time_point deadline(double s) {
    return std::chrono::steady_clock::now() +
           std::chrono::duration_cast<std::chrono::steady_clock::duration>(
               std::chrono::duration<double>(s));
  }
  // Reads what is there, waiting until `end` at most; false on timeout or end of output.
  bool read_some(std::chrono::steady_clock::time_point end) {
    if (out_ < 0 || eof_) return false;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now());
    pollfd p{out_, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(std::max<long>(0, left.count()))) <= 0) return false;
    char b[4096];
    const ssize_t n = read(out_, b, sizeof b);
    if (n <= 0) {
      eof_ = true;
      return false;
    }
    buffer_.append(b, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  bool eof_ = false;
  std::optional<int> status_;
  std::string buffer_;
  std::size_t cursor_ = 0;
};

}  // namespace tiki::test
