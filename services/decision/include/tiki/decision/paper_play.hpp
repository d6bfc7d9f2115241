// tiki-decision's play, the paper's strategy while the ball is in play and at our set pieces:
// roles by an optimal assignment on arrival times (roles.cpp); shoot when the goal is open and the
// shot search finds a safe target, else the best flat or chip pass of the pass map timed so that
// ball and receiver arrive together, else keep the ball (attack.cpp); free kicks timed kick-first
// or run-first (free_kick.cpp); runners at the best points of run/map's zones (running.cpp);
// keeper, defenders on the defense-area line, markers, an interceptor (defense.cpp). Every map is
// optional: a missing or stale one degrades the play (counted) and is never waited for.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "tiki/common/physics.hpp"
#include "tiki/decision/decider.hpp"

namespace tiki::decision {

// The play's parameters (tiki-decision's config binds each once).
struct Tactics {
  double shot_open_angle = 0.06;   // rad: shoot only when the safe run of the goal is this wide
  double shot_margin = 0.05;       // s: ... and the ball beats every opponent to the line by this
  int fallback_shot_rays = 16;     // rays of the decider's own shot search when shot/map is stale
  double pass_min_score = -8.0;    // a pass must score at least this (scores are absolute: with
                                   // tiki-passsearch's weights every pass from our half scores
                                   // below 0, and the best pass is the one that gains most ground)
  double pass_min_distance = 1.0;  // m: a shorter pass is no pass (the receiver is at the ball)
  double pass_min_margin = 0.15;   // s: ... and its receiver beat the first opponent by this
  double chip_margin = 0.2;        // a chip is taken only when it outscores the best flat by this
  double receive_buffer = 0.3;     // s the receiver should be in place before the ball
  double pass_min_speed = 1.5;     // m/s: the passing power never kicks softer
  int hold_invalid_frames = 6;     // frames a held pass may look invalid before it is dropped
  double lane_tolerance = 0.2;     // rad: the pass map still holds the held pass's lane
  double redirect_max_angle = 1.1; // rad: the receiver redirects (one touch) when the refraction
                                   // angle is smaller (the ball meets its front)
  double dribble_distance = 0.7;   // m a kept ball is taken (the rules allow 1 m)
  double keep_max_s = 1.0;         // s of keeping before the best kick there is is taken anyway
  double shot_zone = 3.5;          // m from their goal: a ball this near is kept for a shot (up to
                                   // keep_max_s) rather than passed out of this zone
  double role_hysteresis = 0.4;    // s: a role's holder keeps it unless another arrives this much sooner
  double runner_hysteresis = 0.05; // a runner keeps its point unless the zone's best beats it by this
  double mark_gap = 0.35;          // m from the marked opponent, towards the ball
  double mark_max_x = 1.0;         // m: opponents beyond this x are not marked
  int max_map_lag = 12;            // world states a map may lag behind before it is stale
  double max_map_shift = 0.3;      // m the ball may have moved since a shot or run map
  double kick_deadline_margin = 1.2;  // s before the free kick's time runs out the ball must go
};

class PaperPlay : public Play {
 public:
  PaperPlay(Tactics t, Physics p) : t_(t), ph_(p) {}
  void observe(const Frame& f) override;
  Intents running(const Frame& f) override;
  std::vector<model::Vec2> formation(const Frame& f, std::size_t n) const override;
  Kick set_piece_kick(const Frame& f) const override;
  const Debug* debug() const override { return &debug_; }

  // Shared with the parts in src/ (attack, running, defense): this frame's analysis and the
  // state kept across frames.
  struct Shot {
    bool ok = false;                // the shooting decision holds
    bool found = false;             // some target is safe
    model::Vec2 target;
    double open_angle = 0, margin = 0;
    model::Vec2 latest_target;      // the ray the opponents reach latest, safe or not ...
    double latest_margin = -1e9;    // ... and its margin (-1e9: no ray reaches the goal)
  };
  struct State {
    // This frame.
    const PassMapMerger::Merged* pass = nullptr;  // fresh maps only
    const ShotRays* shot_rays = nullptr;
    const RunGrid* run = nullptr;
    Shot shot;
    std::optional<tiki_msg_PassCandidate> best;   // the pass map's best by the chip rule, may fail thresholds
    // Across frames.
    std::optional<model::Vec2> aim;                // the shot's target while shooting, held while safe
    std::optional<tiki_msg_PassCandidate> held;
    int held_invalid = 0;
    std::uint32_t held_frames = 0;
    bool in_flight = false;                        // the held pass was kicked: the ball is on its way
    std::map<int, int> role_key;                   // robot -> its slot's key last frame
    std::array<std::optional<model::Vec2>, kZones> runner_point;
    bool keeping = false;
    model::Vec2 keep_from;
    double keep_since = 0;
    std::uint32_t degraded = 0;
    std::array<bool, 3> was_fresh{true, true, true};
  };

 private:
  Tactics t_;
  Physics ph_;
  // The set plays ask formation() and set_piece_kick() (const) too: they keep the runners'
  // points and write the account.
  mutable State st_;
  mutable Debug debug_;
};

inline Decider paper_decider(Settings s, Tactics t, Physics p) {
  return Decider(std::move(s), std::make_unique<PaperPlay>(t, p));
}

// Declares the play's parameters (and the physics file) on cfg; the maker it returns builds the
// decider once the parameters are read.
std::function<Decider(Settings)> declare_paper(Config& cfg);

}  // namespace tiki::decision
