#include "tiki/decision/simple_play.hpp"

#include <iterator>

#include "tiki/common/vec.hpp"

namespace tiki::decision {

using model::Vec2;

namespace {

// Formation spots in our half, as fractions of the half-length and half-width (x < 0 is ours).
constexpr Vec2 kFormation[] = {{-0.55, 0.0},  {-0.55, 0.45},  {-0.55, -0.45}, {-0.25, 0.25},
                               {-0.25, -0.25}, {-0.25, 0.7}, {-0.25, -0.7},  {-0.6, 0.75},
                               {-0.6, -0.75},  {-0.1, 0.0},   {-0.1, 0.5},    {-0.1, -0.5},
                               {-0.4, 0.0},   {-0.4, 0.8},   {-0.4, -0.8},   {-0.15, 0.9}};

}  // namespace

std::vector<Vec2> SimplePlay::formation(const Frame& f, std::size_t n) const {
  std::vector<Vec2> spots;
  const double hl = f.s.field.half_length(), hw = f.s.field.half_width();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = kFormation[i % std::size(kFormation)];
    spots.push_back({p.x * hl, p.y * hw});
  }
  return spots;
}

Kick SimplePlay::set_piece_kick(const Frame& f) const {
  if (f.best_pass != nullptr) {
    return {vec(f.best_pass->receive_point), f.best_pass->kind, f.best_pass->kick_speed};
  }
  return {f.s.field.their_goal()};  // at the goal's centre, as hard as allowed
}

Intents SimplePlay::running(const Frame& f) {
  Intents out;
  const Vec2 ball = f.ball();
  const tiki_msg_RobotState* chaser = f.nearest(ball, f.game.no_touch);
  std::vector<Vec2> spots = formation(f, f.players.size());
  std::size_t spot = 0;
  for (const auto* r : f.players) {
    if (r == f.keeper) {
      out.push_back(f.intent(*r, tiki_msg_INTENT_KEEP_GOAL));
    } else if (r == chaser) {
      const Kick k = set_piece_kick(f);  // the best pass, else a shot
      tiki_msg_RobotIntent in = f.intent(*r, tiki_msg_INTENT_KICK);
      in.target = msg(k.target);
      in.kick_kind = k.kind == tiki_msg_KICK_CHIP ? tiki_msg_KICK_CHIP : tiki_msg_KICK_FLAT;
      in.kick_speed = k.speed;
      out.push_back(in);
    } else {
      tiki_msg_RobotIntent in = f.intent(*r, tiki_msg_INTENT_GO_TO);
      in.target = msg(spots[spot++]);
      out.push_back(in);
    }
  }
  return out;
}

}  // namespace tiki::decision
