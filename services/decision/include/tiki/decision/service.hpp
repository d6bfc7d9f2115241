// The process around a decider, the same for tiki-decision and tiki-decision-baseline:
// world/state (+ game/referee, vision/geometry, pass/map) -> decision/intent per robot, written
// with exclusive ownership: the strongest live decider owns the robots, a standby started with a
// lower --strength takes over when it dies, one started with a higher strength takes over at once.
#pragma once

#include <functional>

#include "tiki/decision/decider.hpp"

namespace tiki::decision {

int run_decider(int argc, char** argv, const char* name, const char* what,
                const std::function<Decider(Settings)>& make);

}  // namespace tiki::decision
