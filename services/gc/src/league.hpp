// Small helpers for writing the league's messages: its team enum and its vectors (m, as the game
// events carry them).
#pragma once

#include "ssl_gc_common.pb.h"
#include "ssl_gc_geometry.pb.h"
#include "tiki/gc/truth.hpp"

namespace tiki::gc {

inline ssl::Team league(Team t) {
  switch (t) {
    case Team::Blue: return ssl::BLUE;
    case Team::Yellow: return ssl::YELLOW;
    default: return ssl::UNKNOWN;
  }
}

inline void set_vec(ssl::Vector2* v, model::Vec2 p) {
  v->set_x(static_cast<float>(p.x));
  v->set_y(static_cast<float>(p.y));
}

}  // namespace tiki::gc
