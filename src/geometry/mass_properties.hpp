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
  Vec3 centerOfMass = Vec3::Zero();             ///< in the frame the shape is given in
  Mat3 inertiaPerMass = Mat3::Zero();           ///< inertia tensor about the centre of mass / mass, same frame
  Vec3 principalInertiaPerMass = Vec3::Zero();  ///< eigenvalues of inertiaPerMass, ascending
  Mat3 principalAxes = Mat3::Identity();        ///< columns: the matching unit eigenvectors; a rotation (det = +1)
};

/// The largest shapes computeMassProperties takes (see refuseCostlyShape in the .cpp for
/// the measured costs): skeleton edges and vertices, and skeleton reach (largest vertex
/// distance from the vertices' centroid) in radii R. A skeleton in pieces far apart
/// (disjoint bounding boxes) is integrated piece by piece and the moments added.
inline constexpr int kMaxMassEdges = 500;
inline constexpr int kMaxMassVertices = 1000;
inline constexpr double kMaxReachOverRadius = 500.0;

/// relativeTolerance: target relative error of the volume and of each principal moment
/// (the centre of mass to that fraction of the smallest gyration radius), in [1e-13, 0.1].
/// It is met by error estimates, not bounds: the worst error seen was 1.1 times the
/// tolerance (a rotated non-convex hexapod), most are 100 times below it.
/// Deterministic (the same shape gives the same bits, whatever the number of OpenMP threads).
/// Cost grows with the number of faces and edges: milliseconds for a hexapod, pentagon or
/// Platonic solid given in its own frame, up to ~0.5 s for one in a generic orientation,
/// seconds for meshes of ~100 faces.
/// Throws ShapeError for a tolerance out of range, a shape beyond the two limits above, or
/// when the tolerance was not reached (the message says by how much).
MassProperties computeMassProperties(const Shape& shape, double relativeTolerance = 1e-9);

/// Compute the mass properties, then move the shape so that its centre of mass is the
/// origin and its principal axes (ascending moments) are x, y, z. Sets shape.volume and
/// shape.inertiaPerMass. Returns the properties as computed in the original frame.
MassProperties moveToPrincipalFrame(Shape& shape, double relativeTolerance = 1e-9);

}  // namespace rdem
