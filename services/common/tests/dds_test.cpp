// The DDS layer across processes: typed samples, transient-local state for late readers, keyed
// instances, incompatible QoS, and exclusive ownership handing a robot's intent to a standby.
#include <gtest/gtest.h>
#include <signal.h>

#include <map>
#include <set>
#include <string>

#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"

using namespace tiki;
using test::Proc;

namespace {

}  // namespace

TEST(Dds, TypedSamplesCrossBetweenProcesses) {
  Proc peer({TIKI_DDS_PEER, "frames"});
  ASSERT_TRUE(peer.wait_line("ready", 10).has_value());
  dds::Participant p(0);
  dds::Reader<tiki_msg_WorldState> reader(p, topics::world_state);
  Loop loop(p);
  std::vector<std::uint64_t> ids;
  double x = 0;
  int robots = 0;
  loop.on_data(reader, [&](std::vector<dds::Sample<tiki_msg_WorldState>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      ids.push_back(s->frame_id);
      robots = static_cast<int>(view(s->ours).size());
      if (robots > 0) x = view(s->ours)[0].pos.x;
    }
  });
  ASSERT_TRUE(loop.run_until([&] { return ids.size() >= 20; }, 10));
  EXPECT_EQ(robots, 1);
  EXPECT_DOUBLE_EQ(x, 1.5);
  for (std::size_t i = 1; i < ids.size(); ++i) EXPECT_GT(ids[i], ids[i - 1]);
}

TEST(Dds, LateReaderGetsTransientLocalState) {
  Proc peer({TIKI_DDS_PEER, "geometry"});
  ASSERT_TRUE(peer.wait_line("ready", 10).has_value());
  dds::Participant p(0);
  // Created after the only sample was written.
  dds::Reader<tiki_msg_FieldGeometry> reader(p, topics::vision_geometry);
  Loop loop(p);
  std::optional<dds::Sample<tiki_msg_FieldGeometry>> got;
  loop.on_data(reader, [&](std::vector<dds::Sample<tiki_msg_FieldGeometry>>& samples) {
    for (auto& s : samples) {
      if (s.valid()) got = std::move(s);
    }
  });
  ASSERT_TRUE(loop.run_until([&] { return got.has_value(); }, 10));
  EXPECT_DOUBLE_EQ((*got)->field_length, 12.0);
  ASSERT_EQ(view((*got)->lines).size(), 1u);
  EXPECT_EQ(str(view((*got)->lines)[0].name), "TopTouchLine");
}

TEST(Dds, KeyedInstancesAreIndependent) {
  dds::Participant p(0);
  dds::Writer<tiki_msg_RobotCommand> writer(p, topics::control_command);
  dds::Reader<tiki_msg_RobotCommand> reader(p, topics::control_command);
  for (int round = 0; round < 3; ++round) {
    for (int id : {1, 2}) {
      tiki_msg_RobotCommand c{};
      c.robot_id = static_cast<std::uint8_t>(id);
      c.vel_forward = static_cast<double>(id * 10 + round);
      writer.write(c);
    }
  }
  tiki_msg_RobotCommand key{};
  key.robot_id = 1;
  // Keep last 1 per instance: robot 1 holds its newest command only, robot 2 is untouched by it.
  auto one = reader.take_instance(key);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0]->vel_forward, 12);
  key.robot_id = 2;
  auto two = reader.read_instance(key);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_DOUBLE_EQ(two[0]->vel_forward, 22);
  key.robot_id = 7;
  EXPECT_TRUE(reader.take_instance(key).empty());
}

TEST(Dds, IncompatibleQosIsReportedAndCounted) {
  dds::Participant p(0);
  const auto before = dds::dds_events().incompatible_qos.load();
  dds::Writer<tiki_msg_WorldState> writer(p, topics::world_state);  // best effort
  // A reader that insists on reliable delivery cannot match a best-effort writer.
  auto q = topics::world_state.qos;
  q.reliability = topics::Reliability::Reliable;
  dds_qos_t* qos = dds::make_qos(q, false);
  auto label = dds::make_label(topics::world_state, false);
  dds_listener_t* l = dds::make_status_listener(label.get());
  dds_entity_t rd = dds_create_reader(p.handle(), p.topic(topics::world_state.name,
                                                           topics::world_state.descriptor),
                                      qos, l);
  dds_delete_listener(l);
  dds_delete_qos(qos);
  ASSERT_GT(rd, 0);
  const double end = steady_s() + 5;
  while (dds::dds_events().incompatible_qos.load() < before + 2 && steady_s() < end) {
    dds_sleepfor(DDS_MSECS(5));
  }
  // Both sides report it: the writer (offered) and the reader (requested).
  EXPECT_GE(dds::dds_events().incompatible_qos.load(), before + 2);
  EXPECT_EQ(writer.matched_readers(), 0u);
  dds_delete(rd);
}

