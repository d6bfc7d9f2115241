// The vision packets as a vision client sees them: wrappers decode with the project's protos, each
// camera reports what lies in its region (overlaps seen twice), in mm and rad, with simulation
// time stamps; the geometry names the field lines as SSL-Vision does and comes every 3 s. With
// latency, packets are held that long and say so in t_sent; missed detections drop objects at the
// configured rate, the same ones for the same seed.
#include "tiki/sim/vision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/physics.hpp"

using namespace tiki::sim;
namespace ssl = tiki::ssl;

namespace {

WorldConfig one_robot_field() {
  WorldConfig c;
  c.robots_per_team = 0;
  return c;
}

// The packets as they go over the wire, decoded again.
std::vector<ssl::SSL_WrapperPacket> over_the_wire(VisionBuilder& v, const World& w) {
  std::vector<ssl::SSL_WrapperPacket> out;
  for (const auto& p : v.frame(w)) {
    std::string bytes;
    EXPECT_TRUE(p.SerializeToString(&bytes));
    ssl::SSL_WrapperPacket decoded;
    EXPECT_TRUE(decoded.ParseFromString(bytes));
    out.push_back(decoded);
  }
  return out;
}

// Camera ids whose frame holds blue robot `id`.
std::set<std::uint32_t> cameras_seeing_robot(const std::vector<ssl::SSL_WrapperPacket>& packets,
                                             int id) {
  std::set<std::uint32_t> cams;
  for (const auto& p : packets) {
    for (const auto& r : p.detection().robots_blue()) {
      if (r.robot_id() == static_cast<std::uint32_t>(id)) cams.insert(p.detection().camera_id());
    }
  }
  return cams;
}

const ssl::SSL_FieldLineSegment* line(const ssl::SSL_GeometryData& g, const std::string& name) {
  for (const auto& l : g.field().field_lines()) {
    if (l.name() == name) return &l;
  }
  return nullptr;
}

}  // namespace

TEST(Vision, OneWrapperPerCameraThatDecodes) {
  World w{WorldConfig{}};
  VisionBuilder v(w.config(), VisionConfig{});
  const auto packets = over_the_wire(v, w);
  ASSERT_EQ(packets.size(), 4u);
  std::set<std::uint32_t> ids;
  std::size_t blue = 0, yellow = 0, balls = 0;
  for (const auto& p : packets) {
    ASSERT_TRUE(p.has_detection());
    EXPECT_FALSE(p.has_source());  // like grSim
    ids.insert(p.detection().camera_id());
    EXPECT_EQ(p.detection().frame_number(), 0u);
    EXPECT_DOUBLE_EQ(p.detection().t_capture(), 0.0);
    EXPECT_DOUBLE_EQ(p.detection().t_sent(), 0.0);
    blue += static_cast<std::size_t>(p.detection().robots_blue_size());
    yellow += static_cast<std::size_t>(p.detection().robots_yellow_size());
    balls += static_cast<std::size_t>(p.detection().balls_size());
    for (const auto& r : p.detection().robots_blue()) {
      EXPECT_EQ(r.confidence(), 1.0F);
      EXPECT_LT(r.x(), 0.0F);  // blue starts on the -x half
    }
  }
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 2, 3}));
  EXPECT_GE(blue, 6u);  // every robot at least once (the keeper on the split line twice)
  EXPECT_GE(yellow, 6u);
  EXPECT_EQ(balls, 4u);  // the centre spot is in every camera's overlap
}

