// Bad input (a malformed packet, NaN, an unknown robot id, a value out of range) is counted per kind
// and logged with its source, at most once a second per kind, then dropped (DESIGN.md §4).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace tiki {

class BadInput {
 public:
  explicit BadInput(std::string source) : source_(std::move(source)) {}
  // Counts one dropped input of this kind; detail says what was wrong with it.
  void drop(std::string_view kind, std::string_view detail);
  std::uint64_t count(std::string_view kind) const;
  std::uint64_t total() const;

 private:
  struct Kind {
    std::uint64_t count = 0;
    std::uint64_t logged = 0;   // count at the last log line
    double last_log = -1e9;     // steady seconds
  };
  std::string source_;
  mutable std::mutex mutex_;
  std::map<std::string, Kind, std::less<>> kinds_;
};

// Every bad input this process dropped, over all sources (reported in system/status).
std::uint64_t bad_input_total();

}  // namespace tiki
