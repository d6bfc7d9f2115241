// The league's multicast a log is recorded from and played back onto (vision and referee groups
// and ports, the interface), declared once for tiki-record and tiki-replay.
#pragma once

#include <string>

#include "tiki/common/config.hpp"

namespace tiki::record {

struct Groups {
  std::string vision_group = "224.5.23.2";
  int vision_port = 10020;  // 10006 for SSL-Vision
  std::string referee_group = "224.5.23.1";
  int referee_port = 10003;
  std::string interface = "lo";
};

// Declares the groups' parameters in cfg, bound to g.
void bind_groups(Config& cfg, Groups& g);

}  // namespace tiki::record
