// Tests of the league's wire protocols as tiki defines them (idl/proto): real grSim captures decode
// to what grSim sent, every top-level message survives an encode/decode round trip, the field
// numbers are the league's, and malformed bytes are rejected without crashing.

#include <gtest/gtest.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/stubs/logging.h>
#include <google/protobuf/util/message_differencer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "grSim_Packet.pb.h"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_deployed.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"
#include "ssl_simulation_synchronous.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/proto/sim_replies.hpp"

namespace {

using google::protobuf::util::MessageDifferencer;

std::string read_fixture(const std::string& name) {
  const std::string path = std::string(TIKI_FIXTURES_DIR) + "/" + name;
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <typename Message>
bool parse(Message& msg, const std::string& bytes) {
  return msg.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()));
}

// Serialises, parses into a fresh message and checks that nothing was lost.
template <typename Message>
Message round_trip(const Message& original) {
  EXPECT_TRUE(original.IsInitialized()) << original.InitializationErrorString();
  std::string bytes;
  EXPECT_TRUE(original.SerializeToString(&bytes));
  Message decoded;
  EXPECT_TRUE(parse(decoded, bytes));
  EXPECT_TRUE(MessageDifferencer::Equals(original, decoded))
      << "sent:\n" << original.DebugString() << "got:\n" << decoded.DebugString();
  return decoded;
}

// grSim: field 12 x 9 m, boundary 0.3 m; robots and balls must lie inside, with a margin [mm].
constexpr float kHalfLengthMm = 6000.0F;
constexpr float kHalfWidthMm = 4500.0F;
constexpr float kMarginMm = 300.0F;
constexpr float kPi = std::numbers::pi_v<float>;

void expect_on_field(float x_mm, float y_mm) {
  EXPECT_LE(std::abs(x_mm), kHalfLengthMm + kMarginMm);
  EXPECT_LE(std::abs(y_mm), kHalfWidthMm + kMarginMm);
}

// Camera 0's view as grSim captured it in both fixtures: one ball on the centre spot and eight
// yellow robots on the positive half (blue ones are seen by the other cameras).
void expect_grsim_camera0_frame(const tiki::ssl::SSL_DetectionFrame& frame) {
  EXPECT_LT(frame.camera_id(), 8U);
  EXPECT_EQ(frame.camera_id(), 0U);
  EXPECT_FALSE(frame.has_t_capture_camera());
  EXPECT_GE(frame.t_sent(), frame.t_capture());

  ASSERT_EQ(frame.balls_size(), 1);
  const auto& ball = frame.balls(0);
  EXPECT_GT(ball.confidence(), 0.9F);
  EXPECT_LE(ball.confidence(), 1.0F);
  EXPECT_FLOAT_EQ(ball.x(), 0.0F);
  EXPECT_FLOAT_EQ(ball.y(), 0.0F);
  EXPECT_FALSE(ball.has_z());
  EXPECT_FALSE(ball.has_area());

  EXPECT_EQ(frame.robots_blue_size(), 0);
  ASSERT_EQ(frame.robots_yellow_size(), 8);
  std::set<std::uint32_t> ids;
  for (const auto& robot : frame.robots_yellow()) {
    ASSERT_TRUE(robot.has_robot_id());
    EXPECT_LT(robot.robot_id(), 16U);
    ids.insert(robot.robot_id());
    EXPECT_FLOAT_EQ(robot.confidence(), 1.0F);
    expect_on_field(robot.x(), robot.y());
    EXPECT_GT(robot.x(), 0.0F) << "camera 0 sees the positive half";
    ASSERT_TRUE(robot.has_orientation());
    EXPECT_NEAR(std::abs(robot.orientation()), kPi, 1e-5F) << "yellow faces -x at the start";
    EXPECT_FALSE(robot.has_height());
  }
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 3, 4, 5, 6, 8, 10}));

  // Robot 0 at (1497.6, 1120) mm, robot 10 at (3197.6, 2250) mm.
  EXPECT_NEAR(frame.robots_yellow(0).x(), 1497.57F, 0.01F);
  EXPECT_FLOAT_EQ(frame.robots_yellow(0).y(), 1120.0F);
  EXPECT_EQ(frame.robots_yellow(7).robot_id(), 10U);
  EXPECT_NEAR(frame.robots_yellow(7).x(), 3197.57F, 0.01F);
  EXPECT_FLOAT_EQ(frame.robots_yellow(7).y(), 2250.0F);
}

// True when the message or any message inside it holds fields its definition does not know.
bool has_unknown_fields(const google::protobuf::Message& msg) {
  const auto* reflection = msg.GetReflection();
  if (!reflection->GetUnknownFields(msg).empty()) {
    return true;
  }
  std::vector<const google::protobuf::FieldDescriptor*> fields;
  reflection->ListFields(msg, &fields);
  for (const auto* field : fields) {
    if (field->cpp_type() != google::protobuf::FieldDescriptor::CPPTYPE_MESSAGE) {
      continue;
    }
    if (field->is_repeated()) {
      for (int i = 0; i < reflection->FieldSize(msg, field); ++i) {
        if (has_unknown_fields(reflection->GetRepeatedMessage(msg, field, i))) {
          return true;
        }
      }
    } else if (has_unknown_fields(reflection->GetMessage(msg, field))) {
      return true;
    }
  }
  return false;
}

const tiki::ssl::SSL_FieldLineSegment* find_line(const tiki::ssl::SSL_GeometryFieldSize& field,
                                                 const std::string& name) {
  for (const auto& line : field.field_lines()) {
    if (line.name() == name) {
      return &line;
    }
  }
  return nullptr;
}

// ----------------------------------------------------------------------------------------------
// Real grSim captures

