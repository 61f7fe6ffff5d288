// The blend weights of contact/handover_blend.hpp: their gradients against central finite
// differences of the weights themselves under small rigid motions of either grain. The
// force loop adds -E grad(weight) to blended contacts, so a wrong gradient would break
// energy conservation (tests/physics/test_energy_conservation.cpp checks that too).
#include <gtest/gtest.h>

#include <random>

#include "contact/contact_weight.hpp"
#include "contact/handover_blend.hpp"
#include "contact/narrow_phase.hpp"
#include "geometry/shape_generators.hpp"
#include "support/posed_grain.hpp"

using namespace rdem;
using rdem::support::poseGrain;

namespace {

struct Pose {
  Quat q;
  Vec3 x;
};

/// Weight of contact c when grain i or j is moved by a translation dx or a small rotation
/// (angle-axis vector) dw about its centre.
double movedWeight(const Shape& A, const Pose& pa, const Shape& B, const Pose& pb, const ContactGeometry& c, bool moveI,
                   const Vec3& dx, const Vec3& dw) {
  Pose a = pa, b = pb;
  Pose& moved = moveI ? a : b;
  moved.x += dx;
  if (dw.norm() > 0.0) moved.q = Quat(Eigen::AngleAxisd(dw.norm(), dw.normalized())) * moved.q;
  const auto ga = poseGrain(A, a.q, a.x), gb = poseGrain(B, b.q, b.x);
  return contactWeight(ga.view(), gb.view(), c).weight;
}

void checkPair(const Shape& A, const Shape& B, int poses, int& blended) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto rotation = [&] { return Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized(); };
  const double h = 1e-7;
  const double width = handoverBlendWidth(A.radius, B.radius);
  for (int k = 0; k < poses; ++k) {
    const Pose pa{rotation(), Vec3::Zero()};
    const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Pose pb{rotation(), dir * (A.boundingRadius + B.boundingRadius) * (0.35 + 0.6 * unit(rng))};
    const auto ga = poseGrain(A, pa.q, pa.x), gb = poseGrain(B, pb.q, pb.x);
    std::vector<ContactGeometry> contacts;
    findContacts(ga.view(), gb.view(), 0.0, contacts);
    for (const ContactGeometry& c : contacts) {
      if (!(c.weight < 1.0f)) continue;
      const ContactWeight w = contactWeight(ga.view(), gb.view(), c);
      EXPECT_NEAR(w.weight, c.weight, 1e-6) << "the narrow phase and contactWeight() disagree";
      if (w.weight < 1e-3 || w.weight > 1.0 - 1e-3) continue;  // next to a kink of the smooth step
      ++blended;
      for (int axis = 0; axis < 3; ++axis) {
        const Vec3 e = h * Vec3::Unit(axis);
        const double dxI = (movedWeight(A, pa, B, pb, c, true, e, Vec3::Zero()) -
                            movedWeight(A, pa, B, pb, c, true, -e, Vec3::Zero())) /
                           (2 * h);
        const double dwI = (movedWeight(A, pa, B, pb, c, true, Vec3::Zero(), e) -
                            movedWeight(A, pa, B, pb, c, true, Vec3::Zero(), -e)) /
                           (2 * h);
        const double dxJ = (movedWeight(A, pa, B, pb, c, false, e, Vec3::Zero()) -
                            movedWeight(A, pa, B, pb, c, false, -e, Vec3::Zero())) /
                           (2 * h);
        const double dwJ = (movedWeight(A, pa, B, pb, c, false, Vec3::Zero(), e) -
                            movedWeight(A, pa, B, pb, c, false, Vec3::Zero(), -e)) /
                           (2 * h);
        // The slopes are up to 1.5 / width; the smooth step's curvature (6 / width^2) bounds
        // the differences' error by about h / width^2.
        const double tolerance = 1e-4 / width;
        EXPECT_NEAR(w.forceOnI[axis], dxI, tolerance) << A.name << "/" << B.name << " type " << int(c.type);
        EXPECT_NEAR(w.torqueOnI[axis], dwI, tolerance) << A.name << "/" << B.name << " type " << int(c.type);
        EXPECT_NEAR(-w.forceOnI[axis], dxJ, tolerance) << A.name << "/" << B.name << " type " << int(c.type);
        EXPECT_NEAR(w.torqueOnJ[axis], dwJ, tolerance) << A.name << "/" << B.name << " type " << int(c.type);
      }
    }
  }
}

}  // namespace

TEST(ContactWeight, GradientsMatchFiniteDifferences) {
  const Shape thick = makePentagon(1.0, 0.5), thin = makePentagon(4.0, 0.5);
  const Shape cube = makePlatonic("cube", 1.0, 0.1), hexapod = makeHexapod(2.0, 0.5);
  int blended = 0;
  checkPair(thick, thick, 4000, blended);
  checkPair(thin, thin, 4000, blended);
  checkPair(cube, cube, 4000, blended);
  checkPair(hexapod, thin, 4000, blended);
  EXPECT_GT(blended, 200);
}

// Two hexapod arms have no cover for any handover (one edge per vertex, no face): their
// contacts are never blended.
TEST(ContactWeight, SticksAreNeverBlended) {
  const Shape hexapod = makeHexapod(2.0, 0.5);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int contacts = 0;
  for (int k = 0; k < 3000; ++k) {
    const auto a = poseGrain(hexapod, Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized(), Vec3::Zero());
    const auto b = poseGrain(hexapod, Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized(),
                             Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized() * 2.0);
    std::vector<ContactGeometry> found;
    findContacts(a.view(), b.view(), 0.0, found);
    for (const ContactGeometry& c : found) EXPECT_EQ(c.weight, 1.0f);
    contacts += static_cast<int>(found.size());
  }
  EXPECT_GT(contacts, 500);
}
