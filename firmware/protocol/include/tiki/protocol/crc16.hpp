// CRC-16/CCITT-FALSE (polynomial 0x1021, initial value 0xFFFF, no reflection, no final xor): the
// check value of "123456789" is 0x29B1. Bitwise, no table: 30 bytes cost well under a microsecond
// on the robot's Cortex-M7 and the table would cost 512 bytes of flash.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tiki::protocol {

constexpr std::uint16_t crc16(const std::uint8_t* data, std::size_t n,
                              std::uint16_t crc = 0xFFFF) {
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(data[i]) << 8));
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021U)
                                 : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace tiki::protocol
