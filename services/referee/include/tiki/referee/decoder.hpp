// From the game controller's Referee packets to game/referee, seen from our team: "ours"/"theirs"
// instead of blue/yellow, SI units, one source at a time.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/dds.hpp"

namespace tiki::referee {

using RefereeSample = dds::Sample<tiki_msg_RefereeState>;

struct Settings {
  tiki_msg_TeamColor our_color = tiki_msg_TEAM_BLUE;
  bool default_we_defend_positive_x = false;  // until the game controller says which half
  double source_timeout_s = 5.0;              // a silent source may be replaced after this
};

class Decoder {
 public:
  Decoder(Settings settings, BadInput& bad) : settings_(settings), bad_(bad) {}

  // sender: the datagram's address. Returns the state to publish, or nothing when the packet is
  // dropped (malformed, or from a second game controller while ours is alive).
  std::optional<RefereeSample> decode(std::span<const std::uint8_t> bytes, double t_received,
                                      const std::string& sender);
  // True once per new command (command counter changed): worth a log line.
  bool command_changed() const { return command_changed_; }
  const std::string& source() const { return source_; }

 private:
  Settings settings_;
  BadInput& bad_;
  std::string source_;
  double source_last_seen_ = -1e9;
  std::optional<std::uint32_t> last_counter_;
  bool command_changed_ = false;
};

// The league's command value as it concerns a team of the given colour.
tiki_msg_GameCommand command_for(int league_command, tiki_msg_TeamColor our_color);

}  // namespace tiki::referee