TEST(Vision, EachRobotAppearsInTheCamerasCoveringIt) {
  World w(one_robot_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 7, {3, 2}, 0));
  VisionBuilder v(w.config(), VisionConfig{});
  // grSim's quadrants: 0 (+x,+y), 1 (+x,-y), 2 (-x,-y), 3 (-x,+y); bands 0.3 m wide are shared.
  const std::vector<std::pair<Vec2, std::set<std::uint32_t>>> cases = {
      {{3, 2}, {0}},       {{3, -2}, {1}},     {{-3, -2}, {2}},
      {{-3, 2}, {3}},      {{0.1, 2}, {0, 3}}, {{-0.1, -2}, {1, 2}},
      {{3, 0.14}, {0, 1}}, {{3, 0.16}, {0}},   {{0.05, -0.05}, {0, 1, 2, 3}},
      {{-6.2, 4.7}, {3}},  // in the boundary, by the wall: still seen
  };
  for (const auto& [pos, expected] : cases) {
    w.find(Team::Blue, 7)->pos = pos;
    EXPECT_EQ(cameras_seeing_robot(over_the_wire(v, w), 7), expected) << pos.x << ", " << pos.y;
  }
}

TEST(Vision, PositionsInMillimetresAndHeadingsInRadians) {
  World w(one_robot_field());
  ASSERT_TRUE(w.add_robot(Team::Yellow, 4, {1.234, -0.567}, 1.0));
  ASSERT_TRUE(w.add_robot(Team::Blue, 2, {-2.5, 3.25}, -2.5));
  Ball b;
  b.pos = {2.0, -1.5};
  w.set_ball(b);
  VisionBuilder v(w.config(), VisionConfig{});
  bool saw_yellow = false, saw_blue = false, saw_ball = false;
  for (const auto& p : over_the_wire(v, w)) {
    for (const auto& r : p.detection().robots_yellow()) {
      EXPECT_EQ(r.robot_id(), 4u);
      EXPECT_NEAR(r.x(), 1234.0, 0.01);
      EXPECT_NEAR(r.y(), -567.0, 0.01);
      EXPECT_NEAR(r.orientation(), 1.0, 1e-6);
      EXPECT_NEAR(r.height(), 150.0, 1e-3);
      saw_yellow = true;
    }
    for (const auto& r : p.detection().robots_blue()) {
      EXPECT_NEAR(r.x(), -2500.0, 0.01);
      EXPECT_NEAR(r.y(), 3250.0, 0.01);
      EXPECT_NEAR(r.orientation(), -2.5, 1e-6);
      saw_blue = true;
    }
    for (const auto& ball : p.detection().balls()) {
      EXPECT_NEAR(ball.x(), 2000.0, 0.01);
      EXPECT_NEAR(ball.y(), -1500.0, 0.01);
      EXPECT_FALSE(ball.has_z());  // on the ground
      EXPECT_EQ(p.detection().camera_id(), 1u);
      saw_ball = true;
    }
  }
  EXPECT_TRUE(saw_yellow && saw_blue && saw_ball);
}

TEST(Vision, TimesAreSimulationSecondsAndFramesCount) {
  World w{WorldConfig{}};
  VisionBuilder v(w.config(), VisionConfig{});
  for (int k = 0; k < 5; ++k) {
    for (int i = 0; i < 40; ++i) w.step();
    for (const auto& p : over_the_wire(v, w)) {
      EXPECT_EQ(p.detection().frame_number(), static_cast<std::uint32_t>(k));
      EXPECT_NEAR(p.detection().t_capture(), 0.2 * (k + 1), 1e-9);
      EXPECT_GE(p.detection().t_sent(), p.detection().t_capture());
    }
  }
}

TEST(Vision, GeometryAtTheStartAndEveryThreeSeconds) {
  World w{WorldConfig{}};
  VisionBuilder v(w.config(), VisionConfig{});
  std::vector<double> times;
  for (int i = 0; i <= 200 * 7; ++i) {
    if (i % 4 == 0) {  // 50 frames a second
      const auto packets = over_the_wire(v, w);
      for (std::size_t k = 0; k < packets.size(); ++k) {
        if (!packets[k].has_geometry()) continue;
        EXPECT_EQ(k, 0u) << "geometry rides in the frame's first packet only";
        times.push_back(w.time());
      }
    }
    w.step();
  }
  ASSERT_EQ(times.size(), 3u);
  EXPECT_NEAR(times[0], 0.0, 1e-9);
  EXPECT_NEAR(times[1], 3.0, 0.021);
  EXPECT_NEAR(times[2], 6.0, 0.041);
}

