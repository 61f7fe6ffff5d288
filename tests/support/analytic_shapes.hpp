// Test support: shapes whose mass properties are set from closed forms, so that physics
// tests do not depend on the numerical mass-property code.
#pragma once

#include "geometry/math.hpp"
#include "geometry/shape_generators.hpp"

namespace rdem::support {

/// A sphere of radius R: V = 4/3 pi R^3, I/m = 2/5 R^2.
inline Shape analyticSphere(double radius) {
  Shape s = makeSphere(radius);
  s.volume = 4.0 / 3.0 * kPi * radius * radius * radius;
  s.inertiaPerMass = Vec3::Constant(0.4 * radius * radius);
  return s;
}

}  // namespace rdem::support
