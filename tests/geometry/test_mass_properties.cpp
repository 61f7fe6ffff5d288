// Mass properties of R-shapes against closed forms and independent integrations, never
// against the code under test. Every reference is an exact decomposition of the R-shape
// into pieces with closed-form moments (or a 1-D / sphere quadrature of an analytic
// function, converged to machine precision), derived in the comments.
//
// Tolerances: computeMassProperties is asked for a relative error of 1e-9 (its default),
// the issue requires 1e-4. We check volume and principal moments to kRelative = 1e-8: ten
// times the requested accuracy, because the quadrature's error is an *estimate*, not a
// bound (the worst seen, over many rotated shapes, was 1.1e-9), and still 10^4 times
// tighter than required. References are exact to ~1e-14 (rounding in the closed forms;
// each reference's own self-check says so). Centres of mass are checked to kRelative times
// the smallest gyration radius, the accuracy their tolerance aims at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "geometry/convex_faces.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"

using namespace rdem;

namespace {

constexpr double kRelative = 1e-8;

// ---------------------------------------------------------------------------------------
// Moments of a body about the origin: V = ∫1, first = ∫x, second = ∫x xᵀ (unit density).
struct Body {
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();

  Body& add(const Body& b, double sign = 1.0) {
    volume += sign * b.volume;
    first += sign * b.first;
    second += sign * b.second;
    return *this;
  }
  /// The body moved by x -> origin + Q x (Q orthogonal; a reflection is fine).
  Body placed(const Mat3& Q, const Vec3& origin) const {
    Body b;
    b.volume = volume;
    const Vec3 f = Q * first;
    b.first = f + volume * origin;
    b.second = Q * second * Q.transpose() + f * origin.transpose() + origin * f.transpose() +
               volume * origin * origin.transpose();
    return b;
  }
  Vec3 centre() const { return first / volume; }
  /// Inertia tensor per unit mass about the centre of mass: tr(C) I - C, C the covariance.
  Mat3 inertiaPerMass() const {
    const Vec3 c = centre();
    const Mat3 covariance = second / volume - c * c.transpose();
    return covariance.trace() * Mat3::Identity() - covariance;
  }
  Vec3 principalMoments() const { return Eigen::SelfAdjointEigenSolver<Mat3>(inertiaPerMass()).eigenvalues(); }
};

/// Axis-aligned box [lo, hi]: ∫x_i² = V (h³ - l³) / (3 (h - l)), ∫x_i x_j = V m_i m_j.
Body box(const Vec3& lo, const Vec3& hi) {
  Body b;
  const Vec3 size = hi - lo;
  b.volume = size.prod();
  const Vec3 mid = 0.5 * (lo + hi);
  b.first = b.volume * mid;
  b.second = b.volume * mid * mid.transpose();
  for (int i = 0; i < 3; ++i) b.second(i, i) = b.volume * (hi[i] * hi[i] + hi[i] * lo[i] + lo[i] * lo[i]) / 3.0;
  return b;
}

/// Quarter cylinder {0 <= x <= l, y >= 0, z >= 0, y² + z² <= r²}. Quarter disc moments
/// (polar coordinates): area π r²/4, ∫y = r³/3, ∫y² = π r⁴/16, ∫yz = r⁴/8.
Body quarterCylinder(double r, double l) {
  Body b;
  const double area = kPi * r * r / 4.0, my = r * r * r / 3.0;
  b.volume = l * area;
  b.first = Vec3(l * l / 2.0 * area, l * my, l * my);
  b.second << l * l * l / 3.0 * area, l * l / 2.0 * my, l * l / 2.0 * my,           //
      l * l / 2.0 * my, l * kPi * std::pow(r, 4) / 16.0, l * std::pow(r, 4) / 8.0,  //
      l * l / 2.0 * my, l * std::pow(r, 4) / 8.0, l * kPi * std::pow(r, 4) / 16.0;
  return b;
}

/// Half cylinder {0 <= x <= l, y >= 0, y² + z² <= r²}: half disc area π r²/2, ∫y = 2r³/3,
/// ∫y² = ∫z² = π r⁴/8, ∫yz = ∫z = 0.
Body halfCylinder(double r, double l) {
  Body b;
  const double area = kPi * r * r / 2.0, my = 2.0 * r * r * r / 3.0, m2 = kPi * std::pow(r, 4) / 8.0;
  b.volume = l * area;
  b.first = Vec3(l * l / 2.0 * area, l * my, 0.0);
  b.second << l * l * l / 3.0 * area, l * l / 2.0 * my, 0.0, l * l / 2.0 * my, l * m2, 0.0, 0.0, 0.0, l * m2;
  return b;
}

/// Ball octant {x, y, z >= 0, |x| <= r}: V = π r³/6; ∫x = π r⁴/16 (a quarter of the half
/// ball's π r⁴/4); ∫x² = (4π r⁵/15)/8; ∫xy = (r⁵/5)(∫sin³θ dθ = 2/3)(∫sinφ cosφ dφ = 1/2).
Body ballOctant(double r) {
  Body b;
  b.volume = kPi * r * r * r / 6.0;
  b.first = Vec3::Constant(kPi * std::pow(r, 4) / 16.0);
  b.second = Mat3::Constant(std::pow(r, 5) / 15.0);
  b.second.diagonal().setConstant(kPi * std::pow(r, 5) / 30.0);
  return b;
}

/// Ball wedge {azimuth in [φ0, φ1] about z, |x| <= r}. In cylindrical coordinates, over
/// the half disc ρ >= 0, ρ² + z² <= r²: ∫ρ dρdz = 2r³/3, ∫ρ² = π r⁴/8, ∫ρ³ = 4r⁵/15,
/// ∫ρ z² = 2r⁵/15; the azimuth gives ∫cosφ, ∫cos²φ, ... in closed form.
Body ballWedge(double r, double phi0, double phi1) {
  Body b;
  const double beta = phi1 - phi0, c3 = 4.0 * std::pow(r, 5) / 15.0;
  const double s2 = (std::sin(2 * phi1) - std::sin(2 * phi0)) / 4.0;
  b.volume = beta * 2.0 * r * r * r / 3.0;
  b.first = kPi * std::pow(r, 4) / 8.0 * Vec3(std::sin(phi1) - std::sin(phi0), std::cos(phi0) - std::cos(phi1), 0.0);
  b.second.setZero();
  b.second(0, 0) = c3 * (beta / 2.0 + s2);
  b.second(1, 1) = c3 * (beta / 2.0 - s2);
  b.second(0, 1) = b.second(1, 0) = c3 * (std::pow(std::sin(phi1), 2) - std::pow(std::sin(phi0), 2)) / 2.0;
  b.second(2, 2) = beta * 2.0 * std::pow(r, 5) / 15.0;
  return b;
}

Mat3 columns(const Vec3& a, const Vec3& b, const Vec3& c) {
  Mat3 m;
  m << a, b, c;
  return m;
}

/// Relative difference of the sorted principal moments (a Vec3 of ascending values).
double worstRelative(const Vec3& got, const Vec3& want) {
  return ((got - want).array() / want.array()).abs().maxCoeff();
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; Golub-Welsch not needed).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = t;
    w[i] = 2.0 / ((1.0 - t * t) * dp * dp);
  }
}

