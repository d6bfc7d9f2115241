#include "tiki/radio/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tiki::radio {

namespace {

speed_t speed_of(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 2000000: return B2000000;
    case 3000000: return B3000000;
    case 4000000: return B4000000;
    default: return B0;
  }
}

}  // namespace

bool SerialPort::baud_supported(int baud) { return speed_of(baud) != B0; }

SerialPort::~SerialPort() { close(); }

SerialPort& SerialPort::operator=(SerialPort&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}

SerialPort SerialPort::open(const std::string& path, int baud) {
  const speed_t speed = speed_of(baud);
  if (speed == B0) throw std::runtime_error("baud rate " + std::to_string(baud) + " is not supported");
  SerialPort p;
  p.path_ = path;
  p.fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (p.fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  termios t{};
  if (tcgetattr(p.fd_, &t) != 0) {
    throw std::runtime_error(path + " is no serial line: " + std::strerror(errno));
  }
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS | PARENB);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (cfsetispeed(&t, speed) != 0 || cfsetospeed(&t, speed) != 0 ||
      tcsetattr(p.fd_, TCSANOW, &t) != 0) {
    throw std::runtime_error("cannot configure " + path + ": " + std::strerror(errno));
  }
  tcflush(p.fd_, TCIOFLUSH);
  return p;
}

bool SerialPort::write_all(std::span<const std::uint8_t> data) {
  if (fd_ < 0) {
    errno = EBADF;
    return false;
  }
  // Finish a short write within a small bound; what is left is dropped. A frame cut that way
  // fails its CRC at the dongle, and the next tick's batch starts with a delimiter.
  std::size_t done = 0;
  for (int tries = 0; done < data.size() && tries < 3; ++tries) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    pollfd p{fd_, POLLOUT, 0};
    poll(&p, 1, 1);  // at most 1 ms per try: the send tick must not stall
  }
  if (done < data.size()) {
    errno = EAGAIN;
    return false;
  }
  return true;
}

bool SerialPort::read_available(std::vector<std::uint8_t>& out) {
  if (fd_ < 0) return false;
  std::uint8_t buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n > 0) {
      out.insert(out.end(), buf, buf + n);
      continue;
    }
    if (n == 0) return true;  // nothing (VMIN 0)
    return errno == EAGAIN || errno == EINTR;
  }
}

void SerialPort::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace tiki::radio
