// sim/truth (DDS) -> the game controller's Truth.
#pragma once

#include <optional>
#include <string>

#include "tiki/gc/match.hpp"
#include "tiki/idl/topics.hpp"

namespace tiki::gc {

Team team_of(tiki_msg_TeamColor c);
// nullopt, with the reason in *why, when the sample holds a non-finite number.
std::optional<Truth> truth_from(const tiki_msg_SimTruth& m, std::string* why = nullptr);

}  // namespace tiki::gc
