// tiki-decision: the team's decider, the paper's strategy (paper_play.hpp) inside the set plays
// (decider.hpp).
#include "tiki/decision/paper_play.hpp"
#include "tiki/decision/service.hpp"

int main(int argc, char** argv) {
  return tiki::decision::run_decider(argc, argv, "decision", "decides what every robot of ours does (a decider)",
                                     tiki::decision::declare_paper);
}
