#include "tiki/record/groups.hpp"

namespace tiki::record {

void bind_groups(Config& cfg, Groups& g) {
  cfg.bind("vision_group", g.vision_group, "IPv4", "multicast group of the vision packets");
  cfg.bind("vision_port", g.vision_port, "UDP port", "vision port: 10006 for SSL-Vision, 10020 for the simulators");
  cfg.bind("referee_group", g.referee_group, "IPv4", "multicast group of the referee packets");
  cfg.bind("referee_port", g.referee_port, "UDP port", "referee port");
  cfg.bind("interface", g.interface, "-", "network interface the groups are joined and sent on");
}

}  // namespace tiki::record
