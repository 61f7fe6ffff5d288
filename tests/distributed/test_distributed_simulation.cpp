// A run split over MPI ranks (distributed/distributed_simulation.hpp) against closed forms
// and against one process. Run under mpirun with 1, 2 and 3 ranks (tests/CMakeLists.txt);
// every rank runs every test, so that the collectives meet.
//  - A frictionless gas in a periodic cell keeps its total momentum to rounding, as one
//    process does (each pair force is added to i and taken from j, across the faces too, on
//    the rank that owns each grain); every step, every grain is owned by exactly one rank.
//  - The ranks evaluate each contact with the same i and j, the same history and the same
//    inputs as one process, and each grain's sum over its contacts in the same order: without
//    periodic axes the trajectory is the one process's bit for bit (frictional plates poured
//    on a floor under a servo-controlled lid, which takes the load summed over the ranks).
//  - A sphere rolling without slipping down a slope (a floor under gravity tilted by g_x,
//    tan theta = 0.2 < 7/2 mu) accelerates at a = 5/7 g_x (solid sphere, I = 2/5 m R^2); its
//    floor contact sticks, so its tangential spring holds f_t = 2/7 m g_x: a row of them
//    rolling across the boxes keeps that speed and the one process's trajectory bit for bit
//    only if the springs of the floor contacts travel with the spheres.
//  - The paper's radial compaction (eq. 6): the membrane takes the grains' load summed over
//    every rank's contacts in one process's order, so 200 frictional hexapods compacted on any number
//    of ranks are one process's, grains and membrane, bit for bit.
//  - In a periodic cell a grain is wrapped through a face when its rank rebuilds its lists,
//    and x - L + v dt rounds otherwise than x + v dt - L: one process wrapping at other steps
//    (another skin) gives another trajectory at rounding level. A compressed simple cubic
//    lattice of frictional spheres (fixed contacts, overlap 0.04 R) drifting through the cell
//    under a small perturbation then agrees with one process within 10 x the difference the
//    skin alone makes (and within 1e-9, far below the 0.03 that the migrants' tangential
//    springs left behind gave); likewise in a pressure-controlled cell, whose size follows
//    the virial summed over the ranks.
//  - The examples' other laws (cohesion, Hertz-Mindlin, rolling and twisting resistance) and
//    a mesh wall, continued from a settled state, are one process's bit for bit.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include <unistd.h>

#include "distributed/distributed_simulation.hpp"
#include "distributed/distributed_vtk.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shape_generators.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk/vtk_frame_content.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "simulation/setup.hpp"
#include "support/frictional_pour.hpp"
#include "support/hexapod_compaction.hpp"