namespace {

// Watches decision/intent and records, per robot, which decider's intent arrived last and when.
struct IntentWatch {
  explicit IntentWatch(dds::Participant& p) : reader(p, topics::decision_intent), loop(p) {
    loop.on_data(reader, [this](std::vector<dds::Sample<tiki_msg_RobotIntent>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        last[s->robot_id] = str(s->decider);
        deciders.insert(str(s->decider));
      }
    });
  }
  bool all_from(const std::string& decider) {
    if (last.size() < 3) return false;
    for (auto& [_, d] : last) {
      if (d != decider) return false;
    }
    return true;
  }
  dds::Reader<tiki_msg_RobotIntent> reader;
  Loop loop;
  std::map<int, std::string> last;
  std::set<std::string> deciders;
};

}  // namespace

TEST(Dds, StandbyDeciderTakesOverWhenPrimaryIsKilled) {
  Proc standby({TIKI_DDS_PEER, "intent", "5", "standby"});
  Proc primary({TIKI_DDS_PEER, "intent", "10", "primary"});
  ASSERT_TRUE(standby.wait_line("ready", 10).has_value());
  ASSERT_TRUE(primary.wait_line("ready", 10).has_value());
  dds::Participant p(0);
  IntentWatch watch(p);
  ASSERT_TRUE(watch.loop.run_until([&] { return watch.all_from("primary"); }, 10));
  // While the primary lives, no sample of the weaker standby is delivered.
  watch.deciders.clear();
  watch.loop.run_until([] { return false; }, 0.3);
  EXPECT_EQ(watch.deciders, std::set<std::string>{"primary"});

  const double t_kill = steady_s();
  primary.signal(SIGKILL);
  primary.wait_exit(5);
  ASSERT_TRUE(watch.loop.run_until([&] { return watch.all_from("standby"); }, 5));
  const double takeover = steady_s() - t_kill;
  RecordProperty("takeover_ms", static_cast<int>(takeover * 1000));
  EXPECT_LT(takeover, 1.0) << "standby took " << takeover << " s";
}

TEST(Dds, StandbyDeciderTakesOverWhenPrimaryStopsWriting) {
  Proc standby({TIKI_DDS_PEER, "intent", "5", "standby"});
  Proc primary({TIKI_DDS_PEER, "intent", "10", "primary"});
  ASSERT_TRUE(standby.wait_line("ready", 10).has_value());
  ASSERT_TRUE(primary.wait_line("ready", 10).has_value());
  dds::Participant p(0);
  IntentWatch watch(p);
  ASSERT_TRUE(watch.loop.run_until([&] { return watch.all_from("primary"); }, 10));
  const double t_pause = steady_s();
  primary.signal(SIGUSR1);  // alive, but silent
  ASSERT_TRUE(watch.loop.run_until([&] { return watch.all_from("standby"); }, 5));
  EXPECT_LT(steady_s() - t_pause, 1.0);
}

TEST(Dds, OneLoopWaitsOnSeveralDomains) {
  dds::Participant a(3), b(4);
  dds::Writer<tiki_msg_ServiceStatus> wa(a, topics::system_status), wb(b, topics::system_status);
  dds::Reader<tiki_msg_ServiceStatus> ra(a, topics::system_status), rb(b, topics::system_status);
  Loop loop(a);
  std::set<std::string> seen;
  auto note = [&](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
    for (auto& s : samples) {
      if (s.valid()) seen.insert(str(s->name));
    }
  };
  loop.on_data(ra, note);
  loop.on_data(rb, note);
  tiki_msg_ServiceStatus st{};
  set_str(st.name, "on-3");
  wa.write(st);
  set_str(st.name, "on-4");
  wb.write(st);
  ASSERT_TRUE(loop.run_until([&] { return seen.size() == 2; }, 5));
  EXPECT_EQ(seen, (std::set<std::string>{"on-3", "on-4"}));
}