TEST(GrSimFixture, DetectionPacketDecodes) {
  const std::string bytes = read_fixture("grsim_detection.bin");
  ASSERT_EQ(bytes.size(), 325U);
  tiki::ssl::SSL_WrapperPacket packet;
  ASSERT_TRUE(parse(packet, bytes));
  ASSERT_TRUE(packet.has_detection());
  EXPECT_FALSE(packet.has_geometry());
  EXPECT_FALSE(packet.has_source()) << "grSim does not set the wrapper's source";
  EXPECT_EQ(packet.source(), tiki::ssl::SSL_SOURCE_UNKNOWN);

  const auto& frame = packet.detection();
  EXPECT_EQ(frame.frame_number(), 296U);
  // grSim's clock is simulation seconds since it started, not Unix time.
  EXPECT_NEAR(frame.t_capture(), 3.9333, 1e-4);
  EXPECT_LT(frame.t_capture(), 1e6);
  expect_grsim_camera0_frame(frame);
}

TEST(GrSimFixture, GeometryPacketDecodes) {
  const std::string bytes = read_fixture("grsim_geometry.bin");
  ASSERT_EQ(bytes.size(), 1455U);
  tiki::ssl::SSL_WrapperPacket packet;
  ASSERT_TRUE(parse(packet, bytes));
  EXPECT_FALSE(packet.has_source());

  // grSim puts a detection frame and the geometry in the same packet.
  ASSERT_TRUE(packet.has_detection());
  EXPECT_EQ(packet.detection().frame_number(), 300U);
  EXPECT_NEAR(packet.detection().t_capture(), 4.0, 1e-6);
  expect_grsim_camera0_frame(packet.detection());

  ASSERT_TRUE(packet.has_geometry());
  const auto& field = packet.geometry().field();
  // Division A: 12 x 9 m, goal 1.8 m wide and 0.18 m deep.
  EXPECT_EQ(field.field_length(), 12000);
  EXPECT_EQ(field.field_width(), 9000);
  EXPECT_EQ(field.goal_width(), 1800);
  EXPECT_EQ(field.goal_depth(), 180);
  EXPECT_EQ(field.boundary_width(), 300);
  // grSim leaves out the newer dimensions: derive them from the lines.
  EXPECT_FALSE(field.has_penalty_area_depth());
  EXPECT_FALSE(field.has_penalty_area_width());
  EXPECT_FALSE(field.has_center_circle_radius());
  EXPECT_FALSE(field.has_line_thickness());
  EXPECT_FALSE(field.has_goal_center_to_penalty_mark());
  EXPECT_FALSE(field.has_goal_height());
  EXPECT_FALSE(field.has_ball_radius());
  EXPECT_FALSE(field.has_max_robot_radius());
  // It does send fields 16 and 17 (boundary_width_goal_line, goal_substitution_area_width in the
  // league's current numbering).
  EXPECT_EQ(field.boundary_width_goal_line(), 600);
  EXPECT_EQ(field.goal_substitution_area_width(), 300);

  ASSERT_EQ(field.field_lines_size(), 18);
  for (const char* name :
       {"TopTouchLine", "BottomTouchLine", "LeftGoalLine", "RightGoalLine", "HalfwayLine",
        "CenterLine", "LeftPenaltyStretch", "RightPenaltyStretch", "RightGoalTopLine",
        "RightGoalBottomLine", "RightGoalDepthLine", "LeftGoalTopLine", "LeftGoalBottomLine",
        "LeftGoalDepthLine", "LeftFieldLeftPenaltyStretch", "LeftFieldRightPenaltyStretch",
        "RightFieldLeftPenaltyStretch", "RightFieldRightPenaltyStretch"}) {
    const auto* line = find_line(field, name);
    ASSERT_NE(line, nullptr) << name;
    EXPECT_FLOAT_EQ(line->thickness(), 10.0F) << name;
    EXPECT_FALSE(line->has_type()) << "grSim names the lines but sets no type";
    expect_on_field(line->p1().x(), line->p1().y());
    expect_on_field(line->p2().x(), line->p2().y());
  }

  // The defense area, from the lines: 3.6 m wide, its front line 1.8 m from the goal line centre.
  const auto* stretch = find_line(field, "LeftPenaltyStretch");
  const auto* goal_line = find_line(field, "LeftGoalLine");
  ASSERT_NE(stretch, nullptr);
  ASSERT_NE(goal_line, nullptr);
  EXPECT_FLOAT_EQ(stretch->p1().x(), -4195.0F);
  EXPECT_FLOAT_EQ(stretch->p2().x(), -4195.0F);
  EXPECT_FLOAT_EQ(std::abs(stretch->p2().y() - stretch->p1().y()), 3600.0F);
  EXPECT_FLOAT_EQ(goal_line->p1().x(), -5990.0F);
  EXPECT_NEAR(stretch->p1().x() - goal_line->p1().x(), 1800.0F, 10.0F);
  const auto* top = find_line(field, "TopTouchLine");
  ASSERT_NE(top, nullptr);
  EXPECT_FLOAT_EQ(top->p1().y(), 4495.0F);

  ASSERT_EQ(field.field_arcs_size(), 1);
  const auto& circle = field.field_arcs(0);
  EXPECT_EQ(circle.name(), "CenterCircle");
  EXPECT_FLOAT_EQ(circle.center().x(), 0.0F);
  EXPECT_FLOAT_EQ(circle.center().y(), 0.0F);
  EXPECT_FLOAT_EQ(circle.radius(), 495.0F);
  EXPECT_FLOAT_EQ(circle.a1(), 0.0F);
  EXPECT_FLOAT_EQ(circle.a2(), 2.0F * kPi);
  EXPECT_FLOAT_EQ(circle.thickness(), 10.0F);

  // grSim sends the calibration of the packet's camera only (camera 0 here).
  ASSERT_EQ(packet.geometry().calib_size(), 1);
  const auto& calib = packet.geometry().calib(0);
  EXPECT_EQ(calib.camera_id(), 0U);
  EXPECT_FLOAT_EQ(calib.focal_length(), 390.0F);
  EXPECT_FLOAT_EQ(calib.principal_point_x(), 300.0F);
  EXPECT_FLOAT_EQ(calib.principal_point_y(), 300.0F);
  EXPECT_FLOAT_EQ(calib.tz(), 3500.0F);
  EXPECT_FLOAT_EQ(calib.derived_camera_world_tx(), 3000.0F);
  EXPECT_FLOAT_EQ(calib.derived_camera_world_ty(), 2250.0F);
  EXPECT_FLOAT_EQ(calib.derived_camera_world_tz(), 4000.0F);
  EXPECT_FALSE(calib.has_pixel_image_width());

  // ... and its ball models.
  ASSERT_TRUE(packet.geometry().has_models());
  const auto& models = packet.geometry().models();
  ASSERT_TRUE(models.has_straight_two_phase());
  EXPECT_DOUBLE_EQ(models.straight_two_phase().acc_slide(), -14.0);
  EXPECT_DOUBLE_EQ(models.straight_two_phase().acc_roll(), -0.7);
  EXPECT_DOUBLE_EQ(models.straight_two_phase().k_switch(), 0.7);
  ASSERT_TRUE(models.has_chip_fixed_loss());
  EXPECT_DOUBLE_EQ(models.chip_fixed_loss().damping_xy_first_hop(), 0.6);
  EXPECT_DOUBLE_EQ(models.chip_fixed_loss().damping_xy_other_hops(), 0.96);
  EXPECT_DOUBLE_EQ(models.chip_fixed_loss().damping_z(), 0.42);
}

