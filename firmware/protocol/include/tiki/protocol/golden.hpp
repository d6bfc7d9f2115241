// Reference frames of the packet format: the values and the bytes they must pack to, computed
// independently of frame.hpp (by hand and a script, from the layout in frame.hpp's comment). Both
// sides' tests check them: firmware/tests (on the host and on the emulated Cortex-M7) and
// services/radio's tests (through tiki-radio's serial backend). Changing a byte here is changing
// the radio protocol: bump kVersion.
#pragma once

#include <cstdint>

#include "tiki/protocol/frame.hpp"

namespace tiki::protocol::golden {

// Sequence 7, three robots:
//   robot 3:  forward 1.5 m/s, left -0.5 m/s, turn 2.0 rad/s, flat kick 3.0 m/s, dribbler 0.2,
//             kicker may charge
//   robot 12: forward -4.0 m/s, left 0.25 m/s, turn -10.0 rad/s, chip kick 6.5 m/s, dribbler 1.0
//   robot 15: stop, kicker may charge
inline CommandFrame command_frame() {
  CommandFrame f;
  f.sequence = 7;
  f.count = 3;
  f.robots[0] = {3, false, true, 1.5F, -0.5F, 2.0F, KickKind::Flat, 3.0F, 0.2F};
  f.robots[1] = {12, false, false, -4.0F, 0.25F, -10.0F, KickKind::Chip, 6.5F, 1.0F};
  f.robots[2] = {15, true, true, 0, 0, 0, KickKind::None, 0, 0};
  return f;
}
inline constexpr std::uint8_t kCommandBytes[kFrameSize] = {
    0x11, 0x07, 0x03,                                            // command v1, seq 7, 3 slots
    0x53, 0xDC, 0x05, 0x0C, 0xFE, 0xD0, 0x07, 0x3C, 0x33,        // robot 3
    0x2C, 0x60, 0xF0, 0xFA, 0x00, 0xF0, 0xD8, 0x82, 0xFF,        // robot 12
    0xCF, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,        // robot 15: stop
    0xD6, 0x76};                                                 // CRC16 0x76D6
// The same frame as it goes over the serial link (COBS, then the 0x00 delimiter).
inline constexpr std::uint8_t kCommandSerial[34] = {
    0x11, 0x11, 0x07, 0x03, 0x53, 0xDC, 0x05, 0x0C, 0xFE, 0xD0, 0x07, 0x3C,
    0x33, 0x2C, 0x60, 0xF0, 0xFA, 0x06, 0xF0, 0xD8, 0x82, 0xFF, 0xCF, 0x01,
    0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x03, 0xD6, 0x76, 0x00};

// Sequence 255, HALT, one slot: robot 0 stop.
inline CommandFrame halt_frame() {
  CommandFrame f;
  f.sequence = 255;
  f.halt = true;
  f.count = 1;
  f.robots[0] = {0, true, false, 0, 0, 0, KickKind::None, 0, 0};
  return f;
}
inline constexpr std::uint8_t kHaltBytes[kFrameSize] = {
    0x11, 0xFF, 0x81, 0x80, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x50, 0xAB};

// Robot 3's answer, its sequence 42: ball in the dribbler, kick done, battery 15.8 V, capacitor
// 231.5 V, 17 frames lost, last command frame heard 7, kicker ready, no fault.
inline FeedbackFrame feedback_frame() {
  FeedbackFrame f;
  f.sequence = 42;
  f.count = 1;
  f.robots[0] = {3, true, true, 15.8F, 231.5F, 17, 7, KickerState::Ready, Fault::None};
  return f;
}
inline constexpr std::uint8_t kFeedbackBytes[kFrameSize] = {
    0x21, 0x2A, 0x01,                                            // feedback v1, seq 42, 1 slot
    0x33, 0xB8, 0x3D, 0x0B, 0x09, 0x11, 0x00, 0x07, 0x02,        // robot 3
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0xEC, 0xA2};                                                 // CRC16 0xA2EC
inline constexpr std::uint8_t kFeedbackSerial[34] = {
    0x0A, 0x21, 0x2A, 0x01, 0x33, 0xB8, 0x3D, 0x0B, 0x09, 0x11, 0x03, 0x07,
    0x02, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01,
    0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x03, 0xEC, 0xA2, 0x00};

}  // namespace tiki::protocol::golden
