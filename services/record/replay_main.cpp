// tiki-replay LOG: a league log played back onto the multicast it was heard on (vision and
// referee packets to their groups), in real time, faster (--speed=4) or stepwise (--speed=0: one
// vision frame per line read on stdin), so that a whole stack runs on a recorded game.
#include <spdlog/spdlog.h>
#include <poll.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "tiki/common/clock.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/record/groups.hpp"
#include "tiki/record/replay.hpp"

int main(int argc, char** argv) {
  using tiki::record::MessageType;
  // The log may be named first, without a flag: tiki-replay LOG [--flags].
  std::vector<std::string> args(argv, argv + argc);
  if (args.size() > 1 && args[1].rfind("--", 0) != 0) args[1] = "--file=" + args[1];
  std::vector<char*> av;
  for (auto& a : args) av.push_back(a.data());
  tiki::Config cfg("replay", "plays a league log back onto the vision and referee multicast");
  auto& file = cfg.add("file", "", "path", "the log played (the league's format)");
  auto& speed = cfg.add("speed", 1.0, "-", "times real time; 0: stepwise, one vision frame per line on stdin");
  tiki::record::Groups groups;
  tiki::record::bind_groups(cfg, groups);
  return tiki::run_service(cfg, static_cast<int>(av.size()), av.data(), [&](tiki::Service& svc) {
    tiki::record::LogReader reader(file());
    tiki::record::Replay replay(reader, std::max(0.0, speed()));
    auto socket = tiki::UdpSocket::multicast_sender(groups.interface);
    const tiki::Endpoint vision{groups.vision_group, static_cast<std::uint16_t>(groups.vision_port)};
    const tiki::Endpoint referee{groups.referee_group, static_cast<std::uint16_t>(groups.referee_port)};
    std::uint64_t sent = 0, skipped = 0;
    auto send = [&](const std::vector<tiki::record::LogMessage>& ms) {
      for (const auto& m : ms) {
        if (m.type == MessageType::Vision2014) {
          socket.send_to(m.data, vision);
        } else if (m.type == MessageType::Refbox2013) {
          socket.send_to(m.data, referee);
        } else {
          ++skipped;  // no multicast of ours carries it
          continue;
        }
        ++sent;
      }
      svc.cycle_done();
    };
    bool finished = false;
    auto finish = [&] {
      if (finished) return;
      finished = true;
      if (reader.damaged()) spdlog::warn("{}: damaged from byte {} on; the rest was played", file(), reader.offset());
      spdlog::info("played {}: {} messages sent, {} of other types skipped", file(), sent, skipped);
      svc.loop().stop();
    };
    spdlog::info("playing {} at {} onto {} and {} via {}", file(),
                 speed() > 0 ? fmt::format("{}x", speed()) : "one frame per line", vision.str(), referee.str(),
                 groups.interface);
    if (speed() > 0) {
      svc.loop().every(0.001, [&] {
        send(replay.due(tiki::now_s()));
        if (replay.done()) finish();
      });
      svc.run();
      return;
    }
    // Stepwise: a line on stdin (Enter) sends the next frame; the end of stdin or a signal stops.
    while (!replay.done() && !tiki::shutdown_requested()) {
      pollfd in{STDIN_FILENO, POLLIN, 0};
      if (poll(&in, 1, 100) <= 0) continue;
      char buf[256];
      const ssize_t n = read(STDIN_FILENO, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t i = 0; i < n; ++i) {
        if (buf[i] == '\n') send(replay.step());
      }
    }
    finish();
  });
}
