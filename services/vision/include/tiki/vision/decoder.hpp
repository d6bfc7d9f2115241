// From SSL-Vision wrapper packets (bytes) to tiki's vision/frame and vision/geometry samples: units
// converted (mm -> m), times mapped onto this host's clock, bad content counted and dropped.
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
};

class Decoder {
 public:
  explicit Decoder(BadInput& bad) : bad_(bad) {}
  // sender: the datagram's source address, used when the wrapper names no source.
  Decoded decode(std::span<const std::uint8_t> bytes, double t_received, const std::string& sender);
  const ClockSync& clock() const { return clock_; }

  static constexpr std::size_t kMaxPacketBytes = 65000;
  static constexpr double kMaxAbsCoordinate = 20.0;  // m: beyond any field plus its surroundings
  static constexpr std::uint32_t kMaxCameraId = 31;

 private:
  // The merged geometry: grSim sends one camera's calibration per packet, SSL-Vision all at once.
  std::string merge_geometry(const ssl::SSL_GeometryData& g, const std::string& source);

  BadInput& bad_;
  ClockSync clock_;
  std::string field_bytes_;                    // field and models of the last geometry
  std::map<std::uint32_t, std::string> calib_;  // camera id -> its calibration's bytes
};

// The geometry in SI units. Simulators leave out the penalty-area fields: they are derived from the
// field lines (LeftPenaltyStretch and friends), else taken from the division's defaults.
GeometrySample convert_geometry(const ssl::SSL_GeometryData& g, double t_received);

}  // namespace tiki::vision
