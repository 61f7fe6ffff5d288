// One DEM system split over MPI ranks into boxes (domain_boxes.hpp: a regular grid, or a
// recursive coordinate bisection of the centres, cut again as the grains move). Each rank
// steps a Simulation of the grains it owns (centre in its box) and of ghosts: exact copies of
// the other ranks' grains within the halo width of its box. Stage 2c of the step (the
// Simulation's halo hook, after the drift) either refreshes the ghosts' state from their
// owners (point to point with the neighbouring ranks), or, once some grain has moved half the neighbour skin since the
// last hand-over, hands grains to their new owners with their contacts' histories and rebuilds the ghost sets. Every
// rank then finds the contacts and forces of its own grains as one process would: the grains' local order is that of
// their ids, so each contact is evaluated with the same i and j as in one process.
//
// Invariant (why the halo suffices): halo = 2 r_max + skin + cohesion range, with r_max the
// largest bounding radius. A grain g that is not a ghost of rank B at a hand-over is farther
// than the halo from B's box, hence from every grain B owns; both moving at most skin / 2
// before the next hand-over, they stay farther apart than 2 r_max + range and cannot touch.
// So every contact of an owned grain is found, with its whole history, on its owner's rank.
#pragma once

#include <mpi.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "distributed/domain_boxes.hpp"
#include "distributed/records.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// The part of a grain's state that changes every step: what a ghost's refresh sends.
struct GhostState {
  std::array<double, 3> position{}, velocity{}, angularMomentum{}, angularVelocity{};
  std::array<double, 4> orientation{};
};

/// How a run over ranks cuts its domain into the ranks' boxes.
struct Decomposition {
  bool bisection = false;              ///< a recursive coordinate bisection of the centres; else a grid
  std::array<int, 3> counts{0, 0, 0};  ///< a grid's counts (0, 0, 0: gridCountsFor)
  /// A bisection is cut again at a hand-over once the most grains a rank owns exceed the mean
  /// over the ranks by this factor.
  double rebalanceAbove = 1.05;
  static Decomposition grid(std::array<int, 3> counts = {0, 0, 0}) { return {false, counts, 0.0}; }
  static Decomposition balanced(double above = 1.05) { return {true, {0, 0, 0}, above}; }
};

class DistributedSimulation {
 public:
  /// `whole`: the whole system, set up alike on every rank of `comm` (shapes, laws,
  /// boundaries, grains; not initialised, or restored from a restartState()); its grain g
  /// has id g. The domain is the periodic cell along its periodic axes and the box of the
  /// grains' centres along the others, cut as `how` says (a grid's counts, their product the
  /// number of ranks). Boundaries driven by the grains' load (the membrane, servo walls, a
  /// pressure-controlled cell) take it summed over the ranks (Simulation::LoadSharing).
  /// A sheared cell is cut along y and z only. Inlets and outlets change the grains as in one
  /// process (the same grains, the same ids). Throws std::invalid_argument for counts that
  /// do not fit the ranks (or cut a sheared cell along x).
  DistributedSimulation(MPI_Comm comm, Simulation whole, Decomposition how = Decomposition::grid());
  DistributedSimulation(const DistributedSimulation&) = delete;  // the local stage 2c points at it
  DistributedSimulation& operator=(const DistributedSimulation&) = delete;

  /// Collective: ghosts handed out, then the local Simulation initialised (a restored one
  /// keeps its contacts and forces).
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
  const DomainBoxes& boxes() const { return boxes_; }
  /// Times the bisection was cut again after the start.
  long rebalances() const { return rebalances_; }
  double haloWidth() const { return halo_; }
  int rank() const { return rank_; }
  MPI_Comm communicator() const { return comm_; }
  int rankCount() const { return ranks_; }
  /// Hand-overs since the start (the initial one included).
  long handOvers() const { return handOvers_; }
  /// Grains this rank received from another as their new owner, since the start.
  long migrantsReceived() const { return migrantsReceived_; }
  /// Collective: every owned grain of every rank, sorted by id, on every rank.
  std::vector<GrainRecord> gatherOwned() const;
  /// Collective: the whole system's state on every rank, as one process's restartState()
  /// holds it (grains by id, each contact once, from its grain i's owner, with its springs;
  /// the Verlet lists as if built at this step), for a checkpoint. Restored into a whole
  /// Simulation, it continues on any number of ranks, or in one process
  /// (distributed/distributed_restart.cpp). Every rank holds all of it: fine up to a few
  /// million grains, not at 10^8 (and one gather carries less than 2 GiB).
  RestartState restartState() const;

 private:
  /// Stage 2b over ranks: outlets and inlets as one process runs them (every rank agrees on
  /// the grains taken and poured, and on their ids); the next stage 2c hands over.
  void exchangeStage();
  void haloStage();
  void refreshGhosts();
  void handOver();
  /// Collective: a bisection cut again from every rank's own centres when the load is
  /// unbalanced beyond how_.rebalanceAbove.
  void rebalanceIfNeeded();
  /// Largest squared displacement of an owned grain since the last hand-over (a periodic
  /// axis's wrap not counted).
  double largestOwnedMove2() const;

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  Simulation sim_;
  Decomposition how_;
  DomainBoxes boxes_;
  Vec3 domainLower_ = Vec3::Zero(), domainExtent_ = Vec3::Ones();  ///< as the boxes were cut
  std::array<bool, 3> periodic_{false, false, false};
  std::array<bool, 3> cuttable_{true, true, true};  ///< the axes the boxes may be cut across
  PeriodicLattice lattice_;                         ///< of the whole system's periodic cell, as of this step
  bool followsTheCell_ = false;                     ///< a pressure-controlled cell: the boxes follow its size
  bool hasOutlets_ = false;
  bool grainsChanged_ = false;  ///< by stage 2b of this step: stage 2c hands over
  long wholeCount_ = 0;         ///< grains of the whole system (ids 0 .. wholeCount_ - 1)
  double halo_ = 0.0;
  std::vector<long> ids_;
  std::vector<char> owned_;
  std::vector<Vec3> positionAtHandOver_;
  std::vector<std::vector<int>> sendTo_, receiveFrom_;  ///< per rank: local grains sent / ghosts received
  long handOvers_ = 0;
  long migrantsReceived_ = 0;
  long rebalances_ = 0;
  // The refresh's buffers, kept between steps: no allocation per step once grown.
  std::vector<std::vector<GhostState>> refreshOut_, refreshIn_;
  std::vector<MPI_Request> refreshRequests_;
  std::vector<MPI_Status> refreshStatuses_;
};

}  // namespace rdem
