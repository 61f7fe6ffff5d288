// One DEM system split over MPI ranks by a regular grid of boxes (domain_grid.hpp). Each rank
// steps a Simulation of the grains it owns (centre in its box) and of ghosts: exact copies of
// the other ranks' grains within the halo width of its box. Stage 2c of the step (the
// Simulation's halo hook, after the drift) either refreshes the ghosts' state from their
// owners, or, once some grain has moved half the neighbour skin since the last hand-over,
// hands grains to their new owners with their contacts' histories and rebuilds the ghost
// sets. Every rank then finds the contacts and forces of its own grains as one process would:
// the grains' local order is that of their ids, so each contact is evaluated with the same i
// and j as in one process.
//
// Invariant (why the halo suffices): halo = 2 r_max + skin + cohesion range, with r_max the
// largest bounding radius. A grain g that is not a ghost of rank B at a hand-over is farther
// than the halo from B's box, hence from every grain B owns; both moving at most skin / 2
// before the next hand-over, they stay farther apart than 2 r_max + range and cannot touch.
// So every contact of an owned grain is found, with its whole history, on its owner's rank.
#pragma once

#include <mpi.h>

#include <array>
#include <vector>

#include "distributed/domain_grid.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// One grain as ranks send it: its id in the whole system and its whole state (a ghost or a
/// migrant is an exact copy). Plain arrays: the record is copied as bytes.
struct GrainRecord {
  long id = -1;
  int shape = 0;
  double mass = 0.0;
  std::array<double, 3> principalInertia{}, position{}, velocity{}, angularMomentum{}, angularVelocity{};
  std::array<double, 4> orientation{};  ///< x, y, z, w
};

/// A contact's history as it travels with a migrant: the grains' ids (or the grain and a
/// boundary id), the contact's identity and its springs.
struct ContactRecord {
  long i = -1, j = -1;   ///< ids of the grains i < j; for a boundary contact, j is the boundary's id
  int withBoundary = 0;  ///< 1: a grain-boundary contact
  int type = 0;          ///< ContactType
  int featureI = -1, featureJ = -1;
  std::array<double, 3> tangentialSpring{};
  std::array<double, 7> angularSprings{};  ///< rolling (3), twisting, torque (3)
};

class DistributedSimulation {
 public:
  /// `whole`: the whole system, set up alike on every rank of `comm` (shapes, laws,
  /// boundaries, grains; not initialised); its grain g has id g. The grid is cut from the
  /// periodic cell along its periodic axes and from the box of the grains' centres along the
  /// others, into the counts of gridCountsFor. Throws std::invalid_argument for a boundary a
  /// distributed run does not support yet: a sheared cell, inlets and outlets. Boundaries
  /// driven by the grains' load (the membrane, servo walls, a pressure-controlled cell) take
  /// it summed over the ranks (Simulation::LoadSharing). `counts`, when
  /// given (their product the number of ranks), chooses the grid instead.
  DistributedSimulation(MPI_Comm comm, Simulation whole, std::array<int, 3> counts = {0, 0, 0});
  DistributedSimulation(const DistributedSimulation&) = delete;  // the local stage 2c points at it
  DistributedSimulation& operator=(const DistributedSimulation&) = delete;

  /// Collective: ghosts handed out, then the local Simulation initialised.
  void initialize();
  /// Collective: one step of the whole system.
  void step();

  Simulation& local() { return sim_; }
  const Simulation& local() const { return sim_; }
  /// Per local grain, its id; increasing.
  const std::vector<long>& ids() const { return ids_; }
  bool owns(int localGrain) const { return owned_[localGrain] != 0; }
  int ownedCount() const;
  int ghostCount() const { return static_cast<int>(ids_.size()) - ownedCount(); }
  const DomainGrid& grid() const { return grid_; }
  double haloWidth() const { return halo_; }
  int rank() const { return rank_; }
  int rankCount() const { return ranks_; }
  /// Hand-overs since the start (the initial one included).
  long handOvers() const { return handOvers_; }
  /// Grains this rank received from another as their new owner, since the start.
  long migrantsReceived() const { return migrantsReceived_; }
  /// Collective: every owned grain of every rank, sorted by id, on every rank.
  std::vector<GrainRecord> gatherOwned() const;

 private:
  void haloStage();
  void refreshGhosts();
  void handOver();
  /// Largest squared displacement of an owned grain since the last hand-over (a periodic
  /// axis's wrap not counted).
  double largestOwnedMove2() const;

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Simulation sim_;
  DomainGrid grid_;
  PeriodicLattice lattice_;      ///< of the whole system's periodic cell, as of this step
  bool followsTheCell_ = false;  ///< a pressure-controlled cell: the boxes follow its size
  double halo_ = 0.0;
  std::vector<long> ids_;
  std::vector<char> owned_;
  std::vector<Vec3> positionAtHandOver_;
  std::vector<std::vector<int>> sendTo_, receiveFrom_;  ///< per rank: local grains sent / ghosts received
  long handOvers_ = 0;
  long migrantsReceived_ = 0;
};

}  // namespace rdem
