// With e_n = 1 and mu = 0 the contact law is conservative (a linear spring whose force
// vanishes at first touch), so kinetic + elastic energy must be conserved through many
// collisions of non-spherical grains, up to the error of velocity Verlet: a bounded,
// non-drifting error of order (w0 dt)^2 of the energy in the springs. The test measures
// the largest relative deviation over the run at two time steps and requires second-order
// convergence (ratio > 3 when dt halves, 4 expected; the maximum over a run of random
// collisions is noisier than a single collision) and a bound (w0 dt)^2.
//
// Solid polyhedra (cubes) are not in this list: when a vertex lies over a face and an edge
// leaving that vertex starts to reach past the face's boundary edge, the edge-edge contact
// appears with a finite overlap (see contact/narrow_phase.hpp) and energy is not conserved
// at O(dt^2) through such events.
#include <gtest/gtest.h>

#include <cmath>

#include "io/shape_input.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

namespace {

CaseDescription gasOf(const ShapeSpec& spec, int count) {
  CaseDescription c;
  c.shapes.push_back(makePreparedShape(spec));
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 1.0;
  law.friction = 0.0;
  c.law = law;
  c.density = 1.0;
  c.seed = 3;
  RandomInsertion in;
  in.shape = 0;
  in.count = count;
  in.boxMin = Vec3::Constant(-2.5);
  in.boxMax = Vec3::Constant(2.5);
  in.maxSpeed = 1.0;
  in.maxAngularSpeed = 2.0;
  c.insertions.push_back(in);
  for (int k = 0; k < 3; ++k) {
    c.walls.push_back(Wall{-2.5 * Vec3::Unit(k), Vec3::Unit(k), Vec3::Zero()});
    c.walls.push_back(Wall{2.5 * Vec3::Unit(k), -Vec3::Unit(k), Vec3::Zero()});
  }
  return c;
}

struct EnergyRun {
  double maxRelativeError;
  long stepsWithContacts;
};

EnergyRun run(const CaseDescription& c, double stepsPerCollision, double duration) {
  Simulation sim;
  setUpSimulation(c, sim);
  sim.setTimeStep(sim.shortestCollisionTime() / stepsPerCollision);
  sim.initialize();
  const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
  EnergyRun r{0.0, 0};
  const long steps = static_cast<long>(duration / sim.timeStep());
  for (long n = 0; n < steps; ++n) {
    sim.step();
    r.maxRelativeError = std::max(r.maxRelativeError, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
    r.stepsWithContacts += sim.grainContacts().size() + sim.wallContacts().size() > 0;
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
  const CaseDescription c = gasOf(spec, 30);
  const double stepsPerCollision = 50.0;
  const EnergyRun coarse = run(c, stepsPerCollision, 5.0);
  const EnergyRun fine = run(c, 2.0 * stepsPerCollision, 5.0);
  // Many collisions happened: contacts were present during a good part of the run.
  EXPECT_GT(coarse.stepsWithContacts, 1000);
  const double w0dt = kPi / stepsPerCollision;  // per step, for the stiffest contact
  EXPECT_LT(coarse.maxRelativeError, w0dt * w0dt);
  EXPECT_LT(fine.maxRelativeError, coarse.maxRelativeError / 3.0)
      << "coarse " << coarse.maxRelativeError << " fine " << fine.maxRelativeError;
}

INSTANTIATE_TEST_SUITE_P(NonSphericalGrains, EnergyConservation,
                         ::testing::Values("spherocylinder", "hexapod", "pentagon"));
