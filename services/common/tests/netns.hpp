// For the benchmark programs that open sockets: run inside a private network namespace that holds
// only `lo` (deploy/netns-run.sh), re-running the program there when it is not in one already.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace tiki::test {

// Returns true inside such a namespace; otherwise replaces the process with netns_run running it
// (and returns false only when that failed, with a message).
inline bool in_private_netns(int argc, char** argv, const char* netns_run) {
  if (const char* ns = std::getenv("TIKI_NETNS"); ns != nullptr && std::string(ns) == "1") return true;
  std::vector<char*> args{const_cast<char*>(netns_run)};
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(netns_run, args.data());
  std::perror((std::string(argv[0]) + ": cannot enter a private network namespace").c_str());
  return false;
}

}  // namespace tiki::test
