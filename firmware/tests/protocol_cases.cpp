// The packet format's cases: golden frames both ways, the CRC, corruption, quantization and the
// serial framing. Run by GoogleTest on the host and on the emulated Cortex-M7.
#include <cmath>

#include "testkit.hpp"
#include "tiki/protocol/cobs.hpp"
#include "tiki/protocol/crc16.hpp"
#include "tiki/protocol/frame.hpp"
#include "tiki/protocol/golden.hpp"

namespace tiki::fw::test {
namespace {

using namespace tiki::protocol;

bool same(const Frame& f, const std::uint8_t* bytes) {
  for (std::size_t i = 0; i < kFrameSize; ++i) {
    if (f[i] != bytes[i]) return false;
  }
  return true;
}

// The first differing byte, for a readable failure.
void check_bytes(Context& ctx, const Frame& f, const std::uint8_t* golden) {
  for (std::size_t i = 0; i < kFrameSize; ++i) {
    if (f[i] != golden[i]) {
      Text t;
      t << "byte " << static_cast<long long>(i) << ": " << static_cast<long long>(f[i])
        << " instead of " << static_cast<long long>(golden[i]);
      ctx.check(false, t.c_str(), __FILE__, __LINE__);
      return;
    }
  }
}

void check_command(Context& ctx, const Command& a, const Command& b) {
  FW_CHECK_EQ(a.id, b.id);
  FW_CHECK_EQ(a.stop, b.stop);
  FW_CHECK_EQ(a.charge, b.charge);
  FW_CHECK_NEAR(a.forward_mps, b.forward_mps, 0.0005);
  FW_CHECK_NEAR(a.left_mps, b.left_mps, 0.0005);
  FW_CHECK_NEAR(a.turn_radps, b.turn_radps, 0.0005);
  FW_CHECK_EQ(static_cast<int>(a.kick), static_cast<int>(b.kick));
  FW_CHECK_NEAR(a.kick_speed_mps, b.kick_speed_mps, 0.025);
  FW_CHECK_NEAR(a.dribbler, b.dribbler, 0.002);
}

Frame frame_of(const std::uint8_t* bytes) {
  Frame f{};
  for (std::size_t i = 0; i < kFrameSize; ++i) f[i] = bytes[i];
  return f;
}

void reseal(Frame& f) {
  const std::uint16_t c = crc16(f.data(), kCrcOffset);
  f[kCrcOffset] = static_cast<std::uint8_t>(c & 0xFF);
  f[kCrcOffset + 1] = static_cast<std::uint8_t>(c >> 8);
}

void crc_check_value(Context& ctx) {
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  FW_CHECK_EQ(crc16(text, sizeof text), 0x29B1);
  FW_CHECK_EQ(crc16(text, 0), 0xFFFF);
}

void golden_command_encodes(Context& ctx) {
  check_bytes(ctx, encode(golden::command_frame()), golden::kCommandBytes);
  check_bytes(ctx, encode(golden::halt_frame()), golden::kHaltBytes);
}

void golden_command_decodes(Context& ctx) {
  CommandFrame f;
  FW_REQUIRE(decode(golden::kCommandBytes, kFrameSize, f) == DecodeError::None);
  const CommandFrame g = golden::command_frame();
  FW_CHECK_EQ(f.sequence, 7);
  FW_CHECK(!f.halt);
  FW_REQUIRE(f.count == 3);
  for (int i = 0; i < 3; ++i) check_command(ctx, f.robots[i], g.robots[i]);
  CommandFrame h;
  FW_REQUIRE(decode(golden::kHaltBytes, kFrameSize, h) == DecodeError::None);
  FW_CHECK(h.halt);
  FW_CHECK_EQ(h.sequence, 255);
  FW_CHECK_EQ(h.count, 1);
  FW_CHECK(h.robots[0].stop);
}

void golden_feedback_both_ways(Context& ctx) {
  check_bytes(ctx, encode(golden::feedback_frame()), golden::kFeedbackBytes);
  FeedbackFrame f;
  FW_REQUIRE(decode(golden::kFeedbackBytes, kFrameSize, f) == DecodeError::None);
  FW_CHECK_EQ(f.sequence, 42);
  FW_REQUIRE(f.count == 1);
  const Feedback& b = f.robots[0];
  FW_CHECK_EQ(b.id, 3);
  FW_CHECK(b.ball_in_dribbler);
  FW_CHECK(b.kick_done);
  FW_CHECK_NEAR(b.battery_v, 15.8, 0.0005);
  FW_CHECK_NEAR(b.capacitor_v, 231.5, 0.05);
  FW_CHECK_EQ(b.packets_lost, 17);
  FW_CHECK_EQ(b.last_sequence, 7);
  FW_CHECK(b.kicker == KickerState::Ready);
  FW_CHECK(b.fault == Fault::None);
  // A feedback frame is no command frame and the other way round.
  CommandFrame c;
  FW_CHECK(decode(golden::kFeedbackBytes, kFrameSize, c) == DecodeError::WrongKind);
  FW_CHECK(decode(golden::kCommandBytes, kFrameSize, f) == DecodeError::WrongKind);
  FrameKind kind = FrameKind::Command;
  FW_CHECK(peek_kind(golden::kFeedbackBytes, kFrameSize, kind) && kind == FrameKind::Feedback);
}

void golden_serial_framing(Context& ctx) {
  std::uint8_t out[cobs_max_encoded(kFrameSize) + 1];
  const std::size_t n = cobs_encode(golden::kCommandBytes, kFrameSize, out);
  out[n] = kDelimiter;
  FW_REQUIRE(n + 1 == sizeof golden::kCommandSerial);
  for (std::size_t i = 0; i <= n; ++i) FW_CHECK_EQ(out[i], golden::kCommandSerial[i]);
  const std::size_t m = cobs_encode(golden::kFeedbackBytes, kFrameSize, out);
  out[m] = kDelimiter;
  FW_REQUIRE(m + 1 == sizeof golden::kFeedbackSerial);
  for (std::size_t i = 0; i <= m; ++i) FW_CHECK_EQ(out[i], golden::kFeedbackSerial[i]);

  // A stream: line noise ending in a delimiter, then both frames back to back: the receiver
  // drops the noise (two bad frames) and gets both frames intact.
  CobsReceiver<kFrameSize> rx;
  const std::uint8_t noise[] = {0x37, 0x00, 0x05, 0xFF, 0x12, 0x00};
  int frames = 0;
  for (std::uint8_t b : noise) frames += rx.push(b) ? 1 : 0;
  FW_CHECK_EQ(frames, 0);
  FW_CHECK_EQ(rx.errors(), 2);
  bool command = false;
  for (std::uint8_t b : golden::kCommandSerial) {
    if (rx.push(b)) command = rx.size() == kFrameSize && same(frame_of(rx.data()), golden::kCommandBytes);
  }
  FW_CHECK(command);
  bool feedback = false;
  for (std::uint8_t b : golden::kFeedbackSerial) {
    if (rx.push(b)) feedback = rx.size() == kFrameSize && same(frame_of(rx.data()), golden::kFeedbackBytes);
  }
  FW_CHECK(feedback);
  FW_CHECK_EQ(rx.errors(), 2);
}

void every_single_bit_error_is_caught(Context& ctx) {
  int caught = 0;
  for (std::size_t byte = 0; byte < kFrameSize; ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      Frame f = frame_of(golden::kCommandBytes);
      f[byte] = static_cast<std::uint8_t>(f[byte] ^ (1U << bit));
      CommandFrame out;
      caught += decode(f.data(), f.size(), out) == DecodeError::BadCrc ? 1 : 0;
    }
  }
  FW_CHECK_EQ(caught, 256);
  // Two flipped bytes, too.
  Frame g = frame_of(golden::kCommandBytes);
  g[4] = static_cast<std::uint8_t>(g[4] ^ 0x21);
  g[17] = static_cast<std::uint8_t>(g[17] ^ 0x80);
  CommandFrame out;
  FW_CHECK(decode(g.data(), g.size(), out) == DecodeError::BadCrc);
}

void malformed_frames_are_refused(Context& ctx) {
  CommandFrame out;
  FW_CHECK(decode(golden::kCommandBytes, kFrameSize - 1, out) == DecodeError::WrongSize);
  Frame v = frame_of(golden::kCommandBytes);
  v[0] = 0x12;  // version 2
  reseal(v);
  FW_CHECK(decode(v.data(), v.size(), out) == DecodeError::BadVersion);
  Frame k = frame_of(golden::kCommandBytes);
  k[0] = 0x31;  // kind 3
  reseal(k);
  FW_CHECK(decode(k.data(), k.size(), out) == DecodeError::WrongKind);
  FrameKind kind;
  FW_CHECK(!peek_kind(k.data(), k.size(), kind));
  Frame r = frame_of(golden::kCommandBytes);
  r[2] = 0x07;  // a reserved header bit
  reseal(r);
  FW_CHECK(decode(r.data(), r.size(), out) == DecodeError::BadHeader);
  Frame s = frame_of(golden::kCommandBytes);
  s[3] = static_cast<std::uint8_t>(s[3] | 0x30);  // kick kind 3
  reseal(s);
  FW_CHECK(decode(s.data(), s.size(), out) == DecodeError::BadSlot);
  Frame u = frame_of(golden::kHaltBytes);
  u[14] = 0x01;  // data in an unused slot
  reseal(u);
  FW_CHECK(decode(u.data(), u.size(), out) == DecodeError::BadSlot);
  // A refused frame leaves the output alone.
  out.sequence = 99;
  FW_CHECK(decode(u.data(), u.size(), out) != DecodeError::None);
  FW_CHECK_EQ(out.sequence, 99);
}

void quantization_rounds_and_saturates(Context& ctx) {
  CommandFrame f;
  f.count = 2;
  f.robots[0] = {1, false, false, 40.0F, -40.0F, 0.0015F, KickKind::Flat, 20.0F, 2.0F};
  f.robots[1] = {2, false, false, NAN, -0.0004F, -0.0016F, KickKind::Chip, 0.01F, -1.0F};
  CommandFrame g;
  FW_REQUIRE(decode(encode(f).data(), kFrameSize, g) == DecodeError::None);
  FW_CHECK_NEAR(g.robots[0].forward_mps, 32.767, 1e-4);
  FW_CHECK_NEAR(g.robots[0].left_mps, -32.767, 1e-4);
  FW_CHECK_NEAR(g.robots[0].turn_radps, 0.002, 1e-6);  // rounded half away from zero
  FW_CHECK_NEAR(g.robots[0].kick_speed_mps, 12.75, 1e-4);
  FW_CHECK_NEAR(g.robots[0].dribbler, 1.0, 1e-6);
  FW_CHECK_NEAR(g.robots[1].forward_mps, 0.0, 0.0);  // NaN never goes on the air as a value
  FW_CHECK_NEAR(g.robots[1].left_mps, 0.0, 0.0);
  FW_CHECK_NEAR(g.robots[1].turn_radps, -0.002, 1e-6);
  FW_CHECK(g.robots[1].kick == KickKind::None);  // rounds to no kick at all
  FW_CHECK_NEAR(g.robots[1].kick_speed_mps, 0.0, 0.0);
  FW_CHECK_NEAR(g.robots[1].dribbler, 0.0, 0.0);
  // A stop carries nothing but id, stop and charge.
  CommandFrame s;
  s.count = 1;
  s.robots[0] = {9, true, false, 1.0F, 1.0F, 1.0F, KickKind::Flat, 3.0F, 1.0F};
  const Frame b = encode(s);
  for (std::size_t i = 4; i < kCrcOffset; ++i) FW_CHECK_EQ(b[i], 0);
  FW_CHECK_EQ(b[3], 0x89);
}

void cobs_edge_cases(Context& ctx) {
  std::uint8_t in[300];
  std::uint8_t enc[cobs_max_encoded(sizeof in)];
  std::uint8_t dec[sizeof in];
  const std::size_t lengths[] = {1, 2, 253, 254, 255, 300};
  for (int pattern = 0; pattern < 3; ++pattern) {
    for (std::size_t len : lengths) {
      for (std::size_t i = 0; i < len; ++i) {
        in[i] = pattern == 0 ? 0 : (pattern == 1 ? static_cast<std::uint8_t>(1 + i % 255)
                                                 : static_cast<std::uint8_t>(i % 7 == 0 ? 0 : i));
      }
      const std::size_t n = cobs_encode(in, len, enc);
      FW_CHECK(n <= cobs_max_encoded(len));
      bool zero = false;
      for (std::size_t i = 0; i < n; ++i) zero = zero || enc[i] == 0;
      FW_CHECK(!zero);
      std::size_t m = 0;
      FW_REQUIRE(cobs_decode(enc, n, dec, sizeof dec, m));
      FW_CHECK_EQ(m, len);
      bool equal = m == len;
      for (std::size_t i = 0; i < len && equal; ++i) equal = dec[i] == in[i];
      FW_CHECK(equal);
    }
  }
  // Too long for the receiver: counted and dropped, the next frame is fine.
  CobsReceiver<kFrameSize> rx;
  for (int i = 0; i < 100; ++i) rx.push(0x11);
  FW_CHECK(!rx.push(0x00));
  FW_CHECK_EQ(rx.errors(), 1);
  bool got = false;
  for (std::uint8_t b : golden::kFeedbackSerial) got = rx.push(b) || got;
  FW_CHECK(got);
  FW_CHECK_EQ(rx.size(), kFrameSize);
  // A code byte pointing past the end is no COBS.
  const std::uint8_t bad[] = {0x05, 0x01, 0x02};
  std::size_t m = 0;
  FW_CHECK(!cobs_decode(bad, sizeof bad, dec, sizeof dec, m));
}

}  // namespace

const Case kProtocolCases[] = {
    {"Protocol", "Crc16CheckValue", crc_check_value},
    {"Protocol", "GoldenCommandFramesEncode", golden_command_encodes},
    {"Protocol", "GoldenCommandFramesDecode", golden_command_decodes},
    {"Protocol", "GoldenFeedbackFrameBothWays", golden_feedback_both_ways},
    {"Protocol", "GoldenSerialFraming", golden_serial_framing},
    {"Protocol", "EverySingleBitErrorIsCaught", every_single_bit_error_is_caught},
    {"Protocol", "MalformedFramesAreRefused", malformed_frames_are_refused},
    {"Protocol", "QuantizationRoundsAndSaturates", quantization_rounds_and_saturates},
    {"Protocol", "CobsEdgeCases", cobs_edge_cases},
};
const int kProtocolCaseCount = sizeof kProtocolCases / sizeof kProtocolCases[0];

}  // namespace tiki::fw::test
