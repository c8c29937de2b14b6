#pragma once
/// \file vector3.hpp
/// Vector algebra on Point3 (a std::array<double, 3> used as a vector of R³), shared by the
/// verify, generators and reference libraries. The operators live in their own namespace
/// (ADL cannot find them for std::array): bring them in with
/// `using namespace isopeel::vector3;` inside an implementation file's namespace.
/// Plain double arithmetic, no predicates: exact decisions use CGAL's kernel instead.

#include <cmath>

#include <isopeel/core/point3.hpp>

namespace isopeel::vector3 {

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
/// a / |a|; the unit z vector for a = 0 (a direction must be returned; callers that care
/// check |a| first).
inline Point3 normalized(const Point3& a) {
  const double n = norm(a);
  return n > 0.0 ? (1.0 / n) * a : Point3{0.0, 0.0, 1.0};
}

}  // namespace isopeel::vector3
