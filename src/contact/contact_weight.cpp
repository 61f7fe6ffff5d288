#include "contact/contact_weight.hpp"

#include <algorithm>
#include <cmath>

#include "contact/handover_blend.hpp"
#include "geometry/closest_points.hpp"

namespace rdem {
namespace {

/// w = product of the factors phi(M), and its gradient by the product rule.
class WeightProduct {
 public:
  explicit WeightProduct(ContactWeight* gradient) : out_(gradient) {
    if (out_) *out_ = ContactWeight{};
  }
  /// Multiply by phi, whose slope along the margin is dphi (per unit length); g is the
  /// margin's gradient with P = grain i when pIsI.
  void multiply(double phi, double dphi, const MarginGradient& g, bool pIsI) {
    if (out_) {
      const double scale = weight_ * dphi;
      const Vec3 forceOnI = pIsI ? g.forceOnP : Vec3(-g.forceOnP);
      const Vec3& torqueOnI = pIsI ? g.torqueOnP : g.torqueOnQ;
      const Vec3& torqueOnJ = pIsI ? g.torqueOnQ : g.torqueOnP;
      out_->forceOnI = phi * out_->forceOnI + scale * forceOnI;
      out_->torqueOnI = phi * out_->torqueOnI + scale * torqueOnI;
      out_->torqueOnJ = phi * out_->torqueOnJ + scale * torqueOnJ;
    }
    weight_ *= phi;
  }
  /// Where the margin functions write their gradient: null when none is wanted.
  MarginGradient* gradient() { return out_ ? &margin_ : nullptr; }
  const MarginGradient& margin() const { return margin_; }
  double finish() {
    if (out_) out_->weight = weight_;
    return weight_;
  }
  /// The contact lies beyond its band: no contact.
  double none() {
    weight_ = 0.0;
    if (out_) *out_ = ContactWeight{0.0};
    return 0.0;
  }

