// COBS (consistent overhead byte stuffing) framing for byte streams: the serial link between
// tiki-radio and its radio dongle, and the robot's UART radio module. An encoded frame holds no
// zero byte, so 0x00 delimits frames and a receiver resynchronises at the next 0x00 after line
// noise; integrity is the frame's own CRC16 (frame.hpp). Overhead: one byte per 254, plus the
// delimiter. No allocation: the caller owns every buffer.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tiki::protocol {

inline constexpr std::uint8_t kDelimiter = 0x00;

// The most bytes cobs_encode writes for n input bytes (the delimiter not included).
constexpr std::size_t cobs_max_encoded(std::size_t n) { return n + n / 254 + 1; }

// Encodes n bytes into out (room for cobs_max_encoded(n)); returns the encoded length.
inline std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out) {
  std::size_t code_at = 0;
  std::size_t o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      if (++code == 0xFF) {
        out[code_at] = code;
        code_at = o++;
        code = 1;
      }
    }
  }
  out[code_at] = code;
  return o;
}

// Decodes one encoded frame (without its delimiter) into out (room for cap bytes). False when the
// input is no valid COBS or does not fit; out_len is set only on success.
inline bool cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t cap,
                        std::size_t& out_len) {
  std::size_t i = 0;
  std::size_t o = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0) return false;
    for (std::uint8_t k = 1; k < code; ++k) {
      if (i >= n || in[i] == 0 || o >= cap) return false;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < n) {
      if (o >= cap) return false;
      out[o++] = 0;
    }
  }
  out_len = o;
  return true;
}

// Splits a byte stream into decoded frames. push() one byte at a time; when it returns true,
// data()/size() hold one decoded frame until the next push. A frame that is too long or no valid
// COBS is counted in errors() and dropped; empty frames (repeated delimiters) are ignored.
template <std::size_t MaxFrame>
class CobsReceiver {
 public:
  bool push(std::uint8_t byte) {
    if (byte != kDelimiter) {
      if (encoded_len_ < sizeof encoded_) {
        encoded_[encoded_len_++] = byte;
      } else {
        overflow_ = true;
      }
      return false;
    }
    const std::size_t len = encoded_len_;
    const bool overflowed = overflow_;
    encoded_len_ = 0;
    overflow_ = false;
    if (overflowed) {
      ++errors_;
      return false;
    }
    if (len == 0) return false;
    if (!cobs_decode(encoded_, len, decoded_, MaxFrame, decoded_len_)) {
      ++errors_;
      return false;
    }
    return true;
  }
  const std::uint8_t* data() const { return decoded_; }
  std::size_t size() const { return decoded_len_; }
  std::uint32_t errors() const { return errors_; }

 private:
  std::uint8_t encoded_[cobs_max_encoded(MaxFrame)] = {};
  std::uint8_t decoded_[MaxFrame] = {};
  std::size_t encoded_len_ = 0;
  std::size_t decoded_len_ = 0;
  bool overflow_ = false;
  std::uint32_t errors_ = 0;
};

}  // namespace tiki::protocol
