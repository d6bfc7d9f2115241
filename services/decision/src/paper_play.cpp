// The paper's play frame by frame: the maps' freshness (a stale one is dropped and counted), the
// shooting decision, then the roles: the keeper (which clears a ball at rest in our defense area),
// the attacker (the robot that has the ball first, SBIP), the held pass's receiver, and the others
// by an optimal assignment over runners, defenders and markers in an order that depends on who
// has the ball.
#include <spdlog/spdlog.h>

#include <algorithm>

#include "geometry.hpp"
#include "paper.hpp"
#include "tiki/common/vec.hpp"
#include "tiki/model/ball_flat.hpp"

namespace tiki::decision {

using namespace paper;

namespace {

constexpr double kRunShift = 1.0;       // m the ball may move from run/map's ball (its zones move with it)
constexpr double kMoving = 1.0;         // m/s: a ball this fast is chased (SBIP), not kicked
constexpr double kFlightSpeed = 0.8;    // m/s: the held pass is on its way ...
constexpr double kFlightCos = 0.8;      // ... towards its receive point (cos of the angle)
constexpr int kMaxDefenders = 4;

const char* const kMapName[3] = {"pass/map", "shot/map", "run/map"};

bool recent(const Frame& f, std::uint64_t map_frame, int max_lag) {
  return map_frame + static_cast<std::uint64_t>(max_lag) >= f.world.frame_id;
}

tiki_msg_RobotIntent with_target(const Frame& f, const Robot& r, tiki_msg_IntentKind k, Vec2 p) {
  tiki_msg_RobotIntent in = f.intent(r, k);
  in.target = msg(p);
  return in;
}

}  // namespace

void PaperPlay::observe(const Frame& f) {
  debug_ = Debug{};
  Ctx c(f, t_, ph_, st_);
  const Maps* m = f.maps;
  st_.pass = m && m->pass && m->pass->shards > 0 && recent(f, m->pass->frame_id, t_.max_map_lag) ? m->pass : nullptr;
  st_.shot_rays = m && m->shot && m->shot->shards > 0 && recent(f, m->shot->frame_id, t_.max_map_lag) &&
                          model::distance(m->shot->origin, c.ball) < t_.max_map_shift
                      ? m->shot
                      : nullptr;
  st_.run = m && m->run && m->run->shards > 0 && recent(f, m->run->frame_id, t_.max_map_lag) &&
                    model::distance(m->run->ball, c.ball) < kRunShift
                ? m->run
                : nullptr;
  const std::array<bool, 3> fresh{st_.pass != nullptr, st_.shot_rays != nullptr, st_.run != nullptr};
  if (!fresh[0] || !fresh[1] || !fresh[2]) ++st_.degraded;
  for (int i = 0; i < 3; ++i) {
    if (fresh[i] == st_.was_fresh[i]) continue;
    if (fresh[i]) spdlog::info("{} fresh again ({} states decided without a map so far)", kMapName[i], st_.degraded);
    else spdlog::warn("{} missing or stale: deciding without it ({} states so far)", kMapName[i], st_.degraded);
  }
  st_.was_fresh = fresh;
  st_.shot = judge_shot(c);
  const Robot* passer = f.nearest(c.ball);
  st_.best = best_pass(c, passer != nullptr ? passer->id : -1);

  debug_.pass_map_fresh = fresh[0];
  if (st_.pass != nullptr) {
    debug_.pass_shards = st_.pass->shards;
    debug_.pass_shard_count = st_.pass->shard_count;
  }
  debug_.shot_map_fresh = fresh[1];
  debug_.run_map_fresh = fresh[2];
  debug_.degraded = st_.degraded;
  debug_.has_shot = st_.shot.found;
  debug_.shot_target = st_.shot.target;
  debug_.shot_open_angle = st_.shot.open_angle;
  debug_.shot_margin = st_.shot.margin;
  debug_.pass = st_.best;
}

Intents PaperPlay::running(const Frame& f) {
  Ctx c(f, t_, ph_, st_);
  Intents out;
  Debug& dbg = debug_;
  // The keeper's ball (at rest in our defense area): it clears it.
  const bool keeper_ball = f.keeper_ball();
  if (f.keeper != nullptr) {
    if (keeper_ball) {
      out.push_back(clear(c, *f.keeper, dbg));
    } else {
      out.push_back(f.intent(*f.keeper, tiki_msg_INTENT_KEEP_GOAL));
    }
    dbg.roles.push_back({f.keeper->id, tiki_msg_ROLE_KEEPER, 0, vec(f.keeper->pos)});
  }
  std::vector<const Robot*> rest;
  for (const auto* r : f.players) {
    if (r != f.keeper) rest.push_back(r);
  }
  auto drop = [&](const Robot* r) { rest.erase(std::remove(rest.begin(), rest.end(), r), rest.end()); };

  // The held pass on its way: its receiver takes it, nobody chases it.
  bool flight = false;
  if (st_.held) {
    const Vec2 at = vec(st_.held->receive_point), to = at - c.ball;
    flight = c.player(st_.held->receiver_id) != nullptr && c.ball_speed > kFlightSpeed && to.norm() > 0.15 &&
             c.ball_vel.dot(to) > kFlightCos * c.ball_speed * to.norm();
    if (st_.in_flight && !flight) st_.held.reset();  // caught, stopped or deflected: decide afresh
  }
  st_.in_flight = flight;

  const Robot* attacker = nullptr;
  const Robot* receiver = nullptr;
  if (flight) {
    receiver = c.player(st_.held->receiver_id);
    const auto b = model::FlatBall::from_state(ph_.ball, c.ball, c.ball_vel, c.ball_speed);
    const double t = b.time_at_distance(model::distance(c.ball, vec(st_.held->receive_point)));
    out.push_back(receive(c, *receiver, *st_.held, f.now + (t < 1e6 ? t : 0.0)));
    ++st_.held_frames;
    dbg.choice = tiki_msg_CHOICE_PASS;
    dbg.reason = "pass on its way to the receiver";
  } else if (!keeper_ball) {
    // The attacker: the robot that has the ball first; last frame's keeps it within the hysteresis.
    const Slot at_ball{tiki_msg_ROLE_ATTACKER, 0, c.ball};
    double best = 1e18;
    for (const auto* r : rest) {
      if (r->id == f.game.no_touch) continue;
      double t = ball_time(c, *r, true);
      const auto held = st_.role_key.find(r->id);
      if (held != st_.role_key.end() && held->second == at_ball.key()) t -= t_.role_hysteresis;
      if (t < best) {
        best = t;
        attacker = r;
      }
    }
    if (attacker != nullptr) {
      st_.role_key[attacker->id] = at_ball.key();
      if (c.ball_speed > kMoving) {
        out.push_back(f.intent(*attacker, tiki_msg_INTENT_INTERCEPT));
        dbg.choice = tiki_msg_CHOICE_NONE;
        dbg.reason = "intercept the moving ball";
      } else {
        attack(c, *attacker, out, dbg);
        if (dbg.choice == tiki_msg_CHOICE_PASS && st_.held) receiver = c.player(st_.held->receiver_id);
      }
      dbg.roles.push_back({attacker->id, tiki_msg_ROLE_ATTACKER, 0, c.ball});
      drop(attacker);
    }
  }
  if (receiver != nullptr) {
    st_.role_key[receiver->id] = Slot{tiki_msg_ROLE_RECEIVER, 0, {}}.key();
    dbg.roles.push_back({receiver->id, tiki_msg_ROLE_RECEIVER, 0, vec(st_.held->receive_point)});
    drop(receiver);
    dbg.pass = st_.held;
    dbg.pass_held_frames = st_.held_frames;
  }

  // The others: runners, defenders and markers, in an order that depends on who has the ball.
  const Vec2 skip_at = st_.held ? vec(st_.held->receive_point) : st_.best ? vec(st_.best->receive_point) : c.ball;
  const std::vector<Slot> runners = runner_slots(c, st_.held || st_.best ? &skip_at : nullptr, dbg);
  const std::vector<const Robot*> threats = dangerous(c);
  const bool defending = theirs_first(c);
  const char* order = defending ? "DMDRMRDMRMDM" : "RRDRMDRMDMMD";
  std::vector<Slot> slots;
  std::size_t nr = 0, nm = 0;
  int nd = 0;
  for (const char* k = order; slots.size() < rest.size(); ++k) {
    const char kind = *k != '\0' ? *k : 'D';  // past the order: more defenders
    if (kind == 'R' && nr < runners.size()) slots.push_back(runners[nr++]);
    if (kind == 'M' && nm < threats.size()) {
      const Robot* o = threats[nm++];
      slots.push_back({tiki_msg_ROLE_MARKER, o->id, mark_point(c, *o)});
    }
    if (kind == 'D' && nd < kMaxDefenders) slots.push_back({tiki_msg_ROLE_DEFENDER, nd++, {}});
    if (*k == '\0' && nd >= kMaxDefenders) {  // nothing left to hand out: hold a spot behind the ball
      slots.push_back({tiki_msg_ROLE_NONE, static_cast<int>(slots.size()), c.ball + Vec2{-1.5, 0}});
    }
    if (*k == '\0') --k;  // stay at the end
  }
  const std::vector<Vec2> lines = defend_points(c, nd);
  for (auto& s : slots) {
    if (s.role == tiki_msg_ROLE_DEFENDER) s.target = lines[s.sub];
  }
  const std::vector<int> a = assign(c, rest, slots);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const Robot& r = *rest[i];
    if (a[i] < 0) {
      out.push_back(f.intent(r, tiki_msg_INTENT_STOP));
      continue;
    }
    const Slot& s = slots[a[i]];
    switch (s.role) {
      case tiki_msg_ROLE_DEFENDER: out.push_back(with_target(f, r, tiki_msg_INTENT_DEFEND, s.target)); break;
      case tiki_msg_ROLE_MARKER: {
        tiki_msg_RobotIntent in = with_target(f, r, tiki_msg_INTENT_MARK, s.target);
        in.opponent_id = static_cast<std::uint8_t>(s.sub);
        in.mark_mode = tiki_msg_MARK_PASS;
        out.push_back(in);
        break;
      }
      default: out.push_back(with_target(f, r, tiki_msg_INTENT_GO_TO, s.target)); break;
    }
    dbg.roles.push_back({r.id, s.role, s.role == tiki_msg_ROLE_RUNNER ? s.sub : 0, s.target});
  }
  return out;
}

