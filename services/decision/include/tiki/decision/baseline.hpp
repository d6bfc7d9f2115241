// tiki-decision-baseline's play: a simple, honest opponent. The robot nearest the ball goes to it
// and kicks at the goal's centre; two robots block the shot line in front of our defense area;
// the rest hold a formation; the keeper stays on the goal line, across from the ball. It ignores
// the pass search. Every referee state gets the Decider's set plays, as tiki-decision's does.
#pragma once

#include "tiki/decision/decider.hpp"

namespace tiki::decision {

class BaselinePlay : public Play {
 public:
  Intents running(const Frame& f) override;
  std::vector<model::Vec2> formation(const Frame& f, std::size_t n) const override;
  Kick set_piece_kick(const Frame& f) const override;
};

inline Decider baseline_decider(Settings s) {
  return Decider(std::move(s), std::make_unique<BaselinePlay>());
}

// Where the baseline's keeper stands: on our goal line (touching it), across from the ball.
model::Vec2 goal_line_spot(const model::Field& field, model::Vec2 ball);

}  // namespace tiki::decision
