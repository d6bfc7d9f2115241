// Playing a log back in its own time: each message is due when as much time has passed since the
// start as passed in the log since its first message, divided by the speed (2: twice as fast);
// stepwise, a message is due when the step before it was asked for (one vision frame per step).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tiki/record/log_file.hpp"

namespace tiki::record {

class Replay {
 public:
  // speed > 0: paced; 0: stepwise (step() releases the next vision frame and what precedes it).
  Replay(LogReader& reader, double speed);
  // The messages due at host time now_s (s), in log order; the first call starts the clock.
  std::vector<LogMessage> due(double now_s);
  // Stepwise: the messages up to and including the next vision frame.
  std::vector<LogMessage> step();
  bool done() const { return !pending_; }
  // Log time (ns) of the last message released.
  std::int64_t log_time() const { return last_ns_; }

 private:
  LogReader& reader_;
  double speed_;
  std::optional<LogMessage> pending_;
  std::int64_t first_ns_ = 0, last_ns_ = 0;
  double start_s_ = -1;
};

}  // namespace tiki::record
