// tiki-topic: watch tiki's DDS topics from a shell, as `ros2 topic` does.
//   tiki-topic list [--json]                  every topic of the table, its type, QoS, writers, readers
//   tiki-topic echo TOPIC [--count N] [--json] samples as JSON
//   tiki-topic hz TOPIC [--window S]          the rate, once a second
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/config.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/json.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/service.hpp"
#include "tiki/topic/cli.hpp"
#include "tiki/topic/rate.hpp"
#include "tiki/topic/topics.hpp"

using namespace tiki;
using nlohmann::json;

namespace {

constexpr const char* kUsage =
    "Usage:\n"
    "  tiki-topic list [--json]                   every topic of the table: type, QoS, writers, readers\n"
    "  tiki-topic echo TOPIC [--count N] [--json] print samples as JSON (pretty; one line each with --json)\n"
    "  tiki-topic hz TOPIC [--window S]           print the rate once a second\n";

struct Options {
  Config::Param<int>* domain;
  Config::Param<std::string>* dds_config;
  Config::Param<int>* count;
  Config::Param<bool>* json;
  Config::Param<double>* window;
  Config::Param<double>* timeout;
  Config::Param<double>* discovery;
};

int unknown_topic(const std::string& name) {
  std::string all;
  for (const auto& n : topic::topic_names()) all += "\n  " + n;
  std::fprintf(stderr, "tiki-topic: unknown topic '%s'; the topics are:%s\n", name.c_str(), all.c_str());
  return 2;
}

// --- list ----------------------------------------------------------------------------------------

// Live endpoints per topic name, from a builtin-topic reader (DCPSPublication / DCPSSubscription),
// leaving out our own (the builtin readers) and DDS's builtin topics.
std::map<std::string, int> endpoints(dds_entity_t reader, const dds_guid_t& self) {
  constexpr std::size_t kMax = 4096;
  std::vector<void*> buf(kMax, nullptr);
  std::vector<dds_sample_info_t> info(kMax);
  std::map<std::string, int> count;
  const dds_return_t n = dds_read_mask(reader, buf.data(), info.data(), kMax, kMax,
                                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  for (dds_return_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!info[k].valid_data) continue;
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(buf[k]);
    const std::string name = e->topic_name;
    if (std::memcmp(&e->participant_key, &self, sizeof self) == 0 || name.rfind("DCPS", 0) == 0) continue;
    count[name]++;
  }
  if (n > 0) dds_return_loan(reader, buf.data(), n);
  return count;
}

int count_alive(dds_entity_t reader) {
  constexpr std::size_t kMax = 1024;
  std::vector<void*> buf(kMax, nullptr);
  std::vector<dds_sample_info_t> info(kMax);
  const dds_return_t n = dds_read_mask(reader, buf.data(), info.data(), kMax, kMax,
                                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  int alive = 0;
  for (dds_return_t i = 0; i < n; ++i) alive += info[static_cast<std::size_t>(i)].valid_data ? 1 : 0;
  if (n > 0) dds_return_loan(reader, buf.data(), n);
  return alive;
}

int run_list(const Options& o) {
  dds::Participant p(static_cast<std::uint32_t>((*o.domain)()), (*o.dds_config)());
  const dds_entity_t pubs = dds::check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr), "builtin reader");
  const dds_entity_t subs = dds::check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr), "builtin reader");
  const dds_entity_t parts = dds::check(
      dds_create_reader(p.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr), "builtin reader");

  dds_guid_t self{};
  dds::check(dds_get_guid(p.handle(), &self), "participant guid");
  // Discovery on one host takes milliseconds; stop once the picture has been still for a while
  // after another participant showed up, else after --discovery_s.
  std::map<std::string, int> w, r;
  const double start = steady_s();
  double last_change = start;
  for (;;) {
    auto w2 = endpoints(pubs, self), r2 = endpoints(subs, self);
    const double now = steady_s();
    if (w2 != w || r2 != r) last_change = now;
    w = std::move(w2);
    r = std::move(r2);
    const bool others = count_alive(parts) > 1;  // we are one of them
    if (now - start >= (*o.discovery)()) break;
    if (others && now - start >= 0.3 && now - last_change >= 0.25) break;
    dds_sleepfor(DDS_MSECS(20));
  }

  json out = json::array();
  std::set<std::string> known;
  topic::for_each_topic([&](const auto& t) {
    known.insert(t.name);
    out.push_back({{"topic", t.name},
                   {"type", topic::type_name(t.descriptor)},
                   {"qos", topic::qos_summary(t.qos)},
                   {"writers", w[t.name]},
                   {"readers", r[t.name]}});
  });
  std::set<std::string> others;
  for (const auto* m : {&w, &r}) {
    for (const auto& [name, n] : *m) {
      if (!known.contains(name) && n > 0) others.insert(name);
    }
  }
  if ((*o.json)()) {
    for (const auto& name : others) {
      out.push_back({{"topic", name}, {"type", nullptr}, {"qos", nullptr}, {"writers", w[name]},
                     {"readers", r[name]}, {"in_table", false}});
    }
    std::puts(out.dump().c_str());
    return 0;
  }
  std::size_t wn = 5, wt = 4, wq = 3;
  for (const auto& e : out) {
    wn = std::max(wn, e["topic"].get<std::string>().size());
    wt = std::max(wt, e["type"].get<std::string>().size());
    wq = std::max(wq, e["qos"].get<std::string>().size());
  }
  std::string text = fmt::format("{:<{}}  {:<{}}  {:<{}}  {:>7}  {:>7}\n", "TOPIC", wn, "TYPE", wt,
                                 "QOS", wq, "WRITERS", "READERS");
  for (const auto& e : out) {
    text += fmt::format("{:<{}}  {:<{}}  {:<{}}  {:>7}  {:>7}\n", e["topic"].get<std::string>(), wn,
                        e["type"].get<std::string>(), wt, e["qos"].get<std::string>(), wq,
                        e["writers"].get<int>(), e["readers"].get<int>());
  }
  for (const auto& name : others) {
    text += fmt::format("not in the topic table: {} ({} writers, {} readers)\n", name, w[name], r[name]);
  }
  std::fputs(text.c_str(), stdout);
  return 0;
}