TEST(Vision, GeometryDescribesTheFieldInMillimetres) {
  World w{WorldConfig{}};
  VisionBuilder v(w.config(), VisionConfig{});
  const auto packets = over_the_wire(v, w);
  ASSERT_TRUE(packets[0].has_geometry());
  const auto& g = packets[0].geometry();
  EXPECT_EQ(g.field().field_length(), 12000);
  EXPECT_EQ(g.field().field_width(), 9000);
  EXPECT_EQ(g.field().goal_width(), 1800);
  EXPECT_EQ(g.field().goal_depth(), 180);
  EXPECT_EQ(g.field().boundary_width(), 300);
  EXPECT_EQ(g.field().penalty_area_depth(), 1800);
  EXPECT_EQ(g.field().penalty_area_width(), 3600);
  EXPECT_EQ(g.field().goal_center_to_penalty_mark(), 8000);
  EXPECT_FLOAT_EQ(g.field().ball_radius(), 21.5F);
  EXPECT_FLOAT_EQ(g.field().max_robot_radius(), 90.0F);
  for (const char* name : {"TopTouchLine", "BottomTouchLine", "LeftGoalLine", "RightGoalLine",
                           "HalfwayLine", "CenterLine", "LeftPenaltyStretch", "RightPenaltyStretch",
                           "LeftFieldLeftPenaltyStretch", "LeftFieldRightPenaltyStretch",
                           "RightFieldLeftPenaltyStretch", "RightFieldRightPenaltyStretch"}) {
    EXPECT_NE(line(g, name), nullptr) << name;
  }
  // The defense area from the lines alone, as a client must do for grSim: 1.8 m deep, 3.6 m wide.
  const auto* stretch = line(g, "LeftPenaltyStretch");
  const auto* goal_line = line(g, "LeftGoalLine");
  ASSERT_TRUE(stretch && goal_line);
  EXPECT_NEAR(stretch->p1().x() - goal_line->p1().x(), 1800.0, 0.01);
  EXPECT_NEAR(std::abs(stretch->p2().y() - stretch->p1().y()), 3600.0, 0.01);
  EXPECT_EQ(line(g, "TopTouchLine")->type(), ssl::TopTouchLine);
  EXPECT_NEAR(line(g, "TopTouchLine")->p1().y() + 5.0F, 4500.0,
              0.01);  // outer edge on the field edge
  ASSERT_EQ(g.field().field_arcs_size(), 1);
  EXPECT_EQ(g.field().field_arcs(0).name(), "CenterCircle");
  EXPECT_NEAR(g.field().field_arcs(0).radius(), 495.0, 0.01);
  // Four calibrations, each camera above its quadrant.
  ASSERT_EQ(g.calib_size(), 4);
  for (const auto& c : g.calib()) {
    const double sx = c.camera_id() <= 1 ? 1.0 : -1.0,
                 sy = (c.camera_id() == 0 || c.camera_id() == 3) ? 1.0 : -1.0;
    EXPECT_NEAR(c.derived_camera_world_tx(), sx * 3000.0, 0.01) << c.camera_id();
    EXPECT_NEAR(c.derived_camera_world_ty(), sy * 2250.0, 0.01) << c.camera_id();
    EXPECT_NEAR(c.derived_camera_world_tz(), 4000.0, 0.01);
  }
  // The ball models are the simulator's own numbers (accelerations negative, in m/s^2).
  ASSERT_TRUE(g.models().has_straight_two_phase());
  EXPECT_DOUBLE_EQ(g.models().straight_two_phase().acc_roll(), -w.config().ball.acc_roll);
  EXPECT_DOUBLE_EQ(g.models().straight_two_phase().acc_slide(), -w.config().ball.acc_slide);
  EXPECT_DOUBLE_EQ(g.models().straight_two_phase().k_switch(), w.config().ball.k_switch);
  EXPECT_DOUBLE_EQ(g.models().chip_fixed_loss().damping_z(), w.config().ball.chip_damping_z);
}

