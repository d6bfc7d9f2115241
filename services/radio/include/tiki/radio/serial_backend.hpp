// The serial radio dongle's backend: tiki's own packet format (firmware/protocol, shared with the
// robots' firmware) over a serial line. The dongle is transparent: each 32-byte radio frame goes
// over the line COBS-encoded and ended by 0x00 (the frame's CRC16 covers the line too), and it
// hands back the robots' feedback frames the same way. One tick's robots go out three to a frame
// (frame.hpp says why), each tick's batch starting with a 0x00 so the dongle resynchronises at
// once after line noise.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "tiki/protocol/cobs.hpp"
#include "tiki/protocol/frame.hpp"
#include "tiki/radio/backend.hpp"

namespace tiki::radio {

class SerialBackend final : public Backend {
 public:
  std::string_view name() const override { return "serial"; }
  // Advances the frame sequence number, one per frame (mutable: the encoding is otherwise pure).
  std::vector<std::uint8_t> encode(std::span<const RobotOutput> robots) const override;
  // One decoded feedback frame (FrameStream strips the line's framing). Robot faults and kicker
  // states worth a warning come back as errors.
  bool decode(std::span<const std::uint8_t> frame, double t_received, Reply& out,
              std::string& why) const override;

  // The radio/protocol command of one robot output (SI to the wire's quantization happens in
  // protocol::encode).
  static protocol::Command to_command(const RobotOutput& r);

 private:
  mutable std::uint8_t sequence_ = 0;
};

// Splits the byte stream from the serial line into decoded frames.
class FrameStream {
 public:
  // Calls on_frame with every complete frame in bytes (a frame may span calls).
  void push(std::span<const std::uint8_t> bytes,
            const std::function<void(std::span<const std::uint8_t>)>& on_frame);
  // Frames dropped for bad COBS or length so far.
  std::uint32_t errors() const { return receiver_.errors(); }

 private:
  protocol::CobsReceiver<protocol::kFrameSize> receiver_;
};

}  // namespace tiki::radio
