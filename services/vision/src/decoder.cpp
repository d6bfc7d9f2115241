#include "tiki/vision/decoder.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/seq.hpp"
#include "tiki/common/utf8.hpp"

namespace tiki::vision {

namespace {

constexpr double kMm = 1e-3;

const char* source_name(ssl::SSL_Source s) {
  switch (s) {
    case ssl::SSL_SOURCE_SSL_VISION: return "ssl-vision";
    case ssl::SSL_SOURCE_VISION_PROCESSOR: return "vision-processor";
    case ssl::SSL_SOURCE_GRSIM: return "grsim";
    case ssl::SSL_SOURCE_ERFORCE_SIM: return "erforce-sim";
    case ssl::SSL_SOURCE_OTHER: return "other";
    default: return "unknown";
  }
}

bool finite_all(std::initializer_list<double> v) {
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// Division defaults (rules): A 12 x 9 m with a 3.6 x 1.8 m defense area, B 9 x 6 m with 2 x 1 m.
void default_penalty_area(double field_length, double& width, double& depth) {
  const bool division_a = field_length >= 10.5;
  width = division_a ? 3.6 : 2.0;
  depth = division_a ? 1.8 : 1.0;
}

}  // namespace

GeometrySample convert_geometry(const ssl::SSL_GeometryData& g, double t_received) {
  GeometrySample out(&tiki_msg_FieldGeometry_desc);
  const auto& f = g.field();
  out->field_length = f.field_length() * kMm;
  out->field_width = f.field_width() * kMm;
  out->goal_width = f.goal_width() * kMm;
  out->goal_depth = f.goal_depth() * kMm;
  out->boundary_width = f.boundary_width() * kMm;
  out->center_circle_radius = f.has_center_circle_radius() ? f.center_circle_radius() * kMm : 0.5;
  out->line_thickness = f.has_line_thickness() ? f.line_thickness() * kMm : 0.01;
  // Rules: the penalty mark is 8 m (A) or 6 m (B) from the goal centre.
  out->goal_center_to_penalty_mark = f.has_goal_center_to_penalty_mark()
                                         ? f.goal_center_to_penalty_mark() * kMm
                                         : (out->field_length >= 10.5 ? 8.0 : 6.0);
  out->goal_height = f.has_goal_height() ? f.goal_height() * kMm : 0.155;
  out->ball_radius = f.has_ball_radius() ? f.ball_radius() * kMm : 0.0215;
  out->max_robot_radius = f.has_max_robot_radius() ? f.max_robot_radius() * kMm : 0.09;
  for (const auto& l : f.field_lines()) {
    tiki_msg_FieldLine line{};
    set_wire_str(line.name, l.name());
    line.p1 = {l.p1().x() * kMm, l.p1().y() * kMm};
    line.p2 = {l.p2().x() * kMm, l.p2().y() * kMm};
    line.thickness = l.thickness() * kMm;
    if (view(out->lines).size() < tiki_msg_MAX_FIELD_LINES) push(out->lines, line);
  }
  for (const auto& a : f.field_arcs()) {
    tiki_msg_FieldArc arc{};
    set_wire_str(arc.name, a.name());
    arc.center = {a.center().x() * kMm, a.center().y() * kMm};
    arc.radius = a.radius() * kMm;
    arc.a1 = a.a1();
    arc.a2 = a.a2();
    arc.thickness = a.thickness() * kMm;
    if (view(out->arcs).size() < tiki_msg_MAX_FIELD_ARCS) push(out->arcs, arc);
    if (!f.has_center_circle_radius() && a.name() == "CenterCircle") {
      out->center_circle_radius = arc.radius;
    }
  }
  if (f.has_penalty_area_depth() && f.has_penalty_area_width()) {
    out->penalty_area_depth = f.penalty_area_depth() * kMm;
    out->penalty_area_width = f.penalty_area_width() * kMm;
    out->penalty_area_sent = true;
  } else {
    default_penalty_area(out->field_length, out->penalty_area_width, out->penalty_area_depth);
    // The stretch parallel to the goal line gives both: its length is the width, its distance from
    // the goal line the depth.
    for (const auto& l : view(out->lines)) {
      if (str(l.name) != "LeftPenaltyStretch" && str(l.name) != "RightPenaltyStretch") continue;
      const double width = std::abs(l.p2.y - l.p1.y);
      const double depth = out->field_length / 2 - std::abs(l.p1.x);
      if (std::abs(l.p2.x - l.p1.x) < 1e-3 && width > 0.1 && depth > 0.1) {
        out->penalty_area_width = width;
        out->penalty_area_depth = depth;
      }
      break;
    }
  }
  for (const auto& c : g.calib()) {
    tiki_msg_CameraCalibration cam{};
    cam.camera_id = c.camera_id();
    cam.focal_length = c.focal_length();
    cam.principal_point_x = c.principal_point_x();
    cam.principal_point_y = c.principal_point_y();
    cam.distortion = c.distortion();
    cam.q0 = c.q0();
    cam.q1 = c.q1();
    cam.q2 = c.q2();
    cam.q3 = c.q3();
    cam.tx = c.tx() * kMm;
    cam.ty = c.ty() * kMm;
    cam.tz = c.tz() * kMm;
    cam.has_derived_position = c.has_derived_camera_world_tx();
    cam.derived_x = c.derived_camera_world_tx() * kMm;
    cam.derived_y = c.derived_camera_world_ty() * kMm;
    cam.derived_z = c.derived_camera_world_tz() * kMm;
    cam.pixel_width = c.pixel_image_width();
    cam.pixel_height = c.pixel_image_height();
    if (view(out->cameras).size() < tiki_msg_MAX_CAMERAS) push(out->cameras, cam);
  }
  if (g.has_models()) {
    auto& bm = out->ball_models;
    if (g.models().has_straight_two_phase()) {
      const auto& s = g.models().straight_two_phase();
      bm.has_straight_two_phase = true;
      bm.acc_slide = s.acc_slide();
      bm.acc_roll = s.acc_roll();
      bm.k_switch = s.k_switch();
    }
    if (g.models().has_chip_fixed_loss()) {
      const auto& c = g.models().chip_fixed_loss();
      bm.has_chip_fixed_loss = true;
      bm.damping_xy_first_hop = c.damping_xy_first_hop();
      bm.damping_xy_other_hops = c.damping_xy_other_hops();
      bm.damping_z = c.damping_z();
    }
  }
  out->t_received = t_received;
  return out;
}

// Merges one packet's geometry into what is known; returns what changed ("" for nothing). A
// packet with one calibration adds or updates that camera; with several, it is the whole set.
std::string Decoder::merge_geometry(const ssl::SSL_GeometryData& g, const std::string& source) {
  std::string change;
  ssl::SSL_GeometryData field = g;
  field.clear_calib();
  std::string field_bytes = field.SerializeAsString();
  if (field_bytes != field_bytes_) {
    field_bytes_ = std::move(field_bytes);
    change = fmt::format("field {:.2f} x {:.2f} m", g.field().field_length() * kMm,
                         g.field().field_width() * kMm);
  }
  std::map<std::uint32_t, std::string> calib = g.calib_size() > 1 ? decltype(calib_){} : calib_;
  for (const auto& c : g.calib()) {
    if (c.camera_id() > kMaxCameraId) {
      bad_.drop("geometry", fmt::format("camera id {} from {}", c.camera_id(), source));
      continue;
    }
    calib[c.camera_id()] = c.SerializeAsString();
  }
  std::vector<std::string> cams;
  for (const auto& [id, bytes] : calib) {
    const auto old = calib_.find(id);
    if (old == calib_.end()) cams.push_back(fmt::format("{} calibrated", id));
    else if (old->second != bytes) cams.push_back(fmt::format("{} recalibrated", id));
  }
  for (const auto& [id, _] : calib_) {
    if (!calib.contains(id)) cams.push_back(fmt::format("{} gone", id));
  }
  calib_ = std::move(calib);
  if (!cams.empty()) {
    change += fmt::format("{}camera {}", change.empty() ? "" : "; ", fmt::join(cams, ", "));
  }
  return change;
}

std::string implausible(const tiki_msg_FieldGeometry& g) {
  // The rules: A 12 x 9 m, B 9 x 6 m; real fields differ by centimetres, tests use smaller ones.
  auto out_of = [](double v, double lo, double hi) { return !std::isfinite(v) || v < lo || v > hi; };
  const double half_l = g.field_length / 2, half_w = g.field_width / 2;
  if (out_of(g.field_length, 4.0, 14.0) || out_of(g.field_width, 3.0, 11.0) ||
      g.field_width >= g.field_length) {
    return fmt::format("field {:.2f} x {:.2f} m", g.field_length, g.field_width);
  }
  if (out_of(g.goal_width, 0.3, std::min(2.5, g.field_width / 2)) || out_of(g.goal_depth, 0.05, 0.5)) {
    return fmt::format("goal {:.2f} x {:.2f} m", g.goal_width, g.goal_depth);
  }
  if (out_of(g.boundary_width, 0.0, 2.0)) return fmt::format("boundary {:.2f} m", g.boundary_width);
  if (out_of(g.penalty_area_width, g.goal_width, g.field_width) ||
      out_of(g.penalty_area_depth, 0.1, half_l / 2)) {
    return fmt::format("defense area {:.2f} x {:.2f} m", g.penalty_area_width, g.penalty_area_depth);
  }
  if (out_of(g.center_circle_radius, 0.05, half_w)) return "centre circle";
  const double reach = std::max(half_l, half_w) + g.boundary_width + 0.5;
  auto off_field = [&](const tiki_msg_Vec2& p) {
    return out_of(p.x, -reach, reach) || out_of(p.y, -reach, reach);
  };
  for (const auto& l : view(g.lines)) {
    if (off_field(l.p1) || off_field(l.p2)) return "line " + str(l.name) + " off the field";
  }
  for (const auto& a : view(g.arcs)) {
    if (off_field(a.center) || out_of(a.radius, 0, half_w) || !finite_all({a.a1, a.a2})) {
      return "arc " + str(a.name) + " off the field";
    }
  }
  for (const auto& c : view(g.cameras)) {
    const double q = std::sqrt(c.q0 * c.q0 + c.q1 * c.q1 + c.q2 * c.q2 + c.q3 * c.q3);
    const bool sane = c.camera_id <= Decoder::kMaxCameraId && !out_of(c.focal_length, 1, 1e5) &&
                      !out_of(q, 0.1, 10) && // grSim's is (0.7, 0.7, 0.7, 0.7): not normalised
                      finite_all({c.principal_point_x, c.principal_point_y, c.distortion}) &&
                      !out_of(c.tx, -50, 50) && !out_of(c.ty, -50, 50) && !out_of(c.tz, -50, 50) &&
                      (!c.has_derived_position || (!out_of(c.derived_x, -30, 30) &&
                                                   !out_of(c.derived_y, -30, 30) &&
                                                   !out_of(c.derived_z, 0.1, 30)));
    if (!sane) return fmt::format("camera {} calibration", c.camera_id);
  }
  return "";
}

bool Decoder::follow(const std::string& key, const std::string& sender, bool usable, double t,
                     Decoded& out) {
  if (key == source_) {
    source_last_seen_ = t;
    return true;
  }
  const double silent = t - source_last_seen_;
  if (!source_.empty() && silent < settings_.source_timeout_s) {
    bad_.drop("other vision source", key + " while following " + source_);
    return false;
  }
  if (!usable) {  // only a packet with a frame or a field takes a source over
    bad_.drop("unusable packet", "neither a valid frame nor a plausible field from " + key);
    return false;
  }
  out.source_change = source_.empty()
                          ? "following " + key
                          : fmt::format("following {} ({} silent for {:.1f} s)", key, source_, silent);
  source_ = key;
  source_sender_ = sender;
  source_last_seen_ = t;
  clock_ = ClockSync{};  // another sender, another clock
  field_bytes_.clear();
  calib_.clear();
  return true;
}

Decoded Decoder::decode(std::span<const std::uint8_t> bytes, double t_received,
                        const std::string& sender) {
  Decoded out;
  if (bytes.empty() || bytes.size() > kMaxPacketBytes) {
    bad_.drop("packet size", std::to_string(bytes.size()) + " bytes from " + sender);
    return out;
  }
  // Another sender while ours is alive: dropped before it costs a parse.
  if (!source_.empty() && sender != source_sender_ &&
      t_received - source_last_seen_ < settings_.source_timeout_s) {
    bad_.drop("other vision source", sender + " while following " + source_);
    return out;
  }
  ssl::SSL_WrapperPacket w;
  // Parsed partially so that protobuf does not log the missing fields itself.
  if (!w.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !w.IsInitialized()) {
    bad_.drop("unparsable packet", std::to_string(bytes.size()) + " bytes from " + sender);
    return out;
  }
  const std::string key = w.has_source() ? sender + " (" + source_name(w.source()) + ")" : sender;
  const std::string source = w.has_source() ? source_name(w.source()) : sender;

  std::optional<GeometrySample> geometry;
  std::string why;
  if (w.has_geometry()) {
    geometry = convert_geometry(w.geometry(), t_received);
    why = implausible(**geometry);
  }
  const auto& d = w.detection();
  const bool frame_ok =
      w.has_detection() && d.camera_id() <= kMaxCameraId && finite_all({d.t_capture(), d.t_sent()});
  if (!follow(key, sender, frame_ok || (geometry && why.empty()), t_received, out)) return out;
  if (!w.has_detection() && !w.has_geometry()) bad_.drop("empty packet", "from " + key);
  if (geometry && !why.empty()) {
    bad_.drop("implausible geometry", why + " from " + key);
  } else if (geometry) {
    out.geometry_change = merge_geometry(w.geometry(), source);
    if (!out.geometry_change.empty()) {
      ssl::SSL_GeometryData merged = w.geometry();
      merged.clear_calib();
      for (const auto& [id, c] : calib_) merged.add_calib()->ParseFromString(c);
      out.geometry = convert_geometry(merged, t_received);
    }
  }

  if (!w.has_detection()) return out;
  if (!frame_ok) {
    bad_.drop("detection frame", "camera " + std::to_string(d.camera_id()) + " or times invalid from " +
                                     source);
    return out;
  }
  clock_.update(d.t_sent(), t_received);
  const auto t = clock_.map(d.t_capture(), d.t_sent(), t_received);
  FrameSample f(&tiki_msg_VisionFrame_desc);
  f->camera_id = d.camera_id();
  f->frame_number = d.frame_number();
  f->t_capture = t.t_capture;
  f->t_sent = t.t_sent;
  f->t_received = t_received;
  set_wire_str(f->source, source);

  auto in_range = [&](double x, double y) {
    return std::abs(x) <= kMaxAbsCoordinate && std::abs(y) <= kMaxAbsCoordinate;
  };
  for (const auto& b : d.balls()) {
    const double x = b.x() * kMm, y = b.y() * kMm, z = b.z() * kMm;
    if (!finite_all({x, y, z, b.confidence()}) || !in_range(x, y) || b.confidence() < 0 ||
        b.confidence() > 1) {
      bad_.drop("ball", "NaN or out of range from " + source);
      continue;
    }
    if (view(f->balls).size() >= tiki_msg_MAX_DETECTIONS) {
      bad_.drop("ball", "more than 32 balls in one frame from " + source);
      break;
    }
    tiki_msg_VisionBall vb{};
    vb.confidence = b.confidence();
    vb.pos = {x, y};
    vb.z = z;
    vb.pixel_x = b.pixel_x();
    vb.pixel_y = b.pixel_y();
    push(f->balls, vb);
  }
  auto robots = [&](const auto& list, auto& seq, const char* team) {
    for (const auto& r : list) {
      const double x = r.x() * kMm, y = r.y() * kMm;
      if (!r.has_robot_id() || r.robot_id() > 15) {
        bad_.drop("robot id", std::string(team) + " robot without a valid id from " + source);
        continue;
      }
      if (!finite_all({x, y, r.orientation(), r.confidence()}) || !in_range(x, y) ||
          r.confidence() < 0 || r.confidence() > 1) {
        bad_.drop("robot", std::string(team) + " robot NaN or out of range from " + source);
        continue;
      }
      // Two detections of one id in one camera frame: keep the more confident one.
      bool replaced = false;
      for (auto& existing : view_mut(seq)) {
        if (existing.id != r.robot_id()) continue;
        bad_.drop("duplicate robot id", std::string(team) + " " + std::to_string(r.robot_id()) +
                                            " twice in camera " + std::to_string(d.camera_id()));
        if (r.confidence() > existing.confidence) {
          existing.confidence = r.confidence();
          existing.pos = {x, y};
          existing.orientation = r.orientation();
        }
        replaced = true;
      }
      if (replaced || view(seq).size() >= tiki_msg_MAX_DETECTIONS) continue;
      tiki_msg_VisionRobot vr{};
      vr.id = static_cast<std::uint8_t>(r.robot_id());
      vr.confidence = r.confidence();
      vr.pos = {x, y};
      vr.orientation = r.orientation();
      vr.has_orientation = r.has_orientation();
      vr.height = r.height() * kMm;
      push(seq, vr);
    }
  };
  robots(d.robots_blue(), f->robots_blue, "blue");
  robots(d.robots_yellow(), f->robots_yellow, "yellow");
  out.frame = std::move(f);
  return out;
}

}  // namespace tiki::vision