/// ∫_a^b f by n-point Gauss-Legendre (f smooth on [a, b]).
double integrate(const std::function<double(double)>& f, double a, double b, int n = 40) {
  std::vector<double> x, w;
  gaussLegendre(n, x, w);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += w[i] * f(0.5 * (a + b) + 0.5 * (b - a) * x[i]);
  return 0.5 * (b - a) * sum;
}

// ---------------------------------------------------------------------------------------
// Reference bodies.

/// Rounded box, core a×b×c centred on the origin, radius r: the points whose nearest core
/// point is interior to the core, a face, an edge or a vertex form, disjointly, the core,
/// 6 slabs, 12 quarter cylinders and 8 ball octants.
Body roundedBox(const Vec3& size, double r) {
  const Vec3 h = 0.5 * size;
  Body body = box(-h, h);
  for (int axis = 0; axis < 3; ++axis)
    for (int s : {-1, 1}) {
      Vec3 lo = -h, hi = h;
      if (s > 0) {
        lo[axis] = h[axis];
        hi[axis] = h[axis] + r;
      } else {
        lo[axis] = -h[axis] - r;
        hi[axis] = -h[axis];
      }
      body.add(box(lo, hi));
    }
  for (int axis = 0; axis < 3; ++axis) {
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    for (int sj : {-1, 1})
      for (int sk : {-1, 1}) {
        Vec3 ea = Vec3::Unit(axis), ej = sj * Vec3::Unit(j), ek = sk * Vec3::Unit(k);
        const Vec3 origin = -h[axis] * ea + h[j] * ej + h[k] * ek;
        body.add(quarterCylinder(r, size[axis]).placed(columns(ea, ej, ek), origin));
      }
  }
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        const Vec3 s(sx, sy, sz);
        body.add(ballOctant(r).placed(s.asDiagonal(), s.cwiseProduct(h)));
      }
  return body;
}

/// Plate: regular pentagon of circumscribed diameter L in z = 0 swept by radius r. Nearest
/// skeleton feature: the polygon (prism of thickness 2r), an edge (outer half cylinder),
/// or a vertex (ball wedge between the two edges' outward normals, angle 2π/5).
Body pentagonPlate(double L, double r) {
  std::vector<Vec3> p;
  for (int k = 0; k < 5; ++k)
    p.emplace_back(0.5 * L * std::cos(2 * kPi * k / 5), 0.5 * L * std::sin(2 * kPi * k / 5), 0);
  Body body;
  // Prism: fan of triangles (0, p_k, p_k+1); ∫_T x xᵀ = (A/12)(p pᵀ + q qᵀ + (p+q)(p+q)ᵀ).
  for (int k = 0; k < 5; ++k) {
    const Vec3& a = p[k];
    const Vec3& b = p[(k + 1) % 5];
    const double area = 0.5 * a.cross(b).z();
    Body prism;
    prism.volume = 2 * r * area;
    prism.first = 2 * r * area * (a + b) / 3.0;
    prism.second = 2 * r * area / 12.0 * (a * a.transpose() + b * b.transpose() + (a + b) * (a + b).transpose());
    prism.second(2, 2) = area * 2 * r * r * r / 3.0;
    body.add(prism);
  }
  for (int k = 0; k < 5; ++k) {
    const Vec3 e = (p[(k + 1) % 5] - p[k]).normalized();
    const Vec3 outward(e.y(), -e.x(), 0.0);  // counter-clockwise loop
    body.add(halfCylinder(r, (p[(k + 1) % 5] - p[k]).norm()).placed(columns(e, outward, Vec3::UnitZ()), p[k]));
  }
  for (int k = 0; k < 5; ++k) {
    const Vec3 before = p[k] - p[(k + 4) % 5], after = p[(k + 1) % 5] - p[k];
    const double phi0 = std::atan2(-before.x(), before.y());  // outward normal of the edge ending at p_k
    double phi1 = std::atan2(-after.x(), after.y());
    if (phi1 < phi0) phi1 += 2 * kPi;
    body.add(ballWedge(r, phi0, phi1).placed(Mat3::Identity(), p[k]));
  }
  return body;
}

