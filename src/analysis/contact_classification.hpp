// Contacts counted as the paper's eq. 8 counts them (section 4.2): between two grains, a
// face–face contact is one *triple* contact (3 constraints), a face–edge contact one
// *double*, every other contact *simple*; Zc = 2 (N_s + 2 N_d + 3 N_t) / N_p.
// The narrow phase only yields elementary contacts (vertex–vertex, vertex–edge,
// vertex–face, edge–edge; contact/narrow_phase.hpp): a face lying on a face gives the corners
// of their overlap, an edge lying on a face gives two. classifyPair() finds the flat
// contact regions of one pair geometrically and folds the elementary contacts in them.
//
// Definitions (R_i, R_j the sweeping radii; gap bound G = R_i + R_j + gapFraction ·
// min(R_i, R_j); n, from j to i: the normal of the deepest of the given elementary contacts
// that belong to the candidate region, see below — a candidate with none touches nowhere
// and is no region. For convex grains every contact of the pair belongs to it, so n is the
// pair's contact normal; for non-convex ones each region is judged along its own contacts):
//  - a face is two-sided (either unit normal may be used) unless its shape is `solid`, in
//    which case only the outward normal may; a face *faces the other grain* when one of its
//    admissible normals is within `angle` of the direction towards that grain along n
//    (-n for a face of i, +n for a face of j);
//  - face–face region: a face of i and a face of j that both face the other grain, whose
//    facing normals are antiparallel within `angle`, whose projections on the common plane
//    (normal: the bisector of the two facing normals) overlap with positive area
//    (Sutherland & Hodgman 1974 clipping of convex polygons), and whose skeleton
//    separation along that normal stays within G over the overlap polygon (checked at its
//    corners: the separation of two planes is linear, so its maximum is at a corner);
//  - face–edge region: an edge of one grain parallel to a face of the other (that faces
//    it) within `angle`, whose projection onto the face's plane overlaps the face polygon
//    on a segment of positive length (Cyrus & Beck 1978 clipping), with the distance of
//    the edge to the face's plane within G at both ends of that segment;
//  - an elementary contact belongs to a region when its feature on each grain lies in the
//    closure of the region's feature on that grain (the face with its boundary edges and
//    vertices; the edge with its two vertices).
// Counting: regions whose features share a skeleton vertex on grain i and on grain j are
// one contact patch (the edges of a face lying on a face, a face spanning coplanar faces of
// an OBJ mesh); each elementary contact is absorbed by the first region it belongs to. A
// patch that absorbs a contact is one triple if it holds a face–face region, else one
// double. For convex grains the contact region is connected, so a pair has at most one
// patch. Every elementary contact outside all patches is one simple contact: hexapods and
// spheres (no faces) have only simple contacts, and so does a line contact between
// parallel edges, which the paper lists as edge–edge.
// Regions thinner than 1e-9 of the grains' size are rounding artefacts of a shared vertex or
// edge, not contact regions; near that limit the weighted count hardly depends on the
// choice (the 3 corners of a sliver of face overlap count 3 simple, or one triple = 3).
// Known limitation: two edges of a grain meeting at a vertex, both lying flat on a face
// of the other grain while the two faces fail the gap test over their whole overlap, make
// one double (they span a plane: three constraints).
//
// Default tolerances (the compaction runs at k_n / (p d) ~ 1e3: overlaps ~ 1e-3 d = 2e-3 R):
//  - gapFraction = 0.02: ten times the typical overlap and about twice the largest ones
//    (forces, hence overlaps, reach a few times their mean), so a loaded face contact whose
//    load is uneven across the face (one corner pressed, the opposite one just lifted)
//    stays a triple, while a gap of a few percent of R, a real tilt, does not. A face of
//    length L may thus tilt by gapFraction · R / L (2.5e-3 rad for a plate with L = 8 R).
//  - angle = 0.02 rad (= gapFraction): a tilt θ lifts the far end of a region of length l by
//    θ l, so for regions longer than R the gap test is the stricter one and decides, while
//    regions shorter than R, over which the gap test cannot see a tilt, are held to the
//    tilt that would lift a region of length R by gapFraction · R.
#pragma once

#include "contact/contact_store.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

struct ClassificationTolerances {
  double angle = 0.02;        ///< radians: faces antiparallel, an edge parallel to a face, a face along n
  double gapFraction = 0.02;  ///< skeleton gap over a region <= R_i + R_j + gapFraction · min(R_i, R_j)
};

/// Eq. 8 counts of one pair of grains.
struct PairClassification {
  int simple = 0;   ///< N_s
  int doubles = 0;  ///< N_d: face–edge contacts
  int triples = 0;  ///< N_t: face–face contacts
  int weighted() const { return simple + 2 * doubles + 3 * triples; }
};

/// Classify the elementary contacts [first, first + count) of one pair of grains (all
/// with the same i, j; normals from j to i), posed as `a` (grain i) and `b` (grain j).
/// count = 0 gives all zeros.
PairClassification classifyPair(const PosedShape& a, const PosedShape& b, const Contact* first, int count,
                                const ClassificationTolerances& tol = {});

}  // namespace rdem
