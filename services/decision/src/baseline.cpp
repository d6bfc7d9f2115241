#include "tiki/decision/baseline.hpp"

#include <algorithm>
#include <iterator>

#include "geometry.hpp"
#include "tiki/common/vec.hpp"

namespace tiki::decision {

using model::Vec2;

namespace {

constexpr std::size_t kBlockers = 2;
constexpr double kBlockOut = 0.3;    // m in front of our defense area where the blockers stand
constexpr double kBlockApart = 0.25; // m either side of the shot line
constexpr double kKeeperFollow = 0.3;  // of the ball's y, the keeper's y on the goal line

// Fractions of the half-length and half-width (x < 0 is ours).
constexpr Vec2 kFormation[] = {{-0.35, 0.0}, {-0.2, 0.55}, {-0.2, -0.55}, {-0.55, 0.65},
                               {-0.55, -0.65}, {0.1, 0.3},  {0.1, -0.3},  {-0.45, 0.3},
                               {-0.45, -0.3}, {-0.1, 0.85}, {-0.1, -0.85}, {-0.7, 0.85},
                               {-0.7, -0.85}, {0.2, 0.0},   {-0.3, 0.85},  {-0.3, -0.85}};

}  // namespace

Vec2 goal_line_spot(const model::Field& field, Vec2 ball) {
  const double reach = field.goal_width * 0.5 - kRobotRadius;
  return {-field.half_length() + 0.5 * kRobotRadius, std::clamp(kKeeperFollow * ball.y, -reach, reach)};
}

std::vector<Vec2> BaselinePlay::formation(const Frame& f, std::size_t n) const {
  std::vector<Vec2> spots;
  const double hl = f.s.field.half_length(), hw = f.s.field.half_width();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = kFormation[i % std::size(kFormation)];
    spots.push_back({p.x * hl, p.y * hw});
  }
  return spots;
}

Kick BaselinePlay::set_piece_kick(const Frame& f) const { return {f.s.field.their_goal()}; }

Intents BaselinePlay::running(const Frame& f) {
  Intents out;
  const model::Field& field = f.s.field;
  const Vec2 ball = f.ball(), goal = field.our_goal();
  // The keeper's ball (at rest in our defense area): it kicks it away, nobody else goes in.
  const tiki_msg_RobotState* chaser = f.keeper_ball() ? f.keeper : f.nearest(ball, f.game.no_touch);
  // The shot line from the ball to our goal, where it leaves the front of our defense area.
  const Vec2 line = (ball - goal).norm() > 1e-6 ? (ball - goal).unit() : Vec2{1, 0};
  const double front = field.defense_depth + kRobotRadius + kBlockOut;
  const Vec2 block =
      goal + line * std::min(front / std::max(line.x, 0.3), std::max(0.0, (ball - goal).norm() - 0.4));
  const Vec2 side{-line.y, line.x};

  std::vector<const tiki_msg_RobotState*> rest;
  for (const auto* r : f.players) {
    if (r == f.keeper && r != chaser) {
      tiki_msg_RobotIntent in = f.intent(*r, tiki_msg_INTENT_GO_TO);
      in.target = msg(goal_line_spot(field, ball));
      out.push_back(in);
    } else if (r == chaser) {
      tiki_msg_RobotIntent in = f.intent(*r, tiki_msg_INTENT_KICK);
      in.target = msg(field.their_goal());
      in.kick_kind = tiki_msg_KICK_FLAT;
      out.push_back(in);
    } else {
      rest.push_back(r);
    }
  }
  const std::size_t blockers = std::min(kBlockers, rest.size());
  const auto spots = formation(f, rest.size() - blockers);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    tiki_msg_RobotIntent in = f.intent(*rest[i], tiki_msg_INTENT_GO_TO);
    if (i < blockers) {
      const double s = blockers == 1 ? 0.0 : (i == 0 ? kBlockApart : -kBlockApart);
      in.target = msg(block + side * s);
    } else {
      in.target = msg(spots[i - blockers]);
    }
    out.push_back(in);
  }
  return out;
}

}  // namespace tiki::decision
