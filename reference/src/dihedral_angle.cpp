/// \file dihedral_angle.cpp

#include <cmath>

#include <isopeel/core/vector3.hpp>
#include <isopeel/reference/dihedral_angle.hpp>

namespace isopeel::reference {
using namespace vector3;

double dihedral_angle(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const Point3 axis = b - a;
  const double axis2 = dot(axis, axis);
  Point3 u = c - a;
  Point3 v = d - a;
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
