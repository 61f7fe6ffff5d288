// The sub-element Verlet list (contact/feature_pair_list) against the full narrow phase:
// while no grain has moved its skeleton by more than the skin in total, examining only the
// candidates gives exactly the contacts of examining every feature pair; and the rebuild
// criterion sees rotations, not only translations.
#include <gtest/gtest.h>

#include <random>

#include "contact/feature_pair_list.hpp"
#include "contact/narrow_phase.hpp"
#include "geometry/shape_generators.hpp"
#include "support/contact_comparison.hpp"
#include "support/skeleton_sampling.hpp"

using namespace rdem;

namespace {

std::vector<Shape> shapes() {
  std::vector<Shape> s;
  s.push_back(makeSphere(0.5));
  s.push_back(makeSpherocylinder(2.0, 0.5));
  s.push_back(makeHexapod(2.0, 0.5));   // alpha = 3
  s.push_back(makeHexapod(0.5, 0.5));   // alpha = 1.5
  s.push_back(makePentagon(1.0, 0.5));  // alpha = 2
  s.push_back(makePentagon(4.0, 0.5));  // alpha = 5
  s.push_back(makeBox(Vec3(1.0, 0.6, 0.3), 0.1));
  s.push_back(makePlatonic("dodecahedron", 1.0, 0.1));
  return s;
}

/// A rigid motion of a grain that moves none of its skeleton points by more than `budget`.
void moveWithin(double budget, double skeletonRadius, std::mt19937_64& rng, Vec3& x, Quat& q) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double share = unit(rng);  // how much of the budget goes to translation
  x += share * budget * unit(rng) * rdem::support::randomUnitVector(rng);
  // A point skeleton (a sphere) may turn freely.
  const double angle = skeletonRadius > 0.0 ? (1.0 - share) * budget * unit(rng) / skeletonRadius : unit(rng);
  q = Quat(Eigen::AngleAxisd(angle, rdem::support::randomUnitVector(rng))) * q;
}

struct Counts {
  int configurations = 0, differing = 0, changed = 0;
};

/// Build the candidates at random close poses with range `buildSkin`, move both grains
/// within `skin` / 2 each, and compare the candidate narrow phase with the full one.
Counts compareAfterMotion(double buildSkin, double skin, unsigned seed) {
  const std::vector<Shape> all = shapes();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Counts n;
  for (size_t ia = 0; ia < all.size(); ++ia)
    for (size_t ib = ia; ib < all.size(); ++ib)
      for (int k = 0; k < 40; ++k) {
        const Shape& A = all[ia];
        const Shape& B = all[ib];
        PosedShapeCache posed;
        posed.reserve({&A, &B});
        Vec3 xa = Vec3::Zero(), xb;
        Quat qa = rdem::support::randomRotation(rng), qb = rdem::support::randomRotation(rng);
        // Place b along a random direction where the surfaces are about to touch: the gap
        // (skeleton distance - R_a - R_b) is drawn in [-0.2, 1] x (R_a + R_b) / 4 and
        // found by bisection on the centre distance.
        const Vec3 direction = rdem::support::randomUnitVector(rng);
        const double targetGap = (-0.2 + 1.2 * unit(rng)) * 0.25 * (A.radius + B.radius);
        posed.update(0, xa, qa);
        double lo = 0.0, hi = A.boundingRadius + B.boundingRadius;
        for (int it = 0; it < 50; ++it) {
          const double mid = 0.5 * (lo + hi);
          posed.update(1, mid * direction, qb);
          (rdem::support::gapOfFirstTwo(posed) < targetGap ? lo : hi) = mid;
        }
        xb = hi * direction;
        posed.update(1, xb, qb);
        FeaturePairList list;
        list.setSkin(buildSkin);
        list.build({{0, 1}}, posed);
        std::vector<ContactGeometry> before;
        findContacts(posed.view(0), posed.view(1), 0.0, before);

        moveWithin(0.49 * skin, A.boundingRadius - A.radius, rng, xa, qa);
        moveWithin(0.49 * skin, B.boundingRadius - B.radius, rng, xb, qb);
        posed.update(0, xa, qa);
        posed.update(1, xb, qb);
        std::vector<ContactGeometry> full, fromCandidates;
        findContacts(posed.view(0), posed.view(1), 0.0, full);
        findContacts(posed.view(0), posed.view(1), 0.0, list.begin(0), list.end(0), fromCandidates);
        // Deep interpenetration (skeletons crossing) is beyond any admissible overlap.
        bool admissible = true;
        for (const ContactGeometry& c : full) admissible &= -c.overlap < std::min(A.radius, B.radius);
        if (!admissible) continue;
        ++n.configurations;
        n.differing += !rdem::support::identicalContacts(full, fromCandidates);
        n.changed += full.size() != before.size();
      }
  return n;
}

}  // namespace

TEST(FeaturePairList, CandidatesGiveTheFullNarrowPhaseWhileTheSkinHolds) {
  const double skin = 0.1;
  const Counts n = compareAfterMotion(skin, skin, 20261213);
  EXPECT_GT(n.configurations, 600);
  EXPECT_EQ(n.differing, 0) << "of " << n.configurations;
  // The motions matter: in many configurations contacts appeared or vanished.
  EXPECT_GT(n.changed, n.configurations / 20);
  RecordProperty("configurations", n.configurations);
  RecordProperty("changed", n.changed);
}

TEST(FeaturePairList, CandidatesWithoutSkinMissContactsAfterTheSameMotions) {
  // The control of the test above: a list built with no skin is not enough, so the
  // comparison does detect missing candidates.
  const Counts n = compareAfterMotion(0.0, 0.1, 20261213);
  EXPECT_GT(n.differing, n.configurations / 50);
  RecordProperty("configurations", n.configurations);
  RecordProperty("differing", n.differing);
}

TEST(FeaturePairList, RotationAboutTheCentreTriggersARebuild) {
  const Shape hexapod = makeHexapod(4.0, 0.5);  // arm tips 2 from the centre
  PosedShapeCache posed;
  posed.reserve({&hexapod, &hexapod});
  const Vec3 x0 = Vec3::Zero(), x1(3.0, 0.0, 0.0);
  posed.update(0, x0, Quat::Identity());
  posed.update(1, x1, Quat::Identity());
  FeaturePairList list;
  list.setSkin(0.2);
  EXPECT_TRUE(list.needsRebuild(posed));  // never built
  list.build({{0, 1}}, posed);
  EXPECT_FALSE(list.needsRebuild(posed));
  // Turning grain 0 in place by 0.05 rad moves its tips by about 2 * 0.05 = 0.1 < 0.2.
  posed.update(0, x0, Quat(Eigen::AngleAxisd(0.05, Vec3::UnitZ())));
  EXPECT_FALSE(list.needsRebuild(posed));
  // Turning it further, with its centre still fixed, moves them by about 0.3 > 0.2.
  posed.update(0, x0, Quat(Eigen::AngleAxisd(0.15, Vec3::UnitZ())));
  EXPECT_TRUE(list.needsRebuild(posed));
}
