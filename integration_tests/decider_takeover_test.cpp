// Deciders are swappable while the stack runs, in a private network namespace: tiki-decision owns
// the robots' intents; tiki-decision-baseline started with a higher ownership strength takes them
// over within 100 ms of its first decision; stopped, the first one has them back. A standby takes
// over within 100 ms when the primary is killed (kill -9: it says nothing), twenty times over. The
// world states come from the test (a built scene at 100 Hz), so nothing but the deciders runs.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"

using namespace tiki;

namespace {

constexpr int kDomain = 7;

test::Proc decider(const std::string& program, const std::string& instance, int strength) {
  return test::Proc({std::string(TIKI_BIN_DIR) + "/" + program, "--domain=" + std::to_string(kDomain),
                     "--instance=" + instance, "--strength=" + std::to_string(strength),
                     "--play_without_referee=true"},
                    true);
}

void fill_scene(tiki_msg_WorldState& w) {
  w.our_color = tiki_msg_TEAM_BLUE;
  w.ball.pos = {1.0, 0.5};
  w.ball.visible = true;
  for (int id = 0; id < 3; ++id) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {-3.0 + id, -1.0 + id};
    r.visible = true;
    r.confidence = 1;
    push(w.ours, r);
  }
  tiki_msg_RobotState t{};
  t.id = 0;
  t.pos = {4.0, 0.0};
  t.visible = true;
  t.confidence = 1;
  push(w.theirs, t);
}

// The test's side of the stack: world states at 100 Hz, and when each decider's intents arrived.
struct Bench {
  dds::Participant p{kDomain};
  dds::Writer<tiki_msg_WorldState> world{p, topics::world_state};
  dds::Reader<tiki_msg_RobotIntent> intents{p, topics::decision_intent};
  dds::Reader<tiki_msg_DecisionDebug> debug{p, topics::decision_debug};
  Loop loop{p};
  dds::Sample<tiki_msg_WorldState> w{topics::world_state.descriptor};
  std::map<std::string, double> first_intent, last_intent;  // by decider: when they arrived (host s)
  std::map<std::string, double> first_decided;              // by decider: its first decision (host s)
  std::map<std::string, std::vector<double>> arrivals;      // by decider: every intent's arrival

  Bench() {
    fill_scene(*w);
    loop.every(0.01, [this] {
      ++w->frame_id;
      w->t_capture = w->t_state = now_s();
      world.write(*w);
    });
    loop.on_data(intents, [this](std::vector<dds::Sample<tiki_msg_RobotIntent>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        const std::string who = str(s->decider);
        first_intent.emplace(who, now_s());
        last_intent[who] = now_s();
        arrivals[who].push_back(now_s());
      }
    });
    loop.on_data(debug, [this](std::vector<dds::Sample<tiki_msg_DecisionDebug>>& samples) {
      for (auto& s : samples) {
        if (s.valid()) first_decided.emplace(str(s->decider), s->t_decided);
      }
    });
  }
  // The first of a decider's intents that arrived after t, if any.
  std::optional<double> first_after(const std::string& who, double t) const {
    const auto it = arrivals.find(who);
    if (it == arrivals.end()) return std::nullopt;
    const auto a = std::upper_bound(it->second.begin(), it->second.end(), t);
    if (a == it->second.end()) return std::nullopt;
    return *a;
  }
};

}  // namespace

TEST(DeciderTakeover, AStrongerDeciderTakesOverWithin100msAndGivesBackWhenStopped) {
  Bench b;
  auto& loop = b.loop;
  auto& first_intent = b.first_intent;
  auto& last_intent = b.last_intent;
  auto& first_decided = b.first_decided;

  auto primary = decider("tiki-decision", "primary", 10);
  ASSERT_TRUE(loop.run_until([&] { return first_intent.count("primary") != 0; }, 20)) << primary.output();

  auto stronger = decider("tiki-decision-baseline", "stronger", 20);
  ASSERT_TRUE(loop.run_until(
      [&] { return first_intent.count("stronger") != 0 && first_decided.count("stronger") != 0; }, 20))
      << stronger.output();
  const double takeover = first_intent["stronger"] - first_decided["stronger"];
  RecordProperty("takeover_ms", static_cast<int>(takeover * 1000));
  EXPECT_LT(takeover, 0.1) << "its first decision, then its first intent to arrive";
  // From then on the robots are the stronger decider's: the primary's intents no longer arrive
  // (but for a frame should a stall of the stronger one outlast the lease).
  const double owned_at = now_s();
  loop.run_until([] { return false; }, 0.5);
  const auto since = [&](const std::string& who) {
    const auto& a = b.arrivals[who];
    return a.end() - std::upper_bound(a.begin(), a.end(), owned_at);
  };
  EXPECT_LE(since("primary"), 3) << "the primary's intents still arrived";
  EXPECT_GE(since("stronger"), 3 * 40) << "three robots at 100 Hz for 0.5 s";

  // Stopped (SIGTERM: it leaves cleanly), the primary has the robots back at once.
  stronger.signal(SIGTERM);
  ASSERT_TRUE(stronger.wait_exit(10).has_value());
  const double stopped_at = now_s();
  ASSERT_TRUE(loop.run_until([&] { return last_intent["primary"] > stopped_at; }, 5));
  const double back = last_intent["primary"] - stopped_at;
  RecordProperty("give_back_ms", static_cast<int>(back * 1000));
  EXPECT_LT(back, 0.1);
  primary.signal(SIGTERM);
  EXPECT_TRUE(primary.wait_exit(10).has_value());
}

TEST(DeciderFailover, AStandbyTakesOverWithin100msOfAKill9TwentyTimes) {
  Bench b;
  auto standby = decider("tiki-decision", "standby", 5);
  ASSERT_TRUE(b.loop.run_until([&] { return b.first_intent.count("standby") != 0; }, 20)) << standby.output();
  std::vector<double> failover;
  for (int k = 0; k < 20; ++k) {
    auto primary = decider("tiki-decision", "primary", 10);
    // The primary owns the robots once its intents arrive and the standby's have not for 0.1 s. (A
    // stall of either side longer than the lease hands the robots to the standby for a frame; the
    // primary has them back with its next intent, so ownership is judged on the newest arrivals.)
    const double started = now_s();
    ASSERT_TRUE(b.loop.run_until(
        [&] {
          const double t = now_s();
          return b.first_after("primary", started) && t - b.last_intent["primary"] < 0.05 &&
                 t - b.last_intent["standby"] > 0.1;
        },
        20))
        << "try " << k << ": the primary's newest intent " << now_s() - b.last_intent["primary"]
        << " s ago, the standby's " << now_s() - b.last_intent["standby"] << " s ago";
    const double killed = now_s();
    primary.signal(SIGKILL);
    ASSERT_TRUE(b.loop.run_until([&] { return b.first_after("standby", killed).has_value(); }, 5));
    failover.push_back(*b.first_after("standby", killed) - killed);
    ASSERT_TRUE(primary.wait_exit(5).has_value());
  }
  std::sort(failover.begin(), failover.end());
  const double p50 = failover[failover.size() / 2], worst = failover.back();
  std::printf("failover after kill -9, %zu tries: p50 %.1f ms, worst %.1f ms\n", failover.size(), p50 * 1000,
              worst * 1000);
  RecordProperty("failover_p50_ms", static_cast<int>(p50 * 1000));
  RecordProperty("failover_worst_ms", static_cast<int>(worst * 1000));
  EXPECT_LT(worst, 0.1);
  standby.signal(SIGTERM);
  EXPECT_TRUE(standby.wait_exit(10).has_value());
}
