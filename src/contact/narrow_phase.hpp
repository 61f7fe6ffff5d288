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
// Known limitation: the decomposition is not continuous everywhere. When a vertex lies
// over a face and an edge leaving that vertex comes to cross the face's boundary edge,
// the edge-edge contact between them appears with the overlap the vertex already has
// (its would-be predecessor, the vertex-edge contact, is suppressed by the face). Such
// events occur when grains with faces slide over each other's face boundaries; they
// break energy conservation by about k delta^2 / 2 each (measured: 1 % over 10 time
// units for a gas of 30 elastic rounded cubes). Resting contacts are not affected.
// In a dense packing of frictionless plates the events never stop: nothing damps plates
// sliding or turning over each other's faces, and the jumps feed that motion. Made elastic
// (e_n = 1, no membrane damping), the 8 385-pentagon packing (alpha = 2) gains 0.42 in
// E_kin + E_el + pV over 2 000 steps, 0.35 with half the time step (so it is not the time
// integration), while the same check on 8 385 hexapods, which have no faces, stays within
// 6e-4 (`tools/energy_drift.py STATE`; experiments/figure4/README.md). Weighting the
// corners of a face-face overlap by their exterior angle (continuous for exactly parallel
// faces) was tried and made it worse: faces tilted by a few degrees pass through
// vertex-face, vertex-edge, one edge-edge, then two edge-edge contacts over a displacement
// much larger than the overlap (BENCHMARKS.md, "Tried and not kept").
#pragma once

#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/feature_pairs.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

/// Append every elementary contact between grain i (`a`) and grain j (`b`) with overlap
/// below `range` (range = 0: the touching ones). Returns how many were appended.
int findContacts(const PosedShape& a, const PosedShape& b, double range, std::vector<ContactGeometry>& out);

/// The same, examining only the candidate feature pairs [first, last) (from
/// findFeaturePairs with a range >= `range`, still valid for the current poses): the
/// contacts come out identical, bit for bit and in the same order, as long as the
/// candidates hold every feature pair within reach.
int findContacts(const PosedShape& a, const PosedShape& b, double range, const FeaturePair* first,
                 const FeaturePair* last, std::vector<ContactGeometry>& out);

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
bool pointContact(const Vec3& xa, double ra, const Vec3& ca, const Vec3& xb, double rb, const Vec3& cb, double range,
                  ContactGeometry& out);

}  // namespace rdem