/// Capsule along z, half-length h, radius r, centred: cylinder πr²·2h with ∫z² = πr²(2h)³/12
/// and ∫x² = 2h·πr⁴/4; each hemisphere about its flat face: V = 2πr³/3, ∫z = πr⁴/4,
/// ∫z² = ∫x² = 2πr⁵/15, shifted by h along z (Steiner: ∫(z+h)² = ∫z² + 2h∫z + h²V).
Body capsuleZ(double h, double r) {
  Body b;
  const double hemisphere = 2 * kPi * r * r * r / 3.0;
  b.volume = kPi * r * r * 2 * h + 2 * hemisphere;
  const double axial = kPi * r * r * std::pow(2 * h, 3) / 12.0 +
                       2 * (2 * kPi * std::pow(r, 5) / 15.0 + 2 * h * kPi * std::pow(r, 4) / 4.0 + h * h * hemisphere);
  const double transverse = 2 * h * kPi * std::pow(r, 4) / 4.0 + 2 * (2 * kPi * std::pow(r, 5) / 15.0);
  b.second = Vec3(transverse, transverse, axial).asDiagonal();
  return b;
}

/// A body's moments with its axes permuted so that z goes to `axis`.
Body alongAxis(const Body& b, int axis) {
  Mat3 P = Mat3::Zero();  // maps local (x, y, z) to global (axis+1, axis+2, axis)
  P((axis + 1) % 3, 0) = P((axis + 2) % 3, 1) = P(axis, 2) = 1.0;
  return b.placed(P, Vec3::Zero());
}

// ---------------------------------------------------------------------------------------

MassProperties compute(const Shape& s) { return computeMassProperties(s, 1e-9); }

}  // namespace

TEST(MassProperties, SphereMatchesClosedForm) {
  // V = 4/3 π R³; a ball's inertia per mass about any diameter is 2/5 R².
  const double R = 0.7;
  const MassProperties p = compute(makeSphere(R));
  EXPECT_NEAR(p.volume / (4.0 / 3.0 * kPi * R * R * R), 1.0, kRelative);
  EXPECT_LT(worstRelative(p.principalInertiaPerMass, Vec3::Constant(0.4 * R * R)), kRelative);
  EXPECT_LT(p.centerOfMass.norm(), kRelative * R);
}

TEST(MassProperties, SpherocylinderMatchesClosedForm) {
  for (double alpha : {1.5, 3.0, 11.0}) {
    const double R = 0.5, L = (alpha - 1.0) * 2.0 * R;
    const Body ref = capsuleZ(0.5 * L, R);
    const MassProperties p = compute(makeSpherocylinder(L, R));
    EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative) << "alpha " << alpha;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << "alpha " << alpha;
  }
}

TEST(MassProperties, RoundedBoxMatchesSteinerAndExactDecomposition) {
  const Vec3 size(1.0, 2.0, 3.0);
  const double r = 0.3;
  // Steiner: V = abc + 2(ab + bc + ca) r + π(a + b + c) r² + 4/3 π r³ (checks the decomposition).
  const double a = size.x(), b = size.y(), c = size.z();
  const double steiner =
      a * b * c + 2 * (a * b + b * c + c * a) * r + kPi * (a + b + c) * r * r + 4.0 / 3.0 * kPi * r * r * r;
  const Body ref = roundedBox(size, r);
  ASSERT_NEAR(ref.volume / steiner, 1.0, 1e-14);
  const MassProperties p = compute(makeBox(size, r));
  EXPECT_NEAR(p.volume / steiner, 1.0, kRelative);
  EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative);
}

TEST(MassProperties, PentagonPlatesThickAndThinMatchExactDecomposition) {
  // Steiner for a convex planar polygon: V = 2R·A + (π/2) R² P + 4/3 π R³ (A area, P perimeter).
  for (double alpha : {2.0, 11.0}) {
    const double R = 0.5, L = (alpha - 1.0) * 2.0 * R;
    const double side = L * std::sin(kPi / 5.0), area = 5.0 / 8.0 * L * L * std::sin(2.0 * kPi / 5.0);
    const double steiner = 2 * R * area + kPi / 2.0 * R * R * 5.0 * side + 4.0 / 3.0 * kPi * R * R * R;
    const Body ref = pentagonPlate(L, R);
    ASSERT_NEAR(ref.volume / steiner, 1.0, 1e-14) << "alpha " << alpha;
    const MassProperties p = compute(makePentagon(L, R));
    EXPECT_NEAR(p.volume / steiner, 1.0, kRelative) << "alpha " << alpha;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << "alpha " << alpha;
  }
}

