// The vision clock model on real captures (grSim: its own clock at about 0.98 of ours; ER-Force:
// Unix time) and on made-up late packets, rate changes and jumps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tiki/vision/clock_sync.hpp"

using tiki::vision::ClockSync;

namespace {

struct Packet {
  double recv, t_capture, t_sent;
  int frame;
};

std::vector<Packet> capture(const std::string& name) {
  std::ifstream in(std::string(TIKI_PEERS_DIR) + "/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<Packet> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream l(line);
    Packet p{};
    int camera = 0;
    l >> p.recv >> camera >> p.frame >> p.t_capture >> p.t_sent;
    out.push_back(p);
  }
  return out;
}

struct Errors {
  double max_abs = 0, p99 = 0, median = 0;
};

// Apparent latency (receive minus the mapped capture time) minus the true one, for every packet.
template <class Truth>
Errors apparent_latency_errors(const std::vector<Packet>& packets, Truth truth) {
  ClockSync clock;
  std::vector<double> err;
  for (const Packet& p : packets) {
    clock.update(p.t_sent, p.recv);
    const double apparent = p.recv - clock.map(p.t_capture, p.t_sent, p.recv).t_capture;
    err.push_back(apparent - truth(p));
  }
  std::vector<double> a;
  for (double e : err) a.push_back(std::abs(e));
  std::sort(a.begin(), a.end());
  std::sort(err.begin(), err.end());
  return {a.back(), a[a.size() * 99 / 100], err[err.size() / 2]};
}

void report(const char* what, const Errors& e) {
  std::printf("%s: apparent latency error max %.2f ms, p99 %.2f ms, median %.2f ms\n", what,
              e.max_abs * 1e3, e.p99 * 1e3, e.median * 1e3);
}

}  // namespace

TEST(ClockSync, FollowsGrSimsSlowClockOverTheWholeCapture) {
  const auto packets = capture("grsim_vision_clock.csv");
  ASSERT_EQ(packets.size(), 14117u);
  // grSim sends a frame's cameras right after its step: the frame's first packet marks the step
  // on our clock (to within the loopback's transit), the others waited for it.
  std::map<int, double> first;
  for (const Packet& p : packets) first.emplace(p.frame, p.recv);
  const Errors e =
      apparent_latency_errors(packets, [&](const Packet& p) { return p.recv - first.at(p.frame); });
  report("grSim", e);
  // What is left is grSim's own timer: a step up to 11 ms late looks like a late packet, and a
  // smooth line fitted afterwards over the whole capture is off by as much (13.7 ms, p99 5.3 ms).
  // Before the model (an offset that only moved down), the error ramped up to 0.5 s.
  EXPECT_LT(e.max_abs, 0.016);
  EXPECT_LT(e.p99, 0.008);
  EXPECT_LT(std::abs(e.median), 0.001);
}

TEST(ClockSync, TakesErForcesUnixTimeAsItIs) {
  const auto packets = capture("erforce_vision_clock.csv");
  ASSERT_EQ(packets.size(), 2667u);
  // Unix time stamps on the receiving host's clock: the latency is what the stamps say.
  const Errors e =
      apparent_latency_errors(packets, [](const Packet& p) { return p.recv - p.t_capture; });
  report("ER-Force", e);
  EXPECT_LT(e.max_abs, 0.003);
  ClockSync clock;
  for (const Packet& p : packets) clock.update(p.t_sent, p.recv);
  EXPECT_TRUE(clock.synced_to_unix());
  EXPECT_EQ(clock.resyncs(), 0u);
}

namespace {

// A sender at 60 Hz whose clock runs at `rate` sender seconds per host second, 1 ms latency.
struct Sender {
  double rate, host = 1000.0, sender = 5.0;
  void step(ClockSync& c, double late = 0) {
    host += 1.0 / 60;
    sender += rate / 60;
    c.update(sender, host + 0.001 + late);
  }
  double apparent(const ClockSync& c, double late = 0) const {
    return host + 0.001 + late - c.map(sender, sender, host + 0.001 + late).t_capture;
  }
};

}  // namespace

TEST(ClockSync, OneLatePacketChangesNothing) {
  ClockSync c;
  Sender s{0.98};
  for (int i = 0; i < 120; ++i) s.step(c);
  const double offset = c.offset();
  s.step(c, 0.080);  // 80 ms late
  EXPECT_NEAR(s.apparent(c, 0.080), 0.081, 0.001) << "the late packet shows its lateness";
  EXPECT_NEAR(c.offset(), offset, 1e-3);
  s.step(c);
  EXPECT_NEAR(s.apparent(c), 0.001, 0.001);
  EXPECT_EQ(c.resyncs(), 0u);
  EXPECT_EQ(c.set_aside(), 1u);
}

TEST(ClockSync, FollowsARateChange) {
  ClockSync c;
  Sender s{1.02};
  for (int i = 0; i < 300; ++i) s.step(c);
  EXPECT_NEAR(c.rate(), 1 / 1.02, 1e-3);
  s.rate = 0.98;
  double worst = 0;
  for (int i = 0; i < 600; ++i) {
    s.step(c);
    worst = std::max(worst, std::abs(s.apparent(c) - 0.001));
  }
  EXPECT_NEAR(c.rate(), 1 / 0.98, 1e-3);
  EXPECT_NEAR(s.apparent(c), 0.001, 0.001);
  EXPECT_LT(worst, 0.025) << "while the window turns over";
  EXPECT_EQ(c.resyncs(), 0u);
}

TEST(ClockSync, StartsAgainWhenTheSendersClockJumps) {
  ClockSync c;
  Sender s{0.98};
  for (int i = 0; i < 120; ++i) s.step(c);
  s.sender = 0.0;  // the simulator restarted
  for (int i = 0; i < 20; ++i) {
    s.step(c);
    const double a = s.apparent(c);
    EXPECT_GE(a, 0.0);
    EXPECT_LE(a, ClockSync::kMaxLatency);
  }
  EXPECT_EQ(c.resyncs(), 1u);
  EXPECT_NEAR(s.apparent(c), 0.001, 0.001);
  // Forward as well: a sender's clock set ahead by a minute.
  s.sender += 60;
  for (int i = 0; i < 20; ++i) s.step(c);
  EXPECT_EQ(c.resyncs(), 2u);
  EXPECT_NEAR(s.apparent(c), 0.001, 0.001);
}
