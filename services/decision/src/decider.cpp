#include "tiki/decision/decider.hpp"

#include <algorithm>
#include <cmath>

#include "tiki/common/seq.hpp"
#include "tiki/common/vec.hpp"
#include "geometry.hpp"

namespace tiki::decision {

using model::Vec2;

tiki_msg_RobotIntent Frame::intent(const tiki_msg_RobotState& r, tiki_msg_IntentKind kind) const {
  tiki_msg_RobotIntent in{};
  in.robot_id = r.id;
  in.kind = kind;
  in.frame_id = world.frame_id;
  in.t_capture = world.t_capture;
  in.t_issued = now;
  set_str(in.decider, s.name);
  return in;
}

const tiki_msg_RobotState* Frame::nearest(Vec2 p, int except) const {
  const tiki_msg_RobotState* best = nullptr;
  for (const auto* r : players) {
    if (r == keeper || r->id == except) continue;
    if (best == nullptr || model::distance(vec(r->pos), p) < model::distance(vec(best->pos), p)) best = r;
  }
  return best;
}

bool Frame::keeper_ball() const {
  constexpr double kSlow = 1.0;  // m/s: a faster ball is still on its way (intercepted, not kicked)
  return keeper != nullptr && keeper->id != game.no_touch && vec(world.ball.vel).norm() < kSlow &&
         s.field.our_defense_area().contains(ball());
}

bool Frame::placing() const {
  return (game.phase == Phase::OurPlacement || game.phase == Phase::TheirPlacement) && game.has_target;
}

Vec2 exit_spot(const Frame& f, Vec2 from, std::size_t index) {
  // Off the touch line nearer to the robot, beside the halfway line, a robot's width apart; spots
  // within the rules' distance of the ball (play stopped) or of a placement's lane are skipped
  // (a robot waiting there interferes: the ball often goes out by the halfway line too).
  const model::Field& field = f.s.field;
  const Vec2 b = f.ball();
  auto clear = [&](Vec2 p) {
    if (f.game.phase != Phase::Running && model::distance(p, b) < kBallClear) return false;
    return !f.placing() || model::distance_to_segment(p, b, f.game.target) >= kLaneClear;
  };
  const double side = from.y >= 0 ? 1.0 : -1.0;
  const double y = side * (field.half_width() + field.boundary - kRobotRadius - 0.05);
  constexpr double kStep = 0.3;  // m between waiting robots
  const int slots = static_cast<int>(field.half_length() / kStep) - 1;
  for (int k = static_cast<int>(index); k < slots; ++k) {
    const Vec2 p{-kStep * (k + 1), y};
    if (clear(p)) return p;
  }
  for (int k = 0; k < slots; ++k) {  // our half's touch line is taken: theirs
    const Vec2 p{kStep * (k + 1), y};
    if (clear(p)) return p;
  }
  return {-kStep * static_cast<double>(index + 1), y};
}

Decider::Decider(Settings s, std::unique_ptr<Play> play) : s_(std::move(s)), play_(std::move(play)) {}

namespace {

tiki_msg_Role role_of_intent(tiki_msg_IntentKind k) {
  switch (k) {
    case tiki_msg_INTENT_KEEP_GOAL: return tiki_msg_ROLE_KEEPER;
    case tiki_msg_INTENT_KICK: case tiki_msg_INTENT_DRIBBLE_TO: case tiki_msg_INTENT_INTERCEPT:
    case tiki_msg_INTENT_PLACE_BALL: return tiki_msg_ROLE_ATTACKER;
    case tiki_msg_INTENT_RECEIVE: return tiki_msg_ROLE_RECEIVER;
    case tiki_msg_INTENT_DEFEND: return tiki_msg_ROLE_DEFENDER;
    case tiki_msg_INTENT_MARK: return tiki_msg_ROLE_MARKER;
    default: return tiki_msg_ROLE_NONE;
  }
}

}  // namespace

Intents Decider::decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                        const tiki_msg_PassCandidate* best_pass, double now) {
  return decide(world, referee, best_pass, nullptr, now);
}