TEST(GrSimFixture, EveryFieldIsKnownAndReencodesToTheSameBytes) {
  for (const char* name : {"grsim_detection.bin", "grsim_geometry.bin"}) {
    const std::string bytes = read_fixture(name);
    tiki::ssl::SSL_WrapperPacket packet;
    ASSERT_TRUE(parse(packet, bytes)) << name;
    EXPECT_FALSE(has_unknown_fields(packet)) << name << ": grSim sent a field we do not define";
    EXPECT_EQ(packet.SerializeAsString(), bytes) << name << ": a field was lost or renumbered";
  }
  // The check itself sees an unknown field (number 99, varint 1) appended to a known packet.
  tiki::ssl::SSL_WrapperPacket extended;
  const std::string unknown_field("\x98\x06\x01", 3);
  ASSERT_TRUE(parse(extended, read_fixture("grsim_detection.bin") + unknown_field));
  EXPECT_TRUE(has_unknown_fields(extended));
}

// ----------------------------------------------------------------------------------------------
// Field numbers that peers depend on (a change here breaks the wire, not the build)

TEST(WireNumbers, MatchTheLeague) {
  using namespace tiki::ssl;
  EXPECT_EQ(SSL_WrapperPacket::kDetectionFieldNumber, 1);
  EXPECT_EQ(SSL_WrapperPacket::kGeometryFieldNumber, 2);
  EXPECT_EQ(SSL_WrapperPacket::kSourceFieldNumber, 3);
  EXPECT_EQ(SSL_DetectionFrame::kTCaptureCameraFieldNumber, 8);
  EXPECT_EQ(SSL_DetectionFrame::kRobotsBlueFieldNumber, 7);
  EXPECT_EQ(SSL_DetectionRobot::kHeightFieldNumber, 8);
  EXPECT_EQ(SSL_GeometryFieldSize::kPenaltyAreaDepthFieldNumber, 8);
  EXPECT_EQ(SSL_GeometryFieldSize::kMaxRobotRadiusFieldNumber, 15);
  EXPECT_EQ(SSL_GeometryData::kModelsFieldNumber, 3);
  EXPECT_EQ(Referee::kSourceIdentifierFieldNumber, 18);
  EXPECT_EQ(Referee::kMatchTypeFieldNumber, 19);
  EXPECT_EQ(Referee::kBlueTeamOnPositiveHalfFieldNumber, 10);
  EXPECT_EQ(Referee::kNextCommandFieldNumber, 12);
  EXPECT_EQ(Referee::kCurrentActionTimeRemainingFieldNumber, 15);
  EXPECT_EQ(Referee::kGameEventsFieldNumber, 16);
  EXPECT_EQ(Referee::kGameEventProposalsFieldNumber, 17);
  EXPECT_EQ(Referee::kStatusMessageFieldNumber, 20);
  EXPECT_EQ(Referee_TeamInfo::kBotSubstitutionTimeLeftFieldNumber, 18);
  EXPECT_EQ(GameEvent::kTypeFieldNumber, 40);
  EXPECT_EQ(GameEvent::kIdFieldNumber, 50);
  EXPECT_EQ(GameEvent::kBotDroppedPartsFieldNumber, 51);
  EXPECT_EQ(GameEvent::kExcessiveBotSubstitutionFieldNumber, 52);
  EXPECT_EQ(GameEvent::BOT_DROPPED_PARTS, 47);
  EXPECT_EQ(GameEvent::EXCESSIVE_BOT_SUBSTITUTION, 48);
  EXPECT_EQ(Referee::BALL_PLACEMENT_BLUE, 17);
  EXPECT_EQ(Referee::POST_GAME, 13);
  EXPECT_EQ(RobotCommand::kDribblerSpeedFieldNumber, 5);
  EXPECT_EQ(TeleportBall::kByForceFieldNumber, 9);
  EXPECT_EQ(RobotSpecs::kCustomFieldNumber, 14);
  EXPECT_EQ(SIMULATOR_CAPABILITY_UNKNOWN, 1);
  EXPECT_EQ(grSim_Robot_Command::kVeltangentFieldNumber, 4);
  EXPECT_EQ(grSim_Robot_Command::kWheel4FieldNumber, 12);
  EXPECT_EQ(grSim_RobotReplacement::kTurnonFieldNumber, 6);
}

// ----------------------------------------------------------------------------------------------
// Round trips

