// The four running zones around the ball (zones.hpp has the layout and the numbering).
#include "tiki/gpu_search/zones.hpp"

#include <algorithm>

namespace tiki::gpu_search {

std::array<model::RectT<double>, kZones> zones_for(model::Vec2 ball, const model::Field& f,
                                                   const ZoneLayout& l) {
  const double hl = f.half_length(), y_max = f.half_width() - l.margin;
  const double x_end = hl - f.defense_depth - l.margin;   // short of their defense area
  const double x_lo = -hl + f.defense_depth + l.margin;   // past ours
  const double depth = std::max(l.min_depth, 0.0);
  // The near row starts ahead of the ball, but leaves both rows their minimum depth.
  const double x0 = std::max(x_lo, std::min(ball.x + l.ahead, x_end - 2 * depth));
  double near_to = x0 + l.near_depth, far_from = x_end - l.far_depth;
  if (near_to > far_from) {
    // The rows would overlap: share what lies between the ball and the far row's end, in the
    // ratio of their depths.
    const double share = l.near_depth + l.far_depth > 0 ? l.near_depth / (l.near_depth + l.far_depth) : 0.5;
    const double split = x_end - x0 >= 2 * depth
                             ? std::clamp(x0 + (x_end - x0) * share, x0 + depth, x_end - depth)
                             : 0.5 * (x0 + x_end);  // a field too small for both: halves
    near_to = far_from = split;
  }
  using R = model::RectT<double>;
  return {R{{x0, 0.0}, {near_to, y_max}}, R{{x0, -y_max}, {near_to, 0.0}},
          R{{far_from, 0.0}, {x_end, y_max}}, R{{far_from, -y_max}, {x_end, 0.0}}};
}

}  // namespace tiki::gpu_search
