// Volume, centre of mass and inertia of an R-shape, convex or not: the union of the
// vertex balls, edge cylinders, face slabs and (for a solid) the polyhedron's interior.
// Computed by exact interval integration along parallel lines (each primitive is convex,
// so a line meets it in one interval; the union of intervals is merged exactly) and
// nested adaptive Gauss-Kronrod quadrature over the transverse plane.
// Units: lengths of the shape; inertia is per unit mass (uniform density).
#pragma once

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem {

struct MassProperties {
  double volume = 0.0;
  Vec3 centerOfMass = Vec3::Zero();        ///< in the frame the shape is given in
  Mat3 inertiaPerMass = Mat3::Zero();      ///< inertia tensor about the centre of mass / mass, same frame
  Vec3 principalInertiaPerMass = Vec3::Zero();  ///< eigenvalues of inertiaPerMass, ascending
  Mat3 principalAxes = Mat3::Identity();   ///< columns: the matching unit eigenvectors; a rotation (det = +1)
};

/// relativeTolerance: target relative error of the volume and of the second moments.
MassProperties computeMassProperties(const Shape& shape, double relativeTolerance = 1e-9);

/// Compute the mass properties, then move the shape so that its centre of mass is the
/// origin and its principal axes (ascending moments) are x, y, z. Sets shape.volume and
/// shape.inertiaPerMass. Returns the properties as computed in the original frame.
MassProperties moveToPrincipalFrame(Shape& shape, double relativeTolerance = 1e-9);

}  // namespace rdem
