#include "tiki/common/protobuf_log.hpp"

#include <atomic>

#include <google/protobuf/stubs/logging.h>
#include <spdlog/spdlog.h>

#include "tiki/common/bad_input.hpp"

namespace tiki {

namespace {

std::atomic<BadInput*> g_bad{nullptr};

void handler(google::protobuf::LogLevel level, const char* file, int line, const std::string& message) {
  using google::protobuf::LogLevel;
  if (level == LogLevel::LOGLEVEL_FATAL) {
    // protobuf aborts after this: the one line that says why.
    spdlog::critical("protobuf: {} ({}:{})", message, file, line);
    return;
  }
  if (level == LogLevel::LOGLEVEL_INFO) {
    spdlog::debug("protobuf: {}", message);
    return;
  }
  if (BadInput* bad = g_bad.load()) {
    bad->drop(level == LogLevel::LOGLEVEL_WARNING ? "protobuf warning" : "protobuf error", message);
  }
}

}  // namespace

void route_protobuf_log(const std::string& source) {
  static BadInput bad(source);  // lives as long as the process: protobuf may log at exit
  g_bad = &bad;
  google::protobuf::SetLogHandler(&handler);
}

}  // namespace tiki