std::vector<Vec2> PaperPlay::formation(const Frame& f, std::size_t n) const {
  Ctx c(f, t_, ph_, st_);
  std::vector<Vec2> spots;
  const Phase ph = f.game.phase;
  const bool theirs = ph == Phase::TheirFreeKick || ph == Phase::TheirKickoffPrepare ||
                      ph == Phase::TheirKickoff || ph == Phase::TheirPlacement;
  const Vec2 pass_at = st_.best ? vec(st_.best->receive_point) : c.ball;
  const std::vector<Slot> runners = runner_slots(c, st_.best ? &pass_at : nullptr, debug_);
  const std::vector<Vec2> lines = defend_points(c, theirs ? 3 : 2);
  // Ours to take: the best pass point kept ready (the paper), the runners, then the lines.
  // Theirs: the shot lines, the dangerous opponents, then the runners.
  if (!theirs && st_.best) spots.push_back(pass_at);
  if (theirs) {
    spots.insert(spots.end(), lines.begin(), lines.end());
    for (const auto* o : dangerous(c)) spots.push_back(mark_point(c, *o));
  }
  for (const auto& s : runners) spots.push_back(s.target);
  if (!theirs) spots.insert(spots.end(), lines.begin(), lines.end());
  const std::vector<Vec2> more = defend_points(c, 5);
  for (std::size_t i = 0; spots.size() < n; ++i) spots.push_back(more[i % more.size()] + Vec2{0.3 * static_cast<double>(i / 5 + 1), 0});
  spots.resize(n);
  return spots;
}

