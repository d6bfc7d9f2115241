// tiki-record: the league's multicast (vision and referee packets) into a league log file, each
// message stamped with its receive time; flushed once a second, closed cleanly on SIGTERM.
#include <spdlog/spdlog.h>

#include <memory>
#include <set>
#include <sstream>
#include <vector>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/record/check.hpp"
#include "tiki/record/groups.hpp"
#include "tiki/record/log_file.hpp"
#include "tiki/record/topic_recorder.hpp"

namespace {

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(list);
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using tiki::record::MessageType;
  tiki::Config cfg("record", "the league's vision and referee multicast into a league log file");
  auto& file = cfg.add("file", "tiki.log", "path", "the log written, in the league's format");
  tiki::record::Groups groups;
  tiki::record::bind_groups(cfg, groups);
  auto& flush_s = cfg.add("flush_s", 1.0, "s", "how often what was written goes to the file");
  auto& topics_file = cfg.add("topics_file", "", "path",
                              "tiki's DDS topics beside the log, in a second file of the league's format (empty: none)");
  auto& topic_domains = cfg.add("topic_domains", "", "-", "comma-separated DDS domains whose topics go into topics_file");
  auto& topic_names = cfg.add("topics", "all", "-", "comma-separated topic names recorded into topics_file (all: every one)");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::route_protobuf_log("record");
    tiki::BadInput bad("record");
    tiki::record::LogWriter log(file());
    std::uint64_t vision = 0, referee = 0;
    auto listen = [&](const std::string& group, int port, MessageType type, std::uint64_t& count) {
      auto socket = tiki::UdpSocket::multicast_receiver(group, static_cast<std::uint16_t>(port), groups.interface);
      svc.loop().on_datagram(socket.fd(), [&, type](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
        if (!tiki::record::well_formed(type, bytes)) {
          bad.drop(std::string("malformed ") + tiki::record::name_of(type),
                   std::to_string(bytes.size()) + " bytes from " + tiki::Endpoint::from(from).str());
          return;
        }
        log.write(tiki::record::now_ns(), type, bytes);
        ++count;
        svc.cycle_done();
      });
      return socket;
    };
    auto vision_socket = listen(groups.vision_group, groups.vision_port, MessageType::Vision2014, vision);
    auto referee_socket = listen(groups.referee_group, groups.referee_port, MessageType::Refbox2013, referee);
    spdlog::info("recording {}:{} (vision) and {}:{} (referee) via {} into {}", groups.vision_group,
                 groups.vision_port, groups.referee_group, groups.referee_port, groups.interface, file());
    std::unique_ptr<tiki::record::LogWriter> topic_log;
    std::unique_ptr<tiki::record::TopicRecorder> topics;
    if (!topics_file().empty()) {
      std::vector<std::uint32_t> domains;
      for (const auto& d : split(topic_domains())) domains.push_back(static_cast<std::uint32_t>(std::stoul(d)));
      const auto names = split(topic_names());
      topic_log = std::make_unique<tiki::record::LogWriter>(topics_file());
      topics = std::make_unique<tiki::record::TopicRecorder>(svc.loop(), *topic_log, domains,
                                                             std::set<std::string>(names.begin(), names.end()),
                                                             svc.participant().config_path());
      spdlog::info("recording {} topics of domains {} into {}", topics->readers(), topic_domains(), topics_file());
    }
    svc.loop().every(flush_s(), [&] {
      log.flush();
      if (topic_log) topic_log->flush();
      svc.set_note(std::to_string(log.messages()) + " messages in " + file());
    });
    svc.run();
    log.close();
    if (topic_log) {
      topic_log->close();
      spdlog::info("closed {}: {} samples", topics_file(), topics->samples());
    }
    spdlog::info("closed {}: {} messages ({} vision, {} referee), {} bytes", file(), log.messages(), vision,
                 referee, log.bytes());
  });
}
