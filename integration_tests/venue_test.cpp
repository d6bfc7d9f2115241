// The venue layout on three hosts, each its own network namespace joined to the others by a veth
// pair on a bridge (the venue's switch, in the test's own private namespace), with the stack files
// and the Cyclone DDS configuration a team takes there (deploy/stacks/venue-*.yaml,
// deploy/cyclonedds/venue.xml: unicast discovery between the hosts' addresses, no multicast). A
// fourth host stands in for the field: tiki-sim, tiki-gc and the baseline's team.
// What a coach checks: the team plays (the deciders decide on both shards' pass maps, our robots
// kick); one shard killed, the deciders go on with the other half and the shard rejoins; the GPU
// host's link cut, the deciders go on without pass maps and take them up again when it returns.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/clock.hpp"

using namespace tiki;
using nlohmann::json;

namespace {

const std::string kBin = TIKI_BIN_DIR;
const std::string kStacks = std::string(TIKI_DEPLOY_DIR) + "/stacks";
const std::string kVenueDds = std::string(TIKI_DEPLOY_DIR) + "/cyclonedds/venue.xml";

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// The venue's network: a bridge here, and one namespace per host with its port venue0 on it.
struct Venue {
  struct Host {
    std::string name, ns, address;
  };
  std::vector<Host> hosts;
  const std::string tag = std::to_string(getpid());

  Venue() {
    ok_ = sh("ip link add vbr" + tag + " type bridge mcast_snooping 0 && ip link set vbr" + tag + " up") == 0;
    for (const auto& [name, address] : std::vector<std::pair<std::string, std::string>>{
             {"field", "10.77.0.10"}, {"vision", "10.77.0.1"}, {"gpu", "10.77.0.2"}, {"ai", "10.77.0.3"}}) {
      Host h{name, "tiki" + tag + "-" + name, address};
      const std::string port = port_of(h);
      ok_ = ok_ && sh("ip netns add " + h.ns) == 0 &&
            sh("ip link add " + port + " type veth peer name venue0 netns " + h.ns) == 0 &&
            sh("ip link set " + port + " master vbr" + tag + " up") == 0 &&
            sh(in(h, "ip link set lo up") + " && " + in(h, "ip addr add " + address + "/24 dev venue0") +
               " && " + in(h, "ip link set venue0 up") + " && " +
               in(h, "ip route add 224.0.0.0/4 dev venue0")) == 0;
      hosts.push_back(h);
    }
  }
  ~Venue() {
    for (const auto& h : hosts) sh("ip netns del " + h.ns + " 2>/dev/null");
    sh("ip link del vbr" + tag + " 2>/dev/null");
  }
  bool ok() const { return ok_; }
  const Host& host(const std::string& name) const {
    for (const auto& h : hosts) {
      if (h.name == name) return h;
    }
    throw std::out_of_range(name);
  }
  // The host's port on the switch: down, its link is cut.
  std::string port_of(const Host& h) const { return "v" + tag + h.name.substr(0, 3); }
  static std::string in(const Host& h, const std::string& cmd) { return "ip netns exec " + h.ns + " " + cmd; }
  // A program run on a host.
  static test::Proc run(const Host& h, std::vector<std::string> args) {
    args.insert(args.begin(), {"/usr/sbin/ip", "netns", "exec", h.ns});
    return test::Proc(std::move(args), true);
  }

 private:
  bool ok_ = false;
};

// One JSON sample a line from tiki-topic echo; reads until want(sample) holds or timeout_s passed.
bool read_until(test::Proc& echo, double timeout_s, const std::function<bool(const json&)>& want) {
  const double end = now_s() + timeout_s;
  while (now_s() < end) {
    const auto line = echo.next_line(end - now_s());
    if (!line) return false;
    const auto j = json::parse(*line, nullptr, false);
    if (!j.is_discarded() && want(j)) return true;
  }
  return false;
}

}  // namespace

