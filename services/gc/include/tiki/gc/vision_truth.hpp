// The world as the league's vision packets show it (live from the cameras, or from a log), in the
// game controller's terms (Truth: league coordinates, blue and yellow): a referee without a
// simulator's ground truth, and tiki-stats reading a log. Decoded and filtered by tiki-vision's and
// tiki-worldmodel's libraries; touches from the tracked positions (the cameras see no contact):
// the ball within kTouchGap of a robot's body. A kick is what the world model detects (a ball
// suddenly changed near a robot) that kConfirmS later has left the kicker by kLeftKicker, rolls
// kOutrunsKicker faster than the kicker drives and faster than it came: a robot pushing the ball on
// (dribbling, a bump, running into it) or a ball glancing off a robot is no kick, as the game
// controller counts them (the kicker fired); nor is a ball suddenly elsewhere (kNearKick,
// kNoKickFaster). A ball on the ground is kept inside the walls.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/gc/truth.hpp"
#include "tiki/model/field.hpp"
#include "tiki/vision/decoder.hpp"
#include "tiki/worldmodel/world_builder.hpp"

namespace tiki::gc {

// m between the ball's surface and a robot's body that counts as touching: the vision's noise and
// the dribbler's front inside the robot's circle.
inline constexpr double kTouchGap = 0.01;
inline constexpr double kConfirmS = 0.1;    // s after the detection a kick is confirmed
inline constexpr double kLeftKicker = 0.25;  // m between ball and kicker then (a 1.5 m/s pass: 0.26 m)
inline constexpr double kOutrunsKicker = 0.5;  // m/s the ball rolls faster than its kicker drives then
inline constexpr double kOnGround = 0.03;      // m: a ball lower than this is rolling, not flying
// m/s: a ball seen faster than this after a "kick" was put somewhere else (a teleport, the
// filter's jump to it), not kicked: twice what a kicker may give it.
inline constexpr double kNoKickFaster = 13.0;
// m from the kicker's centre to the ball when the kick is seen (its bar and up to three frames of
// a 6.5 m/s kick's way: 0.41 m); farther, the ball jumped.
inline constexpr double kNearKick = 0.5;

class VisionTruth {
 public:
  VisionTruth(const Physics& physics, BadInput& bad);
  // A vision wrapper packet received at t (s, this host's clock) from sender. The world once per
  // vision cycle, else nothing.
  std::optional<Truth> add(std::span<const std::uint8_t> packet, double t, const std::string& sender = "log");
  // The field from the vision geometry (division A until one came).
  const model::Field& field() const { return field_; }
  const model::BallParams& ball() const { return world_.ball_params(); }

 private:
  Truth truth_of(const tiki_msg_WorldState& w);

  Physics physics_;
  vision::Decoder decoder_;
  worldmodel::WorldBuilder world_;
  model::Field field_ = model::Field::division_a();
  std::uint64_t detected_ = 0, kicks_ = 0;
  struct Pending {
    double t;
    Team team;
    int id;
    double speed_before;  // m/s, the ball's in the world before the kick
    model::Vec2 pos;      // the ball's when the kick was detected
  };
  std::optional<Pending> pending_;  // a kick detected, not yet confirmed
  double ball_speed_ = 0;           // m/s, in the last world
  double last_kick_speed_ = 0;      // m/s, the last kick's, over its first kConfirmS
  Team last_kick_team_ = Team::Unknown, last_touch_team_ = Team::Unknown;
  int last_kick_id_ = -1, last_touch_id_ = -1;
};

}  // namespace tiki::gc