namespace {

/// Tricylinder (intersection of three orthogonal cylinders of radius r): its section at
/// height z = r sinθ is the square |x|, |y| <= a = r cosθ cut by the disc x² + y² <= r².
/// For θ >= π/4 the square lies in the disc (area 4a²); below, per quadrant, a·|z| plus
/// ∫_{|z|}^{a} sqrt(r² - x²) dx, which gives area = 4r² (sinθ cosθ + π/4 - θ). By cubic
/// symmetry ∫x² = ∫y² = ∫z² = ∫ z² area(z) dz. Both pieces are smooth in θ: Gauss-Legendre.
Body tricylinder(double r) {
  auto area = [r](double theta) {
    return theta >= kPi / 4 ? 4 * r * r * std::pow(std::cos(theta), 2)
                            : 4 * r * r * (std::sin(theta) * std::cos(theta) + kPi / 4 - theta);
  };
  auto volume = [&](double t) { return 2 * area(t) * r * std::cos(t); };  // ×2: z < 0
  auto zz = [&](double t) { return 2 * std::pow(r * std::sin(t), 2) * area(t) * r * std::cos(t); };
  Body b;
  b.volume = integrate(volume, 0, kPi / 4) + integrate(volume, kPi / 4, kPi / 2);
  b.second = (integrate(zz, 0, kPi / 4) + integrate(zz, kPi / 4, kPi / 2)) * Mat3::Identity();
  return b;
}

/// Hexapod, arms of length L >= 2r along x, y, z: the union of three capsules, by
/// inclusion-exclusion. With half-length h >= r two capsules meet only in their cylinders,
/// in a Steinmetz bicylinder (section at height z along the common normal: a square of
/// half side a = sqrt(r² - z²); V = 16r³/3, ∫x_i² = ∫(2a)(2a³/3) dz = 64r⁵/45 in the square's
/// plane, ∫z² = ∫4a² z² dz = 16r⁵/15), and all three in the tricylinder.
Body hexapodByInclusionExclusion(double L, double r) {
  Body body;
  for (int axis = 0; axis < 3; ++axis) body.add(alongAxis(capsuleZ(0.5 * L, r), axis));
  for (int normal = 0; normal < 3; ++normal) {
    Body bicylinder;
    bicylinder.volume = 16.0 * r * r * r / 3.0;
    bicylinder.second = Mat3::Identity() * (64.0 * std::pow(r, 5) / 45.0);
    bicylinder.second(normal, normal) = 16.0 * std::pow(r, 5) / 15.0;
    body.add(bicylinder, -1.0);
  }
  return body.add(tricylinder(r));
}

/// Body star-shaped about the origin with radial function ρ(ω): V = ∫ρ³/3 dω,
/// ∫x = ∫ρ⁴/4 ω dω, ∫x xᵀ = ∫ρ⁵/5 ω ωᵀ dω. The sphere is covered by the six cube faces
/// ω = p/|p|, p = ±e_k + u e_i + v e_j, dω = du dv/|p|³, with an n×n Gauss-Legendre rule.
Body starShaped(const std::function<double(const Vec3&)>& radial, int n) {
  std::vector<double> x, w;
  gaussLegendre(n, x, w);
  Body b;
  for (int k = 0; k < 3; ++k)
    for (int s : {-1, 1})
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const Vec3 p = s * Vec3::Unit(k) + x[i] * Vec3::Unit((k + 1) % 3) + x[j] * Vec3::Unit((k + 2) % 3);
          const double norm = p.norm(), weight = w[i] * w[j] / (norm * norm * norm);
          const Vec3 omega = p / norm;
          const double rho = radial(omega);
          b.volume += weight * std::pow(rho, 3) / 3.0;
          b.first += weight * std::pow(rho, 4) / 4.0 * omega;
          b.second += weight * std::pow(rho, 5) / 5.0 * omega * omega.transpose();
        }
  return b;
}

/// Exit distance from the centre of a capsule (axis e_axis, half-length h, radius r)
/// along the unit direction ω, c = |ω·e| = cos of the angle to the axis: through the
/// cylinder at r/sinθ if that point is within the cylinder, else through the end ball
/// centred at h e: t² - 2hc t + h² - r² = 0.
double capsuleExit(const Vec3& omega, int axis, double h, double r) {
  const double c = std::abs(omega[axis]), s = std::sqrt(std::max(0.0, 1.0 - c * c));
  if (s > 0.0 && r / s * c <= h) return r / s;
  return h * c + std::sqrt(r * r - h * h * s * s);
}

}  // namespace

TEST(MassProperties, HexapodWithLongArmsMatchesInclusionExclusion) {
  const double r = 0.5;
  const Body tri = tricylinder(r);
  ASSERT_NEAR(tri.volume / (8.0 * (2.0 - std::sqrt(2.0)) * r * r * r), 1.0, 1e-14);  // the section formula
  for (double alpha : {2.0, 3.0, 11.0}) {                                            // L = (alpha - 1) d >= d
    const double L = (alpha - 1.0) * 2.0 * r;
    const Body ref = hexapodByInclusionExclusion(L, r);
    const MassProperties p = compute(makeHexapod(L, r));
    EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative) << "alpha " << alpha;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << "alpha " << alpha;
    EXPECT_LT(p.centerOfMass.norm(), kRelative * r);
  }
}