namespace rdem {
namespace {

CaseDescription periodicGas(int count, double side, double friction, double restitution) {
  CaseDescription c;
  c.shapes.push_back(makeHexapod(1.0, 0.2));
  moveToPrincipalFrame(c.shapes.back());
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = restitution;
  law.friction = friction;
  law.tangentialStiffness = friction > 0.0 ? 5e3 : 0.0;
  c.law = law;
  PeriodicCell cell;
  cell.lattice.periodic = {true, true, true};
  cell.lattice.size = Vec3::Constant(side);
  c.boundaries.push_back(cell);
  RandomInsertion in;
  in.shape = 0;
  in.count = count;
  in.region.boxMin = Vec3::Zero();
  in.region.boxMax = Vec3::Constant(side);
  in.maxSpeed = 3.0;
  in.maxAngularSpeed = 3.0;
  c.insertions.push_back(in);
  c.seed = 11;
  return c;
}

/// A simple cubic lattice of n^3 frictional spheres of radius R at spacing 2R - overlap,
/// filling a periodic cell, drifting as a whole at (0.7, 0.4, 0.9) with a perturbation of
/// 1 % of that in velocity and spins of 0.1 / s. Sheared (Lees–Edwards at `shearRate`), the
/// images above start offset by one column and the lattice moves with the mean flow too.
CaseDescription driftingLattice(int n, double radius, double overlap, double pressure = 0.0, double shearRate = 0.0) {
  CaseDescription c;
  c.shapes.push_back(makeSphere(radius));
  moveToPrincipalFrame(c.shapes.back());
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.7;
  law.friction = 0.4;
  law.tangentialStiffness = 5e3;
  c.law = law;
  const double spacing = 2.0 * radius - overlap;
  PeriodicCell cell;
  cell.lattice.periodic = {true, true, true};
  cell.lattice.size = Vec3::Constant(n * spacing);
  cell.pressure = pressure;
  cell.mass = 5.0;
  cell.terminalSpeed = pressure > 0.0 ? 1.0 : 0.0;
  cell.sizeAtListBuild = cell.lattice.size;
  cell.lattice.shearRate = shearRate;
  cell.lattice.shear = shearRate != 0.0 ? spacing : 0.0;
  cell.shearAtListBuild = cell.lattice.shear;
  c.boundaries.push_back(cell);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int k = 0; k < n; ++k) {
        GrainPlacement p;
        p.position = spacing * Vec3(a + 0.5, b + 0.5, k + 0.5);
        // Sheared, faster across y: grains go through the sheared faces.
        const Vec3 drift = shearRate != 0.0 ? Vec3(0.4, 1.2, 0.6) : Vec3(0.7, 0.4, 0.9);
        p.velocity = drift + Vec3(shearRate * p.position.y(), 0.0, 0.0) + 0.007 * Vec3(u(rng), u(rng), u(rng));
        p.angularVelocity = 0.1 * Vec3(u(rng), u(rng), u(rng));
        c.grains.push_back(p);
      }
  return c;
}

Simulation setUp(const CaseDescription& c) {
  Simulation sim;
  setUpSimulation(c, sim);
  return sim;
}

int ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

/// Every grain's id appears once among the ranks' owned grains.
bool eachGrainOwnedOnce(const DistributedSimulation& run, int count) {
  const std::vector<GrainRecord> all = run.gatherOwned();
  if (static_cast<int>(all.size()) != count) return false;
  for (int g = 0; g < count; ++g)
    if (all[g].id != g) return false;
  return true;
}

/// One process's grains as records (id = index).
std::vector<GrainRecord> gathered(const GrainSet& grains) {
  std::vector<GrainRecord> all;
  for (int g = 0; g < grains.size(); ++g) {
    GrainRecord r;
    r.id = g;
    r.mass = grains.mass[g];
    for (int a = 0; a < 3; ++a) {
      r.position[a] = grains.position[g][a];
      r.velocity[a] = grains.velocity[g][a];
      r.angularMomentum[a] = grains.angularMomentum[g][a];
    }
    r.orientation = {grains.orientation[g].x(), grains.orientation[g].y(), grains.orientation[g].z(),
                     grains.orientation[g].w()};
    all.push_back(r);
  }
  return all;
}

/// The largest difference between the gathered state and one process's, over positions
/// and velocities (in a periodic `lattice`, from one process's nearest image: across a
/// sheared face, its velocity too), angular momenta and orientations.
double largestDifference(const std::vector<GrainRecord>& all, const GrainSet& serial,
                         const PeriodicLattice& lattice = {}) {
  double largest = 0.0;
  for (const GrainRecord& r : all) {
    const int g = static_cast<int>(r.id);
    const LatticeImage n = lattice.nearestImage(asVec3(r.position) - serial.position[g]);
    const Vec3 x = serial.position[g] + lattice.shift(n), v = serial.velocity[g] + lattice.shiftVelocity(n);
    for (int a = 0; a < 3; ++a) {
      largest = std::max(largest, std::abs(r.position[a] - x[a]));
      largest = std::max(largest, std::abs(r.velocity[a] - v[a]));
      largest = std::max(largest, std::abs(r.angularMomentum[a] - serial.angularMomentum[g][a]));
    }
    const Quat& q = serial.orientation[g];
    largest = std::max({largest, std::abs(r.orientation[0] - q.x()), std::abs(r.orientation[1] - q.y()),
                        std::abs(r.orientation[2] - q.z()), std::abs(r.orientation[3] - q.w())});
  }
  return largest;
}

/// Every local grain is the grain of its id among those gathered from their owners (a ghost
/// where its owner is: the ghosts are refreshed after the drift, and not moved after).
bool ghostsAreTheirOwnersGrains(const DistributedSimulation& run) {
  const std::vector<GrainRecord> all = run.gatherOwned();
  const GrainSet& local = run.local().grains();
  for (int g = 0; g < local.size(); ++g) {
    const long id = run.ids()[g];
    if (id < 0 || id >= static_cast<long>(all.size()) || all[id].id != id ||
        asVec3(all[id].position) != local.position[g])
      return false;
  }
  return true;
}

long migrationsOf(const DistributedSimulation& run) {
  long local = run.migrantsReceived(), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
}

}  // namespace

