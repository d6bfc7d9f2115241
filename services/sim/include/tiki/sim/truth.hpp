// The world as it really is, for sim/truth (the game controller, tests and benchmarks).
#pragma once

#include "tiki/common/dds.hpp"
#include "tiki/sim/world.hpp"

namespace tiki::sim {

// t_host: this host's clock, stamped into the sample.
dds::Sample<tiki_msg_SimTruth> ground_truth(const World& world, double t_host);

}  // namespace tiki::sim