// --- echo and hz ---------------------------------------------------------------------------------

template <class T>
int run_echo(const topics::Topic<T>& t, const Options& o) {
  dds::Participant p(static_cast<std::uint32_t>((*o.domain)()), (*o.dds_config)());
  dds::Reader<T> reader(p, t);
  Loop loop(p);
  const int want = (*o.count)();
  const bool compact = (*o.json)();
  int printed = 0;
  int rc = 0;
  loop.on_data(reader, [&](std::vector<dds::Sample<T>>& samples) {
    for (auto& s : samples) {
      if (!s.valid() || (want > 0 && printed >= want)) continue;
      // Bad bytes are replaced, never fatal: the samples' strings may come off the wire.
      const auto j = to_json(*s);
      const std::string text = j.dump(compact ? -1 : 2, ' ', false, json::error_handler_t::replace);
      std::fwrite(text.data(), 1, text.size(), stdout);
      std::fputc('\n', stdout);
      std::fflush(stdout);
      if (want > 0 && ++printed >= want) loop.stop();
    }
  });
  if ((*o.timeout)() > 0) {
    loop.after((*o.timeout)(), [&] {
      if (want > 0 || printed == 0) {
        spdlog::error("{}: {} sample(s) within {} s, {} wanted", t.name, printed, (*o.timeout)(),
                      want > 0 ? want : 1);
        rc = 1;
      }
      loop.stop();
    });
  }
  loop.run();
  return rc;
}

