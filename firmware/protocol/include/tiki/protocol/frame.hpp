// The radio packet format shared by tiki-radio and the robot firmware. Header-only C++17, no
// allocation, every field packed explicitly little-endian (no bitfields, no packed structs).
//
// Every frame is exactly 32 bytes, the payload of one nRF24L01+-class radio packet:
//
//   byte  0      (kind << 4) | version        kind 1: command (base -> robots), 2: feedback
//   byte  1      sequence number               per sender, +1 per frame, wraps at 255
//   byte  2      bits 0-1: slots in use (0..3); bit 7: HALT (command frames: every robot that
//                hears the frame stops, whether it has a slot or not); bits 2-6: zero
//   bytes 3-11   slot 0 (9 bytes)
//   bytes 12-20  slot 1
//   bytes 21-29  slot 2                        unused slots are all zero
//   bytes 30-31  CRC16/CCITT-FALSE of bytes 0-29, little-endian
//
// Three robots per frame: 32 bytes less a 3-byte header and the 2-byte CRC leave 27 bytes, three
// 9-byte slots. A team of 11 (Division A) needs 4 frames per tick, 16 robots 6; at 2 Mbit/s on air
// a 32-byte packet takes about 0.2 ms, so 6 frames fit a 10 ms tick many times over.
//
// Command slot (9 bytes, robot frame, SI values quantized at this boundary):
//   byte 0     bits 0-3: robot id (0..15); bits 4-5: kick kind (0 none, 1 flat, 2 chip);
//              bit 6: CHARGE (the kicker may charge); bit 7: STOP (brake, ignore the rest)
//   bytes 1-2  forward speed, int16, mm/s       (towards the dribbler)
//   bytes 3-4  left speed, int16, mm/s
//   bytes 5-6  turn speed, int16, mrad/s        (counter-clockwise)
//   byte 7     kick speed, uint8, 0.05 m/s      (0..12.75 m/s; 0 unless a kick kind is set)
//   byte 8     dribbler, uint8, 1/255 of its top speed
//
// Feedback slot (9 bytes; a robot answers each command frame that carries its slot with a
// feedback frame of one slot):
//   byte 0     bits 0-3: robot id; bit 4: ball in dribbler; bit 5: kick done (a kick fired in the
//              last 0.2 s); bits 6-7: zero
//   bytes 1-2  battery, uint16, mV
//   bytes 3-4  kicker capacitor, uint16, 0.1 V
//   bytes 5-6  command frames lost since boot (sequence gaps), uint16, saturating
//   byte 7     sequence number of the last command frame heard
//   byte 8     bits 0-3: kicker state (KickerState); bits 4-7: fault (Fault)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "tiki/protocol/crc16.hpp"

