// The league's log file (what its log tools read and play): the header "SSL_LOG_FILE" and format
// version 1, then per message its receive time (ns since the Unix epoch), its type and its size,
// all big-endian 64/32/32-bit integers, and the message's bytes.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tiki::record {

// The league's message types (as its log tools number them).
enum class MessageType : std::int32_t {
  Blank = 0,
  Unknown = 1,
  Vision2010 = 2,
  Refbox2013 = 3,  // the game controller's Referee packet
  Vision2014 = 4,  // SSL_WrapperPacket
  VisionTracker2020 = 5,
  Index2021 = 6,
  // tiki's extension (topic_recorder.hpp): one DDS sample of tiki's as JSON.
  TikiTopicJson = 1000,
};
const char* name_of(MessageType t);

// The receive time a message is stamped with: ns since the Unix epoch, from the clock every tiki
// process uses (CLOCK_REALTIME).
std::int64_t now_ns();

struct LogMessage {
  std::int64_t t_ns = 0;  // receive time, ns since the Unix epoch
  MessageType type = MessageType::Unknown;
  std::vector<std::uint8_t> data;
};

inline constexpr char kLogHeader[] = "SSL_LOG_FILE";  // 12 bytes, no terminator in the file
inline constexpr std::int32_t kLogVersion = 1;
// A message larger than this is no datagram: a reader takes it for a damaged file.
inline constexpr std::int32_t kMaxMessageBytes = 1 << 20;

// Writes a log; throws std::runtime_error when the file cannot be created or written.
class LogWriter {
 public:
  explicit LogWriter(const std::string& path);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;
  void write(std::int64_t t_ns, MessageType type, std::span<const std::uint8_t> data);
  // Hands what was written to the operating system (a killed recorder loses at most what came since).
  void flush();
  void close();
  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::uint64_t messages_ = 0, bytes_ = 0;
};

// Reads a log message by message. A file that does not start with the header and version throws
// std::runtime_error; a damaged tail (a message cut short, a size beyond kMaxMessageBytes) ends
// the reading there, with damaged() set and what came before still read.
class LogReader {
 public:
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;
  std::optional<LogMessage> next();
  bool damaged() const { return damaged_; }
  // Byte offset of the first message not read (where the damage begins once damaged()).
  std::uint64_t offset() const { return offset_; }

 private:
  std::FILE* f_ = nullptr;
  bool damaged_ = false;
  std::uint64_t offset_ = 0;
};

}  // namespace tiki::record
