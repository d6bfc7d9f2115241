// The vision decoder on real grSim captures and on bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>

#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/seq.hpp"
#include "tiki/vision/decoder.hpp"

using namespace tiki;

namespace {

std::vector<std::uint8_t> fixture(const char* name) {
  std::ifstream f(std::string(TIKI_FIXTURES_DIR) + "/" + name, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::vector<std::uint8_t> bytes_of(const ssl::SSL_WrapperPacket& w) {
  const std::string s = w.SerializeAsString();
  return {s.begin(), s.end()};
}

}  // namespace

TEST(VisionDecoder, GrsimDetectionInMetresOnOurClock) {
  BadInput bad("test");
  vision::Decoder d(bad);
  const double now = 1.7e9;
  auto out = d.decode(fixture("grsim_detection.bin"), now, "127.0.0.1:10020");
  ASSERT_TRUE(out.frame.has_value());
  const auto& f = **out.frame;
  EXPECT_EQ(f.camera_id, 0u);
  EXPECT_EQ(f.frame_number, 296u);
  // grSim sends simulation seconds: the first packet maps its send time onto our receive time.
  EXPECT_FALSE(d.clock().synced_to_unix());
  EXPECT_NEAR(f.t_sent, now, 1e-6);
  ASSERT_EQ(view(f.balls).size(), 1u);
  EXPECT_NEAR(view(f.balls)[0].pos.x, 0.0, 1e-9);
  EXPECT_EQ(view(f.robots_yellow).size(), 8u);
  EXPECT_EQ(view(f.robots_blue).size(), 0u);
  for (const auto& r : view(f.robots_yellow)) {
    EXPECT_GE(r.pos.x, 0.5);   // 547.6 mm .. 3597.6 mm
    EXPECT_LE(r.pos.x, 3.6);
    EXPECT_LE(std::abs(r.pos.y), 2.25 + 1e-6);
  }
  EXPECT_EQ(bad.total(), 0u);
}

TEST(VisionDecoder, GrsimGeometryDerivesTheMissingDefenseArea) {
  BadInput bad("test");
  vision::Decoder d(bad);
  auto out = d.decode(fixture("grsim_geometry.bin"), 100.0, "sim");
  ASSERT_TRUE(out.geometry.has_value());
  const auto& g = **out.geometry;
  EXPECT_DOUBLE_EQ(g.field_length, 12.0);
  EXPECT_DOUBLE_EQ(g.field_width, 9.0);
  EXPECT_DOUBLE_EQ(g.goal_width, 1.8);
  EXPECT_FALSE(g.penalty_area_sent);
  // From LeftPenaltyStretch at x = -4.195 m spanning 3.6 m: 1.805 m from the goal line at 6 m.
  EXPECT_NEAR(g.penalty_area_width, 3.6, 1e-6);
  EXPECT_NEAR(g.penalty_area_depth, 1.805, 1e-6);
  EXPECT_NEAR(g.center_circle_radius, 0.495, 1e-6);
  EXPECT_EQ(view(g.lines).size(), 18u);
  EXPECT_EQ(view(g.cameras).size(), 1u);
  EXPECT_TRUE(g.ball_models.has_straight_two_phase);
  EXPECT_NEAR(g.ball_models.k_switch, 0.7, 1e-9);
  ASSERT_TRUE(out.frame.has_value());
  // The same geometry again is not re-published.
  auto again = d.decode(fixture("grsim_geometry.bin"), 100.016, "sim");
  EXPECT_FALSE(again.geometry.has_value());
  EXPECT_TRUE(again.frame.has_value());
}

TEST(VisionDecoder, UnixTimeSenderIsTrusted) {
  BadInput bad("test");
  vision::Decoder d(bad);
  ssl::SSL_WrapperPacket w;
  auto* det = w.mutable_detection();
  det->set_frame_number(1);
  det->set_camera_id(2);
  det->set_t_capture(1000.000);
  det->set_t_sent(1000.002);
  auto out = d.decode(bytes_of(w), 1000.004, "vision");
  ASSERT_TRUE(out.frame);
  EXPECT_TRUE(d.clock().synced_to_unix());
  EXPECT_DOUBLE_EQ((*out.frame)->t_capture, 1000.0);
}

TEST(VisionDecoder, GrsimsCamerasInSeparatePacketsAreMergedAndSentOnChangeOnly) {
  BadInput bad("test");
  vision::Decoder d(bad);
  std::vector<std::string> changes;
  for (int round = 0; round < 3; ++round) {
    for (int cam = 0; cam < 4; ++cam) {
      const std::string name = "peers/grsim_geometry_cam" + std::to_string(cam) + ".bin";
      auto out = d.decode(fixture(name.c_str()), 100.0 + round * 0.1 + cam * 0.017, "sim");
      ASSERT_TRUE(out.frame) << name;
      if (!out.geometry) continue;
      changes.push_back(out.geometry_change);
      EXPECT_EQ(view((*out.geometry)->cameras).size(), static_cast<std::size_t>(cam + 1));
      EXPECT_DOUBLE_EQ((*out.geometry)->field_length, 12.0);
    }
  }
  // One sample (and log line) per camera learnt, none as grSim cycles through them again.
  ASSERT_EQ(changes.size(), 4u);
  EXPECT_EQ(changes[0], "field 12.00 x 9.00 m; camera 0 calibrated");
  EXPECT_EQ(changes[3], "camera 3 calibrated");
  EXPECT_EQ(bad.total(), 0u);
}

TEST(VisionDecoder, APacketWithSeveralCalibrationsIsTheWholeSet) {
  BadInput bad("test");
  vision::Decoder d(bad);
  ssl::SSL_WrapperPacket w;
  auto* f = w.mutable_geometry()->mutable_field();
  f->set_field_length(9000);
  f->set_field_width(6000);
  f->set_goal_width(1000);
  f->set_goal_depth(180);
  f->set_boundary_width(300);
  for (std::uint32_t id : {0u, 1u, 2u}) {
    auto* c = w.mutable_geometry()->add_calib();
    c->set_camera_id(id);
    c->set_focal_length(500);
    c->set_principal_point_x(300);
    c->set_principal_point_y(200);
    c->set_distortion(0);
    c->set_q0(0);
    c->set_q1(0);
    c->set_q2(0);
    c->set_q3(1);
    c->set_tx(0);
    c->set_ty(0);
    c->set_tz(3500);
  }
  auto first = d.decode(bytes_of(w), 1.0, "vision");
  ASSERT_TRUE(first.geometry);
  EXPECT_EQ(view((*first.geometry)->cameras).size(), 3u);
  EXPECT_FALSE(d.decode(bytes_of(w), 1.1, "vision").geometry) << "nothing changed";
  w.mutable_geometry()->mutable_calib()->RemoveLast();
  w.mutable_geometry()->mutable_calib(1)->set_tz(3600);
  auto second = d.decode(bytes_of(w), 1.2, "vision");
  ASSERT_TRUE(second.geometry);
  EXPECT_EQ(second.geometry_change, "camera 1 recalibrated, 2 gone");
  EXPECT_EQ(view((*second.geometry)->cameras).size(), 2u);
}

TEST(VisionDecoder, BadRobotsAndBallsAreCountedAndDropped) {
  BadInput bad("test");
  vision::Decoder d(bad);
  ssl::SSL_WrapperPacket w;
  auto* det = w.mutable_detection();
  det->set_frame_number(1);
  det->set_camera_id(0);
  det->set_t_capture(1.0);
  det->set_t_sent(1.0);
  auto robot = [&](unsigned id, float x, float conf) {
    auto* r = det->add_robots_blue();
    r->set_robot_id(id);
    r->set_x(x);
    r->set_y(0);
    r->set_confidence(conf);
    r->set_pixel_x(0);
    r->set_pixel_y(0);
  };
  robot(1, 1000, 0.9f);
  robot(1, 1200, 0.95f);                 // duplicate id: the more confident one stays
  robot(2, std::nanf(""), 0.9f);         // NaN
  robot(3, 1e9f, 0.9f);                  // absurd coordinate
  robot(40, 0, 0.9f);                    // id out of range
  auto* b = det->add_balls();
  b->set_x(std::numeric_limits<float>::infinity());
  b->set_y(0);
  b->set_confidence(1);
  b->set_pixel_x(0);
  b->set_pixel_y(0);
  auto out = d.decode(bytes_of(w), 5.0, "x");
  ASSERT_TRUE(out.frame);
  ASSERT_EQ(view((*out.frame)->robots_blue).size(), 1u);
  EXPECT_NEAR(view((*out.frame)->robots_blue)[0].pos.x, 1.2, 1e-6);
  EXPECT_TRUE(view((*out.frame)->balls).empty());
  EXPECT_EQ(bad.count("duplicate robot id"), 1u);
  EXPECT_EQ(bad.count("robot"), 2u);
  EXPECT_EQ(bad.count("robot id"), 1u);
  EXPECT_EQ(bad.count("ball"), 1u);
}

TEST(VisionDecoder, GarbageAndTruncatedPacketsNeverCrash) {
  BadInput bad("test");
  vision::Decoder d(bad);
  const auto good = fixture("grsim_geometry.bin");
  std::mt19937 rng(7);
  std::uint64_t frames = 0;
  for (int i = 0; i < 20000; ++i) {
    auto m = good;
    if (i % 2 == 0) {
      m.resize(rng() % m.size());
    } else {
      for (int k = 0; k < 4; ++k) m[rng() % m.size()] = static_cast<std::uint8_t>(rng());
    }
    auto out = d.decode(m, 10.0 + i * 0.016, "fuzz");
    if (out.frame) {
      frames++;
      for (const auto& r : view((*out.frame)->robots_yellow)) {
        EXPECT_TRUE(std::isfinite(r.pos.x) && std::abs(r.pos.x) <= 20);
      }
    }
  }
  EXPECT_GT(bad.count("unparsable packet"), 1000u);
  EXPECT_EQ(d.decode({}, 1.0, "x").frame.has_value(), false);
  EXPECT_GE(bad.count("packet size"), 1u);
}