namespace tiki::protocol {

inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kFrameSize = 32;
inline constexpr std::size_t kHeaderSize = 3;
inline constexpr std::size_t kSlotSize = 9;
inline constexpr std::size_t kSlotsPerFrame = 3;
inline constexpr std::size_t kCrcOffset = kHeaderSize + kSlotsPerFrame * kSlotSize;  // 30
inline constexpr std::uint8_t kMaxRobotId = 15;
static_assert(kCrcOffset + 2 == kFrameSize, "header, slots and CRC fill the radio payload");

using Frame = std::array<std::uint8_t, kFrameSize>;

enum class FrameKind : std::uint8_t { Command = 1, Feedback = 2 };
enum class KickKind : std::uint8_t { None = 0, Flat = 1, Chip = 2 };
enum class KickerState : std::uint8_t { Off = 0, Charging = 1, Ready = 2, Firing = 3, Discharging = 4 };
enum class Fault : std::uint8_t { None = 0, Tipped = 1, NotFinite = 2, LowBattery = 3 };

// Quantization steps of the wire (SI unit per count).
inline constexpr float kSpeedStep = 0.001F;      // m/s
inline constexpr float kTurnStep = 0.001F;       // rad/s
inline constexpr float kKickStep = 0.05F;        // m/s
inline constexpr float kDribblerStep = 1.0F / 255.0F;
inline constexpr float kBatteryStep = 0.001F;    // V
inline constexpr float kCapacitorStep = 0.1F;    // V

struct Command {
  std::uint8_t id = 0;
  bool stop = false;
  bool charge = false;
  float forward_mps = 0;
  float left_mps = 0;
  float turn_radps = 0;
  KickKind kick = KickKind::None;
  float kick_speed_mps = 0;
  float dribbler = 0;  // 0..1
};

struct CommandFrame {
  std::uint8_t sequence = 0;
  bool halt = false;
  std::uint8_t count = 0;  // slots in use
  Command robots[kSlotsPerFrame] = {};
};

struct Feedback {
  std::uint8_t id = 0;
  bool ball_in_dribbler = false;
  bool kick_done = false;
  float battery_v = 0;
  float capacitor_v = 0;
  std::uint16_t packets_lost = 0;
  std::uint8_t last_sequence = 0;
  KickerState kicker = KickerState::Off;
  Fault fault = Fault::None;
};

struct FeedbackFrame {
  std::uint8_t sequence = 0;
  std::uint8_t count = 0;
  Feedback robots[kSlotsPerFrame] = {};
};

enum class DecodeError : std::uint8_t {
  None,
  WrongSize,     // not 32 bytes
  BadCrc,
  BadVersion,    // another version of this format
  WrongKind,     // a feedback frame where a command was expected, or the other way round
  BadHeader,     // more than 3 slots, or reserved bits set
  BadSlot,       // an unknown kick kind, reserved bits set, or a used slot after an unused one
};

inline const char* to_string(DecodeError e) {
  switch (e) {
    case DecodeError::None: return "ok";
    case DecodeError::WrongSize: return "wrong size";
    case DecodeError::BadCrc: return "bad CRC";
    case DecodeError::BadVersion: return "unknown version";
    case DecodeError::WrongKind: return "wrong frame kind";
    case DecodeError::BadHeader: return "bad header";
    case DecodeError::BadSlot: return "bad slot";
  }
  return "?";
}

namespace detail {

// Rounds to the nearest count and saturates to [lo, hi]; NaN becomes 0 (never sent by tiki-radio,
// which drops such commands, but the packer must not invent a value).
constexpr std::int32_t quantize(float value, float step, std::int32_t lo, std::int32_t hi) {
  if (!(value == value)) return 0;
  const float counts = value / step;
  if (counts >= static_cast<float>(hi)) return hi;
  if (counts <= static_cast<float>(lo)) return lo;
  return static_cast<std::int32_t>(counts < 0 ? counts - 0.5F : counts + 0.5F);
}

constexpr void put_u16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFU);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
constexpr void put_i16(std::uint8_t* p, std::int32_t v) {
  put_u16(p, static_cast<std::uint16_t>(static_cast<std::int16_t>(v)));
}
constexpr std::uint16_t get_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::int16_t get_i16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(get_u16(p));
}

constexpr std::uint8_t header_byte(FrameKind kind) {
  return static_cast<std::uint8_t>((static_cast<std::uint8_t>(kind) << 4) | kVersion);
}

inline void seal(Frame& f) { put_u16(&f[kCrcOffset], crc16(f.data(), kCrcOffset)); }

