// tiki-decision's play while the ball is in play, until the paper's strategy replaces it: the
// robot nearest the ball kicks it (to the best pass's receive point when the pass search has one,
// else at the goal's centre), the keeper guards the goal, the others take a formation in our
// half. Its set pieces kick the best pass too. The set plays for every referee state are the
// Decider's (decider.hpp).
#pragma once

#include "tiki/decision/decider.hpp"

namespace tiki::decision {

class SimplePlay : public Play {
 public:
  Intents running(const Frame& f) override;
  std::vector<model::Vec2> formation(const Frame& f, std::size_t n) const override;
  Kick set_piece_kick(const Frame& f) const override;
};

// tiki-decision's decider: the set plays around SimplePlay.
inline Decider simple_decider(Settings s) { return Decider(std::move(s), std::make_unique<SimplePlay>()); }

}  // namespace tiki::decision
