// A serial line (the radio dongle, a USB CDC device or a UART) in raw mode through termios:
// 8N1, no flow control, no echo or line editing, non-blocking. Writes never wait: what the line
// cannot take now is dropped (stale radio commands are worse than lost ones).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tiki::radio {

class SerialPort {
 public:
  SerialPort() = default;
  ~SerialPort();
  SerialPort(SerialPort&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }
  SerialPort& operator=(SerialPort&& o) noexcept;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Opens and configures the device; throws std::runtime_error (with errno's text) on failure.
  static SerialPort open(const std::string& path, int baud);
  // True when baud is one termios can set on Linux.
  static bool baud_supported(int baud);

  bool is_open() const { return fd_ >= 0; }
  // All of data, or nothing (false with errno set; EAGAIN: the line is full).
  bool write_all(std::span<const std::uint8_t> data);
  // What arrived so far, without waiting; false on an error (the device went away).
  bool read_available(std::vector<std::uint8_t>& out);
  void close();
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace tiki::radio