// Checks size, CRC, version, kind and the slot count; count is set when it returns None.
inline DecodeError check(const std::uint8_t* bytes, std::size_t n, FrameKind kind,
                         std::uint8_t& count) {
  if (n != kFrameSize) return DecodeError::WrongSize;
  if (crc16(bytes, kCrcOffset) != get_u16(bytes + kCrcOffset)) return DecodeError::BadCrc;
  if ((bytes[0] & 0x0FU) != kVersion) return DecodeError::BadVersion;
  if ((bytes[0] >> 4) != static_cast<std::uint8_t>(kind)) return DecodeError::WrongKind;
  count = static_cast<std::uint8_t>(bytes[2] & 0x03U);
  if (count > kSlotsPerFrame || (bytes[2] & 0x7CU) != 0) return DecodeError::BadHeader;
  if (kind == FrameKind::Feedback && (bytes[2] & 0x80U) != 0) return DecodeError::BadHeader;
  for (std::size_t s = count; s < kSlotsPerFrame; ++s) {
    for (std::size_t i = 0; i < kSlotSize; ++i) {
      if (bytes[kHeaderSize + s * kSlotSize + i] != 0) return DecodeError::BadSlot;
    }
  }
  return DecodeError::None;
}

}  // namespace detail

// The kind of a frame that passed its CRC and version check, without decoding it further.
inline bool peek_kind(const std::uint8_t* bytes, std::size_t n, FrameKind& kind) {
  if (n != kFrameSize || crc16(bytes, kCrcOffset) != detail::get_u16(bytes + kCrcOffset) ||
      (bytes[0] & 0x0FU) != kVersion) {
    return false;
  }
  const std::uint8_t k = static_cast<std::uint8_t>(bytes[0] >> 4);
  if (k != static_cast<std::uint8_t>(FrameKind::Command) &&
      k != static_cast<std::uint8_t>(FrameKind::Feedback)) {
    return false;
  }
  kind = static_cast<FrameKind>(k);
  return true;
}

// Slots beyond count are written as zeros; ids are masked to 4 bits (callers check the range).
inline Frame encode(const CommandFrame& in) {
  using namespace detail;
  Frame f{};
  f[0] = header_byte(FrameKind::Command);
  f[1] = in.sequence;
  const std::uint8_t count = in.count > kSlotsPerFrame ? kSlotsPerFrame : in.count;
  f[2] = static_cast<std::uint8_t>(count | (in.halt ? 0x80U : 0U));
  for (std::size_t s = 0; s < count; ++s) {
    const Command& c = in.robots[s];
    std::uint8_t* p = &f[kHeaderSize + s * kSlotSize];
    if (c.stop) {
      p[0] = static_cast<std::uint8_t>((c.id & 0x0FU) | 0x80U | (c.charge ? 0x40U : 0U));
      continue;  // a stop carries no motion, kick or dribbler
    }
    const std::int32_t kick =
        c.kick == KickKind::None ? 0 : quantize(c.kick_speed_mps, kKickStep, 0, 255);
    const KickKind kind = kick == 0 ? KickKind::None : c.kick;
    p[0] = static_cast<std::uint8_t>((c.id & 0x0FU) | (static_cast<std::uint8_t>(kind) << 4) |
                                     (c.charge ? 0x40U : 0U));
    put_i16(p + 1, quantize(c.forward_mps, kSpeedStep, -32767, 32767));
    put_i16(p + 3, quantize(c.left_mps, kSpeedStep, -32767, 32767));
    put_i16(p + 5, quantize(c.turn_radps, kTurnStep, -32767, 32767));
    p[7] = static_cast<std::uint8_t>(kick);
    p[8] = static_cast<std::uint8_t>(quantize(c.dribbler, kDribblerStep, 0, 255));
  }
  seal(f);
  return f;
}