Kick PaperPlay::set_piece_kick(const Frame& f) const {
  Ctx c(f, t_, ph_, st_);
  const Robot* kicker = f.nearest(c.ball);
  const model::Field& field = f.s.field;
  if (f.game.phase == Phase::OurFreeKick && st_.shot.ok) {
    debug_.choice = tiki_msg_CHOICE_SHOOT;
    debug_.reason = "free kick: shot";
    return {st_.shot.target};
  }
  const auto cand = best_pass(c, kicker != nullptr ? kicker->id : -1);
  if (!cand) {
    debug_.choice = tiki_msg_CHOICE_SHOOT;
    debug_.reason = "set piece: no pass, at the goal";
    return {st_.shot.found ? st_.shot.target : field.their_goal()};
  }
  const Robot* receiver = c.player(cand->receiver_id);
  const Timing tm = time_pass(c, *cand, kicker, receiver, f.game.phase == Phase::OurFreeKick);
  debug_.choice = tiki_msg_CHOICE_PASS;
  debug_.reason = tm.wait > 0 ? "set piece pass: the receiver runs first" : "set piece pass: the kicker kicks first";
  debug_.pass = cand;
  debug_.kick_wait = tm.wait;
  return {vec(cand->receive_point), cand->kind, tm.speed, tm.not_before, cand->receiver_id, tm.ball_arrival};
}

