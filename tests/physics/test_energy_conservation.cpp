// With e_n = 1 and mu = 0 the contact law is conservative (a linear spring whose force
// vanishes at first touch), so kinetic + elastic energy must be conserved through many
// collisions of non-spherical grains, up to the error of velocity Verlet: a bounded,
// non-drifting error of order (w0 dt)^2 of the energy in the springs. The test measures
// the largest relative deviation over a run: through many collisions it must stay below
// (w0 dt)^2, and it must shrink at second order. The error a collision leaves has a
// random prefactor (the contact begins at a random point within a step, and its first
// overlap, up to v dt, is a random fraction of the O(dt^2) error), and many-body runs at
// different steps soon follow different paths (chaos), so the order is measured on 40
// independent binary collisions with random orientations, offsets and spins: the mean
// of their largest errors, against dt over a factor 16, must have a log-log slope above
// 1.8 (2 expected; a first-order error would give 1).
//
// Shapes with faces used to break this (contact/narrow_phase.hpp, "Blended handovers"):
// an edge-edge contact appeared or vanished at an end vertex lying over the other grain's
// face, a jump of k delta^2 / 2 that did not shrink with dt (pentagons: slope 0.84). With
// the blended handovers they are second order like the others; rounded cubes, whose many
// corners and edges meet faces in every collision, are the sharpest check (slope 0.04 with
// the blend band shrunk to 1e-9 R, 1.96 with it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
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
  in.region.boxMin = Vec3::Constant(-half);
  in.region.boxMax = Vec3::Constant(half);
  in.maxSpeed = 1.0;
  in.maxAngularSpeed = 2.0;
  c.insertions.push_back(in);
  for (int k = 0; k < 3; ++k) {
    c.boundaries.push_back(Wall{-half * Vec3::Unit(k), Vec3::Unit(k), Vec3::Zero()});
    c.boundaries.push_back(Wall{half * Vec3::Unit(k), -Vec3::Unit(k), Vec3::Zero()});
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
    for (const Contact& k : sim.boundaryContacts().contacts()) now.insert({k.i, -1 - k.j});
    for (const auto& p : now) r.collisions += touching.count(p) == 0;
    touching.swap(now);
  }
  return r;
}

/// Mean over 40 random binary collisions (relative speed 1, random orientations, impact
/// offsets and spins) of the largest relative energy error during and after each.
double meanBinaryCollisionError(const ShapeSpec& spec, double stepsPerCollision) {
  const Shape shape = makePreparedShape(spec);
  std::mt19937_64 rng(99);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto rotation = [&] { return Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized(); };
  double sum = 0.0;
  int collisions = 0;
  while (collisions < 40) {
    Simulation sim;
    LinearSpringDashpot law;
    law.normalStiffness = 1e4;
    law.restitution = 1.0;
    sim.setForceLaw(law);
    const int s = sim.addShape(shape);
    const double reach = 2.0 * shape.boundingRadius;
    const Vec3 offset(reach + 0.05, 0.6 * shape.boundingRadius * unit(rng), 0.6 * shape.boundingRadius * unit(rng));
    sim.addGrain(s, Vec3::Zero(), rotation(), Vec3(0.5, 0, 0), Vec3(unit(rng), unit(rng), unit(rng)));
    sim.addGrain(s, offset, rotation(), Vec3(-0.5, 0, 0), Vec3(unit(rng), unit(rng), unit(rng)));
    sim.setTimeStep(sim.shortestCollisionTime() / stepsPerCollision);
    sim.initialize();
    const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
    double worst = 0.0;
    bool touched = false;
    const long steps = static_cast<long>(2.0 * reach / sim.timeStep());  // long enough to pass each other
    long apart = 0;  // steps since the last contact, once they have touched
    for (long n = 0; n < steps && apart < 50; ++n) {
      sim.step();
      const bool inContact = sim.grainContacts().size() > 0;
      touched = touched || inContact;
      apart = touched && !inContact ? apart + 1 : 0;
      worst = std::max(worst, std::abs(sim.kineticEnergy() + sim.elasticEnergy() - e0) / e0);
    }
    if (!touched) continue;  // they missed each other: draw again
    sum += worst;
    ++collisions;
  }
  return sum / collisions;
}

class EnergyConservation : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(EnergyConservation, ElasticFrictionlessCollisionsConserveEnergyAtSecondOrder) {
  ShapeSpec spec;
  spec.kind = GetParam();
  spec.alpha = 3.0;
  spec.diameter = 0.4;
  spec.edge = 0.4;  // the cube's; the others use alpha
  const double stepsPerCollision = 50.0;
  const double w0dt = kPi / stepsPerCollision;  // per step, for the stiffest contact
  // Many collisions: 30 grains for 5 time units.
  const EnergyRun many = run(gasOf(spec, 30, 1), stepsPerCollision, 5.0);
  EXPECT_GT(many.collisions, 80);
  EXPECT_LT(many.maxRelativeError, w0dt * w0dt);
  // Order: the mean over random binary collisions of the largest relative error.
  const double coarse = meanBinaryCollisionError(spec, 25.0), fine = meanBinaryCollisionError(spec, 400.0);
  const double slope = std::log(coarse / fine) / std::log(16.0);
  std::printf("%s: mean-error slope %.3f (%.3g at pi/25, %.3g at pi/400)\n", GetParam(), slope, coarse, fine);
  EXPECT_GT(slope, 1.8) << "mean error " << coarse << " at w0 dt = pi/25, " << fine << " at pi/400";
}

INSTANTIATE_TEST_SUITE_P(NonSphericalGrains, EnergyConservation,
                         ::testing::Values("spherocylinder", "hexapod", "pentagon", "cube"));
