// Mass properties by nested adaptive quadrature of exact per-line moments.
//
// For every line (x, y, ·) parallel to z, ShapeColumns (geometry/line_intervals.hpp) gives
// exactly ∫dz, ∫z dz, ∫z² dz over the R-shape, and the line's structure (which primitive
// pieces bound the union). Those are integrated over y, then over x, by globally adaptive
// Gauss-Kronrod quadrature (geometry/adaptive_quadrature.hpp).
//
// Non-smooth points. Inner integrals over y start from the primitives' shadow ends (square-
// root edges, jumps) and are split where the line's structure changes, located by sampling
// and bisection: between those points the integrand is analytic. Without that a kink lying
// between a panel's end and its outermost node is seen by neither the Gauss nor the
// Kronrod rule, and the error estimate misses it. Outer integrals over x start from the
// x where the section changes structure (ShapeColumns::xBreakpoints, complete for a convex
// R-shape; for a non-convex one the conservative error estimate covers the rest).
//
// Error control, relative to the result: a pilot pass (one panel per segment, no
// refinement) estimates volume, centre and inertia. The shape is moved to that centre (and,
// if the inertia is far from diagonal, to its axes) so that these tolerances bound each
// principal moment's relative error by tol:
//   volume error          <= tol/4 · V
//   first moments         <= tol/4 · V · sqrt(I_min)       (centre of mass to tol/4 · gyration radius)
//   second moment x_i x_i <= tol/6 · V · min(J_jj, J_kk)   (J: inertia per mass, J_jj = C_ii + C_kk)
//   second moment x_i x_j <= tol/6 · V · sqrt(J_ii J_jj)
// and the inner integrals together get a tenth of that budget (their estimated error is
// propagated and counted against it).
#include "geometry/mass_properties.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include "geometry/adaptive_quadrature.hpp"
#include "geometry/line_intervals.hpp"
#include "geometry/slice_integrator.hpp"

namespace rdem {
namespace {

using quadrature::ErrorEstimate;
using quadrature::Quadrature;
using quadrature::Segment;
using quadrature::Values;

constexpr const auto& kOuterRule = quadrature::kGaussKronrod15;
constexpr int kMaxOuterPanels = 2000;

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

/// The moments' absolute tolerances (see the file comment). Floors (a ball of radius R is
/// always inside; no R-shape has a moment per mass below 0.05 R²) keep them positive on
/// crude estimates.
Moments momentTolerances(const Moments& m, double tol, double radius) {
  const double ballVolume = 4.0 / 3.0 * kPi * radius * radius * radius;
  const double floor = 0.05 * radius * radius;
  double volume = ballVolume, smallest = floor;
  Vec3 J = Vec3::Constant(floor);
  if (m[kVolume] > ballVolume) {
    const CentralInertia c = centralInertia(m);
    volume = c.volume;
    J = c.inertiaPerMass.diagonal().cwiseMax(floor);
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(c.inertiaPerMass, Eigen::EigenvaluesOnly);
    smallest = std::max(floor, eigen.eigenvalues()(0));
  }
  const double first = 0.25 * tol * volume * std::sqrt(smallest), second = tol * volume / 6.0;
  return {0.25 * tol * volume,
          first,
          second * std::min(J.y(), J.z()),
          first,
          second * std::sqrt(J.x() * J.y()),
          second * std::min(J.x(), J.z()),
          first,
          second * std::sqrt(J.x() * J.z()),
          second * std::sqrt(J.y() * J.z()),
          second * std::min(J.x(), J.y())};
}

/// x ↦ the inner integrals turned into the 10 moments, with their propagated error.
/// Thread-safe: each OpenMP thread uses its own SliceIntegrator.
class OuterIntegrand {
 public:
  OuterIntegrand(const ShapeColumns& columns, bool adaptive, const ColumnValues& innerTolerance)
      : adaptive_(adaptive), innerTolerance_(innerTolerance),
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
  return quadrature::integrateAdaptively<10>(kOuterRule, outerSegments(columns), integrand, none, 0, ErrorEstimate::kRaw,
                                             true)
      .value;
}

}  // namespace

MassProperties computeMassProperties(const Shape& shape, double relativeTolerance) {
  if (!(relativeTolerance >= 1e-13 && relativeTolerance <= 0.1))
    throw ShapeError("shape '" + shape.name + "': mass properties need a relative tolerance in [1e-13, 0.1]");
  if (shape.vertices.empty() || !(shape.radius > 0.0)) throw ShapeError("shape '" + shape.name + "': empty shape");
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

  // Main pass about the pilot centre of mass, in the pilot principal frame if the inertia
  // is clearly not diagonal (else the tolerances would be relative to the largest moment).
  Mat3 rotation = Mat3::Identity();  // working frame: x_work = rotation (x - origin)
  if (pilot[kVolume] > 0.0) {
    const CentralInertia c = centralInertia(pilot);
    origin += c.centre;
    const Mat3& J = c.inertiaPerMass;
    double offDiagonal = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) offDiagonal = std::max(offDiagonal, std::abs(J(i, j)) / std::sqrt(J(i, i) * J(j, j)));
    if (offDiagonal > 1e-4) rotation = Eigen::SelfAdjointEigenSolver<Mat3>(J).eigenvectors().transpose();
    if (rotation.determinant() < 0.0) rotation.row(2) *= -1.0;
    work = shape;
    work.transform(origin, rotation);
    // The pilot moments in the new frame, for the tolerances: C = tr(J)/2 I - J.
    const Mat3 inertia = rotation * J * rotation.transpose();
    const Mat3 second = c.volume * (0.5 * inertia.trace() * Mat3::Identity() - inertia);
    pilot = {c.volume, 0.0, second(0, 0), 0.0, second(0, 1), second(1, 1), 0.0, second(0, 2), second(1, 2), second(2, 2)};
  }
  const ShapeColumns columns(work);
  const std::vector<Segment> segments = outerSegments(columns);
  OuterIntegrand integrand(columns, true, innerTolerances(momentTolerances(pilot, relativeTolerance, R), segments));
  const auto tolerance = [&](const Moments& m) { return momentTolerances(m, relativeTolerance, R); };
  // Between breakpoints x ↦ inner integrals is analytic except where curves of structure
  // changes in the (x, y) plane fold; for a convex R-shape those are all breakpoints.
  const ErrorEstimate outerEstimate = columns.convex() ? ErrorEstimate::kAnalytic : ErrorEstimate::kRaw;
  const Quadrature<10> result =
      quadrature::integrateAdaptively<10>(kOuterRule, segments, integrand, tolerance, kMaxOuterPanels, outerEstimate, true);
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
  const Mat3 inertia = rotation.transpose() * c.inertiaPerMass * rotation;
  props.inertiaPerMass = 0.5 * (inertia + inertia.transpose());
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