TEST(DistributedSimulation, AFrictionlessGasInAPeriodicCellKeepsItsMomentumAndEveryGrainOnce) {
  const int count = 150;
  DistributedSimulation run(MPI_COMM_WORLD, setUp(periodicGas(count, 9.0, 0.0, 0.7)));
  run.initialize();
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (const GrainRecord& r : run.gatherOwned()) p += r.mass * Vec3(r.velocity[0], r.velocity[1], r.velocity[2]);
    return p;
  };
  double scale = 0.0;  // sum of |m v|: the rounding of the sum is relative to it
  for (const GrainRecord& r : run.gatherOwned())
    scale += r.mass * Vec3(r.velocity[0], r.velocity[1], r.velocity[2]).norm();
  const Vec3 p0 = momentum();
  int badSteps = 0;
  long contacts = 0;
  for (int s = 0; s < 10000; ++s) {
    run.step();
    badSteps += !eachGrainOwnedOnce(run, count);
    contacts += static_cast<long>(run.local().grainContacts().size());
  }
  EXPECT_EQ(badSteps, 0) << "steps where a grain was lost or owned twice";
  EXPECT_GT(contacts, 1000);
  EXPECT_LT((momentum() - p0).norm(), 1e-12 * scale);
  if (ranks() > 1) {
    EXPECT_GT(migrationsOf(run), 20) << "too few grains changed rank to test the hand-over";
  }
}

/// The drifting lattice on the ranks and in one process, and in one process with another
/// skin: the ranks' largest difference from one process must stay within 10 x the skin's.
void expectTheLatticeFollowsOneProcess(double pressure, double shearRate = 0.0) {
  const CaseDescription c = driftingLattice(6, 0.5, 0.02, pressure, shearRate);
  const double radius = 0.5;
  Simulation serial = setUp(c), otherSkin = setUp(c);
  otherSkin.setNeighborSkin(0.13 * radius);  // the default is 0.5 R: lists rebuilt at other steps
  serial.initialize();
  otherSkin.initialize();
  // A sheared cell on a bisection: free, it would cut x first (the lattice is a cube).
  DistributedSimulation run(MPI_COMM_WORLD, setUp(c),
                            shearRate != 0.0 ? Decomposition::balanced() : Decomposition::grid());
  run.initialize();
  double ranksApart = 0.0, skinsApart = 0.0, cellApart = 0.0;
  for (int s = 0; s < 4000; ++s) {
    serial.step();
    otherSkin.step();
    run.step();
    if (s % 100 == 99) {
      const PeriodicLattice& lattice = serial.lattice();
      ranksApart = std::max(ranksApart, largestDifference(run.gatherOwned(), serial.grains(), lattice));
      skinsApart = std::max(skinsApart, largestDifference(gathered(otherSkin.grains()), serial.grains(), lattice));
      cellApart = std::max(cellApart, (run.local().lattice().size - lattice.size).norm());
    }
  }
  EXPECT_GT(serial.grainContacts().size(), 3u * 6 * 6 * 6 - 1) << "a contact of the lattice opened";
  EXPECT_GT(skinsApart, 0.0) << "the skin made no difference: the case does not cross the faces";
  EXPECT_LE(ranksApart, 10.0 * skinsApart);
  EXPECT_LT(ranksApart, 1e-9);
  EXPECT_LT(cellApart, 1e-9);
  if (pressure > 0.0) {
    EXPECT_LT(serial.lattice().size.x(), 0.995 * std::get<PeriodicCell>(c.boundaries[0]).lattice.size.x())
        << "the cell has not moved";
  }
  if (shearRate != 0.0) {
    EXPECT_EQ(run.local().lattice().shear, serial.lattice().shear);
    if (ranks() > 1) {
      EXPECT_THROW(DistributedSimulation(MPI_COMM_WORLD, setUp(c), Decomposition::grid({ranks(), 1, 1})),
                   std::invalid_argument);
    }
    const PeriodicLattice& start = std::get<PeriodicCell>(c.boundaries[0]).lattice;
    EXPECT_NEAR(serial.lattice().shear - start.shear, shearRate * start.size.y() * serial.time(), 1e-12)
        << "the images slide at shearRate Ly";
  }
  if (ranks() > 1) {
    EXPECT_GT(migrationsOf(run), 50);
  }
}