inline DecodeError decode(const std::uint8_t* bytes, std::size_t n, CommandFrame& out) {
  using namespace detail;
  std::uint8_t count = 0;
  const DecodeError e = check(bytes, n, FrameKind::Command, count);
  if (e != DecodeError::None) return e;
  CommandFrame f;
  f.sequence = bytes[1];
  f.halt = (bytes[2] & 0x80U) != 0;
  f.count = count;
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint8_t* p = bytes + kHeaderSize + s * kSlotSize;
    Command& c = f.robots[s];
    const std::uint8_t kind = static_cast<std::uint8_t>((p[0] >> 4) & 0x03U);
    if (kind > static_cast<std::uint8_t>(KickKind::Chip)) return DecodeError::BadSlot;
    c.id = static_cast<std::uint8_t>(p[0] & 0x0FU);
    c.charge = (p[0] & 0x40U) != 0;
    c.stop = (p[0] & 0x80U) != 0;
    if (c.stop) continue;  // everything else stays zero
    c.kick = static_cast<KickKind>(kind);
    c.forward_mps = static_cast<float>(get_i16(p + 1)) * kSpeedStep;
    c.left_mps = static_cast<float>(get_i16(p + 3)) * kSpeedStep;
    c.turn_radps = static_cast<float>(get_i16(p + 5)) * kTurnStep;
    c.kick_speed_mps = static_cast<float>(p[7]) * kKickStep;
    c.dribbler = static_cast<float>(p[8]) * kDribblerStep;
    if (c.kick == KickKind::None) c.kick_speed_mps = 0;
  }
  out = f;
  return DecodeError::None;
}

inline Frame encode(const FeedbackFrame& in) {
  using namespace detail;
  Frame f{};
  f[0] = header_byte(FrameKind::Feedback);
  f[1] = in.sequence;
  const std::uint8_t count = in.count > kSlotsPerFrame ? kSlotsPerFrame : in.count;
  f[2] = count;
  for (std::size_t s = 0; s < count; ++s) {
    const Feedback& b = in.robots[s];
    std::uint8_t* p = &f[kHeaderSize + s * kSlotSize];
    p[0] = static_cast<std::uint8_t>((b.id & 0x0FU) | (b.ball_in_dribbler ? 0x10U : 0U) |
                                     (b.kick_done ? 0x20U : 0U));
    put_u16(p + 1, static_cast<std::uint16_t>(quantize(b.battery_v, kBatteryStep, 0, 65535)));
    put_u16(p + 3, static_cast<std::uint16_t>(quantize(b.capacitor_v, kCapacitorStep, 0, 65535)));
    put_u16(p + 5, b.packets_lost);
    p[7] = b.last_sequence;
    p[8] = static_cast<std::uint8_t>((static_cast<std::uint8_t>(b.kicker) & 0x0FU) |
                                     (static_cast<std::uint8_t>(b.fault) << 4));
  }
  seal(f);
  return f;
}

inline DecodeError decode(const std::uint8_t* bytes, std::size_t n, FeedbackFrame& out) {
  using namespace detail;
  std::uint8_t count = 0;
  const DecodeError e = check(bytes, n, FrameKind::Feedback, count);
  if (e != DecodeError::None) return e;
  FeedbackFrame f;
  f.sequence = bytes[1];
  f.count = count;
  for (std::size_t s = 0; s < count; ++s) {
    const std::uint8_t* p = bytes + kHeaderSize + s * kSlotSize;
    Feedback& b = f.robots[s];
    if ((p[0] & 0xC0U) != 0) return DecodeError::BadSlot;
    const std::uint8_t kicker = static_cast<std::uint8_t>(p[8] & 0x0FU);
    const std::uint8_t fault = static_cast<std::uint8_t>(p[8] >> 4);
    if (kicker > static_cast<std::uint8_t>(KickerState::Discharging) ||
        fault > static_cast<std::uint8_t>(Fault::LowBattery)) {
      return DecodeError::BadSlot;
    }
    b.id = static_cast<std::uint8_t>(p[0] & 0x0FU);
    b.ball_in_dribbler = (p[0] & 0x10U) != 0;
    b.kick_done = (p[0] & 0x20U) != 0;
    b.battery_v = static_cast<float>(get_u16(p + 1)) * kBatteryStep;
    b.capacitor_v = static_cast<float>(get_u16(p + 3)) * kCapacitorStep;
    b.packets_lost = get_u16(p + 5);
    b.last_sequence = p[7];
    b.kicker = static_cast<KickerState>(kicker);
    b.fault = static_cast<Fault>(fault);
  }
  out = f;
  return DecodeError::None;
}

}  // namespace tiki::protocol
