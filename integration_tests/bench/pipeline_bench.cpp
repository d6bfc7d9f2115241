// pipeline_bench: how long a camera frame takes to become a radio packet, through the whole stack
// (tiki-vision, -worldmodel, -decision, -skills, -radio, and -passsearch when asked), in a private
// network namespace. It sends SSL-Vision packets at 60 Hz (one camera, six robots a team moving on
// small circles, the capture time stamped as the packet leaves), listens to world/state,
// pass/map, decision/intent and control/command on DDS, and takes the radio's packets on the
// simulator's control port. Per stage: the time from the capture to the first sample (or packet)
// that answers that frame, matched by the frame ids the stages stamp; a radio packet answers the
// frame whose command for robot 0 it carries (every frame's command differs, as robot 0 turns).
//
// Four runs: the radio sending as soon as a frame's command set is complete, without and with the
// pass search; the same stack with the radio on a fixed 100 Hz timer, as the reference; and the
// first run with DDS Security, each process with its venue host's identity (make-certs.sh), for
// what authentication, access control and encryption cost.
//   build/bin/pipeline_bench [SECONDS_PER_RUN]   (default 10)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ssl_simulation_robot_control.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "netns.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/proto/bytes.hpp"

using namespace tiki;

namespace {

constexpr double kFrameHz = 60.0;
constexpr int kRobots = 6;  // a team
constexpr std::uint16_t kRadioPort = 10391;

// A stack process, its output in a log file; killed and reaped at the end of the run.
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& log) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    int st = 0;
    for (int i = 0; i < 200 && waitpid(pid_, &st, WNOHANG) == 0; ++i) usleep(10000);
    if (waitpid(pid_, &st, WNOHANG) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, &st, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
};

struct Frame {
  double t_capture = 0;  // s, wall clock, as stamped in the packet
  double world = -1, map = -1, intent = -1, command = -1, radio = -1;  // s after t_capture
  int commands = 0;
  bool has_cmd0 = false;
  float cmd0[3] = {0, 0, 0};  // robot 0's command (forward, left, angular) as a packet holds it
};

struct Packet {
  double t = 0;
  float cmd0[3] = {0, 0, 0};
};

struct Run {
  std::string name;
  bool search = false;
  std::string send_on = "set";
  // DDS Security's certificates (deploy/security/make-certs.sh's folder): every process with its
  // venue host's identity; empty: none.
  std::string security;
};

// The scene at time t: robots on circles of 0.3 m, turning; the ball rolling slowly.
ssl::SSL_WrapperPacket vision_packet(std::uint32_t number, double t) {
  ssl::SSL_WrapperPacket p;
  auto* d = p.mutable_detection();
  d->set_frame_number(number);
  d->set_t_capture(t);
  d->set_t_sent(t);
  d->set_camera_id(0);
  const double bx = 500 * std::cos(0.3 * t), by = 200;
  auto* b = d->add_balls();
  b->set_confidence(1.0F);
  b->set_x(static_cast<float>(bx));
  b->set_y(static_cast<float>(by));
  b->set_pixel_x(0);
  b->set_pixel_y(0);
  for (int team = 0; team < 2; ++team) {
    for (int id = 0; id < kRobots; ++id) {
      auto* r = team == 0 ? d->add_robots_blue() : d->add_robots_yellow();
      const double a = 2.0 * t + id + 3 * team;
      const double x = (team == 0 ? -1 : 1) * (800.0 + 600.0 * id) + 300 * std::cos(a);
      const double y = (id % 3 - 1) * 1500.0 + 300 * std::sin(a);
      r->set_confidence(1.0F);
      r->set_robot_id(static_cast<std::uint32_t>(id));
      r->set_x(static_cast<float>(x));
      r->set_y(static_cast<float>(y));
      r->set_orientation(static_cast<float>(std::atan2(by - y, bx - x) + 0.3 * std::sin(3 * a)));
      r->set_pixel_x(0);
      r->set_pixel_y(0);
    }
  }
  return p;
}

struct Stats {
  double p50 = 0, p99 = 0, worst = 0;
  std::size_t n = 0;
};

Stats stats(std::vector<double> v) {
  Stats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))]; };
  s.p50 = at(0.5) * 1e3;
  s.p99 = at(0.99) * 1e3;
  s.worst = v.back() * 1e3;
  return s;
}

