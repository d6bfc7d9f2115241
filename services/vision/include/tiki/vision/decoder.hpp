// From SSL-Vision wrapper packets (bytes) to tiki's vision/frame and vision/geometry samples: units
// converted (mm -> m), times mapped onto this host's clock, bad content counted and dropped. One
// source is followed at a time (sender address and port, and the wrapper's source where sent), as
// tiki-referee follows one game controller: another sender's packets are dropped until ours has
// been silent for source_timeout_s. Only the followed source's plausible geometry is taken.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/vision/clock_sync.hpp"

namespace tiki::ssl {
class SSL_GeometryData;
}  // namespace tiki::ssl

namespace tiki::vision {

using FrameSample = dds::Sample<tiki_msg_VisionFrame>;
using GeometrySample = dds::Sample<tiki_msg_FieldGeometry>;

struct Decoded {
  std::optional<FrameSample> frame;
  // Set only when the merged geometry differs from the last one sent, with what changed (a line
  // for the log: the field, or which cameras' calibrations).
  std::optional<GeometrySample> geometry;
  std::string geometry_change;
  // Set when this packet's source was taken over (a line for the log and system/status).
  std::string source_change;
};

struct Settings {
  double source_timeout_s = 1.0;  // the followed source silent this long: another may take over
};

class Decoder {
 public:
  explicit Decoder(BadInput& bad) : bad_(bad) {}
  Decoder(Settings settings, BadInput& bad) : settings_(settings), bad_(bad) {}
  // sender: the datagram's source address and port.
  Decoded decode(std::span<const std::uint8_t> bytes, double t_received, const std::string& sender);
  const ClockSync& clock() const { return clock_; }
  // The followed source ("address:port", with " (wrapper source)" where sent); "" before the first.
  const std::string& source() const { return source_; }

  static constexpr std::size_t kMaxPacketBytes = 65000;
  static constexpr double kMaxAbsCoordinate = 20.0;  // m: beyond any field plus its surroundings
  static constexpr std::uint32_t kMaxCameraId = 31;

 private:
  // The merged geometry: grSim sends one camera's calibration per packet, SSL-Vision all at once.
  std::string merge_geometry(const ssl::SSL_GeometryData& g, const std::string& source);
  // Whether a packet from sender may be decoded, taking the source over when ours went silent.
  bool follow(const std::string& key, const std::string& sender, bool usable, double t,
              Decoded& out);

  Settings settings_;
  BadInput& bad_;
  std::string source_, source_sender_;
  double source_last_seen_ = -1e9;
  ClockSync clock_;
  std::string field_bytes_;                    // field and models of the last geometry
  std::map<std::uint32_t, std::string> calib_;  // camera id -> its calibration's bytes
};

// The geometry in SI units. Simulators leave out the penalty-area fields: they are derived from the
// field lines (LeftPenaltyStretch and friends), else taken from the division's defaults.
GeometrySample convert_geometry(const ssl::SSL_GeometryData& g, double t_received);

// Why a geometry is not a field the rules allow ("" when it is): sizes out of the rules' ranges
// (with a margin for real fields), goals or defense area inconsistent with the field, a camera's
// calibration not finite or absurd.
std::string implausible(const tiki_msg_FieldGeometry& g);

}  // namespace tiki::vision
