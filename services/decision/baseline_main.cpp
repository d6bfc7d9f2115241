// tiki-decision-baseline: a simple, honest opponent on the same topic (baseline.hpp), with the
// same set plays; started with a higher --strength it takes over a running stack's robots.
#include "tiki/decision/baseline.hpp"
#include "tiki/decision/service.hpp"

int main(int argc, char** argv) {
  return tiki::decision::run_decider(argc, argv, "decision-baseline",
                                     "a baseline decider: chase and shoot, block, keeper on the line",
                                     tiki::decision::baseline_decider);
}
