// tiki-referee: the game controller's Referee packets from UDP multicast -> game/referee.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/json.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/team.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/common/utf8.hpp"
#include "tiki/referee/decoder.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("referee", "game controller packets from UDP multicast to game/referee");
  auto& group = cfg.add("group", "224.5.23.1", "IPv4", "multicast group of the referee packets");
  auto& port = cfg.add("port", 10003, "UDP port", "referee port");
  auto& interface = cfg.add("interface", "lo", "-", "network interface to join the group on");
  auto& color = cfg.add("our_color", "blue", "-", "our team's colour: blue or yellow");
  tiki::referee::Settings settings;
  cfg.bind("defend_positive_x", settings.default_we_defend_positive_x, "-",
           "our half until the game controller says (blue_team_on_positive_half)");
  cfg.bind("source_timeout_s", settings.source_timeout_s, "s",
           "the game controller followed silent this long: another may take over");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    settings.our_color = tiki::team_color(color());
    tiki::route_protobuf_log("referee");
    tiki::BadInput bad("referee " + group() + ":" + std::to_string(port()));
    tiki::referee::Decoder decoder(settings, bad);
    tiki::dds::Writer<tiki_msg_RefereeState> out(svc.participant(), tiki::topics::game_referee);
    auto socket = tiki::UdpSocket::multicast_receiver(group(), static_cast<std::uint16_t>(port()),
                                                      interface());
    spdlog::info("listening on {}:{} via {} as {}", group(), port(), interface(), color());
    std::string source;
    svc.loop().on_datagram(socket.fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
      const double t = tiki::now_s();
      auto s = decoder.decode(bytes, t, tiki::Endpoint::from(from).str());
      if (!s) return;
      if (decoder.source() != source) {
        source = decoder.source();
        spdlog::info("game controller: {}", tiki::valid_utf8(source));
        svc.set_note("game controller " + tiki::valid_utf8(source));
      }
      if (decoder.command_changed()) {
        spdlog::info("command {} (stage {}, score {}:{})", tiki::name_of((*s)->command),
                     tiki::name_of((*s)->stage), (*s)->ours.score, (*s)->theirs.score);
      }
      out.write(**s);
      svc.cycle_done(t - (*s)->t_packet);
    });
    svc.run();
  });
}