TEST(Venue, ThreeHostsPlayAShardDiesAndRejoinsTheGpuLinkIsCutAndComesBack) {
  Venue v;
  ASSERT_TRUE(v.ok()) << "could not make the venue's network";
  test::TempDir dir;
  auto launch = [&](const std::string& host, const std::string& stack, const std::string& extra) {
    std::vector<std::string> args = {kBin + "/tiki-launch", kStacks + "/" + stack, "--duration", "0",
                                     "--log_dir", dir.path + "/" + host, "--table_period_s", "60"};
    if (!extra.empty()) args.insert(args.end(), {"--extra_args", extra});
    return Venue::run(v.host(host), args);
  };
  // On this machine's CPUs the shards search the match stack's lighter grid; the radio drives the
  // simulated field instead of the dongle.
  const std::string light = "--backend=cpu --threads=1 --directions=64 --speeds=16 --run_step=0.2";
  auto field = launch("field", "venue-field-sim.yaml", "gc:--half_s=600");
  auto vision = launch("vision", "venue-vision.yaml", "");
  auto gpu = launch("gpu", "venue-gpu.yaml", "passsearch-0:" + light + ";passsearch-1:" + light);
  auto ai = launch("ai", "venue-ai.yaml",
                   "radio:--backend=sim --sim_address=10.77.0.10 --bind_address=10.77.0.3");
  // What the coach watches on the AI laptop: the deciders' account of every decision.
  auto debug = Venue::run(v.host("ai"), {kBin + "/tiki-topic", "echo", "decision/debug", "--json",
                                         "--dds_config=" + kVenueDds});
  // The primary's decisions (the standby decides too, and says so under its own name).
  const auto shards = [](const json& d) {
    return d["decider"] == "decision" && d["pass_map_fresh"].get<bool>() ? d["pass_shards"].get<int>() : 0;
  };

  // The team plays: decisions on both shards' maps, our robots kick (the field's ground truth).
  ASSERT_TRUE(read_until(debug, 90, [&](const json& d) { return shards(d) == 2 && d["pass_shard_count"] == 2; }))
      << "no decision on both shards' pass maps: " << debug.output() << field.output() << ai.output();
  auto truth = Venue::run(v.host("field"), {kBin + "/tiki-topic", "echo", "sim/truth", "--json"});
  ASSERT_TRUE(read_until(truth, 60, [](const json& t) { return t["kicks"].get<int>() > 0 && t["last_kick_team"] == "blue"; }))
      << "blue never kicked";
  truth.signal(SIGTERM);

  // One shard killed: the deciders go on with the other's half; restarted, it rejoins.
  const double killed = now_s();
  // (The pattern's brackets keep pkill from matching the shell that runs it.)
  ASSERT_EQ(sh(Venue::in(v.host("gpu"), "pkill -KILL -f -- '--instance=passsearch-[1]'")), 0);
  ASSERT_TRUE(read_until(debug, 5, [&](const json& d) { return d["t_decided"].get<double>() > killed && shards(d) == 1; }))
      << "no decision on the other shard's half alone";
  double t = 0;
  ASSERT_TRUE(read_until(debug, 10, [&](const json& d) {
    t = d["t_decided"].get<double>();
    return t > killed && shards(d) == 2;
  })) << "the shard did not rejoin";
  RecordProperty("shard_rejoined_ms", static_cast<int>((t - killed) * 1000));
  std::printf("a shard killed: both shards again after %.2f s\n", t - killed);

  // The GPU host's link cut: the deciders go on, without pass maps; back, they take them up again.
  const double cut = now_s();
  ASSERT_EQ(sh("ip link set " + v.port_of(v.host("gpu")) + " down"), 0);
  ASSERT_TRUE(read_until(debug, 5, [&](const json& d) {
    t = d["t_decided"].get<double>();
    return t > cut && d["decider"] == "decision" && !d["pass_map_fresh"].get<bool>();
  })) << "no decision without the pass map";
  const double without = t - cut;
  RecordProperty("without_pass_map_after_cut_ms", static_cast<int>(without * 1000));
  // The primary keeps deciding at the world's rate meanwhile (100 Hz): 1.5 s of decisions.
  int decided = 0;
  read_until(debug, 4, [&](const json& d) {
    return d["decider"] == "decision" && d["t_decided"].get<double>() > cut + 1 && ++decided >= 150;
  });
  EXPECT_GE(decided, 150) << "the deciders stalled without the GPU host";
  const double restored = now_s();
  ASSERT_EQ(sh("ip link set " + v.port_of(v.host("gpu")) + " up"), 0);
  ASSERT_TRUE(read_until(debug, 30, [&](const json& d) {
    t = d["t_decided"].get<double>();
    return t > restored && shards(d) == 2;
  })) << "the pass maps did not come back with the link";
  RecordProperty("pass_map_back_after_link_ms", static_cast<int>((t - restored) * 1000));
  std::printf("link cut: without the pass map after %.0f ms; link back: both shards after %.2f s\n",
              without * 1000, t - restored);

  debug.signal(SIGTERM);
  for (auto* l : {&ai, &gpu, &vision, &field}) {
    l->signal(SIGTERM);
    const auto st = l->wait_exit(30);
    EXPECT_TRUE(st.has_value());
  }
}
