// Our team's colour from a config value ("blue" or "yellow").
#pragma once

#include <string>

#include "tiki/common/config.hpp"
#include "tiki/idl/topics.hpp"

namespace tiki {

inline tiki_msg_TeamColor team_color(const std::string& text) {
  if (text == "blue") return tiki_msg_TEAM_BLUE;
  if (text == "yellow") return tiki_msg_TEAM_YELLOW;
  throw ConfigError("our_color must be blue or yellow, not '" + text + "'");
}

}  // namespace tiki