template <class T>
int run_hz(const topics::Topic<T>& t, const Options& o) {
  dds::Participant p(static_cast<std::uint32_t>((*o.domain)()), (*o.dds_config)());
  // A volatile reader (it still matches transient-local writers) counts only live samples, not
  // the last values a state topic hands to a late joiner.
  topics::Topic<T> live = t;
  live.qos.durability = topics::Durability::Volatile;
  dds::Reader<T> reader(p, live);
  Loop loop(p);
  topic::RateWindow rate((*o.window)());
  const int reports = (*o.count)();
  int printed = 0;
  loop.on_data(reader, [&](std::vector<dds::Sample<T>>& samples) {
    const double now = steady_s();
    for (auto& s : samples) {
      if (s.valid()) rate.add(now);
    }
  });
  loop.every(1.0, [&] {
    const std::string line =
        topic::describe(t.name, rate.stats(steady_s()), (*o.window)(), reader.matched_writers());
    std::puts(line.c_str());
    std::fflush(stdout);
    if (reports > 0 && ++printed >= reports) loop.stop();
  });
  loop.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Config cfg("topic", "watches tiki's DDS topics: list, echo, hz");
  Options o{};
  o.domain = &cfg.add("domain", 0, "-", "DDS domain id of the stack to watch");
  o.dds_config = &cfg.add("dds_config", dds::default_config_path(), "path",
                          "Cyclone DDS configuration (the default stays on loopback)");
  auto& log_level = cfg.add("log_level", "warn", "-", "trace, debug, info, warn or error (on stderr)");
  // The launcher names every process of a stack (a stack may echo a topic into its log).
  cfg.add("instance", cfg.name(), "-", "instance name in a stack (the launcher's process name)");
  cfg.per_process("instance");
  o.count = &cfg.add("count", 0, "-", "echo: exit after this many samples; hz: after this many reports; 0: never");
  o.json = &cfg.add("json", false, "-", "echo: one compact JSON object per line; list: a JSON array");
  o.window = &cfg.add("window", 10.0, "s", "hz: the rate is measured over this much of the past");
  o.timeout = &cfg.add("timeout", 0.0, "s", "echo: give up (exit 1) when --count samples did not come in time; 0: wait");
  o.discovery = &cfg.add("discovery_s", 1.0, "s", "list: how long to wait for discovery at most");

  const auto cl = topic::split_command_line(argc, argv, {"json", "print_config", "print_defaults"});
  std::vector<char*> flags{argv[0]};
  std::vector<std::string> flag_text(cl.flags.begin(), cl.flags.end());
  for (auto& f : flag_text) flags.push_back(f.data());
  flags.push_back(nullptr);
  if (cl.help) {
    std::fputs(kUsage, stdout);
    std::fputs("\n", stdout);
    std::fputs(cfg.help().c_str(), stdout);
    return 0;
  }
  if (!cfg.load(static_cast<int>(flags.size()) - 1, flags.data())) {
    std::fprintf(stderr, "tiki-topic: %s\n", cfg.error().c_str());
    return 2;
  }
  if (cfg.defaults_requested()) {
    std::fputs(cfg.file_text().c_str(), stdout);
    return 0;
  }
  if (cfg.print_requested()) {
    std::fputs(cfg.dump().c_str(), stdout);
    return 0;
  }
  const std::string cmd = cl.words.empty() ? "" : cl.words[0];
  const std::size_t want_words = cmd == "list" ? 1 : 2;
  if ((cmd != "list" && cmd != "echo" && cmd != "hz") || cl.words.size() != want_words) {
    std::fprintf(stderr, "tiki-topic: %s\n%s", cmd.empty() ? "no command" : ("cannot read '" + cmd + "...'").c_str(),
                 kUsage);
    return 2;
  }
  if ((*o.count)() < 0 || (*o.window)() <= 0 || (*o.timeout)() < 0 || (*o.discovery)() < 0) {
    std::fprintf(stderr, "tiki-topic: --count, --timeout and --discovery_s must be >= 0, --window > 0\n");
    return 2;
  }
  setup_logging("topic", log_level());
  install_shutdown_signals();
  try {
    if (cmd == "list") return run_list(o);
    int rc = 0;
    const bool found = topic::with_topic(cl.words[1], [&](const auto& t) {
      rc = cmd == "echo" ? run_echo(t, o) : run_hz(t, o);
    });
    return found ? rc : unknown_topic(cl.words[1]);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