Intents Decider::decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                        const Maps& maps, double now) {
  const tiki_msg_PassCandidate* best = maps.pass && maps.pass->best_flat   ? &*maps.pass->best_flat
                                       : maps.pass && maps.pass->best_chip ? &*maps.pass->best_chip
                                                                           : nullptr;
  return decide(world, referee, best, &maps, now);
}

Intents Decider::decide(const tiki_msg_WorldState& world, const tiki_msg_RefereeState* referee,
                        const tiki_msg_PassCandidate* best_pass, const Maps* maps, double now) {
  Intents out;
  const auto ours = view(world.ours);
  game_ = tracker_.update(world, referee, s_.play_without_referee);
  debug_ = Debug{};
  debug_.phase = name(game_.phase);
  if (ours.empty()) return out;
  Frame f{world, game_, s_, best_pass, now, {}, nullptr, maps};

  // The players: the keeper first, then those nearest the field's middle stay; the rest (the
  // referee's allowed number exceeded: a card) go off by the halfway line.
  std::vector<const tiki_msg_RobotState*> rest;
  for (const auto& r : ours) {
    if (r.id == game_.goalie) f.keeper = &r;
    else rest.push_back(&r);
  }
  // Those sent off last frame first (a robot on its way off is not swapped for another that
  // came nearer the exit meanwhile), then the nearest the exit.
  auto to_exit = [&](const tiki_msg_RobotState* r) {
    if (std::find(leaving_.begin(), leaving_.end(), r->id) != leaving_.end()) return -1.0;
    const Vec2 p = vec(r->pos);
    return std::fabs(p.x) + std::max(0.0, s_.field.half_width() - std::fabs(p.y));
  };
  std::stable_sort(rest.begin(), rest.end(), [&](auto* a, auto* b) { return to_exit(a) > to_exit(b); });
  std::vector<const tiki_msg_RobotState*> leaving;
  std::size_t room = game_.max_robots;
  if (f.keeper != nullptr) {
    if (room > 0) {
      f.players.push_back(f.keeper);
      --room;
    } else {
      leaving.push_back(f.keeper);
      f.keeper = nullptr;
    }
  }
  for (auto* r : rest) {
    if (room > 0) {
      f.players.push_back(r);
      --room;
    } else {
      leaving.push_back(r);
    }
  }
  leaving_.clear();
  for (const auto* r : leaving) leaving_.push_back(r->id);
  // In id order (keeper first), so that formation spots do not swap with the sort above.
  std::sort(f.players.begin() + (f.keeper != nullptr ? 1 : 0), f.players.end(),
            [](auto* a, auto* b) { return a->id < b->id; });

  play_->observe(f);
  int special = -1;
  if (game_.phase == Phase::Running) {
    out = play_->running(f);
  } else {
    out = set_play(f, *play_, tracker_, placer_, special);
  }
  if (game_.phase != Phase::OurPlacement) placer_ = -1;
  guard(f, out, special);

  std::size_t k = 0;
  for (const auto* r : leaving) {
    tiki_msg_RobotIntent in = f.intent(*r, tiki_msg_INTENT_GO_TO);
    in.target = msg(exit_spot(f, vec(r->pos), k++));
    if (game_.phase == Phase::Halted) in.kind = tiki_msg_INTENT_STOP;
    in.avoid_ball = game_.phase != Phase::Running;
    if (game_.phase == Phase::Stopped) in.max_speed = kStopSpeed;
    out.push_back(in);
  }

  if (const Debug* d = play_->debug()) debug_ = *d;
  debug_.phase = name(game_.phase);
  for (const auto& in : out) {
    if (debug_.role_of(in.robot_id) != nullptr) continue;
    const bool off = std::any_of(leaving.begin(), leaving.end(), [&](auto* r) { return r->id == in.robot_id; });
    debug_.roles.push_back({in.robot_id, off ? tiki_msg_ROLE_OFF : role_of_intent(in.kind), 0, vec(in.target)});
  }
  return out;
}

}  // namespace tiki::decision