TEST(MassProperties, HexapodWithOverlappingCapsMatchesStarShapedIntegration) {
  // L < d: the arms' end balls overlap, inclusion-exclusion no longer has closed forms.
  // The union of capsules containing the origin is star-shaped about it, with radial
  // function the largest capsule exit distance. On the cube face ±e_k the largest is arm
  // k's (the exit distance grows with |ω_k|), and for alpha < 1 + √2/2 it leaves through
  // the end ball there (cos > 1/√3 > h/sqrt(h² + r²)): smooth on each face, so the product
  // Gauss-Legendre rule converges spectrally (checked: 40 and 60 points agree).
  const double r = 0.5;
  for (double alpha : {1.2, 1.5}) {
    const double h = 0.5 * (alpha - 1.0) * 2.0 * r;
    auto radial = [&](const Vec3& omega) {
      return std::max({capsuleExit(omega, 0, h, r), capsuleExit(omega, 1, h, r), capsuleExit(omega, 2, h, r)});
    };
    const Body ref = starShaped(radial, 40);
    const Body finer = starShaped(radial, 60);
    ASSERT_NEAR(ref.volume / finer.volume, 1.0, 1e-13);
    ASSERT_LT(worstRelative(ref.principalMoments(), finer.principalMoments()), 1e-13);
    const MassProperties p = compute(makeHexapod(2.0 * h, r));
    EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative) << "alpha " << alpha;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << "alpha " << alpha;
  }
}

namespace {

/// 2-D moments (as a slab of unit thickness in z ∈ [0, 1]; only the x, y parts are used)
/// of the L = [0,2]×[0,1] ∪ [0,1]×[1,2] offset by a disc of radius ρ < 1: the L, the
/// outward rectangles of its six edges and quarter discs at its five convex corners, all
/// disjoint except the two rectangles at the reflex corner (1, 1), which share [1,1+ρ]².
Body offsetL(double rho) {
  auto rect = [](double x0, double x1, double y0, double y1) { return box(Vec3(x0, y0, 0), Vec3(x1, y1, 1)); };
  auto quarterDisc = [rho](double cx, double cy, double sx, double sy) {
    return quarterCylinder(rho, 1.0).placed(columns(Vec3::UnitZ(), sx * Vec3::UnitX(), sy * Vec3::UnitY()),
                                            Vec3(cx, cy, 0));
  };
  Body b;
  b.add(rect(0, 2, 0, 1)).add(rect(0, 1, 1, 2));
  b.add(rect(0, 2, -rho, 0)).add(rect(2, 2 + rho, 0, 1)).add(rect(1, 2, 1, 1 + rho));
  b.add(rect(1, 1 + rho, 1, 2)).add(rect(0, 1, 2, 2 + rho)).add(rect(-rho, 0, 0, 2));
  b.add(rect(1, 1 + rho, 1, 1 + rho), -1.0);
  b.add(quarterDisc(0, 0, -1, -1)).add(quarterDisc(2, 0, 1, -1)).add(quarterDisc(2, 1, 1, 1));
  b.add(quarterDisc(1, 2, 1, 1)).add(quarterDisc(0, 2, -1, 1));
  return b;
}

/// The L prism (L × [0, 1]) swept by radius r < 1. Its section at height z is the L offset
/// by ρ(z) = sqrt(r² - d(z)²), d(z) the distance from z to [0, 1] (the distance to a product
/// set adds in squares). So ∫f = ∫ dz ∫_section f: exact for z in [0, 1] (ρ = r), and over
/// the end caps z = -r sinθ, 1 + r sinθ (ρ = r cosθ, dz = r cosθ dθ) a trigonometric
/// polynomial, integrated exactly by Gauss-Legendre.
Body roundedLPrism(double r) {
  auto addLayer = [](Body& total, const Body& section, double z, double weight) {
    // section moments at height z, weighted by dz
    total.volume += weight * section.volume;
    total.first += weight * Vec3(section.first.x(), section.first.y(), z * section.volume);
    Mat3 s = section.second;
    s(0, 2) = s(2, 0) = z * section.first.x();
    s(1, 2) = s(2, 1) = z * section.first.y();
    s(2, 2) = z * z * section.volume;
    total.second += weight * s;
  };
  Body total;
  {  // z in [0, 1]: ∫dz = 1, ∫z dz = 1/2, ∫z² dz = 1/3
    const Body s = offsetL(r);
    total.volume += s.volume;
    total.first += Vec3(s.first.x(), s.first.y(), 0.5 * s.volume);
    Mat3 m = s.second;
    m(0, 2) = m(2, 0) = 0.5 * s.first.x();
    m(1, 2) = m(2, 1) = 0.5 * s.first.y();
    m(2, 2) = s.volume / 3.0;
    total.second += m;
  }
  std::vector<double> x, w;
  gaussLegendre(40, x, w);
  for (int i = 0; i < 40; ++i) {
    const double theta = kPi / 4 * (1 + x[i]), weight = kPi / 4 * w[i] * r * std::cos(theta);
    const Body s = offsetL(r * std::cos(theta));
    addLayer(total, s, -r * std::sin(theta), weight);
    addLayer(total, s, 1 + r * std::sin(theta), weight);
  }
  return total;
}

/// The L prism as a closed, non-convex polyhedron: each L cap split into two convex quads
/// along the diagonal (0,0)-(1,1) (faces must be convex), and the six side faces.
Shape lPrism(double r) {
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  std::vector<Vec3> v;
  for (double z : {0.0, 1.0})
    for (const auto& p : l) v.emplace_back(p.x(), p.y(), z);
  std::vector<std::vector<int>> faces = {{0, 3, 2, 1}, {0, 5, 4, 3}, {6, 7, 8, 9}, {6, 9, 10, 11}};
  for (int k = 0; k < 6; ++k) faces.push_back({k, (k + 1) % 6, (k + 1) % 6 + 6, k + 6});
  return Shape::build("l_prism", r, v, {}, faces);
}

}  // namespace

