// A league log of four cameras at 60 Hz and the referee at 10 Hz, every vision packet the real
// grSim capture (idl/tests/fixtures) with its camera id and frame number set: what the record tests
// and the record soak play, with the packets written kept for the comparison.
#pragma once

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/record/log_file.hpp"

namespace tiki::test {

struct CameraLog {
  std::vector<std::vector<std::uint8_t>> vision, referee;
};

inline constexpr int kLogCameras = 4;

inline CameraLog make_camera_log(const std::string& path, const std::string& fixtures_dir, int frames) {
  auto bytes_of = [](const google::protobuf::Message& m) {
    const std::string s = m.SerializeAsString();
    return std::vector<std::uint8_t>(s.begin(), s.end());
  };
  std::ifstream in(fixtures_dir + "/grsim_detection.bin", std::ios::binary);
  const std::string capture{std::istreambuf_iterator<char>(in), {}};
  ssl::SSL_WrapperPacket packet;
  packet.ParseFromString(capture);
  ssl::Referee ref;
  ref.set_packet_timestamp(0);
  ref.set_stage(ssl::Referee::NORMAL_FIRST_HALF);
  ref.set_command(ssl::Referee::FORCE_START);
  ref.set_command_counter(1);
  ref.set_command_timestamp(0);
  for (auto* team : {ref.mutable_yellow(), ref.mutable_blue()}) {
    team->set_name("tiki");
    team->set_score(0);
    team->set_red_cards(0);
    team->set_yellow_cards(0);
    team->set_timeouts(4);
    team->set_timeout_time(300'000'000);
    team->set_goalkeeper(0);
  }
  CameraLog w;
  record::LogWriter log(path);
  const std::int64_t t0 = 1'800'000'000'000'000'000;
  for (int f = 0; f < frames; ++f) {
    const std::int64_t t = t0 + f * 16'666'667LL;
    if (f % 6 == 0) {
      ref.set_packet_timestamp(static_cast<std::uint64_t>(t / 1000));
      w.referee.push_back(bytes_of(ref));
      log.write(t, record::MessageType::Refbox2013, w.referee.back());
    }
    for (int c = 0; c < kLogCameras; ++c) {
      packet.mutable_detection()->set_camera_id(static_cast<std::uint32_t>(c));
      packet.mutable_detection()->set_frame_number(static_cast<std::uint32_t>(f));
      w.vision.push_back(bytes_of(packet));
      log.write(t + c * 1'000'000LL, record::MessageType::Vision2014, w.vision.back());
    }
  }
  log.close();
  return w;
}

}  // namespace tiki::test
