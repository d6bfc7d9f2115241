#include "tiki/record/log_file.hpp"

#include <array>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace tiki::record {

namespace {

constexpr std::size_t kHeaderBytes = sizeof(kLogHeader) - 1;

template <class T>
void put_be(std::uint8_t* out, T v) {
  auto u = static_cast<std::make_unsigned_t<T>>(v);
  for (int i = sizeof(T) - 1; i >= 0; --i) {
    out[i] = static_cast<std::uint8_t>(u & 0xff);
    u = static_cast<decltype(u)>(u >> 8);
  }
}

template <class T>
T get_be(const std::uint8_t* in) {
  std::make_unsigned_t<T> u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) u = static_cast<decltype(u)>((u << 8) | in[i]);
  return static_cast<T>(u);
}

}  // namespace

std::int64_t now_ns() {
  using namespace std::chrono;
  return duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count();
}

const char* name_of(MessageType t) {
  switch (t) {
    case MessageType::Blank: return "blank";
    case MessageType::Unknown: return "unknown";
    case MessageType::Vision2010: return "vision 2010";
    case MessageType::Refbox2013: return "referee";
    case MessageType::Vision2014: return "vision";
    case MessageType::VisionTracker2020: return "tracker";
    case MessageType::Index2021: return "index";
    case MessageType::TikiTopicJson: return "tiki topic";
  }
  return "unknown";
}

LogWriter::LogWriter(const std::string& path) : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot create the log " + path + ": " + std::strerror(errno));
  std::array<std::uint8_t, kHeaderBytes + 4> head{};
  std::memcpy(head.data(), kLogHeader, kHeaderBytes);
  put_be<std::int32_t>(head.data() + kHeaderBytes, kLogVersion);
  if (std::fwrite(head.data(), 1, head.size(), f_) != head.size()) {
    throw std::runtime_error("cannot write the log " + path);
  }
  bytes_ = head.size();
}

LogWriter::~LogWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void LogWriter::write(std::int64_t t_ns, MessageType type, std::span<const std::uint8_t> data) {
  if (f_ == nullptr) throw std::runtime_error("the log " + path_ + " is closed");
  std::array<std::uint8_t, 16> head{};
  put_be<std::int64_t>(head.data(), t_ns);
  put_be<std::int32_t>(head.data() + 8, static_cast<std::int32_t>(type));
  put_be<std::int32_t>(head.data() + 12, static_cast<std::int32_t>(data.size()));
  if (std::fwrite(head.data(), 1, head.size(), f_) != head.size() ||
      std::fwrite(data.data(), 1, data.size(), f_) != data.size()) {
    throw std::runtime_error("cannot write the log " + path_ + ": " + std::strerror(errno));
  }
  ++messages_;
  bytes_ += head.size() + data.size();
}

void LogWriter::flush() {
  if (f_ != nullptr && std::fflush(f_) != 0) throw std::runtime_error("cannot write the log " + path_);
}

void LogWriter::close() {
  if (f_ == nullptr) return;
  const bool ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok) throw std::runtime_error("cannot close the log " + path_);
}

LogReader::LogReader(const std::string& path) {
  f_ = std::fopen(path.c_str(), "rb");
  if (f_ == nullptr) throw std::runtime_error("cannot open the log " + path + ": " + std::strerror(errno));
  std::array<std::uint8_t, kHeaderBytes + 4> head{};
  if (std::fread(head.data(), 1, head.size(), f_) != head.size() ||
      std::memcmp(head.data(), kLogHeader, kHeaderBytes) != 0) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + " is no league log (no SSL_LOG_FILE header)");
  }
  const auto version = get_be<std::int32_t>(head.data() + kHeaderBytes);
  if (version != kLogVersion) {
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error(path + ": log format version " + std::to_string(version) + ", only 1 is read");
  }
  offset_ = head.size();
}

LogReader::~LogReader() {
  if (f_ != nullptr) std::fclose(f_);
}

std::optional<LogMessage> LogReader::next() {
  if (f_ == nullptr || damaged_) return std::nullopt;
  std::array<std::uint8_t, 16> head{};
  const std::size_t got = std::fread(head.data(), 1, head.size(), f_);
  if (got == 0 && std::feof(f_)) return std::nullopt;  // the clean end
  const auto size = got == head.size() ? get_be<std::int32_t>(head.data() + 12) : -1;
  if (size < 0 || size > kMaxMessageBytes) {
    damaged_ = true;
    return std::nullopt;
  }
  LogMessage m;
  m.t_ns = get_be<std::int64_t>(head.data());
  m.type = static_cast<MessageType>(get_be<std::int32_t>(head.data() + 8));
  m.data.resize(static_cast<std::size_t>(size));
  if (std::fread(m.data.data(), 1, m.data.size(), f_) != m.data.size()) {
    damaged_ = true;
    return std::nullopt;
  }
  offset_ += head.size() + m.data.size();
  return m;
}

}  // namespace tiki::record