TEST(DistributedSimulation, ADriftingFrictionalLatticeInAPeriodicCellFollowsOneProcessToRounding) {
  expectTheLatticeFollowsOneProcess(0.0);
}

// The lattice's pressure is k_n d / l^2 = 1e4 x 0.02 / 0.98^2 = 208 (tests/boundary/
// test_periodic_cell.cpp): under p = 300 the cell shrinks until the overlaps carry it.
TEST(DistributedSimulation, ADriftingLatticeInAPressureControlledCellFollowsOneProcessToRounding) {
  expectTheLatticeFollowsOneProcess(300.0);
}

// Lees–Edwards: the ranks' boxes span x (across which the images slide) and are cut along y,
// so the contacts through the sheared faces join grains of two ranks; a ghost copied across
// such a face is the owner's grain's image, with the image's velocity. The lattice is sheared
// at 0.01 / s for 1.4 s (4 000 steps): the springs of the contacts across y load to k_t x
// 0.01 x 0.98 x 1.4 = 68 < mu k_n overlap = 80, they stick, and no contact opens.
TEST(DistributedSimulation, ADriftingLatticeInAShearedCellFollowsOneProcessToRounding) {
  expectTheLatticeFollowsOneProcess(0.0, 0.01);
}

TEST(DistributedSimulation, FrictionalPlatesPouredOnAFloorFollowOneProcessBitForBit) {
  CaseDescription c = support::frictionalPentagonPour(3);
  c.insertions[0].count = 120;
  c.insertions[0].region.boxMin = Vec3(-2.5, -2.5, 0.0);
  c.insertions[0].region.boxMax = Vec3(2.5, 2.5, 2.0);
  c.gravity = Vec3(6.0, 0.0, -9.81);  // a floor steeper than the friction angle: the plates slide along x
  ServoWall lid;                      // pressing down with the weight of about ten plates (mass drive)
  lid.point = Vec3(0.0, 0.0, 2.3);
  lid.normal = -Vec3::UnitZ();
  lid.mass = 0.002;
  lid.targetForce = 10.0 * 9.81 * c.shapes[0].volume * c.density;
  c.boundaries.push_back(lid);
  Simulation serial = setUp(c);
  serial.initialize();
  DistributedSimulation run(MPI_COMM_WORLD, setUp(c), Decomposition::grid({ranks(), 1, 1}));  // cut across the slope
  run.initialize();
  double largest = 0.0;
  for (int s = 0; s < 8000; ++s) {
    serial.step();
    run.step();
    if (s % 100 == 99) largest = std::max(largest, largestDifference(run.gatherOwned(), serial.grains()));
  }
  EXPECT_EQ(largest, 0.0);
  EXPECT_EQ(std::get<ServoWall>(run.local().boundaries()[1]).point, std::get<ServoWall>(serial.boundaries()[1]).point);
  EXPECT_GT(serial.boundaryLoad(1).normalForce, 0.0)
      << "the lid does not touch the plates " << std::get<ServoWall>(serial.boundaries()[1]).point.transpose() << " "
      << std::get<ServoWall>(serial.boundaries()[1]).speed;
  EXPECT_GT(serial.boundaryContacts().size(), 0u);
  if (ranks() > 1) {
    EXPECT_GT(migrationsOf(run), 10);
  }
}

TEST(DistributedSimulation, SpheresRollingDownASlopeAcrossTheBoxesKeepTheirSpeedAndTheOneProcessTrajectory) {
  const double radius = 0.1, gx = 2.0;
  CaseDescription c;
  c.shapes.push_back(makeSphere(radius));
  moveToPrincipalFrame(c.shapes.back());
  c.density = 1000.0;
  LinearSpringDashpot law;
  law.normalStiffness = 1e5;
  law.restitution = 0.3;
  law.friction = 0.5;
  law.tangentialStiffness = 5e4;
  c.law = law;
  c.gravity = Vec3(gx, 0.0, -9.81);
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  for (int k = 0; k < 12; ++k) {
    GrainPlacement p;
    p.position = Vec3(-1.5 + 0.25 * k, 0.3 * k, radius);
    c.grains.push_back(p);
  }
  Simulation serial = setUp(c);
  serial.initialize();
  DistributedSimulation run(MPI_COMM_WORLD, setUp(c), Decomposition::grid({ranks(), 1, 1}));  // cut across the slope
  run.initialize();
  double largest = 0.0;
  const int steps = static_cast<int>(2.0 / serial.timeStep());
  for (int s = 0; s < steps; ++s) {
    serial.step();
    run.step();
    if (s % 100 == 99) largest = std::max(largest, largestDifference(run.gatherOwned(), serial.grains()));
  }
  EXPECT_EQ(largest, 0.0);
  const double rolling = 5.0 / 7.0 * gx * serial.time();
  for (const GrainRecord& r : run.gatherOwned()) EXPECT_NEAR(r.velocity[0], rolling, 0.01 * rolling) << r.id;
  if (ranks() > 1) {
    EXPECT_GE(migrationsOf(run), 6) << "the spheres of the first box cross into the next";
  }
}

