#include "tiki/common/bad_input.hpp"

#include <atomic>

#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"

namespace tiki {

namespace {
std::atomic<std::uint64_t> g_total{0};
}

std::uint64_t bad_input_total() { return g_total; }

void BadInput::drop(std::string_view kind, std::string_view detail) {
  g_total++;
  std::lock_guard lock(mutex_);
  auto it = kinds_.find(kind);
  if (it == kinds_.end()) it = kinds_.emplace(std::string(kind), Kind{}).first;
  Kind& k = it->second;
  k.count++;
  const double now = steady_s();
  if (now - k.last_log >= 1.0) {
    spdlog::warn("bad input from {}: {} ({}); dropped, {} of this kind so far ({} since last report)",
                 source_, kind, detail, k.count, k.count - k.logged);
    k.last_log = now;
    k.logged = k.count;
  }
}

std::uint64_t BadInput::count(std::string_view kind) const {
  std::lock_guard lock(mutex_);
  auto it = kinds_.find(kind);
  return it == kinds_.end() ? 0 : it->second.count;
}

std::uint64_t BadInput::total() const {
  std::lock_guard lock(mutex_);
  std::uint64_t n = 0;
  for (const auto& [_, k] : kinds_) n += k.count;
  return n;
}

}  // namespace tiki
