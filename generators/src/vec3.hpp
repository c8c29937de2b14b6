#pragma once
/// \file vec3.hpp
/// Small vector helpers on Point3 used inside the generators library (not installed API).

#include <cmath>

#include <isopeel/verify/complex.hpp>

namespace isopeel::generators::detail {

inline Point3 operator+(const Point3& a, const Point3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Point3 operator-(const Point3& a, const Point3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Point3 operator*(double s, const Point3& a) {
  return {s * a[0], s * a[1], s * a[2]};
}
inline double dot(const Point3& a, const Point3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Point3& a) {
  return std::sqrt(dot(a, a));
}
inline double distance(const Point3& a, const Point3& b) {
  return norm(a - b);
}
inline Point3 normalized(const Point3& a) {
  const double n = norm(a);
  return n > 0.0 ? (1.0 / n) * a : Point3{0.0, 0.0, 1.0};
}

}  // namespace isopeel::generators::detail