std::function<Decider(Settings)> declare_paper(Config& cfg) {
  auto t = std::make_shared<Tactics>();
  cfg.bind("shot_open_angle", t->shot_open_angle, "rad", "shoot only when the safe part of the goal is this wide");
  cfg.bind("shot_margin", t->shot_margin, "s", "... and the ball beats every opponent to the goal line by this");
  cfg.bind("fallback_shot_rays", t->fallback_shot_rays, "-", "rays of the decider's own shot search when shot/map is stale");
  cfg.bind("pass_min_score", t->pass_min_score, "-", "a pass must score at least this");
  cfg.bind("pass_min_distance", t->pass_min_distance, "m", "a shorter pass is no pass (its receiver is at the ball)");
  cfg.bind("pass_min_margin", t->pass_min_margin, "s", "a pass's receiver must beat the first opponent by this");
  cfg.bind("chip_margin", t->chip_margin, "-", "a chip is taken only when it outscores the best flat pass by this");
  cfg.bind("receive_buffer", t->receive_buffer, "s", "the receiver should be in place this long before the ball");
  cfg.bind("pass_min_speed", t->pass_min_speed, "m/s", "the passing power never kicks softer");
  cfg.bind("hold_invalid_frames", t->hold_invalid_frames, "-", "world states a held pass may look invalid before it is dropped");
  cfg.bind("lane_tolerance", t->lane_tolerance, "rad", "the pass map still holds the held pass's lane within this");
  cfg.bind("redirect_max_angle", t->redirect_max_angle, "rad", "the receiver redirects at the goal in one touch when the refraction angle (ball's origin to target, at the receiver) is smaller");
  cfg.bind("dribble_distance", t->dribble_distance, "m", "how far a kept ball is taken (the rules allow 1 m)");
  cfg.bind("keep_max_s", t->keep_max_s, "s", "keeping the ball this long at the feet: the best kick there is");
  cfg.bind("shot_zone", t->shot_zone, "m", "a ball this near their goal is kept for a shot (up to keep_max_s), not passed out of this distance");
  cfg.bind("role_hysteresis", t->role_hysteresis, "s", "a role's holder keeps it unless another arrives this much sooner");
  cfg.bind("runner_hysteresis", t->runner_hysteresis, "-", "a runner keeps its point unless the zone's best scores this much more");
  cfg.bind("mark_gap", t->mark_gap, "m", "a marker's distance from its opponent, towards the ball");
  cfg.bind("mark_max_x", t->mark_max_x, "m", "opponents beyond this x (towards their goal) are not marked");
  cfg.bind("max_map_lag", t->max_map_lag, "-", "world states a map may lag behind before it is stale");
  cfg.bind("max_map_shift", t->max_map_shift, "m", "the ball may have moved this far since a shot map");
  cfg.bind("kick_deadline_margin", t->kick_deadline_margin, "s", "a free kick leaves this long before its time runs out");
  auto& physics = add_physics_param(cfg, "the ball and both robot classes (arrival times, passing power, SBIP)");
  return [t, &physics](Settings s) { return paper_decider(std::move(s), *t, load_physics(physics())); };
}

}  // namespace tiki::decision
