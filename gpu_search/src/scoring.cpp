// The five features of a pass and its score, shared by every backend: thin wrappers over
// scoring_hd.hpp, which the GPU runs too.
#include "scoring_hd.hpp"
#include "tiki/gpu_search/pass_search.hpp"

namespace tiki::gpu_search {
namespace {

struct StatePositions {
  const RobotState* s;
  Vec2 operator()(int i) const { return s[i].pos; }
};

}  // namespace

double open_goal_angle(const model::Field& field, Vec2 p, const std::vector<RobotState>& theirs,
                       double r) {
  return scoring::open_goal_angle(field, p, StatePositions{theirs.data()},
                                  static_cast<int>(theirs.size()), r);
}

Features features_at(const PassSearchInput& in, Vec2 point, Vec2 ball_dir, double t, double opp_t) {
  const scoring::Features f = scoring::features_at(
      in.field, StatePositions{in.theirs.data()}, static_cast<int>(in.theirs.size()),
      in.their_params.radius + in.ball.radius, in.margin_cap, point, ball_dir, t, opp_t);
  return {f.time, f.shot_angle, f.goal_distance, f.refraction, f.margin};
}

double score_of(const Weights& w, const Features& f) {
  return scoring::score_of({w.time, w.shot_angle, w.goal_distance, w.refraction, w.margin},
                           {f.time, f.shot_angle, f.goal_distance, f.refraction, f.margin});
}

}  // namespace tiki::gpu_search