TEST(Vision, BallModelsAreTheSharedBallTheWorldMovesWith) {
  // The physics file's ball (what every predicting process loads), then one with other numbers.
  for (const bool from_file : {true, false}) {
    WorldConfig c = one_robot_field();
    c.ball = tiki::load_physics().ball;
    if (!from_file) {
      c.ball.acc_slide = 4.5;
      c.ball.acc_roll = 0.35;
      c.ball.k_switch = 0.65;
      c.ball.chip_damping_xy_first = 0.7;
      c.ball.chip_damping_xy_others = 0.9;
      c.ball.chip_damping_z = 0.45;
      c.ball.radius = 0.0213;
    }
    World w(c);
    VisionBuilder v(c, VisionConfig{});
    const auto g = v.geometry();
    const auto& two_phase = g.models().straight_two_phase();
    const auto& chip = g.models().chip_fixed_loss();
    EXPECT_DOUBLE_EQ(two_phase.acc_slide(), -c.ball.acc_slide) << from_file;
    EXPECT_DOUBLE_EQ(two_phase.acc_roll(), -c.ball.acc_roll) << from_file;
    EXPECT_DOUBLE_EQ(two_phase.k_switch(), c.ball.k_switch) << from_file;
    EXPECT_DOUBLE_EQ(chip.damping_xy_first_hop(), c.ball.chip_damping_xy_first) << from_file;
    EXPECT_DOUBLE_EQ(chip.damping_xy_other_hops(), c.ball.chip_damping_xy_others) << from_file;
    EXPECT_DOUBLE_EQ(chip.damping_z(), c.ball.chip_damping_z) << from_file;
    EXPECT_FLOAT_EQ(g.field().ball_radius(), static_cast<float>(c.ball.radius * 1000.0));
    EXPECT_LT(two_phase.acc_slide(), 0.0);  // the league's sign
  }
}

TEST(Vision, DivisionBAndOtherCameraCounts) {
  WorldConfig c = WorldConfig::division(Division::B);
  World w(c);
  for (int n : {1, 2, 6, 8}) {
    VisionConfig vc;
    vc.camera_count = n;
    VisionBuilder v(c, vc);
    const auto packets = over_the_wire(v, w);
    ASSERT_EQ(packets.size(), static_cast<std::size_t>(n));
    const auto& g = packets[0].geometry();
    EXPECT_EQ(g.field().field_length(), 9000);
    EXPECT_EQ(g.field().field_width(), 6000);
    EXPECT_EQ(g.field().goal_width(), 1000);
    EXPECT_EQ(g.field().penalty_area_depth(), 1000);
    EXPECT_EQ(g.field().goal_center_to_penalty_mark(), 6000);
    EXPECT_EQ(g.calib_size(), n);
    // Every robot is seen by at least one camera.
    std::map<std::pair<int, std::uint32_t>, int> seen;
    for (const auto& p : packets) {
      for (const auto& r : p.detection().robots_blue()) seen[{0, r.robot_id()}]++;
      for (const auto& r : p.detection().robots_yellow()) seen[{1, r.robot_id()}]++;
    }
    EXPECT_EQ(seen.size(), 12u) << n << " cameras";
  }
  VisionConfig bad;
  bad.camera_count = 0;
  EXPECT_THROW(make_cameras(c.field, bad), std::invalid_argument);
}

