// Narrow phase: the elementary contacts between two posed R-shapes (paper, section 2.2).
// Every contact is one of vertex-vertex, vertex-edge, vertex-face or edge-edge; a pair of
// grains holds as many as its geometry gives (crossing hexapod arms, stacked plates).
//
// Rules (a feature pair is reported when its skeleton distance < R_i + R_j + range, and):
//  - vertex-vertex: neither vertex lies over an edge leaving the other one (else the
//    vertex-edge contact is the same contact, seen from the lower-dimensional side);
//  - vertex-edge: the vertex projects strictly inside the edge, not over a face adjacent
//    to the edge (vertex-face covers it), and the edge point is not over a non-parallel
//    edge leaving the vertex (edge-edge, or a vertex farther along, is closer);
//  - vertex-face: the vertex projects strictly inside the convex face (both sides of a
//    face count: plates are two-sided);
//  - edge-edge: the closest points of the two lines are strictly inside both edges, and
//    the edges are not parallel.
// The first three conditions are the first-order conditions of a local minimum of the
// distance on the side where a vertex, an edge and a face meet, so a contact is never
// counted twice there, and a contact hands over continuously (same point, same overlap)
// from one type to the next as grains move. Vertex-face and edge-edge are not filtered
// on their own grain's side: a face lying on a face yields the corners of the overlap
// (vertex-face and edge-edge contacts), and parallel edges yield the vertex-edge contacts
// at both ends of their common stretch — the combinations of elementary contacts the
// paper describes for face-face and line contacts.
//
// Sticks (Shape::sticksOnly: no face, every vertex ends one edge; hexapods, spherocylinders)
// take a short cut with the same result: the distance of two non-parallel segments is
// strictly convex, so at most one of an edge pair's nine sub-element pairs passes the rules,
// the one holding the segments' closest points. Only that one is examined (nearly parallel
// edges, and rounding-level ties, examine all nine), and the contacts are then put in the
// general order.
//
// Blended handovers (contact/handover_blend.hpp, which explains them). On the vertex-edge
// pairs where a third contact can cover the place of a handover (the vertex ends two or more
// edges, or the edge borders a face), the contacts on both sides of each seam stand within a
// band of 0.1 R, weighted so that each appears and vanishes with weight 0; the force loop
// adds the gradient of the weights (contact/contact_weight.hpp). Stick pairs (no face, one
// edge per vertex) keep the exact rules bit for bit. Each contact's `weight` says how much
// of it counts (1 outside bands). With ContactHandover::paper the exact rules alone decide,
// every weight is 1.
#pragma once

#include <cmath>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/feature_pairs.hpp"
#include "contact/handover_blend.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

/// Append every elementary contact between grain i (`a`) and grain j (`b`) with overlap
/// below `range` (range = 0: the touching ones). Returns how many were appended.
/// `handover`: blended (default) or the exact rules alone (contact/handover_blend.hpp).
int findContacts(const PosedShape& a, const PosedShape& b, double range, std::vector<ContactGeometry>& out,
                 ContactHandover handover = ContactHandover::blend);

/// Skipping candidates that cannot touch yet. When a candidate is examined and its
/// features are farther apart than reach by a clearance c, no rule can fire for it until
/// the two grains' skeletons have moved by c between them: the distance between a vertex,
/// an edge or a face of one grain and one of the other is 1-Lipschitz in the displacements
/// of their points, and every skeleton point moves no more than the farthest-moving vertex
/// (contact/feature_pairs.hpp). `travel` is how far grains i and j have moved in all since
/// the list's build (each step's largest vertex displacement, summed); `until[k]` holds
/// travel + c as of candidate k's last examination (0: examine it), and the candidate is
/// skipped while travel stays below it. Skipped candidates would give no contact, so the
/// contacts are the same, bit for bit, with or without skips.
struct CandidateSkips {
  double travel = 0.0;      ///< travel of grain i plus that of grain j since the build
  double* until = nullptr;  ///< one per candidate of [first, last), updated on examination
  double pairUntil = 0.0;   ///< out: the smallest `until` of the pair (skip it all below)
};

/// The same, examining only the candidate feature pairs [first, last) (from
/// findFeaturePairs with a range >= `range`, still valid for the current poses): the
/// contacts come out identical, bit for bit and in the same order, as long as the
/// candidates hold every feature pair within reach. With `skips`, candidates that cannot
/// touch yet are not examined (CandidateSkips), with the same result.
int findContacts(const PosedShape& a, const PosedShape& b, double range, const FeaturePair* first,
                 const FeaturePair* last, std::vector<ContactGeometry>& out, CandidateSkips* skips = nullptr,
                 ContactHandover handover = ContactHandover::blend);

/// True when a grain is a single point swept by its radius (a sphere: one vertex, no
/// edge): its contacts with another such grain need no candidate list.
inline bool isPoint(const Shape& s) { return s.vertices.size() == 1 && s.edges.empty(); }

/// The one possible contact between two point grains (isPoint), vertex-vertex, when its
/// overlap is below `range`: the contact findContacts gives, bit for bit, without the
/// candidates. Returns whether there is one.
bool pointContact(const PosedShape& a, const PosedShape& b, double range, ContactGeometry& out);

/// The same from the raw data of two point grains: their one skeleton point (x), sweeping
/// radius (r) and centre of mass (c, read only when the points coincide), so that a pair
/// loop over many point grains touches nothing else (no shape, no offsets).
/// Inline: the pair loop of a system of spheres calls it for every Verlet pair.
inline bool pointContact(const Vec3& xa, double ra, const Vec3& ca, const Vec3& xb, double rb, const Vec3& cb,
                         double range, ContactGeometry& out) {
  // vertexVertex() without its Voronoi conditions (a point has no edge).
  const double reach = ra + rb + range;
  const Vec3 d = xa - xb;
  const double d2 = d.squaredNorm();
  if (d2 >= reach * reach) return false;
  const double dist = std::sqrt(d2);
  const Vec3 normal = dist > 0.0 ? Vec3(d / dist) : centreNormal(ca, cb);
  out = contactFrom(ContactType::VertexVertex, 0, 0, xb, normal, dist, ra, rb);
  return true;
}

}  // namespace rdem
