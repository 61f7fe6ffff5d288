// The blend weights of elementary contacts (contact/handover_blend.hpp) and their gradients
// with respect to the two grains' rigid motions. The narrow phase calls the weight
// functions to decide and weigh its contacts; the force loop calls contactWeight() for the
// few contacts whose weight is below 1, to add -E(delta) grad(weight) to their wrench.
// Orientation as everywhere in contact/: grain i is `a`, grain j is `b`.
#pragma once

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

/// A weight and its gradient: dw = forceOnI . dx_i + torqueOnI . w_i - forceOnI . dx_j +
/// torqueOnJ . w_j (translations dx, small rotations w about the centres).
struct ContactWeight {
  double weight = 1.0;
  Vec3 forceOnI = Vec3::Zero(), torqueOnI = Vec3::Zero(), torqueOnJ = Vec3::Zero();
};

/// Band width of the blends between grains of sweeping radii ra and rb.
double handoverBlendWidth(double ra, double rb);

/// Whether the handovers of vertex v of P with edge e of Q are blended: a third contact can
/// cover that place (v ends two or more edges, or e borders a face).
inline bool blendedVertexEdge(const Shape& P, int v, const Shape& Q, int e) {
  return P.vertexEdges[v].size() >= 2 || !Q.edgeFaces[e].empty();
}

// The weights of the rules, on blended pairs (0: the contact is beyond its band, none).
// `pIsI`: P is grain i. With `gradient` non-null, the gradient is accumulated into it.

/// Vertex v of P on edge e of Q (t = the projection parameter, strictly inside (0, 1)).
double vertexEdgeWeight(const PosedShape& P, int v, const PosedShape& Q, int e, double width, bool pIsI,
                        ContactWeight* gradient);
/// Vertex va of i against vertex vb of j: kept beyond each blended condition (the other
/// vertex over an edge leaving this one), rejected by the others as the exact rules do.
double vertexVertexWeight(const PosedShape& a, int va, const PosedShape& b, int vb, double width,
                          ContactWeight* gradient);
/// Vertex v of P over face f of Q (its projection strictly inside the face).
double vertexFaceWeight(const PosedShape& P, int v, const PosedShape& Q, int f, double width, bool pIsI,
                        ContactWeight* gradient);
/// Edge ea of i against edge eb of j, closest points at parameters s, t in (0, 1) of lines
/// p0 + s u, q0 + t v; sine2 = |u x v|^2 / (|u|^2 |v|^2).
double edgeEdgeWeight(const PosedShape& a, int ea, const PosedShape& b, int eb, double s, double t, double sine2,
                      double width, ContactWeight* gradient);

/// The weight of contact c between grains a (i) and b (j) at their current poses, with its
/// gradient: what the narrow phase gave it, recomputed in double precision.
ContactWeight contactWeight(const PosedShape& a, const PosedShape& b, const ContactGeometry& c);

}  // namespace rdem
