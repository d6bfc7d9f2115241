// One vision source at a time, and only its plausible geometry: a second sender or a bad field on
// the group must not change tiki's field or mix into its frames.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/json.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/vision/decoder.hpp"

using namespace tiki;

namespace {

ssl::SSL_WrapperPacket grsim(int cam) {
  const std::string name = std::string(TIKI_FIXTURES_DIR) + "/peers/grsim_geometry_cam" +
                           std::to_string(cam) + ".bin";
  std::ifstream f(name, std::ios::binary);
  ssl::SSL_WrapperPacket w;
  EXPECT_TRUE(w.ParseFromIstream(&f)) << name;
  return w;
}

std::vector<std::uint8_t> bytes_of(const ssl::SSL_WrapperPacket& w) {
  const std::string s = w.SerializeAsString();
  return {s.begin(), s.end()};
}

constexpr const char* kReal = "127.0.0.1:40000";
constexpr const char* kOther = "127.0.0.1:40001";

}  // namespace

TEST(VisionSource, ASecondSenderIsDroppedUntilOursIsSilent) {
  BadInput bad("test");
  vision::Decoder d({.source_timeout_s = 1.0}, bad);
  const auto packet = bytes_of(grsim(0));
  auto first = d.decode(packet, 100.0, kReal);
  ASSERT_TRUE(first.frame && first.geometry);
  EXPECT_EQ(first.source_change, "following 127.0.0.1:40000");
  EXPECT_EQ(d.source(), kReal);

  for (double t : {100.5, 101.9}) {
    auto other = d.decode(packet, t, kOther);
    EXPECT_FALSE(other.frame || other.geometry) << t;
    EXPECT_TRUE(other.source_change.empty());
    if (t < 101) EXPECT_TRUE(d.decode(packet, 101.0, kReal).frame);
  }
  EXPECT_EQ(bad.count("other vision source"), 2u);

  // Ours silent for 1.1 s: the other takes over, once, with a fresh clock and field.
  auto taken = d.decode(packet, 102.1, kOther);
  ASSERT_TRUE(taken.frame);
  EXPECT_EQ(taken.source_change, "following 127.0.0.1:40001 (127.0.0.1:40000 silent for 1.1 s)");
  EXPECT_TRUE(taken.geometry);
  EXPECT_NEAR((*taken.frame)->t_sent, 102.1, 1e-6);
  EXPECT_FALSE(d.decode(packet, 102.2, kReal).frame);
  auto again = d.decode(packet, 102.3, kOther);
  EXPECT_TRUE(again.frame && !again.geometry && again.source_change.empty());
}

TEST(VisionSource, TheWrappersSourceIsPartOfIt) {
  BadInput bad("test");
  vision::Decoder d(bad);
  auto w = grsim(1);
  w.set_source(ssl::SSL_SOURCE_SSL_VISION);
  EXPECT_EQ(d.decode(bytes_of(w), 1.0, kReal).source_change, "following 127.0.0.1:40000 (ssl-vision)");
  w.set_source(ssl::SSL_SOURCE_GRSIM);
  EXPECT_FALSE(d.decode(bytes_of(w), 1.01, kReal).frame);
  EXPECT_EQ(bad.count("other vision source"), 1u);
}

TEST(VisionGeometry, ImplausibleFieldsAreDroppedAndTheFieldStays) {
  BadInput bad("test");
  vision::Decoder d(bad);
  ASSERT_TRUE(d.decode(bytes_of(grsim(0)), 1.0, kReal).geometry);
  using Edit = void (*)(ssl::SSL_GeometryData&);
  const Edit edits[] = {
      [](ssl::SSL_GeometryData& g) { g.mutable_field()->set_field_width(810); },
      [](ssl::SSL_GeometryData& g) { g.mutable_field()->set_field_length(120000); },
      [](ssl::SSL_GeometryData& g) { g.mutable_field()->set_goal_width(9000); },
      [](ssl::SSL_GeometryData& g) { g.mutable_field()->set_goal_depth(-180); },
      [](ssl::SSL_GeometryData& g) {
        g.mutable_field()->set_penalty_area_width(10000);
        g.mutable_field()->set_penalty_area_depth(1800);
      },
      [](ssl::SSL_GeometryData& g) { g.mutable_field()->mutable_field_lines(0)->mutable_p1()->set_x(1e9); },
      [](ssl::SSL_GeometryData& g) { g.mutable_calib(0)->set_focal_length(std::nanf("")); },
      [](ssl::SSL_GeometryData& g) { g.mutable_calib(0)->set_derived_camera_world_tz(-4000); },
      [](ssl::SSL_GeometryData& g) {
        auto* c = g.mutable_calib(0);
        c->set_q0(0), c->set_q1(0), c->set_q2(0), c->set_q3(0);
      },
  };
  int i = 0;
  for (const Edit edit : edits) {
    auto w = grsim(0);
    edit(*w.mutable_geometry());
    auto out = d.decode(bytes_of(w), 1.1 + i * 0.01, kReal);
    EXPECT_FALSE(out.geometry) << "edit " << i;
    EXPECT_TRUE(out.frame) << "edit " << i << ": the detection is still good";
    EXPECT_EQ(bad.count("implausible geometry"), static_cast<std::uint64_t>(++i));
  }
  // A real field of other measures (ER-Force's) is a change: published once.
  auto w = grsim(0);
  w.mutable_geometry()->mutable_field()->set_field_length(12040);
  w.mutable_geometry()->mutable_field()->set_field_width(9020);
  auto changed = d.decode(bytes_of(w), 2.0, kReal);
  ASSERT_TRUE(changed.geometry);
  EXPECT_EQ(changed.geometry_change, "field 12.04 x 9.02 m");
  EXPECT_FALSE(d.decode(bytes_of(w), 2.1, kReal).geometry);
  // Division B's field is plausible too.
  EXPECT_EQ(vision::implausible(*vision::convert_geometry([] {
              auto b = grsim(0).geometry();
              b.mutable_field()->set_field_length(9000);
              b.mutable_field()->set_field_width(6000);
              b.mutable_field()->set_goal_width(1000);
              b.mutable_field()->clear_field_lines();
              return b;
            }(), 0)),
            "");
}

TEST(VisionGeometry, AnImplausibleFieldTakesNoSourceOver) {
  BadInput bad("test");
  vision::Decoder d(bad);
  auto w = grsim(0);
  w.clear_detection();
  w.mutable_geometry()->mutable_field()->set_field_width(810);
  EXPECT_FALSE(d.decode(bytes_of(w), 1.0, kReal).geometry);
  EXPECT_EQ(d.source(), "");
  EXPECT_EQ(bad.count("unusable packet"), 1u);
}

TEST(VisionGeometry, WireNamesAreValidUtf8) {
  BadInput bad("test");
  vision::Decoder d(bad);
  auto w = grsim(0);
  w.mutable_geometry()->mutable_field()->mutable_field_lines(0)->set_name("Top\xFFTouch\xC3");
  auto out = d.decode(bytes_of(w), 1.0, kReal);
  ASSERT_TRUE(out.geometry);
  EXPECT_EQ(str(view((*out.geometry)->lines)[0].name), "Top\\xFFTouch\\xC3");
  EXPECT_NO_THROW((void)to_json(**out.geometry).dump());
}
