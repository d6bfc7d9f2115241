// Text that came off the wire (proto2 strings are unchecked bytes) made valid UTF-8 before it enters
// a DDS sample: JSON printers (tiki-topic, the viewer) refuse anything else.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <string_view>

namespace tiki {

// s with every byte that is not part of a well-formed UTF-8 sequence written as "\xNN".
std::string valid_utf8(std::string_view s);
// The longest prefix of valid UTF-8 s that is at most max bytes and ends on a character boundary.
std::size_t utf8_prefix(std::string_view s, std::size_t max);

// Copies wire text into a bounded string: valid UTF-8, truncated between characters.
template <std::size_t N>
void set_wire_str(char (&dst)[N], std::string_view src) {
  const std::string v = valid_utf8(src);
  const std::size_t n = utf8_prefix(v, N - 1);
  std::memcpy(dst, v.data(), n);
  dst[n] = '\0';
}

}  // namespace tiki
