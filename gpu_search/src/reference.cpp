// The serial reference: the straightforward DPPS. For every (kind, direction, speed, robot), time
// advances in fixed steps until the robot is early, or (step 0) model/'s SBIP finds the exact first
// interception; the first teammate and opponent follow.
#include <chrono>

#include "common.hpp"
#include "tiki/model/sbip.hpp"

namespace tiki::gpu_search {
namespace {

using model::ChipBall;
using model::FlatBall;
using model::Interceptor;

class ReferenceBackend final : public Backend {
 public:
  explicit ReferenceBackend(double step) : step_(step) {}
  std::string name() const override { return step_ > 0 ? "reference" : "reference (exact)"; }

  void search(const PassSearchInput& in, PassSearchResult& out) override {
    const auto t0 = std::chrono::steady_clock::now();
    detail::check_input(in);
    const Grid& g = in.grid;
    out.cells.assign(static_cast<std::size_t>(kKinds) * g.directions * g.speeds, Cell{});
    out.feasible.clear();
    std::vector<Interceptor> mates, opps;
    std::vector<int> mate_ids;
    for (const RobotState& r : in.ours) {
      if (r.id == in.passer_id) continue;
      mates.push_back({in.our_params, r.pos, r.vel, r.keeper, false});
      mate_ids.push_back(r.id);
    }
    for (const RobotState& r : in.theirs) opps.push_back({in.their_params, r.pos, r.vel, r.keeper, false});
    for (int k = 0; k < kKinds; ++k) {
      const Kind kind = static_cast<Kind>(k);
      if ((kind == Kind::flat && !g.flat) || (kind == Kind::chip && !g.chip)) continue;
      for (int d = 0; d < g.directions; ++d) {
        for (int s = 0; s < g.speeds; ++s) {
          const double angle = g.direction(d), v = g.speed(s);
          double mt = detail::kNever, ot = detail::kNever;
          int mid = -1;
          Vec2 mp;
          if (kind == Kind::flat) {
            const FlatBall b = FlatBall::kick(in.ball, in.origin, v, angle);
            run(in, b, mates, mate_ids, opps, mid, mt, mp, ot);
          } else {
            const ChipBall b = ChipBall::kick(in.ball, in.origin, v, g.chip_elevation, angle);
            run(in, b, mates, mate_ids, opps, mid, mt, mp, ot);
          }
          Candidate c;
          if (detail::finish_cell(in, kind, d, s, mid, mt, mp, ot,
                                  out.cells[out.cell_index(kind, d, s, g)], c))
            out.feasible.push_back(c);
        }
      }
    }
    detail::pick_best(out);
    out.elapsed_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  static double height(const FlatBall&, double) { return 0.0; }
  static double height(const ChipBall& b, double t) { return b.height(t); }

  // The first step time at which r is early and allowed to touch the ball (SBIP's time with step
  // 0), or never.
  template <class Ball>
  double first_step(const PassSearchInput& in, const Ball& b, const Interceptor& r, Vec2& at) const {
    if (step_ <= 0) {
      model::SbipLimitsT<double> lim;
      lim.field = in.field;
      lim.t_max = in.t_max;
      lim.eps = dpps::kTol;
      const model::SbipResultT<double> res = model::sbip(b, in.ball, r, lim);
      at = res.point;
      return res.found ? res.t : detail::kNever;
    }
    const double reach = r.reach(in.ball);
    for (int i = 0;; ++i) {
      const double t = i * step_;
      if (t > in.t_max) return detail::kNever;
      const Vec2 p = b.position(t);
      if (!in.field.inside(p)) return detail::kNever;  // it left the field (or entered a goal)
      if (!r.keeper && in.field.in_defense_area(p)) continue;
      if (height(b, t) > r.params.height) continue;
      if (model::sbip_detail::robot_time(r, reach, p) <= t) {
        at = p;
        return t;
      }
    }
  }

  template <class Ball>
  void run(const PassSearchInput& in, const Ball& b, const std::vector<Interceptor>& mates,
           const std::vector<int>& ids, const std::vector<Interceptor>& opps, int& mid, double& mt,
           Vec2& mp, double& ot) const {
    for (std::size_t i = 0; i < mates.size(); ++i) {
      Vec2 p;
      const double t = first_step(in, b, mates[i], p);
      if (t < mt) {
        mt = t;
        mid = ids[i];
        mp = p;
      }
    }
    for (const Interceptor& o : opps) {
      Vec2 p;
      ot = std::min(ot, first_step(in, b, o, p));
    }
  }

  double step_;
};

}  // namespace

std::unique_ptr<Backend> make_reference_backend(double step_s) {
  return std::make_unique<ReferenceBackend>(step_s);
}

}  // namespace tiki::gpu_search
