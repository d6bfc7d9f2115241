// The table from a hand-made league log: what the referee and the cameras say becomes the game
// controller's table (goals by kind, fouls, cards, the time in play, possession, a pass).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"
#include "tiki/common/physics.hpp"
#include "tiki/stats/log_table.hpp"

using namespace tiki;
using R = ssl::Referee;

namespace {

struct Robot {
  int id;
  double x, y;
};

constexpr double kFrame = 1.0 / 60;
constexpr double kT0 = 1000.0;  // s: the log's clock (Unix time in a real log)

// A log written as it is read, on its own clock from kT0, with these robots standing still.
class Log {
 public:
  Log(std::vector<Robot> blue, std::vector<Robot> yellow)
      : table_(load_physics(), bad_), blue_(std::move(blue)), yellow_(std::move(yellow)) {}

  // Camera frames at 60 Hz until `until` s into the log, the ball where ball(s) puts it at s.
  template <class Ball>
  void frames(double until, Ball ball) {
    for (; t_ < kT0 + until; t_ += kFrame) {
      const auto [x, y] = ball(t_ - kT0);
      vision(t_, x, y, blue_, yellow_);
    }
  }
  void referee(R::Command command) { referee(t_, command); }

  // One camera frame at t: the ball (m) and the robots (m), as SSL-Vision sends them (mm).
  void vision(double t, double bx, double by, const std::vector<Robot>& blue, const std::vector<Robot>& yellow) {
    ssl::SSL_WrapperPacket p;
    auto* d = p.mutable_detection();
    d->set_frame_number(frame_++);
    d->set_t_capture(t);
    d->set_t_sent(t);
    d->set_camera_id(0);
    auto* b = d->add_balls();
    b->set_confidence(1);
    b->set_x(static_cast<float>(bx * 1e3));
    b->set_y(static_cast<float>(by * 1e3));
    b->set_pixel_x(0);
    b->set_pixel_y(0);
    auto robots = [&](const std::vector<Robot>& rs, bool is_blue) {
      for (const auto& r : rs) {
        auto* o = is_blue ? d->add_robots_blue() : d->add_robots_yellow();
        o->set_confidence(1);
        o->set_robot_id(static_cast<std::uint32_t>(r.id));
        o->set_x(static_cast<float>(r.x * 1e3));
        o->set_y(static_cast<float>(r.y * 1e3));
        o->set_orientation(0);
        o->set_pixel_x(0);
        o->set_pixel_y(0);
      }
    };
    robots(blue, true);
    robots(yellow, false);
    add(t, record::MessageType::Vision2014, p.SerializeAsString());
  }

  // A referee packet at t; a new command counts up the command counter.
  void referee(double t, R::Command command) {
    if (command != command_) ++counter_;
    command_ = command;
    R r;
    r.set_packet_timestamp(static_cast<std::uint64_t>(t * 1e6));
    r.set_stage(R::NORMAL_FIRST_HALF);
    r.set_command(command);
    r.set_command_counter(counter_);
    r.set_command_timestamp(static_cast<std::uint64_t>(t * 1e6));
    r.set_blue_team_on_positive_half(false);
    auto team = [&](R::TeamInfo* info, const char* name, int i) {
      info->set_name(name);
      info->set_score(score[i]);
      info->set_red_cards(0);
      info->set_yellow_cards(cards[i]);
      info->set_timeouts(4);
      info->set_timeout_time(300000000);
      info->set_goalkeeper(0);
      info->set_foul_counter(fouls[i]);
    };
    team(r.mutable_blue(), "team blue", 0);
    team(r.mutable_yellow(), "team yellow", 1);
    add(t, record::MessageType::Refbox2013, r.SerializeAsString());
  }

  nlohmann::json summary() const { return table_.summary(); }
  std::uint32_t score[2]{}, fouls[2]{}, cards[2]{};

 private:
  void add(double t, record::MessageType type, const std::string& bytes) {
    record::LogMessage m;
    m.t_ns = static_cast<std::int64_t>(t * 1e9);
    m.type = type;
    m.data.assign(bytes.begin(), bytes.end());
    table_.add(m);
  }

  BadInput bad_{"stats test"};
  stats::LogTable table_;
  std::vector<Robot> blue_, yellow_;
  double t_ = kT0;
  std::uint32_t frame_ = 0, counter_ = 0;
  R::Command command_ = R::HALT;
};

// Distance covered s seconds after a kick at v (m/s) over length (m), braked to rest over the last
// part at 10 m/s^2 (a receiver's dribbler takes the ball over a few frames).
double glide(double s, double v, double length) {
  constexpr double kBrake = 10.0;
  const double braking = v * v / (2 * kBrake), cruise = (length - braking) / v;
  if (s <= 0) return 0;
  if (s <= cruise) return v * s;
  const double b = std::min(s - cruise, v / kBrake);
  return length - braking + v * b - 0.5 * kBrake * b * b;
}

}  // namespace