std::map<std::string, Stats> run(const Run& r, double seconds, int domain, const std::string& logs) {
  const std::string bin = TIKI_BIN_DIR, dom = "--domain=" + std::to_string(domain);
  std::vector<std::unique_ptr<Child>> stack;
  const std::string plain = dds::default_config_path();
  auto config = [&](const std::string& host) {
    return r.security.empty() ? plain : plain + "," + r.security + "/" + host + ".xml";
  };
  const std::map<std::string, std::string> host_of = {{"vision", "vision"},   {"worldmodel", "vision"},
                                                      {"passsearch", "gpu"},  {"decision", "ai"},
                                                      {"skills", "ai"},       {"radio", "ai"}};
  auto start = [&](const std::string& name, std::vector<std::string> args) {
    args.insert(args.begin(), bin + "/tiki-" + name);
    args.push_back(dom);
    args.push_back("--dds_config=" + config(host_of.at(name)));
    stack.push_back(std::make_unique<Child>(args, logs + "/" + r.name + "-" + name + ".log"));
    if (!stack.back()->started()) std::fprintf(stderr, "pipeline_bench: cannot start tiki-%s\n", name.c_str());
  };
  start("vision", {});
  start("worldmodel", {"--our_color=blue"});
  if (r.search) start("passsearch", {"--threads=1", "--directions=64", "--speeds=16"});
  start("decision", {"--play_without_referee=true"});
  start("skills", {});
  start("radio", {"--backend=sim", "--our_color=blue", "--sim_blue_port=" + std::to_string(kRadioPort),
                  "--send_on=" + r.send_on, "--response_timeout_s=0"});

  dds::Participant part(static_cast<std::uint32_t>(domain), config("ai"));
  dds::Reader<tiki_msg_WorldState> world(part, topics::world_state);
  dds::Reader<tiki_msg_PassMap> maps(part, topics::pass_map);
  dds::Reader<tiki_msg_RobotIntent> intents(part, topics::decision_intent);
  dds::Reader<tiki_msg_RobotCommand> commands(part, topics::control_command);
  auto radio_in = UdpSocket::bound("127.0.0.1", kRadioPort);
  auto vision_out = UdpSocket::multicast_sender("lo");
  const Endpoint vision_group{"224.5.23.2", 10020};

  std::vector<Frame> frames;
  std::map<std::uint64_t, std::size_t> by_world_frame;
  std::vector<Packet> packets;
  bool measuring = false;
  auto frame_of = [&](std::uint64_t world_frame) -> Frame* {
    auto it = by_world_frame.find(world_frame);
    return it == by_world_frame.end() ? nullptr : &frames[it->second];
  };
  Loop loop(part);
  loop.on_data(world, [&](std::vector<dds::Sample<tiki_msg_WorldState>>& samples) {
    const double now = now_s();
    for (auto& w : samples) {
      if (!w.valid() || frames.empty()) continue;
      // The frame it answers: the one captured nearest its capture time (frames are 16.7 ms apart).
      std::size_t best = frames.size() - 1;
      for (std::size_t k = frames.size() > 8 ? frames.size() - 8 : 0; k < frames.size(); ++k) {
        if (std::abs(frames[k].t_capture - w->t_capture) < std::abs(frames[best].t_capture - w->t_capture)) best = k;
      }
      if (std::abs(frames[best].t_capture - w->t_capture) > 0.005 || frames[best].world >= 0) continue;
      frames[best].world = now - frames[best].t_capture;
      by_world_frame[w->frame_id] = best;
    }
  });
  loop.on_data(maps, [&](std::vector<dds::Sample<tiki_msg_PassMap>>& samples) {
    for (auto& m : samples) {
      Frame* f = m.valid() ? frame_of(m->frame_id) : nullptr;
      if (f != nullptr && f->map < 0) f->map = now_s() - f->t_capture;
    }
  });
  loop.on_data(intents, [&](std::vector<dds::Sample<tiki_msg_RobotIntent>>& samples) {
    for (auto& i : samples) {
      Frame* f = i.valid() ? frame_of(i->frame_id) : nullptr;
      if (f != nullptr && f->intent < 0) f->intent = now_s() - f->t_capture;
    }
  });
  loop.on_data(commands, [&](std::vector<dds::Sample<tiki_msg_RobotCommand>>& samples) {
    for (auto& c : samples) {
      Frame* f = c.valid() ? frame_of(c->frame_id) : nullptr;
      if (f == nullptr) continue;
      if (++f->commands == c->set_size) f->command = now_s() - f->t_capture;  // the whole set
      if (c->robot_id == 0) {
        f->has_cmd0 = true;
        f->cmd0[0] = static_cast<float>(c->vel_forward);
        f->cmd0[1] = static_cast<float>(c->vel_left);
        f->cmd0[2] = static_cast<float>(c->vel_angular);
      }
    }
  });
  loop.on_datagram(radio_in.fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in&) {
    const double now = now_s();
    ssl::RobotControl rc;
    if (!measuring || !rc.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) return;
    for (const auto& c : rc.robot_commands()) {
      if (c.id() != 0) continue;
      const auto& v = c.move_command().local_velocity();
      packets.push_back({now, {v.forward(), v.left(), v.angular()}});
    }
  });
  std::uint32_t number = 0;
  const double t_begin = now_s(), warmup = 3.0;
  loop.every(1.0 / kFrameHz, [&] {
    const double t = now_s();
    if (t - t_begin > warmup + seconds) loop.stop();
    if (!measuring && t - t_begin > warmup) {
      measuring = true;  // the stack has discovered itself and settled: measure from here
      frames.clear();
      by_world_frame.clear();
    }
    frames.push_back({});
    frames.back().t_capture = t;
    vision_out.send_to(proto::to_bytes(vision_packet(number++, t)), vision_group);
  });
  loop.run();

  // A packet answers the newest frame captured before it whose robot-0 command it carries.
  for (const auto& pk : packets) {
    for (std::size_t k = frames.size(); k-- > 0;) {
      Frame& f = frames[k];
      if (f.t_capture > pk.t || !f.has_cmd0) continue;
      if (std::equal(f.cmd0, f.cmd0 + 3, pk.cmd0)) {
        if (f.radio < 0) f.radio = pk.t - f.t_capture;
        break;
      }
    }
  }
  std::map<std::string, std::vector<double>> by_stage;
  std::size_t unanswered = 0;
  for (const auto& f : frames) {
    if (f.world < 0) continue;  // the last frames, or one the world model merged
    for (const auto& [name, v] : {std::pair{"world/state", f.world}, std::pair{"pass/map", f.map},
                                  std::pair{"decision/intent", f.intent},
                                  std::pair{"control/command", f.command}, std::pair{"radio packet", f.radio}}) {
      if (v >= 0) by_stage[name].push_back(v);
    }
    if (f.radio < 0) ++unanswered;
  }
  std::map<std::string, Stats> out;
  for (auto& [name, v] : by_stage) out[name] = stats(v);
  std::printf("%-44s frames %zu, with a world state %zu, without a matching radio packet %zu\n",
              r.name.c_str(), frames.size(), by_stage["world/state"].size(), unanswered);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (!test::in_private_netns(argc, argv, TIKI_NETNS_RUN)) return 1;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const std::string logs = std::string(TIKI_BIN_DIR) + "/../logs/pipeline_bench";
  std::filesystem::create_directories(logs);
  const std::string security = logs + "/security";
  if (std::system((std::string(TIKI_DEPLOY_DIR) + "/security/make-certs.sh " + security + " >/dev/null").c_str()) != 0) {
    std::fprintf(stderr, "pipeline_bench: cannot make the DDS Security certificates\n");
    return 1;
  }
  const std::vector<Run> runs = {{"reacting, without the pass search", false, "set", ""},
                                 {"reacting, with the pass search", true, "set", ""},
                                 {"reference: radio on a fixed 100 Hz timer", false, "tick", ""},
                                 {"reacting, with DDS Security", false, "set", security}};
  std::vector<std::map<std::string, Stats>> results;
  int domain = 60;
  for (const auto& r : runs) results.push_back(run(r, seconds, domain++, logs));
  std::printf("\nlatency from the camera's capture, ms (p50 / p99 / worst), %.0f s a run at %.0f Hz\n",
              seconds, kFrameHz);
  std::printf("%-18s", "stage");
  for (const auto& r : runs) std::printf(" | %-28.28s", r.name.c_str());
  std::printf("\n");
  for (const char* stage : {"world/state", "pass/map", "decision/intent", "control/command", "radio packet"}) {
    std::printf("%-18s", stage);
    for (auto& res : results) {
      const auto it = res.find(stage);
      if (it == res.end()) std::printf(" | %-28s", "-");
      else std::printf(" | %6.2f / %6.2f / %6.2f      ", it->second.p50, it->second.p99, it->second.worst);
    }
    std::printf("\n");
  }
  const auto& reactive = results[0]["radio packet"];
  const auto& reference = results[2]["radio packet"];
  std::printf("\ncapture to radio packet without the search: p99 %.2f ms (target 5 ms: %s); the fixed-rate "
              "reference %.2f ms, %.1f times as long\n", reactive.p99, reactive.p99 <= 5.0 ? "met" : "NOT met",
              reference.p99, reactive.p99 > 0 ? reference.p99 / reactive.p99 : 0.0);
  const auto& secured = results[3]["radio packet"];
  std::printf("DDS Security (authenticated, access-controlled, encrypted) costs %+.2f ms at p50, %+.2f ms at "
              "p99 (p99 %.2f ms)\n", secured.p50 - reactive.p50, secured.p99 - reactive.p99, secured.p99);
  std::printf("process logs: %s\n", logs.c_str());
  return reactive.n > 0 ? 0 : 1;
}