TEST(RoundTrip, WrapperPacket) {
  tiki::ssl::SSL_WrapperPacket packet;
  packet.set_source(tiki::ssl::SSL_SOURCE_SSL_VISION);
  auto* frame = packet.mutable_detection();
  frame->set_frame_number(123456);
  frame->set_t_capture(1700000000.125);
  frame->set_t_sent(1700000000.130);
  frame->set_t_capture_camera(42.5);
  frame->set_camera_id(3);
  auto* ball = frame->add_balls();
  ball->set_confidence(0.8F);
  ball->set_area(77);
  ball->set_x(-1234.5F);
  ball->set_y(987.25F);
  ball->set_z(40.0F);
  ball->set_pixel_x(320.5F);
  ball->set_pixel_y(240.25F);
  for (std::uint32_t id : {2U, 15U}) {
    auto* robot = frame->add_robots_blue();
    robot->set_confidence(0.95F);
    robot->set_robot_id(id);
    robot->set_x(100.0F * static_cast<float>(id));
    robot->set_y(-50.0F);
    robot->set_orientation(-1.5F);
    robot->set_pixel_x(10.0F);
    robot->set_pixel_y(20.0F);
    robot->set_height(140.0F);
  }
  auto* geometry = packet.mutable_geometry();
  auto* field = geometry->mutable_field();
  field->set_field_length(9000);
  field->set_field_width(6000);
  field->set_goal_width(1000);
  field->set_goal_depth(180);
  field->set_boundary_width(300);
  field->set_penalty_area_depth(1000);
  field->set_penalty_area_width(2000);
  field->set_center_circle_radius(500);
  field->set_line_thickness(10);
  field->set_goal_center_to_penalty_mark(6000);
  field->set_goal_height(155);
  field->set_ball_radius(21.5F);
  field->set_max_robot_radius(90.0F);
  auto* line = field->add_field_lines();
  line->set_name("LeftPenaltyStretch");
  line->mutable_p1()->set_x(-3500.0F);
  line->mutable_p1()->set_y(-1000.0F);
  line->mutable_p2()->set_x(-3500.0F);
  line->mutable_p2()->set_y(1000.0F);
  line->set_thickness(10.0F);
  line->set_type(tiki::ssl::LeftPenaltyStretch);
  auto* arc = field->add_field_arcs();
  arc->set_name("CenterCircle");
  arc->mutable_center()->set_x(0.0F);
  arc->mutable_center()->set_y(0.0F);
  arc->set_radius(500.0F);
  arc->set_a1(0.0F);
  arc->set_a2(6.2831855F);
  arc->set_thickness(10.0F);
  arc->set_type(tiki::ssl::CenterCircle);
  auto* calib = geometry->add_calib();
  calib->set_camera_id(3);
  calib->set_focal_length(500.0F);
  calib->set_principal_point_x(390.0F);
  calib->set_principal_point_y(290.0F);
  calib->set_distortion(0.1F);
  calib->set_q0(0.0F);
  calib->set_q1(1.0F);
  calib->set_q2(0.0F);
  calib->set_q3(0.0F);
  calib->set_tx(1.0F);
  calib->set_ty(2.0F);
  calib->set_tz(4000.0F);
  calib->set_pixel_image_width(780);
  calib->set_pixel_image_height(580);
  auto* flat = geometry->mutable_models()->mutable_straight_two_phase();
  flat->set_acc_slide(-3.0);
  flat->set_acc_roll(-0.26);
  flat->set_k_switch(0.64);

  const auto decoded = round_trip(packet);
  EXPECT_EQ(decoded.source(), tiki::ssl::SSL_SOURCE_SSL_VISION);
  EXPECT_EQ(decoded.detection().robots_blue(1).robot_id(), 15U);
  EXPECT_DOUBLE_EQ(decoded.detection().t_capture(), 1700000000.125);
  EXPECT_FLOAT_EQ(decoded.geometry().field().ball_radius(), 21.5F);
  EXPECT_EQ(decoded.geometry().field().field_lines(0).type(), tiki::ssl::LeftPenaltyStretch);
}

tiki::ssl::Referee::TeamInfo make_team(const std::string& name, std::uint32_t goalkeeper) {
  tiki::ssl::Referee::TeamInfo team;
  team.set_name(name);
  team.set_score(2);
  team.set_red_cards(0);
  team.add_yellow_card_times(45'000'000);
  team.add_yellow_card_times(110'000'000);
  team.set_yellow_cards(2);
  team.set_timeouts(4);
  team.set_timeout_time(300'000'000);
  team.set_goalkeeper(goalkeeper);
  team.set_foul_counter(1);
  team.set_can_place_ball(true);
  team.set_max_allowed_bots(9);
  team.set_bot_substitution_intent(false);
  team.set_hull_color(tiki::ssl::HULL_COLOR_DARK);
  return team;
}