TEST(Vision, PixelsFollowTheCalibration) {
  World w(one_robot_field());
  VisionBuilder v(w.config(), VisionConfig{});
  const Camera& cam = v.cameras()[0];
  // Right below the camera: the principal point.
  const Vec2 centre = cam.project(cam.position, 0.0);
  EXPECT_NEAR(centre.x, cam.image_width / 2.0, 1e-9);
  EXPECT_NEAR(centre.y, cam.image_height / 2.0, 1e-9);
  // The region's corners stay inside the image.
  for (Vec2 corner : {Vec2{cam.x_min, cam.y_min}, Vec2{cam.x_max, cam.y_max}}) {
    const Vec2 px = cam.project(corner, 0.0);
    EXPECT_GE(px.x, -1e-6);
    EXPECT_LE(px.x, cam.image_width + 1e-6);
    EXPECT_GE(px.y, -1e-6);
    EXPECT_LE(px.y, cam.image_height + 1e-6);
  }
}

TEST(Vision, NoiseHasTheConfiguredSpreadAndFollowsTheSeed) {
  World w(one_robot_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 0, {3, 2}, 0.5));
  VisionConfig vc;
  vc.position_noise = 0.01;
  vc.orientation_noise = 0.02;
  auto sample = [&](std::uint64_t seed) {
    vc.seed = seed;
    VisionBuilder v(w.config(), vc);
    std::vector<double> xs, hs;
    for (int i = 0; i < 2000; ++i) {
      for (const auto& p : v.frame(w)) {
        for (const auto& r : p.detection().robots_blue()) {
          xs.push_back(r.x());
          hs.push_back(r.orientation());
        }
      }
    }
    return std::make_pair(xs, hs);
  };
  const auto [xs, hs] = sample(7);
  ASSERT_EQ(xs.size(), 2000u);
  double mean = 0, var = 0, hvar = 0;
  for (double x : xs) mean += x / static_cast<double>(xs.size());
  for (double x : xs) var += (x - mean) * (x - mean) / static_cast<double>(xs.size());
  for (double h : hs) hvar += (h - 0.5) * (h - 0.5) / static_cast<double>(hs.size());
  EXPECT_NEAR(mean, 3000.0, 1.0);
  EXPECT_NEAR(std::sqrt(var), 10.0, 0.5);  // 0.01 m in mm
  EXPECT_NEAR(std::sqrt(hvar), 0.02, 0.002);
  EXPECT_EQ(sample(7).first, xs);
  EXPECT_NE(sample(8).first, xs);
}

TEST(Vision, NoiseCanBeChangedWhileRunning) {
  World w(one_robot_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 0, {3, 2}, 0.5));
  VisionBuilder v(w.config(), VisionConfig{});
  auto robot_x = [&] { return v.frame(w)[0].detection().robots_blue(0).x(); };
  EXPECT_EQ(robot_x(), 3000.0F);
  v.set_noise(0.05, 0.0);
  bool moved = false;
  for (int i = 0; i < 10; ++i) moved = moved || robot_x() != 3000.0F;
  EXPECT_TRUE(moved);
  v.set_noise(0.0, 0.0);
  EXPECT_EQ(robot_x(), 3000.0F);
}

namespace {

// Objects (balls and robots) in all of a frame's packets.
std::size_t objects(const std::vector<ssl::SSL_WrapperPacket>& packets) {
  std::size_t n = 0;
  for (const auto& p : packets) {
    const auto& d = p.detection();
    n += static_cast<std::size_t>(d.balls_size() + d.robots_blue_size() + d.robots_yellow_size());
  }
  return n;
}

}  // namespace

