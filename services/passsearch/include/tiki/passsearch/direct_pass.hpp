// The first pass search: a direct flat pass from the ball to every teammate, judged by whether an
// opponent can reach the ball's path first. A later version replaces it with the paper's DPPS over
// every direction and speed (gpu_search/); the service around it stays.
#pragma once

#include <cstdint>

#include "tiki/common/dds.hpp"

namespace tiki::passsearch {

using PassMapSample = dds::Sample<tiki_msg_PassMap>;

struct Settings {
  double robot_speed = 3.0;        // m/s, how fast any robot is assumed to get anywhere
  double ball_deceleration = 0.3;  // m/s^2, rolling
  double arrival_speed = 1.5;      // m/s, ball speed wanted at the receiver
  double max_kick_speed = 6.5;     // m/s, the rule's limit
  double min_margin = 0.2;         // s, a teammate must be this much earlier than any opponent
  std::uint16_t shard = 0;         // this process's share of the receivers ...
  std::uint16_t shard_count = 1;   // ... out of this many
};

// Searches from the ball; the passer (our robot nearest the ball) is not a receiver.
PassMapSample search(const tiki_msg_WorldState& world, const Settings& s);

// Parses "K/N" (0 <= K < N <= 64); false when malformed.
bool parse_shard(const std::string& text, std::uint16_t& k, std::uint16_t& n);

}  // namespace tiki::passsearch
