// The paper's four zones of the front field for off-the-ball running, which move with the ball:
// one layout, one function. tiki-passsearch lays them out and publishes each in run/map
// (RunZone.area), so the decider runs to the zones the grid was searched on.
//
// Our frame (we attack +x; left is +y). Two rows across the field, each split at y = 0 into a
// left and a right column:
//   zone I   (index 0): near row, left   — ahead of the ball, from ball.x + ahead, near_depth deep
//   zone II  (index 1): near row, right
//   zone III (index 2): far row, left    — in front of their defense area, far_depth deep
//   zone IV  (index 3): far row, right
// (with few robots the decider fills III and IV first). The far row ends margin short of their
// defense area; when the ball is so far up that the rows would overlap, the space between the
// ball and that line is shared between them, each row at least min_depth (the rows then start
// behind ball.x + ahead). Every zone keeps margin inside the touch lines, and the near row
// starts no nearer our goal than margin past our defense area: no zone touches a defense area.
#pragma once

#include <array>

#include "tiki/model/field.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::gpu_search {

struct ZoneLayout {
  double ahead = 0.5;       // m: the near row starts this far ahead of the ball (+x)
  double near_depth = 2.5;  // m along x of zones I and II
  double far_depth = 2.0;   // m along x of zones III and IV
  double min_depth = 1.0;   // m: neither row gets shallower when the ball is deep in their half
  double margin = 0.2;      // m kept from the touch lines and the defense areas
};

inline constexpr int kZones = 4;

std::array<model::RectT<double>, kZones> zones_for(model::Vec2 ball, const model::Field& field,
                                                   const ZoneLayout& layout);

}  // namespace tiki::gpu_search
