// Coordination's overlap statistics: over all force-carrying grain contacts, and over the
// contacts whose two grains lie in the core ball (analysis/coordination.hpp). Two pairs of
// spheres pressed together by hand, at known depths, one pair in the core and one outside.
#include <gtest/gtest.h>

#include "analysis/coordination.hpp"
#include "io/shape_input.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

namespace {

/// Spheres of diameter 1: a pair at the origin overlapping by `coreDepth`, a pair 10 away
/// overlapping by `outerDepth`, and a lone sphere between them, in the core, touching nothing.
CaseDescription twoPressedPairs(double coreDepth, double outerDepth) {
  ShapeSpec spec;
  spec.kind = "sphere";
  spec.diameter = 1.0;
  CaseDescription c;
  c.shapes.push_back(makePreparedShape(spec));
  c.duration = 1.0;
  const auto place = [&](double x) {
    GrainPlacement g;
    g.position = Vec3(x, 0.0, 0.0);
    c.grains.push_back(g);
  };
  place(-0.5 + coreDepth / 2);
  place(0.5 - coreDepth / 2);
  place(4.0);
  place(10.0);
  place(11.0 - outerDepth);
  return c;
}

}  // namespace

TEST(Coordination, CoreOverlapsCountOnlyContactsBetweenTwoCoreGrains) {
  const double coreDepth = 0.01, outerDepth = 0.05;
  Simulation sim;
  setUpSimulation(twoPressedPairs(coreDepth, outerDepth), sim);
  sim.initialize();
  ASSERT_EQ(sim.grainContacts().size(), 2u);
  const Coordination z = measureCoordination(sim, Vec3::Zero(), 5.0);
  EXPECT_NEAR(z.maxOverlap, outerDepth, 1e-12);
  EXPECT_NEAR(z.meanOverlap, (coreDepth + outerDepth) / 2, 1e-12);
  EXPECT_NEAR(z.maxOverlapCore, coreDepth, 1e-12);
  EXPECT_NEAR(z.meanOverlapCore, coreDepth, 1e-12);
  // No core ball (radius 0): the core statistics are those of all grains.
  const Coordination all = measureCoordination(sim, Vec3::Zero(), 0.0);
  EXPECT_NEAR(all.maxOverlapCore, outerDepth, 1e-12);
  EXPECT_NEAR(all.meanOverlapCore, all.meanOverlap, 1e-12);
}

// A contact with one grain inside the core ball and one outside is not a core contact.
TEST(Coordination, AContactAcrossTheCoreBoundaryIsNotACoreContact) {
  Simulation sim;
  setUpSimulation(twoPressedPairs(0.02, 0.03), sim);
  sim.initialize();
  // The origin pair's centres are at x = -0.49 and +0.49: a ball of radius 0.495 around
  // x = -0.19 holds only the first (0.30 away; the second is 0.68 away).
  const Coordination z = measureCoordination(sim, Vec3(-0.19, 0.0, 0.0), 0.495);
  EXPECT_NEAR(z.maxOverlap, 0.03, 1e-12);
  EXPECT_EQ(z.maxOverlapCore, 0.0);
  EXPECT_EQ(z.meanOverlapCore, 0.0);
}

// f of isostaticity per shape: contact normals pass through the skeleton, so a sphere's
// rotations are free (3 left), a spherocylinder's spin about its axis too (5), and any
// skeleton that is not on one line is held in all six (hexapods, plates, polyhedra).
TEST(Coordination, FrictionlessDegreesOfFreedomFollowTheSkeleton) {
  const auto of = [](const std::string& kind, double alpha) {
    rdem::ShapeSpec spec;
    spec.kind = kind;
    spec.alpha = alpha;
    spec.diameter = 1.0;
    return rdem::frictionlessDegreesOfFreedom(rdem::makePreparedShape(spec));
  };
  EXPECT_EQ(of("sphere", 1.0), 3);
  EXPECT_EQ(of("spherocylinder", 3.0), 5);
  EXPECT_EQ(of("hexapod", 2.0), 6);
  EXPECT_EQ(of("pentagon", 3.0), 6);
  rdem::Shape chain;  // three collinear vertices: still a line
  chain.radius = 0.1;
  chain.vertices = {rdem::Vec3(0, 0, 0), rdem::Vec3(1, 1, 0), rdem::Vec3(2, 2, 0)};
  EXPECT_EQ(rdem::frictionlessDegreesOfFreedom(chain), 5);
  chain.vertices.push_back(rdem::Vec3(2, 2, 0.5));
  EXPECT_EQ(rdem::frictionlessDegreesOfFreedom(chain), 6);
}