// The compaction on a grid and on a bisection cut again as the membrane moves the grains
// in: both are one process's bit for bit (which rank owns a grain changes no arithmetic),
// and the bisection keeps every rank's count within its threshold (5 %) of the mean, plus
// the grains that moved since the last hand-over's cut.
TEST(DistributedSimulation, ARadialCompactionOfHexapodsIsOneProcessesBitForBitOnAGridAndABisection) {
  const CaseDescription c = support::hexapodCompaction(2, 0.3, 200, 1.5);  // frictional: springs travel too
  Simulation serial = setUp(c);
  serial.initialize();
  DistributedSimulation onGrid(MPI_COMM_WORLD, setUp(c));
  DistributedSimulation balanced(MPI_COMM_WORLD, setUp(c), Decomposition::balanced(1.05));
  onGrid.initialize();
  balanced.initialize();
  const double startRadius = serial.pressureSphere().radius;
  double largest = 0.0, membraneApart = 0.0, worstBalance = 0.0;
  for (int s = 0; s < 6000; ++s) {
    serial.step();
    for (DistributedSimulation* run : {&onGrid, &balanced}) {
      run->step();
      if (s % 200 != 199) continue;
      largest = std::max(largest, largestDifference(run->gatherOwned(), serial.grains()));
      membraneApart =
          std::max(membraneApart, std::abs(run->local().pressureSphere().radius - serial.pressureSphere().radius));
    }
    if (s % 200 == 199) {
      int most = balanced.ownedCount();
      MPI_Allreduce(MPI_IN_PLACE, &most, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
      worstBalance = std::max(worstBalance, most / (200.0 / ranks()));
    }
  }
  EXPECT_LT(serial.pressureSphere().radius, 0.9 * startRadius) << "the membrane has not moved in";
  EXPECT_GT(serial.grainContacts().size(), 200u);
  EXPECT_EQ(largest, 0.0);
  EXPECT_EQ(membraneApart, 0.0);
  if (ranks() > 1) {
    EXPECT_GE(migrationsOf(onGrid), 4) << "grains move inwards, a few across the boxes' faces";
    // On 2 ranks the one cut, through the centre, stays balanced as the grains move in; on 3
    // the cuts at a third of the grains fall behind them.
    if (ranks() > 2) {
      EXPECT_GE(balanced.rebalances(), 1) << "the grains moved in: the cuts no longer share them equally";
    }
    // Between two cuts a rank's count drifts by the grains crossing its faces: a few.
    EXPECT_LE(worstBalance, 1.05 + 4.0 / (200.0 / ranks())) << "most grains owned / mean";
  }
}

/// Spheres and rounded cubes poured by two inlets (batches at intervals, from t = 0) onto a
/// floor tilted by 0.35 rad down towards +x, between side walls, frictional (mu = 0.2 <
/// tan 0.35 = 0.365: the cubes slide, the spheres roll), and taken away by an outlet at x > 3;
/// 40 spheres lie there from the start.
CaseDescription pourAndDrain() {
  CaseDescription c;
  c.shapes.push_back(makeSphere(0.25));
  c.shapes.push_back(makeBox(Vec3::Constant(0.3), 0.05, "cube"));
  for (Shape& s : c.shapes) moveToPrincipalFrame(s);
  LinearSpringDashpot law;
  law.normalStiffness = 2e3;
  law.restitution = 0.5;
  law.friction = 0.2;
  law.tangentialStiffness = 1e3;
  c.law = law;
  c.gravity = Vec3(0.0, 0.0, -9.81);
  const double tilt = 0.35;
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3(std::sin(tilt), 0.0, std::cos(tilt)), Vec3::Zero()});
  c.boundaries.push_back(Wall{Vec3(0.0, -1.5, 0.0), Vec3::UnitY(), Vec3::Zero()});
  c.boundaries.push_back(Wall{Vec3(0.0, 1.5, 0.0), -Vec3::UnitY(), Vec3::Zero()});
  c.boundaries.push_back(Wall{Vec3(-5.0, 0.0, 0.0), Vec3::UnitX(), Vec3::Zero()});
  Inlet spheres;
  spheres.shape = 0;
  spheres.region.boxMin = Vec3(-4.8, -1.4, 2.4);
  spheres.region.boxMax = Vec3(-2.0, 1.4, 3.6);
  spheres.batch = 15;
  spheres.interval = 0.2;
  spheres.total = 150;
  spheres.maxSpeed = 0.5;
  spheres.maxAngularSpeed = 2.0;
  spheres.seed = 3;
  c.boundaries.push_back(spheres);
  Inlet cubes = spheres;
  cubes.shape = 1;
  cubes.region.boxMin = Vec3(-2.5, -1.4, 2.4);  // overlaps the spheres' region: cubes placed among them
  cubes.region.boxMax = Vec3(0.0, 1.4, 3.6);
  cubes.batch = 8;
  cubes.interval = 0.25;
  cubes.start = 0.1;
  cubes.total = 60;
  cubes.seed = 4;
  c.boundaries.push_back(cubes);
  Outlet outlet;
  outlet.region.boxMin = Vec3(3.0, -10.0, -10.0);
  outlet.region.boxMax = Vec3(10.0, 10.0, 10.0);
  c.boundaries.push_back(outlet);
  RandomInsertion lying;
  lying.shape = 0;
  lying.count = 40;
  lying.region.boxMin = Vec3(-4.5, -1.4, 1.7);
  lying.region.boxMax = Vec3(2.5, 1.4, 2.2);
  c.insertions.push_back(lying);
  c.seed = 5;
  return c;
}