// Blue takes a free kick into yellow's goal (+x): a free kick's goal and a shot. Yellow's free kick
// then passes a blue robot (a touch) on its way into blue's goal: a goal by regular play. Between
// them the referee counts two fouls against blue and a card for yellow.
TEST(LogTable, GoalsByKindFoulsCardsAndTheTimeInPlay) {
  Log log({{0, 2.88, 0.0}, {1, -4.0, 0.0}}, {{0, -1.88, 0.0}});
  log.referee(R::STOP);
  log.frames(1.0, [](double) { return std::pair{3.0, 0.0}; });
  log.referee(R::DIRECT_FREE_BLUE);
  log.frames(1.5, [](double) { return std::pair{3.0, 0.0}; });
  // Kicked at 3 m/s from 1.5 s: over yellow's goal line (6 m) at 2.5 s.
  log.frames(2.6, [](double s) { return std::pair{3.0 + 3.0 * (s - 1.5), 0.0}; });
  log.score[0] = 1;
  log.referee(R::STOP);
  EXPECT_EQ(log.summary()["teams"]["blue"]["goals_by"]["free_kick"], 1) << log.summary().dump(2);
  const double in_play_first = log.summary()["in_play_s"].get<double>();
  EXPECT_NEAR(in_play_first, 2.6 - 1.5, 0.1);  // from the kick (0.05 m: 17 ms) to the STOP

  log.fouls[0] = 2;
  log.cards[1] = 1;
  log.frames(3.0, [](double) { return std::pair{-2.0, 0.0}; });
  log.referee(R::DIRECT_FREE_YELLOW);
  log.frames(3.5, [](double) { return std::pair{-2.0, 0.0}; });
  // Kicked at 3 m/s towards blue's goal (-x), over blue robot 1 at -4 m, over the line at 4.83 s.
  log.frames(4.9, [](double s) { return std::pair{-2.0 - 3.0 * (s - 3.5), 0.0}; });
  log.score[1] = 1;
  log.referee(R::STOP);
  log.frames(5.0, [](double) { return std::pair{0.0, 0.0}; });

  const auto j = log.summary();
  EXPECT_EQ(j["source"], "tiki-stats");
  EXPECT_EQ(j["score"]["blue"], 1);
  EXPECT_EQ(j["score"]["yellow"], 1);
  EXPECT_EQ(j["teams"]["blue"]["goals_by"]["free_kick"], 1) << j.dump(2);
  EXPECT_EQ(j["teams"]["yellow"]["goals_by"]["regular"], 1) << j.dump(2);
  EXPECT_EQ(j["teams"]["yellow"]["goals_by"]["free_kick"], 0);
  EXPECT_EQ(j["teams"]["blue"]["shots"], 1);
  EXPECT_EQ(j["teams"]["yellow"]["shots"], 1);
  EXPECT_EQ(j["teams"]["blue"]["fouls"], 2);
  EXPECT_EQ(j["teams"]["yellow"]["yellow_cards"], 1);
  EXPECT_EQ(j["teams"]["blue"]["name"], "team blue");
  EXPECT_NEAR(j["match_s"].get<double>(), 5.0, 0.05);
  EXPECT_NEAR(j["in_play_s"].get<double>(), (2.6 - 1.5) + (4.9 - 3.5), 0.15);
  // Blue is first at both balls (its kicker behind the first, its robot 1 on the second's path).
  const double b = j["possession"]["blue"].get<double>(), y = j["possession"]["yellow"].get<double>();
  EXPECT_GT(b, y);
  EXPECT_NEAR(b + y, j["in_play_s"].get<double>() / j["match_s"].get<double>(), 0.01);
  EXPECT_EQ(j["log"]["referee"], 5);
}

// A pass: blue 0 kicks across to blue 1, who stops it at its front; then a pass that yellow takes.
TEST(LogTable, APassCompletedByATeammateAndOneTakenByTheOpponent) {
  Log log({{0, -0.12, 0.0}, {1, 0.0, 2.0}}, {{0, 0.6, 0.9}});
  log.referee(R::FORCE_START);
  log.frames(1.0, [](double) { return std::pair{0.0, 0.0}; });
  // Across to blue 1 at 2 m/s, taken at its front (y = 2 - 0.12) and held there.
  log.frames(3.0, [](double s) { return std::pair{0.0, glide(s - 1.0, 2.0, 1.88)}; });
  // Blue 1 passes on at 2 m/s, wide of the goal; it ends at yellow 0's body (0.12 m short of its
  // centre, 1.15 m away).
  log.frames(5.0, [](double s) {
    const double ux = 0.6 / std::hypot(0.6, 0.98), uy = -0.98 / std::hypot(0.6, 0.98), d = glide(s - 3.0, 2.0, std::hypot(0.6, 0.98) - 0.12);
    return std::pair{ux * d, 1.88 + uy * d};
  });
  const auto j = log.summary();
  EXPECT_EQ(j["teams"]["blue"]["passes_tried"], 2) << j.dump(2);
  EXPECT_EQ(j["teams"]["blue"]["passes_completed"], 1) << j.dump(2);
  EXPECT_EQ(j["teams"]["yellow"]["kicks"], 0);  // taking a ball is no kick
}
