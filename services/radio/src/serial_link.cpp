#include "tiki/radio/serial_link.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "tiki/common/config.hpp"

namespace tiki::radio {

SerialLink::SerialLink(std::string device, int baud, double retry_s)
    : device_(std::move(device)), baud_(baud), retry_s_(retry_s), bad_(device_) {
  if (!SerialPort::baud_supported(baud_)) {
    throw ConfigError("serial_baud " + std::to_string(baud_) + " is not supported");
  }
}

void SerialLink::fail(const char* what, double now) {
  spdlog::warn("serial: {} {} failed: {}; reopening", what, device_, std::strerror(errno));
  port_.close();
  next_open_ = now + retry_s_;
}

void SerialLink::receive(double now, const ReplyFn& fn) {
  if (!port_.is_open() && now >= next_open_) {
    try {
      port_ = SerialPort::open(device_, baud_);
      spdlog::info("serial: {} open at {} baud", device_, baud_);
      open_failing_ = false;
    } catch (const std::exception& e) {
      if (!open_failing_) spdlog::warn("serial: {}; trying again every {} s", e.what(), retry_s_);
      open_failing_ = true;
      next_open_ = now + retry_s_;
    }
  }
  received_.clear();
  if (port_.is_open() && !port_.read_available(received_)) fail("reading", now);
  const std::uint32_t errors_before = stream_.errors();
  stream_.push(received_, fn);
  if (stream_.errors() > errors_before) {
    bad_.drop("bad_serial_frame",
              std::to_string(stream_.errors() - errors_before) + " frames with bad COBS or length");
  }
}

bool SerialLink::send(std::span<const std::uint8_t> bytes, double now) {
  if (!port_.is_open()) return false;
  if (port_.write_all(bytes)) {
    line_full_ = false;
    return true;
  }
  if (errno == EAGAIN) {
    if (!line_full_) spdlog::warn("serial: {} cannot take a tick's frames: dropped", device_);
    line_full_ = true;
    return true;  // the line is there, only slow: not a failure to report as one
  }
  fail("writing", now);
  return false;
}

}  // namespace tiki::radio
