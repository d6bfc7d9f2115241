// match_bench: the paper's Table 1 over N whole matches of tiki (blue, tiki-decision) against the
// baseline decider (yellow), each the match stack (deploy/stacks/match.yaml) to its end in a
// private network namespace, its table from the game controller's summary. Prints each match's
// table, the average, and tiki's figures against the paper's at RoboCup 2019: possession at least
// 68.8% (blue's share of the time either team had the ball), at least 2.7 goals a match on average,
// never fewer goals than the opponent.
//   build/bin/match_bench [MATCHES] [HALF_SECONDS]   (default 3 matches of two 300-s halves: about
//                                                    25 minutes each on a 2-core machine)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "netns.hpp"
#include "tiki/gc/match_stats.hpp"
#include "tiki/stats/log_table.hpp"

namespace {

constexpr double kPaperPossession = 0.688;
constexpr double kPaperGoals = 2.7;

// Runs one match to its end; its launcher's output in <dir>/launch.out. False when it could not
// start or did not end cleanly.
bool play(const std::string& dir, int half_s) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const int break_s = half_s < 300 ? std::max(10, half_s / 6) : 300;
  const std::vector<std::string> args = {std::string(TIKI_BIN_DIR) + "/tiki-launch", TIKI_MATCH_STACK,
                                         "--duration", "0", "--log_dir", dir, "--extra_args",
                                         "gc:--half_s=" + std::to_string(half_s) +
                                             " --half_time_s=" + std::to_string(break_s)};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string out = dir + "/launch.out";
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const bool spawned = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&fa);
  if (!spawned) return false;
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

double share(const nlohmann::json& summary) {
  const double b = summary["teams"]["blue"]["possession"], y = summary["teams"]["yellow"]["possession"];
  return b + y > 0 ? b / (b + y) : 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (!tiki::test::in_private_netns(argc, argv, TIKI_NETNS_RUN)) return 1;
  const int matches = argc > 1 ? std::atoi(argv[1]) : 3;
  const int half_s = argc > 2 ? std::atoi(argv[2]) : 300;
  if (matches < 1 || half_s < 1) {
    std::fprintf(stderr, "usage: match_bench [MATCHES] [HALF_SECONDS]\n");
    return 2;
  }
  const std::string logs =
      std::filesystem::weakly_canonical(std::string(TIKI_BIN_DIR) + "/../logs/match_bench").string();
  std::vector<nlohmann::json> tables;
  int never_behind = 0;
  for (int k = 1; k <= matches; ++k) {
    const std::string dir = logs + "/match-" + std::to_string(k);
    std::printf("match %d of %d (two halves of %d s): logs in %s\n", k, matches, half_s, dir.c_str());
    std::fflush(stdout);
    if (!play(dir, half_s)) std::printf("  the stack did not end cleanly (see %s/launch.out)\n", dir.c_str());
    std::ifstream in(dir + "/summary.json");
    if (!in) {
      std::printf("  no summary: the match is left out\n");
      continue;
    }
    const nlohmann::json j = nlohmann::json::parse(in);
    std::printf("%s  tiki's share of possession %.1f%%\n\n", tiki::gc::table_text(j).c_str(), 100 * share(j));
    never_behind += j["teams"]["blue"]["goals"] >= j["teams"]["yellow"]["goals"] ? 1 : 0;
    tables.push_back(j);
  }
  if (tables.empty()) return 1;
  const nlohmann::json avg = tiki::stats::average(tables);
  double possession = 0, goals = 0;
  for (const auto& t : tables) possession += share(t), goals += t["teams"]["blue"]["goals"].get<double>();
  possession /= static_cast<double>(tables.size());
  goals /= static_cast<double>(tables.size());
  std::printf("%s\n", tiki::gc::table_text(avg, 1).c_str());
  auto line = [](const char* what, double value, double paper, bool ok) {
    std::printf("  %-44s %7.2f   paper %5.2f  %s\n", what, value, paper, ok ? "ok" : "MISSED");
  };
  std::printf("tiki against the baseline, %zu matches, against the paper's RoboCup 2019 figures:\n", tables.size());
  line("possession, share of the time either had it, %", 100 * possession, 100 * kPaperPossession,
       possession >= kPaperPossession);
  line("goals a match", goals, kPaperGoals, goals >= kPaperGoals);
  std::printf("  %-44s %4d of %zu  %s\n", "matches with at least the opponent's goals", never_behind, tables.size(),
              never_behind == static_cast<int>(tables.size()) ? "ok" : "MISSED");
  return 0;
}
