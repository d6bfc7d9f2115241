#include "tiki/record/replay.hpp"

#include <cmath>

namespace tiki::record {

Replay::Replay(LogReader& reader, double speed) : reader_(reader), speed_(speed), pending_(reader.next()) {
  if (pending_) first_ns_ = last_ns_ = pending_->t_ns;
}

std::vector<LogMessage> Replay::due(double now_s) {
  std::vector<LogMessage> out;
  if (start_s_ < 0) start_s_ = now_s;
  const auto log_ns = std::llround((now_s - start_s_) * speed_ * 1e9);  // of the log played so far
  while (pending_ && pending_->t_ns - first_ns_ <= log_ns) {
    last_ns_ = pending_->t_ns;
    out.push_back(std::move(*pending_));
    pending_ = reader_.next();
  }
  return out;
}

std::vector<LogMessage> Replay::step() {
  std::vector<LogMessage> out;
  while (pending_) {
    const bool frame = pending_->type == MessageType::Vision2014;
    last_ns_ = pending_->t_ns;
    out.push_back(std::move(*pending_));
    pending_ = reader_.next();
    if (frame) break;
  }
  return out;
}

}  // namespace tiki::record
