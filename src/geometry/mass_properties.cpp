// Mass properties by nested adaptive quadrature of exact per-line moments.
//
// For every line (x, y, ·) parallel to z, ShapeColumns (geometry/shape_columns.hpp) gives
// exactly ∫dz, ∫z dz, ∫z² dz over the R-shape and the line's structure (which primitive
// pieces bound the union). SliceIntegrator (geometry/slice_integrator.hpp) integrates them
// over y, cutting y where the structure changes so that each piece is analytic; here they
// are integrated over x, both by globally adaptive Gauss-Kronrod quadrature (QUADPACK's
// QAG, geometry/adaptive_quadrature.hpp). The outer integral starts from the x where the
// section by the plane x changes structure (ShapeColumns::xBreakpoints: complete for a
// convex R-shape, whose outer error estimate may then assume analyticity; a non-convex one
// also folds where its primitives intersect, left to the conservative estimate |K - G|).
//
// Error control, relative to the result. A pilot pass (one panel per segment, no
// refinement) estimates volume, centre and inertia; the shape is moved to that centre
// (moments about a far origin lose digits), and these tolerances bound each principal
// moment's relative error by tol:
//   volume error          <= tol/4 · V
//   first moments         <= tol/4 · V · sqrt(I_min)       (centre of mass to tol/4 · gyration radius)
//   second moment x_i x_i <= tol/6 · V · min(J_jj, J_kk)   (J: inertia per mass, J_jj = C_ii + C_kk)
//   second moment x_i x_j <= tol/6 · V · sqrt(J_ii J_jj)
// with every J_ii replaced by I_min (the smallest principal moment) in a frame oblique to
// the principal axes. The inner integrals get a tenth of that budget; their estimated
// errors are propagated and counted against it. Estimates, not bounds: the worst error
// seen at tol = 1e-9 was 1.1e-9 (a rotated, non-convex hexapod), usually it is < 1e-11.
// The first panels of the outer integral are computed by OpenMP threads; the result does
// not depend on their number.
#include "geometry/mass_properties.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "geometry/adaptive_quadrature.hpp"
#include "geometry/shape_columns.hpp"
#include "geometry/slice_integrator.hpp"