 private:
  ContactWeight* out_;
  MarginGradient margin_;
  double weight_ = 1.0;
};

/// The factor 1 - h(M / width) of a condition the contact is kept beyond (vertex-edge).
void fallingFactor(WeightProduct& w, double margin, double width, bool pIsI) {
  const double x = margin / width;
  w.multiply(1.0 - smoothStep(x), -smoothStepSlope(x) / width, w.margin(), pIsI);
}

/// The factor h(M / width) of a contact rising from a seam (vertex-face, edge-edge).
void risingFactor(WeightProduct& w, double margin, double width, bool pIsI) {
  const double x = margin / width;
  w.multiply(smoothStep(x), smoothStepSlope(x) / width, w.margin(), pIsI);
}

}  // namespace

double handoverBlendWidth(double ra, double rb) { return kHandoverBlendFraction * std::min(ra, rb); }

double vertexEdgeWeight(const PosedShape& P, int v, const PosedShape& Q, int e, double width, bool pIsI,
                        ContactWeight* gradient) {
  WeightProduct w(gradient);
  const Vec3& x = P.vertices[v];
  const Vec3& q0 = Q.vertices[Q.shape->edges[e][0]];
  const Vec3 u = Q.vertices[Q.shape->edges[e][1]] - q0;
  const double uu = u.squaredNorm();
  const Vec3 onEdge = q0 + u * ((x - q0).dot(u) / uu);
  // Most candidates lie beyond the band of a condition (a vertex well over the face): tell
  // those first, from margins times a length, without a square root.
  const double width2 = width * width;
  for (const EdgeFace& ef : Q.shape->edgeFaces[e]) {
    const double scaled = (x - q0).dot(ef.inwardSign * Q.faceNormals[ef.face].cross(u));  // margin * |u|
    if (scaled > 0.0 && scaled * scaled >= width2 * uu) return w.none();
  }
  for (int pe : P.shape->vertexEdges[v]) {
    const Vec3 along = otherEnd(P, pe, v) - x;
    const double scaled = (onEdge - x).dot(along);  // margin * |along|
    if (scaled > 0.0 && scaled * scaled >= width2 * along.squaredNorm() &&
        along.cross(u).squaredNorm() > kParallelSine * kParallelSine * along.squaredNorm() * uu)
      return w.none();
  }
  const Vec3 unit = u / std::sqrt(uu);
  // Rising from the two ends of the edge, where vertex-vertex (kept beyond) takes over.
  const double fromStart = planeMargin(x, q0, unit, P.center, Q.center, w.gradient());
  if (fromStart < width) risingFactor(w, fromStart, width, pIsI);
  const Vec3& q1 = Q.vertices[Q.shape->edges[e][1]];
  const double fromEnd = planeMargin(x, q1, -unit, P.center, Q.center, w.gradient());
  if (fromEnd < width) risingFactor(w, fromEnd, width, pIsI);
  for (const EdgeFace& ef : Q.shape->edgeFaces[e]) {
    const Vec3 into = ef.inwardSign * Q.faceNormals[ef.face].cross(unit);
    const double margin = planeMargin(x, q0, into, P.center, Q.center, w.gradient());
    if (margin >= width) return w.none();
    if (margin > 0.0) fallingFactor(w, margin, width, pIsI);
  }
  for (int pe : P.shape->vertexEdges[v]) {
    const Vec3 along = otherEnd(P, pe, v) - x;
    if ((onEdge - x).dot(along) <= 0.0) continue;
    if (along.cross(u).squaredNorm() <= kParallelSine * kParallelSine * along.squaredNorm() * uu) continue;
    const double margin = edgeMargin(x, along.normalized(), q0, unit, P.center, Q.center, w.gradient());
    if (margin >= width) return w.none();
    if (margin > 0.0) fallingFactor(w, margin, width, pIsI);
  }
  return w.finish();
}

double vertexVertexWeight(const PosedShape& a, int va, const PosedShape& b, int vb, double width,
                          ContactWeight* gradient) {
  WeightProduct w(gradient);
  // Vertex x of P over the edges of Q leaving y (vertex-edge takes over there): false when
  // the contact is beyond a band, or beyond an exact (unblended) condition.
  auto keptOverEdgesOf = [&](const PosedShape& P, int vx, const PosedShape& Q, int vy, bool pIsI) {
    const Vec3& x = P.vertices[vx];
    const Vec3& y = Q.vertices[vy];
    for (int e : Q.shape->vertexEdges[vy]) {
      const Vec3 along = (otherEnd(Q, e, vy) - y).normalized();
      if ((x - y).dot(along) <= 0.0) continue;
      if (!blendedVertexEdge(*P.shape, vx, *Q.shape, e)) return false;
      const double margin = planeMargin(x, y, along, P.center, Q.center, w.gradient());
      if (margin >= width) return false;
      fallingFactor(w, margin, width, pIsI);
    }
    return true;
  };
  if (!keptOverEdgesOf(a, va, b, vb, true) || !keptOverEdgesOf(b, vb, a, va, false)) return w.none();
  return w.finish();
}

double vertexFaceWeight(const PosedShape& P, int v, const PosedShape& Q, int f, double width, bool pIsI,
                        ContactWeight* gradient) {
  WeightProduct w(gradient);
  const Vec3& x = P.vertices[v];
  const std::vector<int>& loop = Q.shape->faces[f].loop;
  const Vec3& n = Q.faceNormals[f];
  const int count = static_cast<int>(loop.size());
  for (int k = 0; k < count; ++k) {
    const Vec3& from = Q.vertices[loop[k]];
    const Vec3& to = Q.vertices[loop[k + 1 == count ? 0 : k + 1]];
    const Vec3 edge = to - from;
    // depth * |edge|, positive inside (the loop runs counter-clockwise around n): most
    // vertices lie deeper than the band, which this tells without a square root.
    const double scaledDepth = edge.cross(x - from).dot(n);
    if (scaledDepth > 0.0 && scaledDepth * scaledDepth >= width * width * edge.squaredNorm()) continue;
    const Vec3 into = n.cross(edge.normalized());
    const double depth = planeMargin(x, from, into, P.center, Q.center, w.gradient());
    if (depth < width) risingFactor(w, depth, width, pIsI);
  }
  return w.finish();
}

double edgeEdgeWeight(const PosedShape& a, int ea, const PosedShape& b, int eb, double s, double t, double sine2,
                      double width, ContactWeight* gradient) {
  WeightProduct w(gradient);
  const auto& edgeA = a.shape->edges[ea];
  const auto& edgeB = b.shape->edges[eb];
  const Vec3 &p0 = a.vertices[edgeA[0]], &p1 = a.vertices[edgeA[1]];
  const Vec3 &q0 = b.vertices[edgeB[0]], &q1 = b.vertices[edgeB[1]];
  const double lengthA2 = (p1 - p0).squaredNorm(), lengthB2 = (q1 - q0).squaredNorm();
  // The margin at an end vertex is the distance from it to the closest point, times sine2
  // (handover_blend.hpp, edgeMargin); the gradient comes from edgeMargin itself. Most
  // closest points lie farther than the band from every end, which the squared margins
  // tell without a square root.
  auto end = [&](const PosedShape& P, int vertex, const Vec3& x, const Vec3& to, double length2, const PosedShape& Q,
                 int edge, const Vec3& linePoint, const Vec3& lineEnd, double fromX, bool pIsI) {
    const double scaled = fromX * sine2;  // margin / |edge|
    if (scaled * scaled * length2 >= width * width || !blendedVertexEdge(*P.shape, vertex, *Q.shape, edge)) return;
    const double length = std::sqrt(length2);
    if (w.gradient())
      edgeMargin(x, (to - x) / length, linePoint, (lineEnd - linePoint).normalized(), P.center, Q.center, w.gradient());
    risingFactor(w, scaled * length, width, pIsI);
  };
  end(a, edgeA[0], p0, p1, lengthA2, b, eb, q0, q1, s, true);
  end(a, edgeA[1], p1, p0, lengthA2, b, eb, q0, q1, 1.0 - s, true);
  end(b, edgeB[0], q0, q1, lengthB2, a, ea, p0, p1, t, false);
  end(b, edgeB[1], q1, q0, lengthB2, a, ea, p0, p1, 1.0 - t, false);
  return w.finish();
}

ContactWeight contactWeight(const PosedShape& a, const PosedShape& b, const ContactGeometry& c) {
  ContactWeight out;
  const double width = handoverBlendWidth(a.shape->radius, b.shape->radius);
  switch (c.type) {
    case ContactType::VertexEdge:
      if (blendedVertexEdge(*a.shape, c.featureI, *b.shape, c.featureJ))
        vertexEdgeWeight(a, c.featureI, b, c.featureJ, width, true, &out);
      break;
    case ContactType::EdgeVertex:
      if (blendedVertexEdge(*b.shape, c.featureJ, *a.shape, c.featureI))
        vertexEdgeWeight(b, c.featureJ, a, c.featureI, width, false, &out);
      break;
    case ContactType::VertexVertex:
      vertexVertexWeight(a, c.featureI, b, c.featureJ, width, &out);
      break;
    case ContactType::VertexFace:
      vertexFaceWeight(a, c.featureI, b, c.featureJ, width, true, &out);
      break;
    case ContactType::FaceVertex:
      vertexFaceWeight(b, c.featureJ, a, c.featureI, width, false, &out);
      break;
    case ContactType::EdgeEdge: {
      const auto& edgeA = a.shape->edges[c.featureI];
      const auto& edgeB = b.shape->edges[c.featureJ];
      const Vec3 &p0 = a.vertices[edgeA[0]], &q0 = b.vertices[edgeB[0]];
      const Vec3 u = a.vertices[edgeA[1]] - p0, v = b.vertices[edgeB[1]] - q0;
      double s = 0.0, t = 0.0;
      if (!closestLineParameters(p0, u, q0, v, s, t)) break;
      const double sine2 = u.cross(v).squaredNorm() / (u.squaredNorm() * v.squaredNorm());
      edgeEdgeWeight(a, c.featureI, b, c.featureJ, s, t, sine2, width, &out);
      break;
    }
    case ContactType::VertexBoundary:
      break;
  }
  return out;
}

}  // namespace rdem
