// A protobuf message as the bytes of one datagram (the league's protocols are one message each).
#pragma once

#include <cstdint>
#include <vector>

namespace tiki::proto {

template <class Message>
std::vector<std::uint8_t> to_bytes(const Message& m) {
  std::vector<std::uint8_t> bytes(m.ByteSizeLong());
  m.SerializeToArray(bytes.data(), static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace tiki::proto
