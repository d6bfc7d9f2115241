// tiki-decision: the team's decider (simple_play.hpp inside the set plays, decider.hpp).
#include "tiki/decision/service.hpp"
#include "tiki/decision/simple_play.hpp"

int main(int argc, char** argv) {
  return tiki::decision::run_decider(argc, argv, "decision", "decides what every robot of ours does (a decider)",
                                     tiki::decision::simple_decider);
}
