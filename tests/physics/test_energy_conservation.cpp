// With e_n = 1 and mu = 0 the contact law is conservative (a linear spring whose force
// vanishes at first touch), so kinetic + elastic energy must be conserved through many
// collisions of non-spherical grains, up to the error of velocity Verlet: a bounded,
// non-drifting error of order (w0 dt)^2 of the energy in the springs. The test measures
// the largest relative deviation over a run: through many collisions it must stay below
// (w0 dt)^2, and it must shrink at second order. The prefactor of the error varies from
// run to run (a contact begins at a random point within a step, and its first overlap,
// up to v dt, is a random fraction of the O(dt^2) error), so the order is measured as
// the slope of log(error) against log(dt) over a factor 16 in dt: 2 expected, more than
// 1.7 required (a prefactor varying by 2x moves the slope by 0.25); a first-order error
// would give 1. The order is measured on short runs of a few grains, where the runs at
// all time steps see the same collisions (many-body collisions are chaotic).
//
// Solid polyhedra (cubes) are not in this list: when a vertex lies over a face and an edge
// leaving that vertex starts to reach past the face's boundary edge, the edge-edge contact
// appears with a finite overlap (see contact/narrow_phase.hpp) and energy is not conserved
// at O(dt^2) through such events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include "io/shape_input.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

namespace {

CaseDescription gasOf(const ShapeSpec& spec, int count, std::uint64_t seed, double half = 2.5) {
  CaseDescription c;
  c.shapes.push_back(makePreparedShape(spec));
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 1.0;
  law.friction = 0.0;
  c.law = law;
  c.density = 1.0;
  c.seed = seed;
  RandomInsertion in;
  in.shape = 0;
  in.count = count;
  in.boxMin = Vec3::Constant(-half);
  in.boxMax = Vec3::Constant(half);
  in.maxSpeed = 1.0;
  in.maxAngularSpeed = 2.0;
  c.insertions.push_back(in);
  for (int k = 0; k < 3; ++k) {
    c.walls.push_back(Wall{-half * Vec3::Unit(k), Vec3::Unit(k), Vec3::Zero()});
    c.walls.push_back(Wall{half * Vec3::Unit(k), -Vec3::Unit(k), Vec3::Zero()});
  }
  return c;
}

struct EnergyRun {
  double maxRelativeError;
  long collisions;  // contacts that began (grain-grain and grain-wall)
};

EnergyRun run(const CaseDescription& c, double stepsPerCollision, double duration) {
  Simulation sim;
  setUpSimulation(c, sim);
  sim.setTimeStep(sim.shortestCollisionTime() / stepsPerCollision);
  sim.initialize();
  const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
  EnergyRun r{0.0, 0};
  // A collision begins when a grain pair (or grain and wall) gets its first contact.
  std::set<std::pair<int, int>> touching, now;
  const long steps = static_cast<long>(duration / sim.timeStep());
  for (long n = 0; n < steps; ++n) {
    sim.step();
    r.maxRelativeError = std::max(r.maxRelativeError, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
    now.clear();
    for (const Contact& k : sim.grainContacts().contacts()) now.insert({k.i, k.j});
    for (const Contact& k : sim.wallContacts().contacts()) now.insert({k.i, -1 - k.j});
    for (const auto& p : now) r.collisions += touching.count(p) == 0;
    touching.swap(now);
  }
  return r;
}

class EnergyConservation : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(EnergyConservation, ElasticFrictionlessCollisionsConserveEnergyAtSecondOrder) {
  ShapeSpec spec;
  spec.kind = GetParam();
  spec.alpha = 3.0;
  spec.diameter = 0.4;
  const double stepsPerCollision = 50.0;
  const double w0dt = kPi / stepsPerCollision;  // per step, for the stiffest contact
  // Many collisions: 30 grains for 5 time units.
  const EnergyRun many = run(gasOf(spec, 30, 1), stepsPerCollision, 5.0);
  EXPECT_GT(many.collisions, 80);
  EXPECT_LT(many.maxRelativeError, w0dt * w0dt);
  // Order: a few grains, a few collisions, the same ones at every time step.
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const CaseDescription c = gasOf(spec, 8, seed, 1.5);
    const EnergyRun coarse = run(c, 25.0, 2.0);
    const EnergyRun fine = run(c, 400.0, 2.0);
    ASSERT_GT(coarse.collisions, 2);
    EXPECT_EQ(coarse.collisions, fine.collisions) << "the runs saw different collisions";
    const double slope = std::log(coarse.maxRelativeError / fine.maxRelativeError) / std::log(16.0);
    EXPECT_GT(slope, 1.7) << "seed " << seed << ": error " << coarse.maxRelativeError << " at w0 dt = pi/25, "
                          << fine.maxRelativeError << " at pi/400";
  }
}

INSTANTIATE_TEST_SUITE_P(NonSphericalGrains, EnergyConservation,
                         ::testing::Values("spherocylinder", "hexapod", "pentagon"));