namespace rdem {
namespace {

using quadrature::ErrorEstimate;
using quadrature::Quadrature;
using quadrature::Segment;
using quadrature::Values;

constexpr const auto& kOuterRule = quadrature::kGaussKronrod15;
constexpr int kMaxOuterPanels = 2000;
constexpr int kMaxPilotTurns = 4;         // turns of a faceless skeleton towards its principal axes
constexpr double kObliqueInertia = 1e-6;  // |J_ij| / sqrt(J_ii J_jj) beyond which the frame is not principal

// Outer integrand components: volume, ∫x, ∫x², ∫y, ∫xy, ∫y², ∫z, ∫xz, ∫yz, ∫z².
enum Moment { kVolume, kX, kXX, kY, kXY, kYY, kZ, kXZ, kYZ, kZZ };
using Moments = Values<10>;

Moments momentsAt(const ColumnValues& g, double x) {
  return {g[0], x * g[0], x * x * g[0], g[1], x * g[1], g[2], g[3], x * g[3], g[4], g[5]};
}

/// Volume, centre of mass and inertia per unit mass about it, from moments about the origin.
struct CentralInertia {
  double volume;
  Vec3 centre;
  Mat3 inertiaPerMass;
};

CentralInertia centralInertia(const Moments& m) {
  CentralInertia c;
  c.volume = m[kVolume];
  c.centre = Vec3(m[kX], m[kY], m[kZ]) / c.volume;
  Mat3 second;
  second << m[kXX], m[kXY], m[kXZ], m[kXY], m[kYY], m[kYZ], m[kXZ], m[kYZ], m[kZZ];
  const Mat3 covariance = second / c.volume - c.centre * c.centre.transpose();
  c.inertiaPerMass = covariance.trace() * Mat3::Identity() - covariance;
  return c;
}

/// max |J_ij| / sqrt(J_ii J_jj) over i != j: 0 in the principal frame.
double obliquity(const Mat3& J) {
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) worst = std::max(worst, std::abs(J(i, j)) / std::sqrt(J(i, i) * J(j, j)));
  return worst;
}

/// The moments' absolute tolerances (see the file comment). Floors (a ball of radius R is
/// always inside; no R-shape has a moment per mass below 0.05 R²) keep them positive on
/// crude estimates.
Moments momentTolerances(const Moments& m, double tol, double radius) {
  const double ballVolume = 4.0 / 3.0 * kPi * radius * radius * radius;
  const double floor = 0.05 * radius * radius;
  double volume = ballVolume, smallest = floor;
  Mat3 J = floor * Mat3::Identity();
  if (m[kVolume] > ballVolume) {
    const CentralInertia c = centralInertia(m);
    volume = c.volume;
    J = c.inertiaPerMass;
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(J, Eigen::EigenvaluesOnly);
    smallest = std::max(floor, eigen.eigenvalues()(0));
  }
  // In a frame oblique to the principal axes any second moment feeds the smallest moment.
  const Vec3 d =
      obliquity(J) > kObliqueInertia ? Vec3(Vec3::Constant(smallest)) : Vec3(J.diagonal().cwiseMax(smallest));
  const double first = 0.25 * tol * volume * std::sqrt(smallest), second = tol * volume / 6.0;
  return {0.25 * tol * volume,
          first,
          second * std::min(d.y(), d.z()),
          first,
          second * std::sqrt(d.x() * d.y()),
          second * std::min(d.x(), d.z()),
          first,
          second * std::sqrt(d.x() * d.z()),
          second * std::sqrt(d.y() * d.z()),
          second * std::min(d.x(), d.y())};
}

/// x ↦ the inner integrals turned into the 10 moments, with their propagated error.
/// Thread-safe: each OpenMP thread uses its own SliceIntegrator.
class OuterIntegrand {
 public:
  OuterIntegrand(const ShapeColumns& columns, bool adaptive, const ColumnValues& innerTolerance)
      : adaptive_(adaptive),
        innerTolerance_(innerTolerance),
        slices_(std::max(1, omp_get_max_threads()), SliceIntegrator(columns)) {}

  void operator()(double x, Moments& value, Moments& propagated) {
    const int thread = std::min(omp_get_thread_num(), static_cast<int>(slices_.size()) - 1);
    const Quadrature<6> inner = slices_[thread].integrate(x, adaptive_, innerTolerance_);
    if (adaptive_ && !inner.converged) ++unconvergedInner_;
    ColumnValues error;
    for (int j = 0; j < 6; ++j) error[j] = inner.error[j] + inner.propagated[j];
    value = momentsAt(inner.value, x);
    propagated = momentsAt(error, std::abs(x));
  }

  int unconvergedInner() const { return unconvergedInner_; }