TEST(MassProperties, RotatedAndMovedHexapodsMatchTheirReferences) {
  // The references are frame-independent; in a generic frame every face and arm is oblique
  // to the integration lines, and arms poke out between others over short ranges (the
  // hardest case for the quadrature: those excursions must be found, not sampled).
  const double r = 0.5;
  const Mat3 rotation =
      (Eigen::AngleAxisd(1.4, Vec3(1, 1, 3).normalized()) * Eigen::AngleAxisd(-1.5, Vec3(-2, 0.5, 2).normalized()))
          .toRotationMatrix();
  for (double alpha : {1.5, 3.0}) {
    const double L = (alpha - 1.0) * 2.0 * r, h = 0.5 * L;
    Body ref;
    if (alpha >= 2.0) {
      ref = hexapodByInclusionExclusion(L, r);
    } else {
      ref = starShaped(
          [&](const Vec3& w) {
            return std::max({capsuleExit(w, 0, h, r), capsuleExit(w, 1, h, r), capsuleExit(w, 2, h, r)});
          },
          40);
    }
    Shape shape = makeHexapod(L, r);
    shape.transform(Vec3(3.0, -2.0, 5.0), rotation);
    const MassProperties p = compute(shape);
    EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative) << "alpha " << alpha;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << "alpha " << alpha;
    EXPECT_LT((p.centerOfMass - rotation * Vec3(-3.0, 2.0, -5.0)).norm(), kRelative * r) << "alpha " << alpha;
  }
}

TEST(MassProperties, NonConvexLPrismMatchesSectionDecomposition) {
  // The closed form for the volume: section area 3 + 8ρ + (5π/4 - 1)ρ² (perimeter 8, five
  // right convex corners, one reflex), ∫ρ dz = π r²/4 and ∫ρ² dz = 2r³/3 per cap.
  const double r = 0.3;
  const double volume = (3 + 8 * r + (5 * kPi / 4 - 1) * r * r) +
                        2 * (3 * r + 8 * kPi * r * r / 4 + (5 * kPi / 4 - 1) * 2 * r * r * r / 3);
  const Body ref = roundedLPrism(r);
  ASSERT_NEAR(ref.volume / volume, 1.0, 1e-14);
  const Shape shape = lPrism(r);
  ASSERT_TRUE(shape.solid);
  const MassProperties p = compute(shape);
  EXPECT_NEAR(p.volume / volume, 1.0, kRelative);
  EXPECT_LT((p.centerOfMass - ref.centre()).norm(), kRelative);
  EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative);
}

TEST(MassProperties, HollowCubeIsTheRoundedCubeMinusItsCore) {
  // Faces without the interior (surfaceOnly): the points within r of the cube's surface
  // are the rounded cube minus the inner cube of side a - 2r. A line through it meets two
  // separate intervals.
  const double a = 1.0, r = 0.2;
  std::vector<Vec3> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1 ? 0.5 : -0.5, k & 2 ? 0.5 : -0.5, k & 4 ? 0.5 : -0.5);
  const Shape hollow = Shape::build("hollow_cube", r, v, {}, convexHullFaces(v), true);
  ASSERT_FALSE(hollow.solid);
  const double inner = 0.5 * a - r;
  Body ref = roundedBox(Vec3::Constant(a), r);
  ref.add(box(Vec3::Constant(-inner), Vec3::Constant(inner)), -1.0);
  const MassProperties p = compute(hollow);
  EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative);
  EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative);
}

