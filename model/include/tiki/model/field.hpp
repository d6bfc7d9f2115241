// The field in our frame (we attack +x; our goal at -x): the playing area, the goals and the
// defense areas, with the tests the searches need: inside, in a defense area, and where a straight
// path enters and leaves a rectangle.
#pragma once

#include "tiki/model/hd.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki::model {

template <class T>
struct RectT {
  Vec2T<T> min, max;
  TIKI_HD bool contains(Vec2T<T> p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  TIKI_HD RectT grown(T m) const { return {{min.x - m, min.y - m}, {max.x + m, max.y + m}}; }
  // A point inside, moved just out through the nearest side (1 mm beyond it); one outside as it is.
  TIKI_HD Vec2T<T> out_of(Vec2T<T> p) const {
    if (!contains(p)) return p;
    const T dl = p.x - min.x, dr = max.x - p.x, db = p.y - min.y, dt = max.y - p.y;
    const T m = min_of(min_of(dl, dr), min_of(db, dt));
    const T e = T(1e-3);
    if (m == dl) return {min.x - e, p.y};
    if (m == dr) return {max.x + e, p.y};
    if (m == db) return {p.x, min.y - e};
    return {p.x, max.y + e};
  }
  // The part [s0, s1] of the path p + dir * s, s in [0, len], inside the rectangle (slab method).
  // False when the path misses it.
  TIKI_HD bool clip(Vec2T<T> p, Vec2T<T> dir, T len, T& s0, T& s1) const {
    T lo = 0, hi = len;
    const T pv[2] = {p.x, p.y}, dv[2] = {dir.x, dir.y};
    const T mn[2] = {min.x, min.y}, mx[2] = {max.x, max.y};
    for (int k = 0; k < 2; ++k) {
      if (dv[k] == T(0)) {
        if (pv[k] < mn[k] || pv[k] > mx[k]) return false;
        continue;
      }
      const T inv = T(1) / dv[k];
      T a = (mn[k] - pv[k]) * inv, b = (mx[k] - pv[k]) * inv;
      if (a > b) { const T tmp = a; a = b; b = tmp; }
      lo = max_of(lo, a);
      hi = min_of(hi, b);
      if (lo > hi) return false;
    }
    s0 = lo;
    s1 = hi;
    return true;
  }
};

template <class T>
struct FieldT {
  T length = T(12.0);          // m, goal line to goal line
  T width = T(9.0);            // m, touch line to touch line
  T goal_width = T(1.8);       // m
  T goal_depth = T(0.18);      // m
  T defense_depth = T(1.8);    // m, from the goal line into the field
  T defense_width = T(3.6);    // m, along the goal line
  T boundary = T(0.3);         // m of floor outside the lines

  TIKI_HD static FieldT division_a() { return {}; }
  TIKI_HD static FieldT division_b() {
    return {T(9.0), T(6.0), T(1.0), T(0.18), T(1.0), T(2.0), T(0.3)};
  }

  TIKI_HD T half_length() const { return length * T(0.5); }
  TIKI_HD T half_width() const { return width * T(0.5); }
  TIKI_HD RectT<T> playing_area() const {
    return {{-half_length(), -half_width()}, {half_length(), half_width()}};
  }
  TIKI_HD RectT<T> our_defense_area() const {
    return {{-half_length(), -defense_width * T(0.5)},
            {-half_length() + defense_depth, defense_width * T(0.5)}};
  }
  TIKI_HD RectT<T> their_defense_area() const {
    return {{half_length() - defense_depth, -defense_width * T(0.5)},
            {half_length(), defense_width * T(0.5)}};
  }
  TIKI_HD Vec2T<T> our_goal() const { return {-half_length(), T(0)}; }
  TIKI_HD Vec2T<T> their_goal() const { return {half_length(), T(0)}; }
  // The goal posts of the goal at +x (their goal) or -x (ours).
  TIKI_HD Vec2T<T> post(bool theirs, bool left) const {
    const T x = theirs ? half_length() : -half_length();
    const T y = (left ? T(0.5) : T(-0.5)) * goal_width;
    return {x, y};
  }

  // A point inside a defense area (as the caller grew it), moved out into the field: through the
  // nearest side that faces the field, never over the goal line (a robot there would be trapped
  // behind the goal). One outside, as it is.
  TIKI_HD Vec2T<T> out_of_defense_area(RectT<T> area, Vec2T<T> p) const {
    if (area.min.x + area.max.x > T(0)) area.max.x += length;  // their area: the goal line at +x
    else area.min.x -= length;
    return area.out_of(p);
  }

  TIKI_HD bool inside(Vec2T<T> p) const { return playing_area().contains(p); }
  TIKI_HD bool in_defense_area(Vec2T<T> p, T margin = T(0)) const {
    return our_defense_area().grown(margin).contains(p) ||
           their_defense_area().grown(margin).contains(p);
  }
  // How far the path p + dir * s stays inside the playing area (0 when p is outside).
  TIKI_HD T exit_distance(Vec2T<T> p, Vec2T<T> dir, T max_len) const {
    T s0 = 0, s1 = 0;
    if (!playing_area().clip(p, dir, max_len, s0, s1) || s0 > T(0)) return T(0);
    return s1;
  }
  // Whether the segment a-b crosses the goal line at x = half_length (theirs) or -half_length
  // (ours) between the posts.
  TIKI_HD bool segment_enters_goal(Vec2T<T> a, Vec2T<T> b, bool theirs) const {
    const T x = theirs ? half_length() : -half_length();
    if ((a.x - x) * (b.x - x) > T(0) || a.x == b.x) return false;
    const T u = (x - a.x) / (b.x - a.x);
    const T y = a.y + (b.y - a.y) * u;
    return y >= -goal_width * T(0.5) && y <= goal_width * T(0.5);
  }
};

using Field = FieldT<double>;
using FieldF = FieldT<float>;

}  // namespace tiki::model
