#include "simulation/compaction_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "simulation/setup.hpp"

namespace rdem {

double sweepingDiameter(const Shape& shape) { return 2.0 * shape.radius; }

double initialPackingFractionFor(const Shape& shape) {
  const double r = shape.boundingRadius;
  const double filled = shape.volume / (4.0 / 3.0 * std::numbers::pi * r * r * r);
  return std::min(0.3, 0.6 * filled);
}

double timeStepFractionFor(const Shape& shape) { return shape.faces.empty() ? 0.08 : 0.04; }

double membraneMass(const CompactionSettings& s, double initialRadius) {
  const double grainMass = s.shape.volume;  // density 1
  if (s.membraneMassRatio > 0.0) return s.membraneMassRatio * s.count * grainMass;
  // With the damping, the membrane closes at its terminal speed with the pressure balanced
  // by the damping term: a grain it meets is only brought to that speed. A light membrane
  // then also brings little kinetic energy, (1/2) M v*^2, into the packing when it jams.
  if (s.membraneSpeedLimit > 0.0) return 0.1 * s.count * grainMass;
  // Undamped, before the grains gather into a shell the membrane pushes the few it meets
  // with the whole p 4 pi R^2 and drags them at its own acceleration p 4 pi R^2 / M;
  // keeping the force m p 4 pi R^2 / M on one grain below k_n d / 100 bounds its overlap
  // to 1 % of d.
  const double d = sweepingDiameter(s.shape);
  const double area = 4.0 * std::numbers::pi * initialRadius * initialRadius;
  const double kn = s.stiffnessLevel * s.pressure * d;
  return std::max(0.1 * s.count * grainMass, 100.0 * grainMass * s.pressure * area / (kn * d));
}

CaseDescription compactionCase(const CompactionSettings& s) {
  if (s.count <= 0) throw std::invalid_argument("the number of grains must be > 0");
  if (!(s.pressure > 0.0)) throw std::invalid_argument("the pressure must be > 0");
  if (!(s.stiffnessLevel > 0.0)) throw std::invalid_argument("the stiffness level must be > 0");
  if (!(s.shape.volume > 0.0)) throw std::invalid_argument("the shape has no mass properties");
  const double d = sweepingDiameter(s.shape);
  const double phi0 = s.initialPackingFraction > 0.0 ? s.initialPackingFraction : initialPackingFractionFor(s.shape);

  CaseDescription c;
  c.sourceFile = "<compaction>";
  c.seed = s.seed;
  c.density = 1.0;
  c.viscousDamping = s.viscousDamping * std::sqrt(s.pressure / c.density) / d;
  c.neighborSkin = s.skinRatio * s.shape.radius;
  c.contactHandover = s.contactHandover;  // 0: the engine's default
  LinearSpringDashpot law;
  law.normalStiffness = s.stiffnessLevel * s.pressure * d;
  law.restitution = s.restitution;
  law.tangentialStiffness = s.tangentialStiffnessRatio * law.normalStiffness;
  law.friction = s.friction;
  law.frictionRule = s.frictionRule;
  c.law = law;
  c.shapes.push_back(s.shape);

  const double grainVolume = s.count * s.shape.volume;
  const double terminalSpeed = s.membraneSpeedLimit * d * std::sqrt(law.normalStiffness / s.shape.volume);
  if (s.periodic) {
    // The cell holds the grains at phi0 (no margin: there is no wall to keep off).
    PeriodicCell cell;
    cell.lattice.periodic = {true, true, true};
    cell.lattice.size = Vec3::Constant(std::cbrt(grainVolume / phi0));
    cell.sizeAtListBuild = cell.lattice.size;
    cell.pressure = s.pressure;
    cell.mass = s.membraneMassRatio > 0.0 ? s.membraneMassRatio * grainVolume : 0.1 * grainVolume;
    cell.terminalSpeed = terminalSpeed;
    RandomInsertion in;
    in.shape = 0;
    in.count = s.count;
    in.region.boxMin = Vec3::Zero();
    in.region.boxMax = cell.lattice.size;
    in.maxSpeed = s.initialSpeed * std::sqrt(s.pressure / c.density);
    in.maxAttemptsPerGrain = 100000;
    c.insertions.push_back(in);
    c.boundaries.push_back(cell);
    return c;
  }
  // phi0 is the packing fraction of the ball the centres are drawn in; the membrane
  // starts a bounding radius further out, so that every grain fits inside it.
  const double radius = std::cbrt(grainVolume / (4.0 / 3.0 * std::numbers::pi * phi0)) + s.shape.boundingRadius;
  RandomInsertion in;
  in.shape = 0;
  in.count = s.count;
  in.region.center = Vec3::Zero();
  in.region.radius = radius;
  in.maxSpeed = s.initialSpeed * std::sqrt(s.pressure / c.density);
  in.maxAttemptsPerGrain = 100000;
  c.insertions.push_back(in);

  PressureSphere sphere;
  sphere.center = Vec3::Zero();
  sphere.radius = radius;
  sphere.mass = membraneMass(s, radius);
  sphere.pressure = s.pressure;
  sphere.terminalSpeed = terminalSpeed;
  c.boundaries.push_back(sphere);
  return c;
}

namespace {

void stiffenMembrane(std::vector<Boundary>& boundaries, double factor) {
  for (Boundary& b : boundaries) {
    if (auto* sphere = std::get_if<PressureSphere>(&b)) sphere->terminalSpeed *= std::sqrt(factor);
    if (auto* cell = std::get_if<PeriodicCell>(&b)) cell->terminalSpeed *= std::sqrt(factor);
  }
}

}  // namespace

void stiffenCompaction(CaseDescription& c, double factor) {
  if (!(factor >= 1.0)) throw std::invalid_argument("the stiffening factor must be >= 1");
  LinearSpringDashpot& law = std::get<LinearSpringDashpot>(c.law);
  law.normalStiffness *= factor;
  law.tangentialStiffness *= factor;
  stiffenMembrane(c.boundaries, factor);
}

void restoreStiffened(Simulation& into, RestartState soft, const CaseDescription& stiffCase, double factor,
                      double timeStepFraction) {
  for (auto* contacts : {&soft.grainContacts, &soft.boundaryContacts})
    for (Contact& c : *contacts) c.tangentialSpring /= factor;
  CaseDescription placed = stiffCase;
  placed.insertions.clear();  // the grains are the soft phase's
  setUpSimulation(placed, into);
  into.restore(soft);
  // The restored boundaries carry the soft phase's v*, archived with their state.
  stiffenMembrane(into.boundaries(), factor);
  into.setTimeStep(timeStepFraction * into.shortestCollisionTime());
}

}  // namespace rdem
