// tiki-stats LOG...: the paper's Table 1 (possession, goals by regular play, free kick and penalty,
// shots, passes tried and completed) for each league log and, for several, on average; --json
// prints {"matches": [...], "average": {...}} instead of the tables.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <string>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/gc/match_stats.hpp"
#include "tiki/record/log_file.hpp"
#include "tiki/stats/log_table.hpp"

namespace {

constexpr char kUsage[] =
    "usage: tiki-stats LOG... [--json] [--physics=FILE]\n"
    "  the paper's Table 1 from league logs (tiki-record's, the league's): per match and on average\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> logs;
  bool json = false;
  std::string physics_path = tiki::default_physics_path();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a.rfind("--physics=", 0) == 0) physics_path = a.substr(10);
    else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a.rfind("--", 0) == 0) {
      std::fprintf(stderr, "tiki-stats: unknown option %s\n%s", a.c_str(), kUsage);
      return 2;
    } else {
      logs.push_back(a);
    }
  }
  if (logs.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  try {
    const tiki::Physics physics = tiki::load_physics(physics_path);
    std::vector<nlohmann::json> tables;
    for (const auto& path : logs) {
      tiki::BadInput bad("stats");
      tiki::stats::LogTable table(physics, bad);
      tiki::record::LogReader reader(path);
      while (auto m = reader.next()) table.add(*m);
      nlohmann::json j = table.summary();
      j["log"]["path"] = path;
      j["log"]["damaged"] = reader.damaged();
      j["log"]["dropped"] = bad.total();
      if (reader.damaged()) spdlog::warn("{}: damaged from byte {} on; the table counts what came before", path, reader.offset());
      if (!json) std::printf("%s\n%s\n", path.c_str(), tiki::gc::table_text(j).c_str());
      tables.push_back(std::move(j));
    }
    const nlohmann::json avg = tiki::stats::average(tables);
    if (json) {
      std::printf("%s\n", nlohmann::json{{"matches", tables}, {"average", avg}}.dump(2).c_str());
    } else if (tables.size() > 1) {
      std::printf("%s\n", tiki::gc::table_text(avg, 1).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tiki-stats: %s\n", e.what());
    return 1;
  }
  return 0;
}
