/// \file dihedral_angle.cpp

#include <cmath>

#include <isopeel/reference/dihedral_angle.hpp>

namespace isopeel::reference {
namespace {

Point3 sub(const Point3& p, const Point3& q) {
  return {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
}
double dot(const Point3& p, const Point3& q) {
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
}
Point3 cross(const Point3& p, const Point3& q) {
  return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}

}  // namespace

double dihedral_angle(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const Point3 axis = sub(b, a);
  const double axis2 = dot(axis, axis);
  Point3 u = sub(c, a);
  Point3 v = sub(d, a);
  const double cu = dot(u, axis) / axis2;
  const double cv = dot(v, axis) / axis2;
  for (int i = 0; i < 3; ++i) {
    u[i] -= cu * axis[i];
    v[i] -= cv * axis[i];
  }
  const Point3 w = cross(u, v);
  return std::atan2(std::sqrt(dot(w, w)), dot(u, v));
}

}  // namespace isopeel::reference
