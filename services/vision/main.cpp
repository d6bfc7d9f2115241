// tiki-vision: SSL-Vision (or simulator) wrapper packets from UDP multicast -> vision/frame per camera
// packet and vision/geometry when it changes.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/protobuf_log.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/udp.hpp"
#include "tiki/vision/decoder.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("vision", "SSL-Vision packets from UDP multicast to vision/frame and vision/geometry");
  auto& group = cfg.add("group", "224.5.23.2", "IPv4", "multicast group of the vision packets");
  auto& port = cfg.add("port", 10020, "UDP port",
                       "vision port: 10006 for SSL-Vision, 10020 for the simulators");
  auto& interface = cfg.add("interface", "lo", "-", "network interface to join the group on");
  tiki::vision::Settings settings;
  cfg.bind("source_timeout_s", settings.source_timeout_s, "s",
           "the vision source followed silent this long: another sender may take over");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::route_protobuf_log("vision");
    tiki::BadInput bad("vision " + group() + ":" + std::to_string(port()));
    tiki::vision::Decoder decoder(settings, bad);
    tiki::dds::Writer<tiki_msg_VisionFrame> frames(svc.participant(), tiki::topics::vision_frame);
    tiki::dds::Writer<tiki_msg_FieldGeometry> geometry(svc.participant(),
                                                       tiki::topics::vision_geometry);
    auto socket = tiki::UdpSocket::multicast_receiver(group(), static_cast<std::uint16_t>(port()),
                                                      interface());
    spdlog::info("listening on {}:{} via {}", group(), port(), interface());
    bool clock_logged = false;
    std::uint64_t resyncs = 0;
    svc.loop().on_datagram(socket.fd(), [&](std::span<const std::uint8_t> bytes, const sockaddr_in& from) {
      const double t = tiki::now_s();
      auto d = decoder.decode(bytes, t, tiki::Endpoint::from(from).str());
      if (!d.source_change.empty()) {
        spdlog::info("vision source: {}", d.source_change);
        svc.set_note("vision source " + decoder.source());
      }
      if (d.geometry) {
        geometry.write(**d.geometry);
        spdlog::info("geometry: {} ({} cameras calibrated)", d.geometry_change,
                     tiki::view((*d.geometry)->cameras).size());
      }
      if (d.frame) {
        const auto& clock = decoder.clock();
        if (!clock_logged || clock.resyncs() != resyncs) {
          spdlog::info("vision clock{}: {} (offset {:.3f} s)", clock_logged ? " jumped" : "",
                       clock.synced_to_unix() ? "Unix time" : "sender's own clock", clock.offset());
          clock_logged = true;
          resyncs = clock.resyncs();
        }
        frames.write(**d.frame);
        svc.cycle_done(t - (*d.frame)->t_capture);
      }
    });
    svc.run();
  });
}
