// A camera frame built up detection by detection, and a geometry with one camera's calibration,
// for the world model's tests.
#pragma once

#include <cstdint>

#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/idl/topics.hpp"

namespace tiki::test {

struct Frame {
  dds::Sample<tiki_msg_VisionFrame> s{&tiki_msg_VisionFrame_desc};
  Frame(std::uint32_t cam, double t) {
    s->camera_id = cam;
    s->t_capture = t;
  }
  const tiki_msg_VisionFrame& operator*() const { return *s; }
  Frame& ball(double x, double y, double confidence = 0.9) {
    tiki_msg_VisionBall b{};
    b.pos = {x, y};
    b.confidence = confidence;
    push(s->balls, b);
    return *this;
  }
  Frame& robot(bool blue, int id, double x, double y, double o) {
    tiki_msg_VisionRobot r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    r.orientation = o;
    r.confidence = 1;
    push(blue ? s->robots_blue : s->robots_yellow, r);
    return *this;
  }
};

// Camera 0 above (x, y) at height, its position known when calibrated.
inline dds::Sample<tiki_msg_FieldGeometry> camera_geometry(double x, double y, double height, bool calibrated) {
  dds::Sample<tiki_msg_FieldGeometry> g(&tiki_msg_FieldGeometry_desc);
  tiki_msg_CameraCalibration c{};
  c.camera_id = 0;
  c.has_derived_position = calibrated;
  c.derived_x = x;
  c.derived_y = y;
  c.derived_z = height;
  push(g->cameras, c);
  return g;
}

}  // namespace tiki::test
