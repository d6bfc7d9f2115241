// tiki-record: the league's multicast (vision and referee packets) into a league log file, each
// message stamped with its receive time; flushed once a second, closed cleanly on SIGTERM.
#include <spdlog/spdlog.h>

#include <chrono>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/record/check.hpp"
#include "tiki/record/log_file.hpp"

namespace {

std::int64_t now_ns() {
  using namespace std::chrono;
  return duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  using tiki::record::MessageType;
  tiki::Config cfg("record", "the league's vision and referee multicast into a league log file");
  auto& file = cfg.add("file", "tiki.log", "path", "the log written, in the league's format");
  auto& vision_group = cfg.add("vision_group", "224.5.23.2", "IPv4", "multicast group of the vision packets");
  auto& vision_port = cfg.add("vision_port", 10020, "UDP port", "vision port: 10006 for SSL-Vision, 10020 for the simulators");
  auto& referee_group = cfg.add("referee_group", "224.5.23.1", "IPv4", "multicast group of the referee packets");
  auto& referee_port = cfg.add("referee_port", 10003, "UDP port", "referee port");
  auto& interface = cfg.add("interface", "lo", "-", "network interface to join the groups on");
  auto& flush_s = cfg.add("flush_s", 1.0, "s", "how often what was written goes to the file");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::route_protobuf_log("record");
    tiki::BadInput bad("record");
    tiki::record::LogWriter log(file());
    std::uint64_t vision = 0, referee = 0;
    auto listen = [&](const std::string& group, int port, MessageType type, std::uint64_t& count) {
      auto socket = tiki::UdpSocket::multicast_receiver(group, static_cast<std::uint16_t>(port), interface());
      svc.loop().on_datagram(socket.fd(), [&, type](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
        if (!tiki::record::well_formed(type, bytes)) {
          bad.drop(std::string("malformed ") + tiki::record::name_of(type),
                   std::to_string(bytes.size()) + " bytes from " + tiki::Endpoint::from(from).str());
          return;
        }
        log.write(now_ns(), type, bytes);
        ++count;
        svc.cycle_done();
      });
      return socket;
    };
    auto vision_socket = listen(vision_group(), vision_port(), MessageType::Vision2014, vision);
    auto referee_socket = listen(referee_group(), referee_port(), MessageType::Refbox2013, referee);
    spdlog::info("recording {}:{} (vision) and {}:{} (referee) via {} into {}", vision_group(), vision_port(),
                 referee_group(), referee_port(), interface(), file());
    svc.loop().every(flush_s(), [&] {
      log.flush();
      svc.set_note(std::to_string(log.messages()) + " messages in " + file());
    });
    svc.run();
    log.close();
    spdlog::info("closed {}: {} messages ({} vision, {} referee), {} bytes", file(), log.messages(), vision,
                 referee, log.bytes());
  });
}
