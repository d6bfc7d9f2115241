// A venue network's garbage, in a private network namespace: while tiki-sim sends vision, this
// test stands in for the game controller and drives blue robot 1 on a circle through the
// simulator's robot port, another socket floods the vision and referee groups and the simulator's
// ports with random bytes and truncated and bit-flipped real packets, 10,000 a second for 10 s, and
// a second sender replays another simulator's real packets (grSim's, as a Division B field). What a
// user checks: one field for the whole run, no frame from the second sender, frames from tiki-sim
// throughout, the referee on its game controller, the robot still driving as told, every process
// alive, the drops counted, a few log lines a second at most.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>

#include <fstream>
#include <iterator>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <set>

#include "proc.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"

using namespace tiki;
using Bytes = std::vector<std::uint8_t>;

namespace {

constexpr double kFloodS = 10.0;
constexpr int kPerMs = 10;  // flood datagrams per millisecond: 10,000 a second
const Endpoint kVisionSim{"224.5.23.2", 10020}, kVisionReal{"224.5.23.2", 10006},
    kReferee{"224.5.23.1", 10003};
// tiki-sim's simulation-protocol ports: its control, blue's and yellow's robots.
const Endpoint kSimControl{"127.0.0.1", 10300}, kSimBlue{"127.0.0.1", 10301}, kSimYellow{"127.0.0.1", 10302};
constexpr double kDriveSpeed = 0.5, kDriveTurn = 1.0;  // robot 1's circle: m/s forward, rad/s

Bytes fixture(const std::string& name) {
  std::ifstream f(std::string(TIKI_PEERS_DIR) + "/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

template <class M>
Bytes bytes_of(const M& m) {
  const std::string s = m.SerializeAsString();
  return {s.begin(), s.end()};
}

std::uint16_t local_port(int fd) {
  sockaddr_in a{};
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  return ntohs(a.sin_port);
}

ssl::Referee referee_packet(const std::string& source, std::uint32_t counter) {
  ssl::Referee r;
  r.set_source_identifier(source);
  r.set_packet_timestamp(static_cast<std::uint64_t>(now_s() * 1e6));
  r.set_stage(ssl::Referee::NORMAL_FIRST_HALF);
  r.set_command(ssl::Referee::STOP);
  r.set_command_counter(counter);
  r.set_command_timestamp(1);
  for (auto* t : {r.mutable_yellow(), r.mutable_blue()}) {
    t->set_name("team");
    t->set_score(0);
    t->set_red_cards(0);
    t->set_yellow_cards(0);
    t->set_timeouts(4);
    t->set_timeout_time(300'000'000);
    t->set_goalkeeper(0);
  }
  return r;
}

// A process's log lines, read as they come so that its pipe never fills.
struct Log {
  explicit Log(std::vector<std::string> args) : proc(std::move(args), true) {}
  test::Proc proc;
  std::vector<std::pair<double, std::string>> lines;  // steady time read, text
  void drain() {
    while (auto l = proc.next_line(0)) lines.emplace_back(steady_s(), *l);
  }
  std::size_t count(double from, double to, const std::string& text = "") const {
    std::size_t n = 0;
    for (const auto& [t, l] : lines) n += t >= from && t < to && l.find(text) != std::string::npos;
    return n;
  }
};

ssl::RobotControl drive_robot1() {
  ssl::RobotControl c;
  auto* r = c.add_robot_commands();
  r->set_id(1);
  auto* v = r->mutable_move_command()->mutable_local_velocity();
  v->set_forward(static_cast<float>(kDriveSpeed));
  v->set_left(0);
  v->set_angular(static_cast<float>(kDriveTurn));
  return c;
}

}  // namespace

TEST(VisionFlood, OneSourceOneFieldAndQuietLogs) {
  const std::string bin = TIKI_BIN_DIR;
  std::map<std::string, Log> procs;
  auto start = [&](const std::string& name, std::vector<std::string> args) {
    args.insert(args.begin(), bin + "/tiki-" + name);
    procs.emplace(std::piecewise_construct, std::forward_as_tuple(name), std::forward_as_tuple(args));
  };
  start("sim", {"--robots_per_team", "3"});
  start("vision", {});
  start("referee", {});

  dds::Participant p(0);
  dds::Reader<tiki_msg_VisionFrame> frames(p, topics::vision_frame);
  dds::Reader<tiki_msg_FieldGeometry> geometry(p, topics::vision_geometry);
  dds::Reader<tiki_msg_RefereeState> referee(p, topics::game_referee);
  dds::Reader<tiki_msg_ServiceStatus> status(p, topics::system_status);
  Loop loop(p);

  auto gc = UdpSocket::multicast_sender("lo");
  auto second = UdpSocket::multicast_sender("lo");
  auto flood = UdpSocket::multicast_sender("lo");
  const std::string second_source = "127.0.0.1:" + std::to_string(local_port(second.fd()));

  std::map<std::string, std::size_t> frames_by_source;
  double last_real_frame = 0, max_real_gap = 0, flood_start = 1e18, flood_end = 1e18;
  std::optional<tiki_msg_Vec2> robot1;  // where tiki-sim's vision last saw blue 1 ...
  double robot1_path = 0;               // ... and how far it went during the flood
  loop.on_data(frames, [&](std::vector<dds::Sample<tiki_msg_VisionFrame>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      const std::string src = str(s->source);
      frames_by_source[src]++;
      if (src == second_source) continue;
      const double now = steady_s();
      for (const auto& r : view(s->robots_blue)) {
        if (r.id != 1) continue;
        if (robot1 && now > flood_start && now < flood_end) {
          robot1_path += std::hypot(r.pos.x - robot1->x, r.pos.y - robot1->y);
        }
        robot1 = r.pos;
      }
      if (now > flood_start && last_real_frame > 0) {
        max_real_gap = std::max(max_real_gap, now - last_real_frame);
      }
      last_real_frame = now;
    }
  });
  std::set<std::pair<double, double>> fields;
  std::size_t geometries = 0;
  loop.on_data(geometry, [&](std::vector<dds::Sample<tiki_msg_FieldGeometry>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      geometries++;
      fields.insert({s->field_length, s->field_width});
    }
  });
  std::set<std::string> referee_sources;
  std::size_t referee_states = 0;
  loop.on_data(referee, [&](std::vector<dds::Sample<tiki_msg_RefereeState>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      referee_states++;
      referee_sources.insert(str(s->source));
    }
  });
  struct Seen {
    bool alive = false;
    double t = 0;
    std::uint64_t errors = 0;
    std::string message;
  };
  std::map<std::string, Seen> seen;
  loop.on_data(status, [&](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
    for (auto& s : samples) {
      const std::string name = str(s->instance);
      if (s.valid()) seen[name] = {true, s->t, s->errors, str(s->message)};
      else if (s.info().instance_state != DDS_IST_ALIVE) seen[name].alive = false;
    }
  });
  loop.every(0.05, [&] {
    for (auto& [_, l] : procs) l.drain();
  });
  const std::uint32_t counter = 1;  // a game controller repeats its command
  loop.every(0.1, [&] { gc.send_to(bytes_of(referee_packet("tiki-test-gc", counter)), kReferee); });
  auto team = UdpSocket::bound("127.0.0.1", 0);  // our radio's place: robot 1 on its circle, 60 Hz
  const Bytes drive = bytes_of(drive_robot1());
  loop.every(1.0 / 60, [&] { team.send_to(drive, kSimBlue); });

  // Before the flood: frames from tiki-sim, its field, our game controller.
  ASSERT_TRUE(loop.run_until([&] {
    return !frames_by_source.empty() && !fields.empty() && referee_states > 0 &&
           seen["vision"].alive && seen["referee"].alive && seen["sim"].alive;
  }, 30)) << procs.at("vision").proc.output();
  ASSERT_EQ(frames_by_source.size(), 1u);
  const std::string real_source = frames_by_source.begin()->first;

  // What the flood is made of.
  std::vector<Bytes> vision_real;
  for (int cam = 0; cam < 4; ++cam) {
    vision_real.push_back(fixture("grsim_geometry_cam" + std::to_string(cam) + ".bin"));
  }
  std::vector<Bytes> replay;  // another simulator, set up for Division B: a field of its own
  for (const auto& b : vision_real) {
    ssl::SSL_WrapperPacket w;
    ASSERT_TRUE(w.ParseFromArray(b.data(), static_cast<int>(b.size())));
    w.mutable_geometry()->mutable_field()->set_field_length(9000);
    w.mutable_geometry()->mutable_field()->set_field_width(6000);
    replay.push_back(bytes_of(w));
  }
  const Bytes referee_real = bytes_of(referee_packet("rogue-gc", 7));
  // For the simulator's ports: real commands of their kinds. Only garbage that no longer reads as
  // one is sent there (a command that does read is input, not garbage: it would move robots).
  ssl::SimulatorCommand teleport;
  auto* tb = teleport.mutable_control()->mutable_teleport_ball();
  tb->set_x(1.0F);
  tb->set_y(1.0F);
  const Bytes sim_control_real = bytes_of(teleport), sim_robots_real = drive;
  std::mt19937 rng(20);
  auto garbage = [&](const Bytes& real) {
    Bytes b = real;
    const auto kind = rng() % 3;
    if (kind == 0) {  // random bytes
      b.resize(1 + rng() % 600);
      for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    } else if (kind == 1) {  // truncated
      b.resize(1 + rng() % b.size());
    } else {  // three bits flipped
      for (int k = 0; k < 3; ++k) b[rng() % b.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    }
    return b;
  };
  std::map<std::string, std::uint64_t> sent;  // by port
  std::map<std::string, std::uint64_t> errors_before;
  for (const auto& name : {"vision", "referee", "sim"}) errors_before[name] = seen[name].errors;
  auto sim_garbage = [&](const Endpoint& to) {
    for (;;) {
      Bytes b = garbage(to.port == kSimControl.port ? sim_control_real : sim_robots_real);
      const bool reads = to.port == kSimControl.port
                             ? ssl::SimulatorCommand().ParseFromArray(b.data(), static_cast<int>(b.size()))
                             : ssl::RobotControl().ParseFromArray(b.data(), static_cast<int>(b.size()));
      if (!reads) return b;
    }
  };

  flood_start = steady_s();
  flood_end = flood_start + kFloodS;
  double flood_sent_until = flood_start;
  loop.every(0.001, [&] {
    const double now = steady_s();
    const double until = std::min(now, flood_end);
    for (; flood_sent_until < until; flood_sent_until += 1e-3) {
      for (int i = 0; i < kPerMs; ++i) {
        const int k = static_cast<int>(rng() % 6);
        const Endpoint& to = k == 0   ? kVisionSim
                             : k == 1 ? kVisionReal
                             : k == 2 ? kReferee
                             : k == 3 ? kSimControl
                             : k == 4 ? kSimBlue
                                      : kSimYellow;
        flood.send_to(k >= 3 ? sim_garbage(to) : garbage(k == 2 ? referee_real : vision_real[rng() % 4]), to);
        sent[std::to_string(to.port)]++;
      }
    }
  });
  std::size_t replayed = 0;
  loop.every(1.0 / 240, [&] {
    if (steady_s() >= flood_end) return;
    second.send_to(replay[replayed++ % replay.size()], kVisionSim);
  });
  // The flood, then a status from each written after it (once a second), so its counts hold it all.
  const double flood_end_unix = now_s() + kFloodS;
  ASSERT_TRUE(loop.run_until([&] {
    return seen["vision"].t > flood_end_unix + 0.1 && seen["referee"].t > flood_end_unix + 0.1 &&
           seen["sim"].t > flood_end_unix + 0.1;
  }, kFloodS + 10));
  for (auto& [_, l] : procs) l.drain();

  // One field, tiki-sim's Division A, for the whole run.
  EXPECT_EQ(fields.size(), 1u);
  EXPECT_EQ(*fields.begin(), std::make_pair(12.0, 9.0));
  // No frame from the second sender; tiki-sim's throughout.
  EXPECT_GT(replayed, 100u);
  EXPECT_EQ(frames_by_source[second_source], 0u);
  EXPECT_EQ(frames_by_source.size(), 2u) << "only tiki-sim's (and the second sender's zero)";
  EXPECT_LT(max_real_gap, 0.5);
  RecordProperty("max_frame_gap_ms", static_cast<int>(max_real_gap * 1000));
  RecordProperty("frames_second_sender", static_cast<int>(frames_by_source[second_source]));
  EXPECT_EQ(referee_sources, std::set<std::string>{"tiki-test-gc"});
  // Play went on: robot 1 drove its circle all along (its path as long as told, within a third).
  RecordProperty("robot1_path_m", std::to_string(robot1_path));
  EXPECT_GT(robot1_path, 0.67 * kDriveSpeed * kFloodS);
  EXPECT_LT(robot1_path, 1.33 * kDriveSpeed * kFloodS);
  // Every process alive.
  for (auto& [name, l] : procs) {
    EXPECT_TRUE(seen[name].alive) << name;
    EXPECT_FALSE(l.proc.wait_exit(0).has_value()) << name << " exited:\n" << l.proc.output();
  }
  EXPECT_NE(seen["vision"].message.find("vision source " + real_source), std::string::npos)
      << seen["vision"].message;
  // The drops counted (a datagram may also be lost in a full socket buffer).
  const std::uint64_t vision_drops = seen["vision"].errors - errors_before["vision"];
  const std::uint64_t referee_drops = seen["referee"].errors - errors_before["referee"];
  EXPECT_GE(vision_drops, sent["10020"] / 2) << sent["10020"] << " sent";
  EXPECT_GE(referee_drops, sent["10003"] / 2) << sent["10003"] << " sent";
  RecordProperty("vision_drops", static_cast<int>(vision_drops));
  RecordProperty("vision_datagrams", static_cast<int>(sent["10020"] + replayed));
  RecordProperty("referee_drops", static_cast<int>(referee_drops));
  RecordProperty("referee_datagrams", static_cast<int>(sent["10003"]));
  const std::uint64_t sim_sent = sent["10300"] + sent["10301"] + sent["10302"];
  const std::uint64_t sim_drops = seen["sim"].errors - errors_before["sim"];
  EXPECT_GE(sim_drops, sim_sent / 2) << sim_sent << " sent";
  RecordProperty("sim_drops", static_cast<int>(sim_drops));
  RecordProperty("sim_datagrams", static_cast<int>(sim_sent));
  // A few log lines a second per process, none of them protobuf's own, no field change.
  for (auto& [name, l] : procs) {
    const double per_s = static_cast<double>(l.count(flood_start, flood_end + 0.5)) / (kFloodS + 0.5);
    EXPECT_LE(per_s, 5.0) << name << ":\n" << l.proc.output();
    EXPECT_EQ(l.count(0, 1e18, "libprotobuf"), 0u) << name;
    RecordProperty("log_lines_per_s_" + name, std::to_string(per_s));
  }
  // tiki-topic prints the field after it all.
  test::Proc topic({bin + "/tiki-topic", "echo", "vision/geometry", "--count", "1", "--timeout", "10"}, true);
  const auto topic_exit = topic.wait_exit(15);
  ASSERT_TRUE(topic_exit);
  EXPECT_TRUE(WIFEXITED(*topic_exit) && WEXITSTATUS(*topic_exit) == 0) << topic.output();
  // tiki-sim's field, published and logged once.
  EXPECT_EQ(geometries, 1u);
  EXPECT_EQ(procs.at("vision").count(0, 1e18, "geometry:"), 1u) << procs.at("vision").proc.output();
}