TEST(Vision, MissedDetectionsAtTheConfiguredRate) {
  World w{WorldConfig{}};  // 12 robots and the ball, some seen by two cameras
  for (const double rate : {0.05, 0.2, 0.5}) {
    SCOPED_TRACE(testing::Message() << "rate " << rate);
    VisionConfig all;
    VisionConfig some;
    some.missed_detection = rate;
    VisionBuilder full(w.config(), all);
    VisionBuilder missing(w.config(), some);
    std::size_t seen_all = 0, seen = 0;
    for (int k = 0; k < 2000; ++k) {
      w.step();
      seen_all += objects(full.frame(w));
      seen += objects(missing.frame(w));
    }
    const double missed = 1.0 - static_cast<double>(seen) / static_cast<double>(seen_all);
    RecordProperty("missed_permille_at_" + std::to_string(std::lround(rate * 100)) + "pct",
                   static_cast<int>(std::lround(missed * 1000)));
    EXPECT_NEAR(missed, rate, 0.02);
  }
  VisionConfig bad;
  bad.missed_detection = 1.5;
  EXPECT_THROW(VisionBuilder(w.config(), bad), std::invalid_argument);
}

TEST(Vision, MissedDetectionsAreTheSameForTheSameSeed) {
  World w{WorldConfig{}};
  VisionConfig c;
  c.missed_detection = 0.3;
  VisionBuilder a(w.config(), c), b(w.config(), c);
  c.seed = 2;
  VisionBuilder other(w.config(), c);
  bool differs = false;
  for (int k = 0; k < 50; ++k) {
    w.step();
    const auto pa = a.frame(w), pb = b.frame(w), po = other.frame(w);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      EXPECT_EQ(pa[i].SerializeAsString(), pb[i].SerializeAsString());
      if (pa[i].SerializeAsString() != po[i].SerializeAsString()) differs = true;
    }
  }
  EXPECT_TRUE(differs);
}

TEST(Vision, LatencyHoldsPacketsAndStampsTheSendTime) {
  World w{WorldConfig{}};
  VisionConfig c;
  c.latency = 0.05;
  VisionBuilder v(w.config(), c);
  VisionDelay delay(c.latency);
  // Frames at 60 Hz, steps at 200 Hz, as tiki-sim runs them: each packet leaves at the first step
  // at or after its capture time plus the latency.
  double next_frame = 0.0;
  std::vector<double> lateness;
  for (int i = 0; i < 400; ++i) {
    w.step();
    if (w.time() + 1e-9 >= next_frame) {
      delay.push(w.time(), v.frame(w));
      next_frame += 1.0 / 60;
    }
    for (const auto& p : delay.due(w.time())) {
      EXPECT_NEAR(p.detection().t_sent() - p.detection().t_capture(), 0.05, 1e-9);
      lateness.push_back(w.time() - p.detection().t_capture());
    }
  }
  ASSERT_GT(lateness.size(), 100u);
  for (double l : lateness) {
    EXPECT_GE(l, 0.05 - 1e-9);
    EXPECT_LT(l, 0.05 + w.dt());
  }
  EXPECT_LE(delay.held(), 4u);  // about 0.05 s of frames
  // Without latency they leave at once, stamped as captured.
  VisionBuilder now(w.config(), VisionConfig{});
  VisionDelay none(0.0);
  none.push(w.time(), now.frame(w));
  const auto out = none.due(w.time());
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].detection().t_sent(), out[0].detection().t_capture());
}

// The realism of the league's other simulators (deploy/config/realism/Realistic.yaml) ------------

// t_capture may claim a later capture than the real one (a vision that stamps only part of its
// delay): t_sent still says when the frame left.
TEST(Vision, TheStampMayLeaveOutPartOfTheDelay) {
  World w(one_robot_field());
  VisionConfig c;
  c.latency = 0.035;
  c.stamp_late = 0.025;
  VisionBuilder v(w.config(), c);
  for (int k = 0; k < 7; ++k) w.step();
  const auto d = v.frame(w).front().detection();
  EXPECT_NEAR(d.t_capture(), w.time() + 0.025, 1e-9);
  EXPECT_NEAR(d.t_sent() - d.t_capture(), 0.010, 1e-9);
}

