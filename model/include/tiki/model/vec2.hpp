// A 2-D vector in metres (or m/s), for the game's geometry on host and device.
#pragma once

#include <cmath>

#include "tiki/model/hd.hpp"

namespace tiki::model {

template <class T>
struct Vec2T {
  T x{}, y{};
  TIKI_HD constexpr Vec2T operator+(Vec2T o) const { return {x + o.x, y + o.y}; }
  TIKI_HD constexpr Vec2T operator-(Vec2T o) const { return {x - o.x, y - o.y}; }
  TIKI_HD constexpr Vec2T operator*(T k) const { return {x * k, y * k}; }
  TIKI_HD constexpr Vec2T operator/(T k) const { return {x / k, y / k}; }
  TIKI_HD constexpr Vec2T operator-() const { return {-x, -y}; }
  TIKI_HD constexpr Vec2T& operator+=(Vec2T o) { x += o.x; y += o.y; return *this; }
  TIKI_HD constexpr Vec2T& operator-=(Vec2T o) { x -= o.x; y -= o.y; return *this; }
  TIKI_HD constexpr T dot(Vec2T o) const { return x * o.x + y * o.y; }
  TIKI_HD constexpr T cross(Vec2T o) const { return x * o.y - y * o.x; }
  TIKI_HD T norm() const { return std::sqrt(x * x + y * y); }
  TIKI_HD constexpr T norm2() const { return x * x + y * y; }
  TIKI_HD T angle() const { return std::atan2(y, x); }
  // Unit vector; zero stays zero.
  TIKI_HD Vec2T unit() const {
    const T n = norm();
    return n > T(0) ? Vec2T{x / n, y / n} : Vec2T{};
  }
  // Counter-clockwise rotation by a (rad).
  TIKI_HD Vec2T rotated(T a) const {
    const T c = std::cos(a), s = std::sin(a);
    return {c * x - s * y, s * x + c * y};
  }
  TIKI_HD static Vec2T polar(T length, T a) { return {length * std::cos(a), length * std::sin(a)}; }
};

using Vec2 = Vec2T<double>;
using Vec2f = Vec2T<float>;

template <class T>
TIKI_HD T distance(Vec2T<T> a, Vec2T<T> b) {
  return (a - b).norm();
}

// Distance from p to the segment a-b.
template <class T>
TIKI_HD T distance_to_segment(Vec2T<T> p, Vec2T<T> a, Vec2T<T> b) {
  const Vec2T<T> ab = b - a;
  const T l2 = ab.norm2();
  T t = l2 > T(0) ? (p - a).dot(ab) / l2 : T(0);
  t = t < T(0) ? T(0) : (t > T(1) ? T(1) : t);
  return (p - (a + ab * t)).norm();
}

// Angle wrapped into [-pi, pi].
template <class T>
TIKI_HD T wrap_angle(T a) {
  return std::remainder(a, T(2.0 * 3.14159265358979323846));
}

}  // namespace tiki::model
