// The process around a decider, the same for tiki-decision and tiki-decision-baseline:
// world/state (+ game/referee, vision/geometry, pass/map, shot/map, run/map) -> decision/intent
// per robot and decision/debug per world state; the intents are written
// with exclusive ownership: the strongest live decider owns the robots, a standby started with a
// lower --strength takes over when it dies, one started with a higher strength takes over at once.
#pragma once

#include <functional>

#include "tiki/common/config.hpp"
#include "tiki/decision/decider.hpp"

namespace tiki::decision {

using MakeDecider = std::function<Decider(Settings)>;

int run_decider(int argc, char** argv, const char* name, const char* what, const MakeDecider& make);
// The same for a decider with parameters of its own: declare adds them to the config and
// returns the maker, called once they are read.
int run_decider(int argc, char** argv, const char* name, const char* what,
                const std::function<MakeDecider(Config&)>& declare);

}  // namespace tiki::decision