// Inlets and outlets over ranks (stage 2b): every rank counts each grain an outlet takes in
// id order and renumbers the grains left as one process does; every rank places each batch
// among the grains near the inlet gathered by id, and keeps the new grains in its box. Then
// the grains, their ids, the counts of grains and mass taken and poured are one process's
// bit for bit, every grain owned once at every step; the bookkeeping closes: grains = 40 +
// poured - taken.
TEST(DistributedSimulation, GrainsPouredByInletsAndTakenByAnOutletAreOneProcesssBitForBit) {
  const CaseDescription c = pourAndDrain();
  Simulation serial = setUp(c);
  serial.initialize();
  DistributedSimulation run(MPI_COMM_WORLD, setUp(c), Decomposition::balanced());
  run.initialize();
  double largest = 0.0;
  int badSteps = 0;
  long contactSteps = 0;  // grain contacts summed over the steps
  const int steps = static_cast<int>(5.0 / serial.timeStep());
  for (int s = 0; s < steps; ++s) {
    serial.step();
    run.step();
    contactSteps += static_cast<long>(serial.grainContacts().size());
    badSteps += !eachGrainOwnedOnce(run, serial.grains().size());
    badSteps += !ghostsAreTheirOwnersGrains(run);
    if (s % 100 == 99) largest = std::max(largest, largestDifference(run.gatherOwned(), serial.grains()));
  }
  EXPECT_EQ(badSteps, 0) << "steps where a grain was lost, owned twice, numbered otherwise than in one process, "
                            "or had a ghost of another id";
  EXPECT_NO_THROW(run.restartState());  // its contacts name the grains by id
  EXPECT_EQ(largest, 0.0);
  const auto& ran = run.local().boundaries();
  const auto& one = serial.boundaries();
  const Outlet& outlet = std::get<Outlet>(one[6]);
  const double poured = std::get<Inlet>(one[4]).inserted + std::get<Inlet>(one[5]).inserted;
  EXPECT_EQ(std::get<Outlet>(ran[6]).removed, outlet.removed);
  EXPECT_EQ(std::get<Outlet>(ran[6]).removedMass, outlet.removedMass);
  EXPECT_EQ(std::get<Inlet>(ran[4]).inserted, std::get<Inlet>(one[4]).inserted);
  EXPECT_EQ(std::get<Inlet>(ran[5]).inserted, std::get<Inlet>(one[5]).inserted);
  EXPECT_EQ(serial.grains().size(), 40 + poured - outlet.removed);
  EXPECT_GT(poured, 150.0) << "the inlets poured too little";
  EXPECT_GT(outlet.removed, 20.0) << "too few grains reached the outlet";
  EXPECT_GT(contactSteps, 20L * steps) << "the grains hardly touch";
  if (ranks() > 1) {
    EXPECT_GT(migrationsOf(run), 20) << "the grains roll across the boxes";
  }
}

