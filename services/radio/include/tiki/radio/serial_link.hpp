// The radio dongle's serial line, kept open: opened at the first tick, and after a failure (the
// device cannot be opened, a read or write fails: unplugged) closed and tried again every retry_s.
// A line too slow for one tick's frames drops them and stays up (stale commands are worse than
// lost ones). Frames with bad COBS or length are counted as bad input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/radio/link.hpp"
#include "tiki/radio/serial_backend.hpp"
#include "tiki/radio/serial_port.hpp"

namespace tiki::radio {

class SerialLink final : public Link {
 public:
  // Throws ConfigError when the baud rate is not one the line can be set to.
  SerialLink(std::string device, int baud, double retry_s);

  const std::string& name() const override { return device_; }
  std::string silence_problem() const override { return "no feedback from the robots on " + device_; }
  // Opens the line when due, then reads it: every complete frame goes to fn.
  void receive(double now, const ReplyFn& fn) override;
  bool send(std::span<const std::uint8_t> bytes, double now) override;

  bool is_open() const { return port_.is_open(); }
  const BadInput& bad_frames() const { return bad_; }

 private:
  void fail(const char* what, double now);

  std::string device_;
  int baud_;
  double retry_s_;
  SerialPort port_;
  FrameStream stream_;
  BadInput bad_;
  double next_open_ = 0;      // steady s
  bool open_failing_ = false;  // the last try to open failed (logged once per failure run)
  bool line_full_ = false;     // the last tick's frames were dropped (logged once per run)
  std::vector<std::uint8_t> received_;
};

}  // namespace tiki::radio