namespace {

/// Volume and ∫|x|² of a convex polytope (centred, faces counter-clockwise from outside)
/// swept by radius R, by the nearest-feature decomposition of the parallel body: the core
/// (tetrahedra from the origin: ∫x xᵀ = V/20 (Σ v vᵀ + (Σv)(Σv)ᵀ)); per face a prism of
/// height R (∫_0^R |p + t n|² dt = R|p|² + R² (n·p) + R³/3, n·p = h the face's offset); per
/// edge PQ a cylinder sector of the exterior dihedral angle θ (∫ over the sector of u is
/// (2R³/3) sin(θ/2) along the bisector, of |u|² θR⁴/4); per vertex v a ball sector over
/// the normal cone, solid angle Ω and ∫ω dω = Σ_k (θ_k/2) n_k×n_{k+1}/|n_k×n_{k+1}| (the
/// vector area of a closed cone vanishes). Its volume is Steiner's formula.
struct PolarMoment {
  double volume = 0.0, polar = 0.0;
};

PolarMoment sweptPolytope(const Shape& s) {
  const double R = s.radius;
  PolarMoment m;
  for (const Face& f : s.faces)
    for (size_t k = 1; k + 1 < f.loop.size(); ++k) {
      const Vec3 &a = s.vertices[f.loop[0]], &b = s.vertices[f.loop[k]], &c = s.vertices[f.loop[k + 1]];
      const double tetra = a.dot(b.cross(c)) / 6.0, triangle = 0.5 * (b - a).cross(c - a).norm();
      const double sq = a.squaredNorm() + b.squaredNorm() + c.squaredNorm() + (a + b + c).squaredNorm();
      m.volume += tetra + triangle * R;
      m.polar +=
          tetra / 20.0 * sq + R * triangle / 12.0 * sq + R * R * f.offset * triangle + triangle * R * R * R / 3.0;
    }
  for (int e = 0; e < s.edgeCount(); ++e) {
    const Vec3 &P = s.vertices[s.edges[e][0]], &Q = s.vertices[s.edges[e][1]];
    const Vec3 &n1 = s.faces[s.edgeFaces[e][0].face].normal, &n2 = s.faces[s.edgeFaces[e][1].face].normal;
    const double theta = std::atan2(n1.cross(n2).norm(), n1.dot(n2)), l = (Q - P).norm();
    const Vec3 bisector = (n1 + n2).normalized();
    m.volume += l * theta * R * R / 2.0;
    m.polar += theta * R * R / 2.0 * l * (P.squaredNorm() + P.dot(Q) + Q.squaredNorm()) / 3.0 +
               l * (P + Q).dot(bisector) * 2.0 * R * R * R / 3.0 * std::sin(theta / 2.0) +
               l * theta * std::pow(R, 4) / 4.0;
  }
  for (int v = 0; v < s.vertexCount(); ++v) {
    const Vec3 axis = s.vertices[v].normalized();
    std::vector<Vec3> normals;
    for (const Face& f : s.faces)
      if (std::find(f.loop.begin(), f.loop.end(), v) != f.loop.end()) normals.push_back(f.normal);
    const Vec3 u = (normals[0] - normals[0].dot(axis) * axis).normalized(), w = axis.cross(u);
    std::sort(normals.begin(), normals.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2(p.dot(w), p.dot(u)) < std::atan2(q.dot(w), q.dot(u));
    });  // counter-clockwise seen from outside
    double omega = 0.0;
    Vec3 meanDirection = Vec3::Zero();
    const size_t n = normals.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec3 &p = normals[k], &q = normals[(k + 1) % n];
      meanDirection += 0.5 * std::atan2(p.cross(q).norm(), p.dot(q)) * p.cross(q).normalized();
      if (k >= 1 && k + 1 < n) {  // Van Oosterom & Strackee (1983): solid angle of a triangle
        const Vec3& o = normals[0];
        omega += 2.0 * std::atan2(o.dot(p.cross(q)), 1.0 + o.dot(p) + p.dot(q) + q.dot(o));
      }
    }
    const Vec3& x = s.vertices[v];
    m.volume += omega * R * R * R / 3.0;
    m.polar += x.squaredNorm() * omega * R * R * R / 3.0 + 2.0 * x.dot(meanDirection) * std::pow(R, 4) / 4.0 +
               omega * std::pow(R, 5) / 5.0;
  }
  return m;
}

}  // namespace

TEST(MassProperties, PlatonicSolidsMatchSteinerAndTheParallelBodyDecomposition) {
  // Steiner: V = V_core + S R + M R² + 4/3 π R³, M = E·a·(π - δ)/2 (δ the dihedral angle).
  struct Solid {
    const char* kind;
    double volume, area;  // per a³, a²
    int edges;
    double dihedral;
  };
  const double s5 = std::sqrt(5.0);
  const Solid solids[] = {{"tetrahedron", 1 / (6 * std::sqrt(2.0)), std::sqrt(3.0), 6, std::acos(1.0 / 3)},
                          {"cube", 1, 6, 12, kPi / 2},
                          {"octahedron", std::sqrt(2.0) / 3, 2 * std::sqrt(3.0), 12, std::acos(-1.0 / 3)},
                          {"dodecahedron", (15 + 7 * s5) / 4, 3 * std::sqrt(25 + 10 * s5), 30, std::acos(-1 / s5)},
                          {"icosahedron", 5 * (3 + s5) / 12, 5 * std::sqrt(3.0), 30, std::acos(-s5 / 3)}};
  const double a = 1.0, R = 0.2;
  for (const Solid& solid : solids) {
    const double steiner = solid.volume * a * a * a + solid.area * a * a * R +
                           solid.edges * a * (kPi - solid.dihedral) / 2 * R * R + 4.0 / 3.0 * kPi * R * R * R;
    const Shape shape = makePlatonic(solid.kind, a, R);
    const PolarMoment ref = sweptPolytope(shape);
    ASSERT_NEAR(ref.volume / steiner, 1.0, 1e-13) << solid.kind;
    // Platonic symmetry makes the inertia isotropic: each moment is (2/3)∫|x|² dV / V.
    const double moment = 2.0 / 3.0 * ref.polar / ref.volume;
    const MassProperties p = compute(shape);
    EXPECT_NEAR(p.volume / steiner, 1.0, kRelative) << solid.kind;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, Vec3::Constant(moment)), kRelative) << solid.kind;
  }
}