// The laws and boundaries of the examples over ranks: cohesion (cohesive_cubes), Hertz-Mindlin
// with its damping solved for the restitution (hertz_beads), rolling and twisting resistance
// (rolling_hexapods), a mesh wall (the hopper's floor with its orifice, 400 hexapods poured
// close above it, its inlet and outlet left out), each case run in one process until its
// grains touch, then continued from that state both in one process and on a bisection of
// the ranks: without periodic axes, one process's run bit for bit, springs included.
struct ExampleCase {
  const char* name;
  long settle;  ///< steps in one process before the comparison, at least: the grains touch by then
  bool hopperWithoutInletAndOutlet = false;
};

CaseDescription exampleCase(const ExampleCase& example) {
  const std::string directory = std::string(RDEM_SOURCE_DIR) + "/examples/" + example.name;
  if (!example.hopperWithoutInletAndOutlet) return readCaseFile(directory + "/case.toml");
  std::ifstream in(directory + "/case.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.erase(text.find("[[inlet]]"), text.find("[output]") - text.find("[[inlet]]"));
  text.replace(text.find("count = 5600"), 12, "count = 400");
  text.replace(text.find("box_max = [8.0, 8.0, 25.0]"), 27, "box_max = [8.0, 8.0, 4.0]");
  text.replace(text.find("\"floor.obj\""), 11, "\"" + directory + "/floor.obj\"");
  return readCaseText(text, "the hopper without its inlet and outlet");
}

TEST(DistributedSimulation, TheExamplesLawsAndMeshWallAreOneProcesssOverRanks) {
  for (const ExampleCase& example : {ExampleCase{"cohesive_cubes", 16000}, ExampleCase{"hertz_beads", 24000},
                                     ExampleCase{"rolling_hexapods", 24000}, ExampleCase{"hopper", 9000, true}}) {
    SCOPED_TRACE(example.name);
    CaseDescription c = exampleCase(example);
    Simulation serial = setUp(c);
    serial.initialize();
    // The grains land and bounce: past `settle`, on until more than 20 of them touch.
    while (serial.stepCount() < example.settle ||
           (serial.grainContacts().size() <= 20u && serial.stepCount() < 2 * example.settle))
      serial.step();
    c.grains.clear();  // the grains come from the settled state
    c.insertions.clear();
    Simulation whole = setUp(c);
    whole.restore(serial.restartState());
    DistributedSimulation run(MPI_COMM_WORLD, std::move(whole), Decomposition::balanced());
    run.initialize();
    EXPECT_GT(serial.grainContacts().size(), 20u) << "too few contacts to compare";
    if (example.hopperWithoutInletAndOutlet) {
      EXPECT_GT(serial.boundaryContacts().size(), 20u) << "too few grains on the mesh floor";
    }
    double largest = 0.0;
    for (long s = 0; s < 3000; ++s) {
      serial.step();
      run.step();
      if (s % 500 == 499) largest = std::max(largest, largestDifference(run.gatherOwned(), serial.grains()));
    }
    EXPECT_EQ(largest, 0.0);
  }
}

// A checkpoint of a run on N ranks restarts on M: the frictional compaction stopped at step
// 3 000 on all the ranks, its gathered state restored in one process, and written by rank 0
// as a checkpoint file that N - 1 ranks read (a sub-communicator; one rank when N = 1), both
// continued to step 6 000: each ends as the run straight through in one process, bit for
// bit (grains, springs through the restart, membrane).
TEST(DistributedSimulation, ACheckpointOfNRanksRestartsOnMRanksBitForBit) {
  const CaseDescription c = support::hexapodCompaction(2, 0.3, 200, 1.5);
  Simulation straight = setUp(c);
  straight.initialize();
  for (int s = 0; s < 6000; ++s) straight.step();
  DistributedSimulation first(MPI_COMM_WORLD, setUp(c));
  first.initialize();
  for (int s = 0; s < 3000; ++s) first.step();
  const RestartState state = first.restartState();
  EXPECT_EQ(state.grains.size(), 200);
  EXPECT_GT(state.grainContacts.size(), 100u);

  Simulation oneProcess = setUp(c);
  oneProcess.restore(state);
  for (int s = 0; s < 3000; ++s) oneProcess.step();
  EXPECT_EQ(largestDifference(gathered(oneProcess.grains()), straight.grains()), 0.0);
  EXPECT_EQ(oneProcess.pressureSphere().radius, straight.pressureSphere().radius);

  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  long id = static_cast<long>(getpid());  // rank 0's: one file for all the ranks
  MPI_Bcast(&id, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("rdem_mpi_checkpoint_" + std::to_string(id) + ".bin");
  if (rank == 0) {
    Checkpoint checkpoint;
    checkpoint.command = "run";
    checkpoint.options = "{}";
    checkpoint.simulation = state;
    writeCheckpoint(file.string(), checkpoint);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const RestartState fromFile = readCheckpoint(file.string()).simulation;
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) std::filesystem::remove(file);
  const int fewer = std::max(1, ranks() - 1);
  MPI_Comm sub = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, rank < fewer ? 0 : MPI_UNDEFINED, rank, &sub);
  if (sub != MPI_COMM_NULL) {
    Simulation restored = setUp(c);
    restored.restore(fromFile);
    DistributedSimulation second(sub, std::move(restored));
    second.initialize();
    for (int s = 0; s < 3000; ++s) second.step();
    EXPECT_EQ(second.rankCount(), fewer);
    EXPECT_EQ(largestDifference(second.gatherOwned(), straight.grains()), 0.0);
    EXPECT_EQ(second.local().pressureSphere().radius, straight.pressureSphere().radius);
    MPI_Comm_free(&sub);
  }
}

// The VTK frames of a run over ranks are one parallel series: every rank's piece holds its
// own grains, and together they are one process's frame of the same state (points summed;
// tools/check_pvtp.py then opens the series in ParaView, ctest Mpi.ParaViewOpens...). The
// files go to RDEM_MPI_VTK_DIR when it is set (ctest sets it), else to a folder removed after.
TEST(DistributedSimulation, ItsVtkFramesAreOneParallelSeriesOfOneProcesssGrains) {
  const CaseDescription c = support::hexapodCompaction(2, 0.3, 200, 1.5);
  Simulation serial = setUp(c);
  serial.initialize();
  DistributedSimulation run(MPI_COMM_WORLD, setUp(c));
  run.initialize();
  for (int s = 0; s < 500; ++s) {
    serial.step();
    run.step();
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char* given = std::getenv("RDEM_MPI_VTK_DIR");
  long id = static_cast<long>(getpid());
  MPI_Bcast(&id, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  const std::filesystem::path dir =
      given ? std::filesystem::path(given)
            : std::filesystem::temp_directory_path() / ("rdem_mpi_vtk_" + std::to_string(id));
  if (rank == 0) std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  DistributedVtkSeries series(dir.string(), run, kDefaultMeshResolution);
  series.write(run);
  if (rank == 0) {
    VtkFrameWriter oneProcess((dir / "serial").string(), serial, 1, kDefaultMeshResolution);
    oneProcess.write(serial);
    EXPECT_TRUE(std::filesystem::exists(dir / "grains_00000500.pvtp"));
    EXPECT_TRUE(std::filesystem::exists(dir / "grains.pvd"));
    for (int r = 0; r < ranks(); ++r)
      EXPECT_TRUE(std::filesystem::exists(dir / ("grains_00000500_" + std::to_string(r) + ".vtp"))) << r;
  }
  // The pieces' points add up to one process's frame.
  const std::vector<RShapeMesh> meshes = [&] {
    std::vector<RShapeMesh> m;
    for (const Shape& s : serial.shapes()) m.push_back(meshRShape(s, kDefaultMeshResolution));
    return m;
  }();
  std::vector<int> own;
  for (int g = 0; g < run.local().grains().size(); ++g)
    if (run.owns(g)) own.push_back(g);
  long points = grainSurfaces(run.local(), meshes, own).pointCount(), total = 0;
  MPI_Allreduce(&points, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, grainSurfaces(serial, meshes, allGrains(serial)).pointCount());
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0 && !given) std::filesystem::remove_all(dir);
}

}  // namespace rdem

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {  // one report: rank 0's (a failure on another rank still fails the run)
    ::testing::TestEventListeners& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int failed = RUN_ALL_TESTS() != 0 ? 1 : 0, anyFailed = 0;
  MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return anyFailed;
}
