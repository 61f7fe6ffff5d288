// Candidate skips (CandidateSkips in contact/narrow_phase.hpp) against the narrow phase that
// examines every candidate: over a run of small rigid motions, passing over the candidates
// whose clearance the grains' travel has not used up gives exactly the same contacts, while
// most candidates are in fact passed over; and the comparison does catch a skip that trusts
// a clearance for too long.
#include <gtest/gtest.h>

#include <cmath>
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
  s.push_back(makeSpherocylinder(2.0, 0.5));
  s.push_back(makeHexapod(2.0, 0.5));   // alpha = 3
  s.push_back(makePentagon(1.0, 0.5));  // alpha = 2
  s.push_back(makePentagon(4.0, 0.5));  // alpha = 5
  s.push_back(makeBox(Vec3(1.0, 0.6, 0.3), 0.1));
  s.push_back(makePlatonic("dodecahedron", 1.0, 0.1));
  return s;
}

struct Counts {
  long steps = 0, differing = 0, examined = 0, skipped = 0;
};

/// Random close pairs; the candidates built with `skin`; then `moves` rigid steps of
/// random size, each grain's travel staying below skin / 2 in all, and at each step the
/// narrow phase with skips against the one without. `trust` scales the travel the skips
/// are told of (1: the truth; below 1, a skip that outlives its clearance).
Counts compareOverMotion(double skin, double trust, unsigned seed) {
  const std::vector<Shape> all = shapes();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Counts n;
  for (size_t ia = 0; ia < all.size(); ++ia)
    for (size_t ib = ia; ib < all.size(); ++ib)
      for (int k = 0; k < 30; ++k) {
        const Shape& A = all[ia];
        const Shape& B = all[ib];
        PosedShapeCache posed;
        posed.reserve({&A, &B});
        Vec3 x[2] = {Vec3::Zero(), Vec3::Zero()};
        Quat q[2] = {rdem::support::randomRotation(rng), rdem::support::randomRotation(rng)};
        // b along a random direction, its gap drawn in [-0.2, 1] x (R_a + R_b) / 4.
        const Vec3 direction = rdem::support::randomUnitVector(rng);
        const double targetGap = (-0.2 + 1.2 * unit(rng)) * 0.25 * (A.radius + B.radius);
        posed.update(0, x[0], q[0]);
        double lo = 0.0, hi = A.boundingRadius + B.boundingRadius;
        for (int it = 0; it < 50; ++it) {
          const double mid = 0.5 * (lo + hi);
          posed.update(1, mid * direction, q[1]);
          (rdem::support::gapOfFirstTwo(posed) < targetGap ? lo : hi) = mid;
        }
        x[1] = hi * direction;
        posed.update(1, x[1], q[1]);
        FeaturePairList list;
        list.setSkin(skin);
        list.build({{0, 1}}, posed);
        std::vector<double> until(list.size(), 0.0);
        double travel[2] = {0.0, 0.0};
        // Each grain drifts towards the other and turns, steadily, with a random speed, so
        // that gaps close over the run (new contacts appear), and stops before its travel
        // reaches skin / 2.
        const double skeletonRadius[2] = {A.boundingRadius - A.radius, B.boundingRadius - B.radius};
        Vec3 drift[2], axis[2];
        double spin[2];
        const int moves = 40;
        for (int g = 0; g < 2; ++g) {
          const double perMove = 0.49 * skin / moves * (0.2 + 0.8 * unit(rng));
          const double share = unit(rng);
          const Vec3 towards = (g == 0 ? direction : Vec3(-direction)) + 0.5 * rdem::support::randomUnitVector(rng);
          drift[g] = share * perMove * towards.normalized();
          axis[g] = rdem::support::randomUnitVector(rng);
          spin[g] = (1.0 - share) * perMove / skeletonRadius[g];
        }
        for (int m = 0; m < moves; ++m) {
          for (int g = 0; g < 2; ++g) {
            x[g] += drift[g];
            q[g] = (Quat(Eigen::AngleAxisd(spin[g], axis[g])) * q[g]).normalized();
            travel[g] += std::sqrt(posed.update(g, x[g], q[g]));
          }
          if (travel[0] + travel[1] >= skin) break;  // the list itself would be rebuilt
          CandidateSkips skips{trust * (travel[0] + travel[1]), until.data(), 0.0};
          for (double u : until) n.skipped += skips.travel < u;
          n.examined += static_cast<long>(until.size());
          std::vector<ContactGeometry> withSkips, every;
          findContacts(posed.view(0), posed.view(1), 0.0, list.begin(0), list.end(0), withSkips, &skips);
          findContacts(posed.view(0), posed.view(1), 0.0, list.begin(0), list.end(0), every);
          // Deep interpenetration (skeletons crossing) is beyond any admissible overlap.
          bool admissible = true;
          for (const ContactGeometry& c : every) admissible &= -c.overlap < std::min(A.radius, B.radius);
          if (!admissible) break;
          ++n.steps;
          n.differing += !rdem::support::identicalContacts(withSkips, every);
        }
      }
  return n;
}

}  // namespace

TEST(CandidateSkips, GiveTheContactsOfExaminingEveryCandidate) {
  const Counts n = compareOverMotion(0.1, 1.0, 20261217);
  EXPECT_GT(n.steps, 10000);
  EXPECT_EQ(n.differing, 0) << "of " << n.steps << " steps";
  // Not vacuous: most candidates are passed over at most steps.
  EXPECT_GT(n.skipped, n.examined / 2) << n.skipped << " of " << n.examined;
  RecordProperty("steps", static_cast<int>(n.steps));
  RecordProperty("skipped_share_percent", static_cast<int>(100 * n.skipped / n.examined));
}

TEST(CandidateSkips, TrustingAClearanceTooLongMissesContacts) {
  // The control: told of only half the travel, the skips keep passing over candidates that
  // have come within reach, and the comparison sees it.
  const Counts n = compareOverMotion(0.1, 0.5, 20261217);
  EXPECT_GT(n.differing, n.steps / 200) << "of " << n.steps << " steps";
  RecordProperty("differing", static_cast<int>(n.differing));
}
