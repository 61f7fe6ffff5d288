// Blended handovers: how the narrow phase keeps the contact potential continuous where one
// elementary contact gives way to another that is not at the same point.
//
// Why. Each contact of a pair stores E(delta) = k delta^2 / 2. Where a contact's region
// ends and its successor starts at the same point with the same overlap (vertex-edge
// becoming edge-edge along an arm), the sum is continuous. It is not where the successor
// is suppressed because a third contact already covers that place: an edge-edge contact
// reaching the end vertex of its edge while that vertex lies over the other grain's face
// (vertex-face holds it), or while another edge at that vertex also crosses (its
// edge-edge holds it). Unblended, the contact vanishes (or appears) there with its full
// energy, the forces do not derive from a potential, and frictionless plates sliding over
// each other's rims gain energy (docs/history.md, "Plates heat themselves").
//
// The cure. At a vertex-edge pair (v on grain P, edge f on grain Q) where such a cover is
// possible (v ends two or more edges, or f borders a face), every handover is blended over
// a band of width `fade` of its margin M (a length, M = 0 where the exact rules hand over):
//  - vertex-edge is kept inside the band beyond each of its Voronoi conditions (the faces at
//    f, the edges at v), with the factor 1 - h(M / fade) per condition;
//  - the contact it hands over to rises with h(M / fade): vertex-face by its depth inside
//    each boundary edge of the face, edge-edge by the margin at each blended end vertex;
// with h the C1 smooth step (h(0) = 0, h(1) = 1). Every contact so appears and vanishes
// with a zero weight, and U = sum of weight * E(delta) is continuous. Its force is the
// weighted contact force plus -E(delta) grad(weight): the margins' gradients with respect to
// the two grains' rigid motions are below, so the force field is conservative again.
// Pairs where no cover is possible (two hexapod arms: one edge per vertex, no face) keep
// the exact rules, bit for bit.
#pragma once

#include "geometry/math.hpp"

namespace rdem {

/// How the narrow phase hands a contact over from one elementary type to another:
///  - blend: as above, every contact appearing and vanishing with a zero weight, so that
///    the contact potential is continuous;
///  - paper: the exact rules alone, every elementary contact carrying its full force
///    (eqs. 1-3 on each, as the paper and Rockable do): a contact may appear or vanish
///    with its energy where a third contact covers the place of a handover.
enum class ContactHandover { blend, paper };

/// The names as the case file spells them, in enum order.
inline constexpr const char* kContactHandoverNames[] = {"blend", "paper"};

/// The band width of the blends, as a fraction of the smaller sweeping radius: wide enough
/// that the blend's force, -E grad(weight) ~ k delta^2 / fade, stays a small fraction
/// of k delta at the overlaps of a packing (1e-3 d), narrow enough that a contact is
/// blended over a small part of an edge.
inline constexpr double kHandoverBlendFraction = 0.1;

/// C1 smooth step: 0 for x <= 0, 3x^2 - 2x^3 on [0, 1], 1 for x >= 1.
inline double smoothStep(double x) { return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x); }
inline double smoothStepSlope(double x) { return x <= 0.0 || x >= 1.0 ? 0.0 : 6.0 * x * (1.0 - x); }

/// How a margin M changes under rigid motions of grain P (which holds the vertex) and grain
/// Q: dM = forceOnP . dx_P + torqueOnP . w_P - forceOnP . dx_Q + torqueOnQ . w_Q, for
/// translations dx and small rotations w about the grains' centres.
struct MarginGradient {
  Vec3 forceOnP = Vec3::Zero(), torqueOnP = Vec3::Zero(), torqueOnQ = Vec3::Zero();
};

/// Margin of point x (of P) beyond a plane of Q through b with unit normal m: (x - b) . m.
/// Vertex-face depth inside a boundary edge, vertex-edge margin over a face.
inline double planeMargin(const Vec3& x, const Vec3& b, const Vec3& m, const Vec3& centreP, const Vec3& centreQ,
                          MarginGradient* gradient) {
  if (gradient) {
    gradient->forceOnP = m;
    gradient->torqueOnP = (x - centreP).cross(m);
    gradient->torqueOnQ = -(x - centreQ).cross(m);
  }
  return (x - b).dot(m);
}

/// Margin of vertex x of P, along the unit direction w of one of its edges, towards the
/// line of Q through b with unit direction f: (q - x) . w, q the projection of x on the
/// line. Positive: moving from x along the edge brings it closer to the line (the
/// vertex-edge condition that hands over to edge-edge). Equals s |edge| sin^2(angle) for
/// the edge-edge closest-point parameter s measured from x.
inline double edgeMargin(const Vec3& x, const Vec3& w, const Vec3& b, const Vec3& f, const Vec3& centreP,
                         const Vec3& centreQ, MarginGradient* gradient) {
  const Vec3 r = x - b;
  const double rf = r.dot(f), wf = w.dot(f);
  const Vec3 wPerp = w - wf * f;
  if (gradient) {
    const Vec3 rPerp = r - rf * f;
    gradient->forceOnP = -wPerp;
    gradient->torqueOnP = -(x - centreP).cross(wPerp) - w.cross(rPerp);
    gradient->torqueOnQ = (b - centreQ).cross(wPerp) + f.cross(wf * r + rf * w);
  }
  return -r.dot(wPerp);
}

}  // namespace rdem
