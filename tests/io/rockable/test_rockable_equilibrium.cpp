// A Rockable state at rest stays at rest. Two frictionless rounded cubes stacked under
// gravity on a floor (the top one turned and shifted, so that the contacts between them
// include crossings of edges and corners near the other cube's rim) are relaxed with a
// background drag to static equilibrium, written as a Rockable conf and read back, which
// imports with contact_handover = "paper" as Rockable runs it. Then:
//  - every contact carries f_n = k_n |delta_n| (eq. 1, weight 1), up to the dashpot's force
//    at the residual velocities the bound below allows;
//  - over 1 000 undamped steps the kinetic energy stays at round-off level. A residual
//    force of relative size eps accelerates a grain by eps g, so after T = 1000 dt the
//    kinetic energy is about m (eps g T)^2 / 2. The positions' round-off (1e-16 of 0.5)
//    leaves residual forces of k_n 1e-16 / (m g) = 1e-12 of the weight: with eps = 1e-12,
//    T = 0.28 s, the bound is 5e-24 J, taken as 1e-24 m g d (d = 1.1, the cube's side).
// The same state with the blend (contact/handover_blend.hpp) carries weighted contacts near
// the rims: their forces are not k_n |delta_n|, and the cubes start to move.
#include <gtest/gtest.h>

#include "support/scratch_directory.hpp"

#include <cmath>

#include "io/rockable/rockable_export.hpp"
#include "io/rockable/rockable_import.hpp"
#include "io/shape_input.hpp"
#include "physics/energy.hpp"
#include "simulation/setup.hpp"

using namespace rdem;

namespace {

constexpr double kG = 9.81, kNormalStiffness = 1e5, kTurn = 0.02;

CaseDescription stackedCubes() {
  ShapeSpec spec;
  spec.kind = "cube";
  spec.edge = 1.0;
  spec.radius = 0.05;
  CaseDescription c;
  c.sourceFile = "<test>";
  c.duration = 1.0;
  c.gravity = Vec3(0, 0, -kG);
  c.shapes.push_back(makePreparedShape(spec));
  c.shapes[0].name = "cube";
  LinearSpringDashpot law;
  law.normalStiffness = kNormalStiffness;
  law.restitution = 0.5;
  c.law = law;
  const double side = 1.0 + 2 * 0.05;
  const Quat align = Quat::FromTwoVectors(c.shapes[0].faces[0].normal, Vec3::UnitZ());
  c.grains.push_back({0, Vec3(0, 0, 0.5 * side), align});
  c.grains.push_back({0, Vec3(0, 0, 1.5 * side), Quat(Eigen::AngleAxisd(kTurn, Vec3::UnitZ())) * align});
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  return c;
}

double kineticEnergy(const Simulation& sim) {
  return translationalKineticEnergy(sim.grains()) + rotationalKineticEnergy(sim.grains());
}

/// Largest |f_n - k_n |delta_n|| over the grain contacts, relative to the top cube's weight.
double largestForceDeviation(const Simulation& sim, double weight) {
  double worst = 0.0;
  for (const Contact& c : sim.grainContacts().contacts())
    worst = std::max(worst, std::abs(c.normalForce - kNormalStiffness * std::abs(c.geometry.overlap)) / weight);
  return worst;
}

class RockableEquilibrium : public support::ScratchDirectoryTest {};

}  // namespace

TEST_F(RockableEquilibrium, AStateAtRestStaysAtRestWithThePapersHandover) {
  // Relax in rdem with the paper's handover and a drag near critical for the contacts.
  CaseDescription c = stackedCubes();
  c.contactHandover = ContactHandover::paper;
  Simulation relax;
  setUpSimulation(c, relax);
  relax.initialize();
  const double mass = relax.grains().mass[1], weight = mass * kG;
  relax.setViscousDamping(0.5 * std::sqrt(kNormalStiffness / mass));
  for (int n = 0; n < 60000; ++n) relax.step();
  const double side = 1.1, bound = 1e-24 * weight * side;
  ASSERT_LT(kineticEnergy(relax), bound);  // at rest to round-off (positions stop changing)
  ASSERT_GE(relax.grainContacts().size(), 3u);

  // As a Rockable conf, read back (the grains bit for bit; the history is dropped, and
  // frictionless contacts have none).
  c.grains.clear();
  for (int g = 0; g < 2; ++g)
    c.grains.push_back({0, relax.grains().position[g], relax.grains().orientation[g], relax.grains().velocity[g],
                        relax.grains().angularVelocity[g]});
  Simulation exporter;
  setUpSimulation(c, exporter);
  exporter.initialize();
  writeRockableExport((dir_ / "rockable").string(), makeRockableExport(exporter, c));
  const RockableImport imported = readRockableConf((dir_ / "rockable" / "conf0").string());
  EXPECT_EQ(imported.description.contactHandover, ContactHandover::paper);

  auto runFromConf = [&](ContactHandover handover, double& forceDeviation) {
    CaseDescription state = imported.description;
    state.contactHandover = handover;
    Simulation sim;
    setUpSimulation(state, sim);
    sim.initialize();
    forceDeviation = largestForceDeviation(sim, weight);
    for (int n = 0; n < 1000; ++n) sim.step();
    return kineticEnergy(sim);
  };
  double paperDeviation = 0.0, blendDeviation = 0.0;
  const double paperEnergy = runFromConf(ContactHandover::paper, paperDeviation);
  const double blendEnergy = runFromConf(ContactHandover::blend, blendDeviation);
  // The dashpot of a contact whose grains still move at the bound's speed sqrt(2 E / m_eff)
  // adds c v_n to k_n |delta_n|: that, relative to the weight, is the tolerance.
  const double effectiveMass = 0.5 * mass;
  const double dashpot = std::get<LinearSpringDashpot>(c.law).normalDamping(effectiveMass);
  EXPECT_LT(paperDeviation, dashpot * std::sqrt(2.0 * bound / effectiveMass) / weight);
  EXPECT_LT(paperEnergy, bound);
  std::printf("paper: |f_n - k_n delta| / mg <= %.3g, E_kin after 1000 steps %.3g (bound %.3g); blend: %.3g, %.3g\n",
              paperDeviation, paperEnergy, bound, blendDeviation, blendEnergy);
  // The blend weighs the contacts near the rims: not eq. 1, and not at rest.
  EXPECT_GT(blendDeviation, 1e-3);
  EXPECT_GT(blendEnergy, 1e6 * bound);
}
