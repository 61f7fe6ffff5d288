// The effective radius R* of an elementary contact, from the local shapes of the two
// surfaces (a Hertzian law's contact scale; Johnson, Contact Mechanics (1985), section 4.2):
//  - vertex-vertex: two spheres of radii R_i, R_j: R* = R_i R_j / (R_i + R_j);
//  - vertex-face: a sphere of radius R on a flat face: R* = R (of the vertex's grain);
//  - vertex-edge: a sphere R_s on a cylinder R_c: principal relative radii
//    R' = R_s R_c / (R_s + R_c) (across the cylinder) and R'' = R_s (along it), and the
//    equivalent radius R* = sqrt(R' R'');
//  - edge-edge: two cylinders R_i, R_j whose axes make the angle phi: R* = 1 / (2 sqrt(A B))
//    with A + B = (1/R_i + 1/R_j) / 2, B - A = sqrt(1/R_i^2 + 1/R_j^2 + 2 cos(2 phi) / (R_i R_j)) / 2
//    (R / sin(phi) for equal radii). Nearly parallel edges make a line contact, where R*
//    grows without bound: sin(phi) is floored at kLineContactSine (R* <= 10 R);
//  - grain-boundary: the grain's vertex sphere on the boundary, taken as flat: R* = R.
#pragma once

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

/// Below this sine of the angle between two edges, an edge-edge contact's R* is that of this
/// angle (a line contact has no Hertzian radius).
inline constexpr double kLineContactSine = 0.1;

/// R* of grain contact c between grains a (i) and b (j) at their current poses.
double contactCurvatureRadius(const PosedShape& a, const PosedShape& b, const ContactGeometry& c);

/// R* of two crossed cylinders of radii ri, rj whose axes make an angle of sine `sine`.
double crossedCylindersRadius(double ri, double rj, double sine);

}  // namespace rdem