TEST(RoundTrip, RefereeWithGameEvent) {
  tiki::ssl::Referee referee;
  referee.set_source_identifier("4c1b5e0a-6a8f-4f39-9d0c-0123456789ab");
  referee.set_match_type(tiki::ssl::ELIMINATION_PHASE);
  referee.set_packet_timestamp(1'700'000'000'123'456ULL);
  referee.set_stage(tiki::ssl::Referee::NORMAL_SECOND_HALF);
  referee.set_stage_time_left(-1'500'000);
  referee.set_command(tiki::ssl::Referee::BALL_PLACEMENT_BLUE);
  referee.set_command_counter(57);
  referee.set_command_timestamp(1'700'000'000'000'000ULL);
  *referee.mutable_yellow() = make_team("Yellow Team", 0);
  *referee.mutable_blue() = make_team("tiki", 1);
  referee.mutable_designated_position()->set_x(-2500.0F);
  referee.mutable_designated_position()->set_y(1200.0F);
  referee.set_blue_team_on_positive_half(true);
  referee.set_next_command(tiki::ssl::Referee::DIRECT_FREE_BLUE);
  referee.set_current_action_time_remaining(29'000'000);
  referee.set_status_message("Ball left the field");

  auto* event = referee.add_game_events();
  event->set_id("ev-1");
  event->set_type(tiki::ssl::GameEvent::BALL_LEFT_FIELD_TOUCH_LINE);
  event->add_origin("TIGERs AutoRef");
  event->set_created_timestamp(1'699'999'999'000'000ULL);
  auto* left = event->mutable_ball_left_field_touch_line();
  left->set_by_team(tiki::ssl::YELLOW);
  left->set_by_bot(4);
  left->mutable_location()->set_x(-2.5F);
  left->mutable_location()->set_y(3.0F);

  auto* group = referee.add_game_event_proposals();
  group->set_id("proposal-1");
  group->set_accepted(false);
  auto* proposed = group->add_game_events();
  proposed->set_type(tiki::ssl::GameEvent::BOT_KICKED_BALL_TOO_FAST);
  proposed->mutable_bot_kicked_ball_too_fast()->set_by_team(tiki::ssl::BLUE);
  proposed->mutable_bot_kicked_ball_too_fast()->set_initial_ball_speed(6.9F);
  proposed->mutable_bot_kicked_ball_too_fast()->set_chipped(true);

  const auto decoded = round_trip(referee);
  EXPECT_EQ(decoded.command(), tiki::ssl::Referee::BALL_PLACEMENT_BLUE);
  EXPECT_EQ(decoded.next_command(), tiki::ssl::Referee::DIRECT_FREE_BLUE);
  EXPECT_TRUE(decoded.blue_team_on_positive_half());
  EXPECT_EQ(decoded.blue().goalkeeper(), 1U);
  ASSERT_EQ(decoded.yellow().yellow_card_times_size(), 2);
  ASSERT_EQ(decoded.game_events_size(), 1);
  const auto& got = decoded.game_events(0);
  EXPECT_EQ(got.event_case(), tiki::ssl::GameEvent::kBallLeftFieldTouchLine);
  EXPECT_EQ(got.ball_left_field_touch_line().by_team(), tiki::ssl::YELLOW);
  EXPECT_FLOAT_EQ(got.ball_left_field_touch_line().location().x(), -2.5F);
  EXPECT_EQ(decoded.game_event_proposals(0).game_events(0).event_case(),
            tiki::ssl::GameEvent::kBotKickedBallTooFast);
}

TEST(RoundTrip, GameEventsOfEveryKindInTheOneof) {
  // Every oneof member survives, including the nested MultipleFouls with its own events.
  tiki::ssl::GameEvent fouls;
  fouls.set_type(tiki::ssl::GameEvent::MULTIPLE_FOULS);
  fouls.mutable_multiple_fouls()->set_by_team(tiki::ssl::BLUE);
  auto* cause = fouls.mutable_multiple_fouls()->add_caused_game_events();
  cause->set_type(tiki::ssl::GameEvent::BOT_CRASH_UNIQUE);
  cause->mutable_bot_crash_unique()->set_by_team(tiki::ssl::BLUE);
  cause->mutable_bot_crash_unique()->set_violator(3);
  cause->mutable_bot_crash_unique()->set_victim(7);
  cause->mutable_bot_crash_unique()->set_crash_speed(2.1F);
  EXPECT_EQ(round_trip(fouls).multiple_fouls().caused_game_events(0).bot_crash_unique().victim(),
            7U);

  tiki::ssl::GameEvent goal;
  goal.set_type(tiki::ssl::GameEvent::GOAL);
  goal.mutable_goal()->set_by_team(tiki::ssl::YELLOW);
  goal.mutable_goal()->set_kicking_team(tiki::ssl::BLUE);
  goal.mutable_goal()->set_kicking_bot(5);
  goal.mutable_goal()->set_max_ball_height(0.1F);
  goal.mutable_goal()->set_num_robots_by_team(6);
  goal.mutable_goal()->set_last_touch_by_team(1'700'000'000'000'000ULL);
  goal.mutable_goal()->set_message("own goal");
  EXPECT_EQ(round_trip(goal).goal().kicking_team(), tiki::ssl::BLUE);

  tiki::ssl::GameEvent handled;
  handled.set_type(tiki::ssl::GameEvent::CHALLENGE_FLAG_HANDLED);
  handled.mutable_challenge_flag_handled()->set_by_team(tiki::ssl::YELLOW);
  handled.mutable_challenge_flag_handled()->set_accepted(true);
  EXPECT_TRUE(round_trip(handled).challenge_flag_handled().accepted());

  tiki::ssl::GameEvent unsporting;
  unsporting.set_type(tiki::ssl::GameEvent::UNSPORTING_BEHAVIOR_MINOR);
  unsporting.mutable_unsporting_behavior_minor()->set_by_team(tiki::ssl::BLUE);
  unsporting.mutable_unsporting_behavior_minor()->set_reason("delaying the game");
  EXPECT_EQ(round_trip(unsporting).unsporting_behavior_minor().reason(), "delaying the game");
}

TEST(RoundTrip, RobotControlAndResponse) {
  tiki::ssl::RobotControl control;
  auto* kick = control.add_robot_commands();
  kick->set_id(3);
  auto* local = kick->mutable_move_command()->mutable_local_velocity();
  local->set_forward(1.5F);
  local->set_left(-0.25F);
  local->set_angular(2.0F);
  kick->set_kick_speed(5.5F);
  kick->set_kick_angle(45.0F);
  kick->set_dribbler_speed(8000.0F);
  auto* global = control.add_robot_commands();
  global->set_id(0);
  global->mutable_move_command()->mutable_global_velocity()->set_vel_x(-1.0F);
  global->mutable_move_command()->mutable_global_velocity()->set_vel_y(0.5F);
  global->mutable_move_command()->mutable_global_velocity()->set_vel_angular(0.0F);
  auto* wheels = control.add_robot_commands();
  wheels->set_id(7);
  auto* wheel = wheels->mutable_move_command()->mutable_wheel_velocity();
  wheel->set_front_right(1.0F);
  wheel->set_back_right(1.0F);
  wheel->set_back_left(-1.0F);
  wheel->set_front_left(-1.0F);

  const auto decoded = round_trip(control);
  ASSERT_EQ(decoded.robot_commands_size(), 3);
  EXPECT_EQ(decoded.robot_commands(0).move_command().command_case(),
            tiki::ssl::RobotMoveCommand::kLocalVelocity);
  EXPECT_FLOAT_EQ(decoded.robot_commands(0).kick_angle(), 45.0F);
  EXPECT_EQ(decoded.robot_commands(2).move_command().command_case(),
            tiki::ssl::RobotMoveCommand::kWheelVelocity);
  // An unset kick angle reads as a flat kick.
  EXPECT_FALSE(decoded.robot_commands(1).has_kick_angle());
  EXPECT_FLOAT_EQ(decoded.robot_commands(1).kick_angle(), 0.0F);

  tiki::ssl::RobotControlResponse response;
  auto* error = response.add_errors();
  error->set_code("UNSUPPORTED_MOVE");
  error->set_unsupported_capability(tiki::ssl::SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);
  error->set_message("wheel velocities are not supported");
  auto* feedback = response.add_feedback();
  feedback->mutable_id()->set_id(3);
  feedback->mutable_id()->set_team(tiki::ssl::BLUE);
  feedback->set_dribbler_ball_contact(true);
  tiki::ssl::RobotLimits custom_payload;
  custom_payload.set_vel_absolute_max(3.0F);
  feedback->mutable_custom()->PackFrom(custom_payload);

  const auto decoded_response = round_trip(response);
  EXPECT_EQ(decoded_response.errors(0).unsupported_capability(),
            tiki::ssl::SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);
  EXPECT_TRUE(decoded_response.feedback(0).dribbler_ball_contact());
  tiki::ssl::RobotLimits unpacked;
  ASSERT_TRUE(decoded_response.feedback(0).custom().UnpackTo(&unpacked));
  EXPECT_FLOAT_EQ(unpacked.vel_absolute_max(), 3.0F);
}

TEST(RoundTrip, SimulatorCommandWithTeleportAndResponse) {
  tiki::ssl::SimulatorCommand command;
  auto* ball = command.mutable_control()->mutable_teleport_ball();
  ball->set_x(1.0F);
  ball->set_y(-0.5F);
  ball->set_z(0.0F);
  ball->set_vx(2.0F);
  ball->set_vy(0.0F);
  ball->set_vz(0.0F);
  ball->set_teleport_safely(true);
  ball->set_roll(true);
  auto* robot = command.mutable_control()->add_teleport_robot();
  robot->mutable_id()->set_id(5);
  robot->mutable_id()->set_team(tiki::ssl::YELLOW);
  robot->set_x(-3.0F);
  robot->set_y(1.0F);
  robot->set_orientation(1.57F);
  robot->set_present(true);
  auto* removed = command.mutable_control()->add_teleport_robot();
  removed->mutable_id()->set_id(11);
  removed->mutable_id()->set_team(tiki::ssl::BLUE);
  removed->set_present(false);
  command.mutable_control()->set_simulation_speed(2.0F);

  auto* config = command.mutable_config();
  config->set_vision_port(10020);
  auto* specs = config->add_robot_specs();
  specs->mutable_id()->set_id(5);
  specs->mutable_id()->set_team(tiki::ssl::YELLOW);
  specs->set_mass(2.3F);
  specs->set_max_linear_kick_speed(6.5F);
  specs->set_center_to_dribbler(0.075F);
  specs->mutable_limits()->set_vel_absolute_max(3.2F);
  auto* angles = specs->mutable_wheel_angles();
  angles->set_front_right(0.52F);
  angles->set_back_right(2.36F);
  angles->set_back_left(3.93F);
  angles->set_front_left(5.76F);
  tiki::ssl::RobotLimits realism_payload;
  realism_payload.set_acc_brake_absolute_max(6.0F);
  config->mutable_realism_config()->add_custom()->PackFrom(realism_payload);

  const auto decoded = round_trip(command);
  ASSERT_EQ(decoded.control().teleport_robot_size(), 2);
  EXPECT_TRUE(decoded.control().teleport_robot(0).present());
  EXPECT_FALSE(decoded.control().teleport_robot(1).present());
  EXPECT_TRUE(decoded.control().teleport_robot(1).has_present());
  EXPECT_FALSE(decoded.control().teleport_ball().by_force());
  EXPECT_FLOAT_EQ(decoded.config().robot_specs(0).radius(), 0.09F) << "league default";
  EXPECT_FLOAT_EQ(decoded.config().robot_specs(0).height(), 0.15F) << "league default";
  tiki::ssl::RobotLimits unpacked;
  ASSERT_TRUE(decoded.config().realism_config().custom(0).UnpackTo(&unpacked));
  EXPECT_FLOAT_EQ(unpacked.acc_brake_absolute_max(), 6.0F);

  tiki::ssl::SimulatorResponse response;
  auto* error = response.add_errors();
  error->set_code("TELEPORT_OUT_OF_FIELD");
  error->set_message("robot 5 is outside the field");
  EXPECT_EQ(round_trip(response).errors(0).code(), "TELEPORT_OUT_OF_FIELD");
}

TEST(RoundTrip, SynchronousSimulation) {
  tiki::ssl::SimulationSyncRequest request;
  request.set_sim_step(1.0F / 60.0F);
  request.mutable_simulator_command()->mutable_control()->set_simulation_speed(1.0F);
  auto* cmd = request.mutable_robot_control()->add_robot_commands();
  cmd->set_id(1);
  cmd->set_kick_speed(3.0F);
  EXPECT_FLOAT_EQ(round_trip(request).sim_step(), 1.0F / 60.0F);

  tiki::ssl::SimulationSyncResponse response;
  auto* frame = response.add_detection();
  frame->set_frame_number(1);
  frame->set_t_capture(0.5);
  frame->set_t_sent(0.5);
  frame->set_camera_id(1);
  response.mutable_robot_control_response()->add_feedback()->mutable_id()->set_id(1);
  EXPECT_EQ(round_trip(response).detection(0).camera_id(), 1U);
}

TEST(RoundTrip, GrSimPacketWithCommandsAndReplacement) {
  tiki::ssl::grSim_Packet packet;
  auto* commands = packet.mutable_commands();
  commands->set_timestamp(12.5);
  commands->set_isteamyellow(true);
  auto* robot = commands->add_robot_commands();
  robot->set_id(4);
  robot->set_kickspeedx(4.0F);
  robot->set_kickspeedz(1.0F);
  robot->set_veltangent(1.2F);
  robot->set_velnormal(-0.3F);
  robot->set_velangular(3.0F);
  robot->set_spinner(true);
  robot->set_wheelsspeed(false);
  auto* wheels = commands->add_robot_commands();
  wheels->set_id(9);
  wheels->set_kickspeedx(0.0F);
  wheels->set_kickspeedz(0.0F);
  wheels->set_veltangent(0.0F);
  wheels->set_velnormal(0.0F);
  wheels->set_velangular(0.0F);
  wheels->set_spinner(false);
  wheels->set_wheelsspeed(true);
  wheels->set_wheel1(10.0F);
  wheels->set_wheel2(-10.0F);
  wheels->set_wheel3(-10.0F);
  wheels->set_wheel4(10.0F);

  auto* replacement = packet.mutable_replacement();
  replacement->mutable_ball()->set_x(0.5);
  replacement->mutable_ball()->set_y(-0.25);
  replacement->mutable_ball()->set_vx(1.0);
  replacement->mutable_ball()->set_vy(0.0);
  auto* placed = replacement->add_robots();
  placed->set_x(-4.0);
  placed->set_y(0.0);
  placed->set_dir(90.0);
  placed->set_id(0);
  placed->set_yellowteam(false);
  placed->set_turnon(true);

  const auto decoded = round_trip(packet);
  EXPECT_TRUE(decoded.commands().isteamyellow());
  ASSERT_EQ(decoded.commands().robot_commands_size(), 2);
  EXPECT_FLOAT_EQ(decoded.commands().robot_commands(1).wheel4(), 10.0F);
  EXPECT_DOUBLE_EQ(decoded.replacement().robots(0).dir(), 90.0);
  EXPECT_DOUBLE_EQ(decoded.replacement().ball().vx(), 1.0);
}

// ----------------------------------------------------------------------------------------------
// Malformed input

TEST(Malformed, TruncatedFixtureIsRejected) {
  const google::protobuf::LogSilencer quiet;  // protobuf logs each refused packet
  const std::string bytes = read_fixture("grsim_detection.bin");
  ASSERT_GT(bytes.size(), 2U);
  // The packet is one length-delimited detection frame: every proper, non-empty prefix is broken.
  for (std::size_t length = 1; length < bytes.size(); ++length) {
    tiki::ssl::SSL_WrapperPacket packet;
    EXPECT_FALSE(parse(packet, bytes.substr(0, length))) << "prefix of " << length << " bytes";
  }

  const std::string geometry = read_fixture("grsim_geometry.bin");
  tiki::ssl::SSL_WrapperPacket packet;
  EXPECT_FALSE(parse(packet, geometry.substr(0, geometry.size() - 7)));
  EXPECT_FALSE(parse(packet, geometry.substr(0, geometry.size() / 2)));
}

TEST(Malformed, GarbageIsRejected) {
  const google::protobuf::LogSilencer quiet;  // protobuf logs each refused packet
  const std::vector<std::string> garbage = {
      std::string(16, '\xff'),            // a varint that never ends
      std::string("\x0f\x01\x02\x03", 4), // field 1 with wire type 7, which does not exist
      std::string("\x0a\x7f\x01", 3),     // field 1 claims 127 bytes, 1 follows
      std::string("\x0b\x08\x01", 3),     // a start-group that never ends
      std::string("\x00\x00", 2),         // field number 0
  };
  for (const auto& bytes : garbage) {
    tiki::ssl::SSL_WrapperPacket wrapper;
    EXPECT_FALSE(parse(wrapper, bytes));
    tiki::ssl::Referee referee;
    EXPECT_FALSE(parse(referee, bytes));
    tiki::ssl::grSim_Packet grsim;
    EXPECT_FALSE(parse(grsim, bytes));
    tiki::ssl::SimulatorCommand sim;
    EXPECT_FALSE(parse(sim, bytes));
  }
}

TEST(Malformed, RandomBytesNeverCrash) {
  const google::protobuf::LogSilencer quiet;  // protobuf logs each refused packet
  // Random bytes can happen to be valid (unknown fields are skipped); they must never crash, and
  // whatever parses must be complete.
  std::mt19937 rng(20240611U);
  int rejected = 0;
  constexpr int kTries = 2000;
  for (int i = 0; i < kTries; ++i) {
    std::string bytes(static_cast<std::size_t>(1 + rng() % 300), '\0');
    for (auto& byte : bytes) {
      byte = static_cast<char>(rng() & 0xFFU);
    }
    tiki::ssl::SSL_WrapperPacket wrapper;
    tiki::ssl::Referee referee;
    tiki::ssl::RobotControl control;
    const bool wrapper_ok = parse(wrapper, bytes);
    if (wrapper_ok) {
      EXPECT_TRUE(wrapper.IsInitialized());
    } else {
      ++rejected;
    }
    if (parse(referee, bytes)) {
      EXPECT_TRUE(referee.IsInitialized());
    }
    if (parse(control, bytes)) {
      EXPECT_TRUE(control.IsInitialized());
    }
  }
  EXPECT_GT(rejected, kTries / 2);
}

TEST(Malformed, DetectionMissingRequiredFieldsIsRejected) {
  const google::protobuf::LogSilencer quiet;  // protobuf logs each refused packet
  tiki::ssl::SSL_WrapperPacket packet;
  packet.mutable_detection()->set_frame_number(7);  // no t_capture, t_sent, camera_id
  auto* robot = packet.mutable_detection()->add_robots_yellow();
  robot->set_robot_id(1);  // no confidence, x, y, pixel_x, pixel_y
  EXPECT_FALSE(packet.IsInitialized());
  const std::string bytes = packet.SerializePartialAsString();

  tiki::ssl::SSL_WrapperPacket decoded;
  EXPECT_FALSE(parse(decoded, bytes));
  // The bytes themselves are well formed: only the required-field check refuses them.
  EXPECT_TRUE(decoded.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(decoded.detection().frame_number(), 7U);

  // Same for a geometry without its field size, and a referee packet without its teams.
  tiki::ssl::SSL_WrapperPacket geometry_only;
  geometry_only.mutable_geometry()->add_calib()->set_camera_id(0);
  tiki::ssl::SSL_WrapperPacket decoded_geometry;
  EXPECT_FALSE(parse(decoded_geometry, geometry_only.SerializePartialAsString()));

  tiki::ssl::Referee referee;
  referee.set_packet_timestamp(1);
  referee.set_stage(tiki::ssl::Referee::NORMAL_FIRST_HALF);
  referee.set_command(tiki::ssl::Referee::HALT);
  tiki::ssl::Referee decoded_referee;
  EXPECT_FALSE(parse(decoded_referee, referee.SerializePartialAsString()));
}

// ----------------------------------------------------------------------------------------------
// Simulator replies in both forms: the deployed simulators' real bytes and the league's form

std::vector<std::uint8_t> peer_bytes(const std::string& name) {
  const std::string s = read_fixture("peers/" + name);
  return {s.begin(), s.end()};
}

TEST(SimReplies, GrSimsAndErForcesRobotFeedbackHasItsId) {
  for (const char* name :
       {"grsim_robot_control_response.bin", "erforce_robot_control_response.bin"}) {
    const auto r = tiki::proto::read_robot_control_response(peer_bytes(name));
    ASSERT_TRUE(r) << name;
    ASSERT_EQ(r->feedback.size(), 1u) << name;
    EXPECT_EQ(r->feedback[0].id, 2u);
    EXPECT_EQ(r->feedback[0].team, tiki::ssl::UNKNOWN);
    EXPECT_FALSE(r->feedback[0].dribbler_ball_contact);
    EXPECT_EQ(r->without_id, 0u);
    EXPECT_TRUE(r->errors.empty());
  }
  const auto empty = tiki::proto::read_robot_control_response(
      peer_bytes("grsim_robot_control_response_unknown_id.bin"));
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->feedback.empty());
}

TEST(SimReplies, ErrorMessagesArriveWhole) {
  const auto g = tiki::proto::read_robot_control_response(
      peer_bytes("grsim_robot_control_response_error.bin"));
  ASSERT_TRUE(g);
  ASSERT_EQ(g->errors.size(), 1u);
  EXPECT_EQ(g->errors[0].text(), "GRSIM_UNSUPPORTED_MOVE_COMMAND: Unsupported move command");
  ASSERT_EQ(g->feedback.size(), 1u);
  EXPECT_EQ(g->feedback[0].id, 2u);

  const auto e = tiki::proto::read_robot_control_response(
      peer_bytes("erforce_robot_control_response_error.bin"));
  ASSERT_TRUE(e);
  ASSERT_EQ(e->errors.size(), 1u);
  EXPECT_EQ(e->errors[0].code, "VELOCITY_TYPE");
  EXPECT_EQ(e->errors[0].message,
            "The received message had a velocity type unsupported by this simulator (Robot :2)");
  EXPECT_TRUE(e->feedback.empty());

  const auto p =
      tiki::proto::read_simulator_response(peer_bytes("erforce_simulator_response_error.bin"));
  ASSERT_TRUE(p);
  ASSERT_EQ(p->size(), 1u);
  EXPECT_EQ((*p)[0].text(),
            "PARTIAL_COORD: Partial coordinates are not implemented yet: position ball");
  const auto t =
      tiki::proto::read_simulator_response(peer_bytes("grsim_simulator_response_error.bin"));
  ASSERT_TRUE(t);
  ASSERT_EQ(t->size(), 1u);
  EXPECT_EQ((*t)[0].text(), "GRSIM_UNSUPPORTED_TELEPORT_SAFELY: no message");
  const auto ok = tiki::proto::read_simulator_response(peer_bytes("grsim_simulator_response.bin"));
  ASSERT_TRUE(ok);
  EXPECT_TRUE(ok->empty());
}

TEST(SimReplies, TheLeaguesCurrentFormIsReadToo) {
  tiki::ssl::RobotControlResponse league;
  auto* f = league.add_feedback();
  f->mutable_id()->set_id(4);
  f->mutable_id()->set_team(tiki::ssl::YELLOW);
  f->set_dribbler_ball_contact(true);
  league.add_feedback()->set_dribbler_ball_contact(true);  // no id at all
  auto* e = league.add_errors();
  e->set_code("UNSUPPORTED");
  e->set_unsupported_capability(tiki::ssl::SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);
  e->set_message("wheel velocities");
  league.add_errors()->set_unsupported_capability(
      tiki::ssl::SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);
  const std::string bytes = league.SerializePartialAsString();
  const auto r = tiki::proto::read_robot_control_response(
      {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->feedback.size(), 1u);
  EXPECT_EQ(r->feedback[0].id, 4u);
  EXPECT_EQ(r->feedback[0].team, tiki::ssl::YELLOW);
  EXPECT_TRUE(r->feedback[0].dribbler_ball_contact);
  EXPECT_EQ(r->without_id, 1u);
  ASSERT_EQ(r->errors.size(), 2u);
  EXPECT_EQ(r->errors[0].text(), "UNSUPPORTED: wheel velocities");
  EXPECT_EQ(r->errors[1].text(), "no code: unsupported SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY");
}

TEST(SimReplies, WhatTikiSendsIsTheDeployedForm) {
  tiki::ssl::deployed::RobotControlResponse sent;
  sent.add_feedback()->set_id(2);
  sent.mutable_feedback(0)->set_dribbler_ball_contact(false);
  std::string bytes;
  ASSERT_TRUE(sent.SerializeToString(&bytes));
  EXPECT_EQ(bytes, read_fixture("peers/grsim_robot_control_response.bin"))
      << "the same bytes as grSim's and ER-Force's reply";
  EXPECT_EQ(tiki::ssl::deployed::SimulatorError::kMessageFieldNumber, 2);
  EXPECT_EQ(tiki::ssl::SimulatorError::kMessageFieldNumber, 3);  // the league's current form
}

TEST(SimReplies, GarbageIsNeitherForm) {
  const std::vector<std::uint8_t> garbage(16, 0xff);
  EXPECT_FALSE(tiki::proto::read_robot_control_response(garbage));
  EXPECT_FALSE(tiki::proto::read_simulator_response(garbage));
}

}  // namespace
