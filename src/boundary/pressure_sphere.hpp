// The pressure-controlled spherical membrane of the radial compaction (paper, eq. 6; a
// boundary of boundary/boundary.hpp): a
// sphere of centre c and radius R(t) holding the grains inside, pressed inward by the
// pressure p and pushed outward by the grains. Its radius obeys
//     M R'' = F_out - p 4 pi R^2,
// where F_out = sum of the normal forces the grains exert on it, counted positive
// outward (the paper writes sum f_i + p 4 pi R^2 = M R'' with f_i the grains' forces and the
// pressure term counted inward). Equilibrium: F_out = p 4 pi R^2.
// Optional damping: with terminalSpeed v* > 0 the term -(p 4 pi R^2 / v*) R' is added, so
// that the membrane closing on the dilute initial gas never moves faster than v* under the
// pressure alone (else it reaches speeds whose impacts crush the grains). It vanishes at
// rest, so the final equilibrium is that of eq. 6; v* = 0 gives eq. 6 exactly.
// Integration: the damping terms that depend on R' itself (the v* term and the dashpots of
// the membrane's own contacts, C = -dF_out/dR') are taken implicitly in each half kick
// (backward Euler on R'). Explicitly they are unstable once C dt / M > 2: a light membrane
// held by a few hundred dashpots chatters with period two and is never in equilibrium
// (pentagons, Np = 300, dt = t_col/12.5; docs/history.md, "Choosing the defaults"). M is
// fictitious (the paper's) and only the equilibrium F_out = p 4 pi R^2 matters: it is kept.
// Contacts: a grain touches the inner surface only at skeleton vertices (the distance to
// the centre is convex, so on a segment or a convex polygon it is largest at a corner);
// the normal points from the membrane into the grain (towards the centre); overlap < 0
// means the grain crosses the surface.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "contact/contact_geometry.hpp"
#include "contact/posed_shape.hpp"

namespace rdem {

struct BoundaryLoad;

struct PressureSphere {
  static constexpr const char* name = "pressure_sphere";
  static constexpr bool takesLoad = true;  ///< F_out drives R (eq. 6)
  Vec3 center = Vec3::Zero();
  double radius = 1.0;          ///< R
  double radialVelocity = 0.0;  ///< R', > 0 when expanding
  double mass = 1.0;            ///< fictitious mass M
  double pressure = 0.0;        ///< p >= 0, pushes inward
  double terminalSpeed = 0.0;   ///< v* of the optional damping; 0: none
  double outwardForce = 0.0;    ///< F_out from the grains at the last force evaluation
  /// C = -dF_out/dR' at the last force evaluation: the dashpots of the membrane contacts
  /// whose force is not clamped at zero.
  double contactDamping = 0.0;
  double velocityAtForces = 0.0;  ///< the R' that F_out was evaluated with

  double area() const;
  /// Velocity of the surface at world point x (radial).
  Vec3 surfaceVelocity(const Vec3& x) const;
  /// Volume enclosed, 4/3 pi R^3.
  double volume() const;

  /// Append the vertex-membrane contacts of a posed grain with overlap below `range`.
  int findContacts(const PosedShape& grain, double range, std::vector<ContactGeometry>& out) const;
  Vec3 velocityAt(const Vec3& x) const { return surfaceVelocity(x); }
  /// The two halves of the velocity-Verlet step of R, run with the grains' (stages 1, 2, 7);
  /// the half kick is implicit in R' for the damping (see above).
  void halfKick(double dt);
  void drift(double dt) { radius += dt * radialVelocity; }
  /// F_out = the sum of the normal forces, C = the sum of their dashpots, at this R'.
  void takeLoad(const BoundaryLoad& load);
  std::optional<std::string> failure() const;
  std::string deepOverlapHint() const;
  std::string label(int) const { return "the pressure sphere"; }
  /// A contracting, damped, loaded membrane, for the contract tests over every boundary.
  static PressureSphere example();
  template <class Archive>
  void archive(Archive& a) {
    a(center);
    for (double* v : {&radius, &radialVelocity, &mass, &pressure, &terminalSpeed, &outwardForce, &contactDamping,
                      &velocityAtForces})
      a(*v);
  }
};

}  // namespace rdem
