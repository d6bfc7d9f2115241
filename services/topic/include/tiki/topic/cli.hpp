// tiki-topic's command line: the words (command, topic) apart from the flags, which go to Config.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace tiki::topic {

struct CommandLine {
  std::vector<std::string> words;  // e.g. {"echo", "world/state"}
  std::vector<std::string> flags;  // e.g. {"--count", "1", "--json"}, in Config's syntax
  bool help = false;
};

// A word right after a flag is that flag's value ("--count 5"), unless the flag is one of
// bool_flags ("--json world/state" keeps world/state a word).
CommandLine split_command_line(int argc, const char* const* argv, const std::set<std::string>& bool_flags);

}  // namespace tiki::topic
