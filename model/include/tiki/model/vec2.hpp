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

TIKI_HD inline double distance(Vec2 a, Vec2 b) { return (a - b).norm(); }

// Distance from p to the segment a-b.
TIKI_HD inline double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = ab.norm2();
  double t = l2 > 0 ? (p - a).dot(ab) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return (p - (a + ab * t)).norm();
}

// Angle wrapped into [-pi, pi].
TIKI_HD inline double wrap_angle(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

}  // namespace tiki::model