 private:
  bool adaptive_;
  ColumnValues innerTolerance_;
  std::vector<SliceIntegrator> slices_;
  std::atomic<int> unconvergedInner_{0};
};

std::vector<Segment> outerSegments(const ShapeColumns& columns) {
  const std::vector<double> x = columns.xBreakpoints();
  std::vector<Segment> segments;
  for (size_t k = 0; k + 1 < x.size(); ++k) segments.push_back({x[k], x[k + 1]});
  return segments;
}

/// The inner integrals' tolerances: a tenth of the outer budget spread over the x-range,
/// through the factors x, x² that turn them into moments.
ColumnValues innerTolerances(const Moments& t, const std::vector<Segment>& segments) {
  const double xMin = segments.front().from, xMax = segments.back().to;
  const double reach = std::max(std::abs(xMin), std::abs(xMax));
  const double share = 0.1 / (xMax - xMin);
  return {share * std::min({t[kVolume], t[kX] / reach, t[kXX] / (reach * reach)}),
          share * std::min(t[kY], t[kXY] / reach),
          share * t[kYY],
          share * std::min(t[kZ], t[kXZ] / reach),
          share * t[kYZ],
          share * t[kZZ]};
}

/// Moments about the origin of the given frame: the pilot pass.
Moments pilotMoments(const Shape& shape) {
  const ShapeColumns columns(shape);
  OuterIntegrand integrand(columns, false, {});
  const auto none = [](const Moments&) { return Moments{}; };
  return quadrature::integrateAdaptively<10>(kOuterRule, outerSegments(columns), integrand, none, 0,
                                             ErrorEstimate::kRaw, true)
      .value;
}

/// The skeleton split into pieces whose R-shapes lie in disjoint boxes: vertex ids per
/// piece, ascending, pieces in the order of their first vertex. Vertices joined by an edge
/// or a face are in one piece, and so are two pieces whose bounding boxes (skeleton ± R)
/// meet; the R-shapes of different pieces are therefore disjoint and their moments add.
/// (Integrated as one, far-apart pieces cost minutes: the inner tolerance is spread over
/// the empty x-range between them.)
std::vector<std::vector<int>> disjointPieces(const Shape& shape) {
  const int n = shape.vertexCount();
  std::vector<int> parent(n);
  for (int v = 0; v < n; ++v) parent[v] = v;
  const auto root = [&parent](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const auto join = [&](int a, int b) { parent[root(a)] = root(b); };
  for (const auto& e : shape.edges) join(e[0], e[1]);
  for (const Face& f : shape.faces)
    for (int v : f.loop) join(v, f.loop[0]);
  const Vec3 inflate = Vec3::Constant(shape.radius);
  for (bool merged = true; merged;) {
    merged = false;
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<Vec3> lower(n, Vec3::Constant(inf)), upper(n, Vec3::Constant(-inf));
    for (int v = 0; v < n; ++v) {
      lower[root(v)] = lower[root(v)].cwiseMin(shape.vertices[v] - inflate);
      upper[root(v)] = upper[root(v)].cwiseMax(shape.vertices[v] + inflate);
    }
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        if (root(a) != a || root(b) != b) continue;
        if ((lower[a].array() <= upper[b].array()).all() && (lower[b].array() <= upper[a].array()).all()) {
          join(b, a);
          merged = true;
        }
      }
  }
  std::vector<int> pieceOfRoot(n, -1);
  std::vector<std::vector<int>> pieces;
  for (int v = 0; v < n; ++v) {
    int& piece = pieceOfRoot[root(v)];
    if (piece < 0) {
      piece = static_cast<int>(pieces.size());
      pieces.emplace_back();
    }
    pieces[piece].push_back(v);
  }
  return pieces;
}

/// The sub-shape of one piece (its vertices renumbered in order).
Shape pieceShape(const Shape& shape, const std::vector<int>& vertexIds) {
  std::vector<int> newId(shape.vertexCount(), -1);
  std::vector<Vec3> vertices;
  for (int v : vertexIds) {
    newId[v] = static_cast<int>(vertices.size());
    vertices.push_back(shape.vertices[v]);
  }
  std::vector<std::array<int, 2>> edges;
  for (const auto& e : shape.edges)
    if (newId[e[0]] >= 0) edges.push_back({newId[e[0]], newId[e[1]]});
  std::vector<std::vector<int>> loops;
  for (const Face& f : shape.faces)
    if (newId[f.loop[0]] >= 0) {
      std::vector<int> loop;
      for (int v : f.loop) loop.push_back(newId[v]);
      loops.push_back(std::move(loop));
    }
  return Shape::build(shape.name, shape.radius, std::move(vertices), std::move(edges), std::move(loops), !shape.solid);
}

/// Volume, centre and inertia per mass of disjoint bodies together (parallel-axis theorem).
MassProperties combined(const std::vector<MassProperties>& parts) {
  MassProperties all;
  for (const MassProperties& p : parts) {
    all.volume += p.volume;
    all.centerOfMass += p.volume * p.centerOfMass;
  }
  all.centerOfMass /= all.volume;
  for (const MassProperties& p : parts) {
    const Vec3 r = p.centerOfMass - all.centerOfMass;
    all.inertiaPerMass +=
        p.volume / all.volume * (p.inertiaPerMass + r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  }
  return all;
}

/// The cost of the integration grows as about E^2.3 with the skeleton's edges E (a flat
/// 100-gon 0.2 s, a 250-gon 1.4 s, a 500-gon 7 s; prisms alike per edge) and sharply with the
/// reach of the skeleton in radii R (the smallest moment, of order R^2, is resolved to the
/// tolerance beside moments of order reach^2: a hexapod of reach 300 R takes 0.01 s, 500 R
/// 5 s, 700 R 12 s). Beyond kMaxMassEdges and kMaxReachOverRadius the shape is refused with
/// that reason instead of computed for minutes.
void refuseCostlyShape(const Shape& shape) {
  if (shape.edgeCount() > kMaxMassEdges)
    throw ShapeError("shape '" + shape.name + "': " + std::to_string(shape.edgeCount()) + " edges, more than " +
                         std::to_string(kMaxMassEdges) +
                         ": the mass properties' cost grows as about edges^2.3 (7 s "
                         "at 500 edges); merge coplanar faces or simplify the mesh",
                     "edges");
  if (shape.vertexCount() > kMaxMassVertices)
    throw ShapeError("shape '" + shape.name + "': " + std::to_string(shape.vertexCount()) + " vertices, more than " +
                         std::to_string(kMaxMassVertices) + ": the mass properties' cost grows with every primitive",
                     "vertices");
  double reach = 0.0;
  Vec3 centre = Vec3::Zero();
  for (const Vec3& v : shape.vertices) centre += v / static_cast<double>(shape.vertices.size());
  for (const Vec3& v : shape.vertices) reach = std::max(reach, (v - centre).norm());
  if (reach > kMaxReachOverRadius * shape.radius) {
    std::ostringstream msg;
    msg << "shape '" << shape.name << "': its skeleton reaches " << reach / shape.radius
        << " radii R from its centre, more than " << kMaxReachOverRadius
        << ": the mass properties resolve moments of order R^2 beside ones of order reach^2, at a cost that grows "
           "sharply with the ratio (5 s at 500); give a larger radius or a shorter skeleton";
    throw ShapeError(msg.str(), "radius");
  }
}

/// The mass properties of one piece (disjointPieces), principal axes left unset.
MassProperties pieceMassProperties(const Shape& shape, double relativeTolerance) {
  const double R = shape.radius;

  // Pilot pass about the skeleton's bounding-box centre (moments about a far origin would
  // lose digits to cancellation).
  Vec3 lower = shape.vertices[0], upper = shape.vertices[0];
  for (const Vec3& v : shape.vertices) {
    lower = lower.cwiseMin(v);
    upper = upper.cwiseMax(v);
  }
  Vec3 origin = 0.5 * (lower + upper);
  Shape work = shape;
  work.transform(origin, Mat3::Identity());
  Moments pilot = pilotMoments(work);

  // Main pass about the pilot centre of mass. A skeleton without faces oblique to the axes
  // is turned to the pilot's principal axes: in an oblique frame every second moment must be
  // resolved to the smallest one's tolerance (30 s for a capsule 80 R long, 0.01 s turned).
  // A shape with faces keeps the given orientation: turned, faces parallel to the lines
  // would be left oblique by the pilot's error, the costliest case.
  Mat3 rotation = Mat3::Identity();  // the main pass's frame: x -> rotation (x - origin)
  if (pilot[kVolume] > 0.0) {
    const CentralInertia c = centralInertia(pilot);
    origin += c.centre;
    work = shape;
    work.transform(origin, rotation);
    const Vec3 shift = c.centre;  // moments about the new origin, for the tolerances
    pilot[kXX] -= c.volume * shift.x() * shift.x();
    pilot[kYY] -= c.volume * shift.y() * shift.y();
    pilot[kZZ] -= c.volume * shift.z() * shift.z();
    pilot[kXY] -= c.volume * shift.x() * shift.y();
    pilot[kXZ] -= c.volume * shift.x() * shift.z();
    pilot[kYZ] -= c.volume * shift.y() * shift.z();
    pilot[kX] = pilot[kY] = pilot[kZ] = 0.0;
  }
  // Each turn's pilot is more accurate than the last (the capsules come closer to the
  // axes, where they are integrated exactly), so two or three turns make the frame principal.
  for (int turn = 0; turn < kMaxPilotTurns && shape.faces.empty() && pilot[kVolume] > 0.0; ++turn) {
    const CentralInertia c = centralInertia(pilot);
    if (!(obliquity(c.inertiaPerMass) > kObliqueInertia)) break;
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(0.5 * (c.inertiaPerMass + c.inertiaPerMass.transpose()));
    origin += rotation.transpose() * c.centre;
    rotation = eigen.eigenvectors().transpose() * rotation;
    work = shape;
    work.transform(origin, rotation);
    pilot = pilotMoments(work);
  }
  const ShapeColumns columns(work);
  const std::vector<Segment> segments = outerSegments(columns);
  OuterIntegrand integrand(columns, true, innerTolerances(momentTolerances(pilot, relativeTolerance, R), segments));
  const auto tolerance = [&](const Moments& m) { return momentTolerances(m, relativeTolerance, R); };
  // Between breakpoints x ↦ inner integrals is analytic except where curves of structure
  // changes in the (x, y) plane fold; for a convex R-shape those are all breakpoints.
  const ErrorEstimate outerEstimate = columns.convex() ? ErrorEstimate::kAnalytic : ErrorEstimate::kRaw;
  const Quadrature<10> result = quadrature::integrateAdaptively<10>(kOuterRule, segments, integrand, tolerance,
                                                                    kMaxOuterPanels, outerEstimate, true);
  if (!result.converged) {
    const Moments t = tolerance(result.value);
    double worst = 0.0;
    for (int j = 0; j < 10; ++j) worst = std::max(worst, (result.error[j] + result.propagated[j]) / t[j]);
    std::ostringstream msg;
    msg << "shape '" << shape.name << "': mass properties did not reach the relative tolerance " << relativeTolerance
        << " (estimated error " << worst << " times too large after " << result.panels << " outer panels, "
        << integrand.unconvergedInner() << " unconverged inner integrals)";
    throw ShapeError(msg.str());
  }

  const CentralInertia c = centralInertia(result.value);
  MassProperties props;
  props.volume = c.volume;
  props.centerOfMass = origin + rotation.transpose() * c.centre;
  props.inertiaPerMass = rotation.transpose() * c.inertiaPerMass * rotation;
  return props;
}

}  // namespace

MassProperties computeMassProperties(const Shape& shape, double relativeTolerance) {
  if (!(relativeTolerance >= 1e-13 && relativeTolerance <= 0.1))
    throw ShapeError("shape '" + shape.name + "': mass properties need a relative tolerance in [1e-13, 0.1]");
  if (shape.vertices.empty() || !(shape.radius > 0.0)) throw ShapeError("shape '" + shape.name + "': empty shape");
  refuseCostlyShape(shape);
  const std::vector<std::vector<int>> pieces = disjointPieces(shape);
  MassProperties props;
  if (pieces.size() == 1) {
    props = pieceMassProperties(shape, relativeTolerance);
  } else {
    std::vector<MassProperties> parts;
    for (const std::vector<int>& piece : pieces)
      parts.push_back(pieceMassProperties(pieceShape(shape, piece), relativeTolerance));
    props = combined(parts);
  }
  props.inertiaPerMass = 0.5 * (props.inertiaPerMass + props.inertiaPerMass.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(props.inertiaPerMass);  // ascending eigenvalues
  props.principalInertiaPerMass = eigen.eigenvalues();
  props.principalAxes = eigen.eigenvectors();
  if (props.principalAxes.determinant() < 0.0) props.principalAxes.col(2) *= -1.0;
  return props;
}

MassProperties moveToPrincipalFrame(Shape& shape, double relativeTolerance) {
  const MassProperties props = computeMassProperties(shape, relativeTolerance);
  shape.transform(props.centerOfMass, props.principalAxes.transpose());
  shape.volume = props.volume;
  shape.inertiaPerMass = props.principalInertiaPerMass;
  return props;
}

}  // namespace rdem