// Each camera's detections are off by the offset, each in its own direction: where two cameras
// see a robot they disagree, by up to twice the offset.
TEST(Vision, EachCameraIsOffByItsOwnOffset) {
  World w(one_robot_field());
  ASSERT_TRUE(w.add_robot(Team::Blue, 3, {0.05, 1.0}, 0.0));  // on the split line: cameras 0 and 3
  VisionConfig c;
  c.camera_offset = 0.02;
  VisionBuilder v(w.config(), c);
  std::vector<std::pair<double, double>> seen;
  for (const auto& p : v.frame(w)) {
    for (const auto& r : p.detection().robots_blue()) seen.emplace_back(r.x() / 1000.0, r.y() / 1000.0);
  }
  ASSERT_EQ(seen.size(), 2u);
  for (const auto& [x, y] : seen) EXPECT_NEAR(std::hypot(x - 0.05, y - 1.0), 0.02, 1e-4);
  EXPECT_GT(std::hypot(seen[0].first - seen[1].first, seen[0].second - seen[1].second), 1e-3);
}

// A robot between a camera and the ball hides it from that camera; beside or behind it, not.
TEST(Vision, ARobotHidesTheBallFromACameraBehindIt) {
  for (const bool occlusion : {true, false}) {
    WorldConfig wc = one_robot_field();
    wc.robot.height = 0.15;
    World w(wc);
    VisionConfig c;
    c.camera_count = 1;  // one camera above the middle of the field
    c.ball_occlusion = occlusion;
    VisionBuilder v(w.config(), c);
    const Vec2 ball{3.0, 2.0};
    const Vec2 to_cam = (Vec2{0, 0} - ball).unit();
    Ball b;
    b.pos = ball;
    w.set_ball(b);
    auto balls = [&] { return v.frame(w).front().detection().balls_size(); };
    ASSERT_TRUE(w.add_robot(Team::Blue, 0, ball + to_cam * 0.12, 0.0));  // between: hidden
    EXPECT_EQ(balls(), occlusion ? 0 : 1);
    w.find(Team::Blue, 0)->pos = ball - to_cam * 0.12;  // behind the ball: seen
    EXPECT_EQ(balls(), 1);
    w.find(Team::Blue, 0)->pos = ball + Vec2{-to_cam.y, to_cam.x} * 0.12;  // beside: seen
    EXPECT_EQ(balls(), 1);
  }
}

// False balls at the configured rate per robot, each at one end of a robot's dribbler bar; the
// ball's own misses on top of the robots'.
TEST(Vision, FalseBallsAtTheBarsEndsAndTheBallMissedOnItsOwn) {
  World w{WorldConfig{}};  // 12 robots
  VisionConfig c;
  c.camera_count = 1;
  c.false_balls_per_robot_s = 2.0;
  c.missed_ball = 0.3;
  VisionBuilder v(w.config(), c);
  const double at_end = std::hypot(w.config().robot.ball_at_dribbler(w.config().ball.radius),
                                   w.config().robot.dribbler_width / 2);
  int frames = 0, real = 0, fake = 0, robots = 0;
  for (int k = 0; k < 2000; ++k) {  // 10 s
    w.step();
    ++frames;
    const auto d = v.frame(w).front().detection();
    robots += d.robots_blue_size() + d.robots_yellow_size();
    for (const auto& b : d.balls()) {
      const Vec2 p{b.x() / 1000.0, b.y() / 1000.0};
      if ((p - w.ball().pos).norm() < 1e-3) {
        ++real;
        continue;
      }
      ++fake;
      double nearest = 1e9;
      for (const Robot& r : w.robots()) nearest = std::min(nearest, std::abs((p - r.pos).norm() - at_end));
      EXPECT_LT(nearest, 1e-3);
    }
  }
  EXPECT_EQ(robots, 12 * frames);  // robots are not missed
  EXPECT_NEAR(real / static_cast<double>(frames), 0.7, 0.03);
  EXPECT_NEAR(fake, 12 * 2.0 * 10.0, 60);  // 240 expected
}