namespace {

/// An asymmetric, non-convex R-shape: a solid irregular tetrahedron with an edge sticking out
/// and a lone vertex ball, off the origin.
Shape irregularShape() {
  std::vector<Vec3> v = {Vec3(0.1, 0.2, 0.0), Vec3(1.3, 0.1, 0.2), Vec3(0.4, 1.1, -0.1),
                         Vec3(0.5, 0.4, 0.9), Vec3(2.2, 1.0, 0.7), Vec3(-0.6, 0.9, 0.8)};
  return Shape::build("irregular", 0.25, v, {{1, 4}}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
}

}  // namespace

TEST(MassProperties, PrincipalFrameIsCentredDiagonalAscendingAndFrameIndependent) {
  Shape shape = irregularShape();
  const MassProperties original = computeMassProperties(shape);
  // The same shape rotated and translated arbitrarily has the same volume and moments, and
  // its centre of mass moves with it.
  Shape moved = shape;
  const Mat3 rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.9, Vec3(-2, 0.5, 1).normalized()))
          .toRotationMatrix();
  const Vec3 shift(3.0, -2.0, 5.0);
  moved.transform(shift, rotation);  // x -> rotation (x - shift)
  const MassProperties m = computeMassProperties(moved);
  const double size = std::sqrt(original.principalInertiaPerMass[0]);
  EXPECT_NEAR(m.volume / original.volume, 1.0, kRelative);
  EXPECT_LT(worstRelative(m.principalInertiaPerMass, original.principalInertiaPerMass), kRelative);
  EXPECT_LT((m.centerOfMass - rotation * (original.centerOfMass - shift)).norm(), kRelative * size);

  const MassProperties before = moveToPrincipalFrame(shape);
  EXPECT_NEAR(before.principalAxes.determinant(), 1.0, 1e-12);
  EXPECT_EQ(shape.volume, before.volume);
  EXPECT_EQ(shape.inertiaPerMass, before.principalInertiaPerMass);
  EXPECT_LT(shape.inertiaPerMass[0], shape.inertiaPerMass[1]);
  EXPECT_LT(shape.inertiaPerMass[1], shape.inertiaPerMass[2]);
  const MassProperties after = computeMassProperties(shape);
  EXPECT_LT(after.centerOfMass.norm(), kRelative * size);
  const double largest = after.principalInertiaPerMass[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      EXPECT_LT(std::abs(after.inertiaPerMass(i, j)), kRelative * largest) << i << j;
    }
  EXPECT_LT(worstRelative(after.inertiaPerMass.diagonal(), shape.inertiaPerMass), kRelative);
}

TEST(MassProperties, SlenderObliqueSticksMatchTheCapsuleInTheirFrame) {
  // A capsule of half-length h and radius r along the unit vector a through o is capsuleZ
  // placed by a rotation taking z to a. Oblique to the axes, every second moment of a frame
  // not principal feeds the smallest one (r² beside h²): these are the sticks the
  // integration turns to their axes first. The tensor is compared in the given frame.
  const double r = 0.05;
  const Vec3 o(0.3, -0.2, 0.1);
  for (const Vec3& direction : {Vec3(0.1, 0.8, 0.45), Vec3(0.6, 4.0, 0.4), Vec3(1.0, -7.5, 4.5)}) {
    const Vec3 a = direction.normalized();
    const double h = 0.5 * direction.norm();
    const Mat3 Q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
    const Body ref = capsuleZ(h, r).placed(Q, o);
    const MassProperties p = compute(Shape::build("stick", r, {o - h * a, o + h * a}, {{0, 1}}, {}));
    EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative) << h / r;
    EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative) << h / r;
    const double largest = ref.principalMoments()[2];
    EXPECT_LT((p.inertiaPerMass - ref.inertiaPerMass()).cwiseAbs().maxCoeff(), kRelative * largest) << h / r;
    EXPECT_LT((p.centerOfMass - o).norm(), kRelative * r) << h / r;
    EXPECT_NEAR(std::abs(p.principalAxes.col(0).dot(a)), 1.0, kRelative) << h / r;
  }
}

TEST(MassProperties, PiecesFarApartAddUp) {
  // A ball and an oblique stick 9 apart with no edge between them: the grain's moments are
  // the sum of the two bodies' (their R-shapes are disjoint), about the common centre.
  const double r = 0.05, h = 0.5;
  const Vec3 ballCentre(-0.5, -0.5, -0.5), stickCentre(0.5, -8.0, 4.0), a = Vec3(1, 2, 2).normalized();
  const Mat3 Q = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), a).toRotationMatrix();
  Body ref = capsuleZ(0.0, r).placed(Mat3::Identity(), ballCentre);
  ref.add(capsuleZ(h, r).placed(Q, stickCentre));
  const MassProperties p =
      compute(Shape::build("apart", r, {stickCentre - h * a, ballCentre, stickCentre + h * a}, {{0, 2}}, {}));
  EXPECT_NEAR(p.volume / ref.volume, 1.0, kRelative);
  EXPECT_LT(worstRelative(p.principalInertiaPerMass, ref.principalMoments()), kRelative);
  EXPECT_LT((p.centerOfMass - ref.centre()).norm(), kRelative * r);
  // Two balls 9 apart: 2/5 R² about the line of centres, 2/5 R² + (9/2)² across it.
  const MassProperties balls = compute(Shape::build("balls", r, {Vec3(0, 0, 0), Vec3(9, 0, 0)}, {}, {}));
  EXPECT_LT(worstRelative(balls.principalInertiaPerMass, Vec3(0.4 * r * r, 0.4 * r * r + 20.25, 0.4 * r * r + 20.25)),
            kRelative);
}

TEST(MassProperties, IsDeterministic) {
  const Shape s = makeHexapod(0.6, 0.5);
  const MassProperties a = computeMassProperties(s), b = computeMassProperties(s);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.inertiaPerMass, b.inertiaPerMass);
}

TEST(MassProperties, RejectsAToleranceItCannotMeet) {
  EXPECT_THROW(computeMassProperties(makeSphere(1.0), 0.0), ShapeError);
  EXPECT_THROW(computeMassProperties(makeSphere(1.0), 1e-16), ShapeError);
  EXPECT_THROW(computeMassProperties(makeSphere(1.0), std::nan("")), ShapeError);
}
