// One DEM system and its time step. The stages of a step run in this fixed order
// (ARCHITECTURE.md):
//   1. halfKick        v, L  += F, torque  * dt/2              physics/integrator
//   2. drift           x, q  advance by dt; boundaries move      physics/integrator, boundary/
//   2b. exchange       outlets take grains away, inlets pour     boundary/outlet, boundary/inlet,
//                      new ones (only in cases that have them)   simulation/grain_exchange
//   2c. halo           a distributed run's ghost copies brought  distributed/ (the hook set by
//                      up to date, grains handed between ranks   setHaloExchange; none otherwise)
//   3. pose            world vertices and normals of each grain contact/posed_shape
//   4. broadPhase      Verlet list rebuilt only when needed      contact/neighbor_list
//   5. narrowPhase     elementary contacts, history carried over contact/narrow_phase, contact_store
//   6. forces          force law on every contact, gravity;      physics/contact_forces
//                      the optional background drag             physics/viscous_damping
//                      the boundaries' loads (F_out of eq. 6)    boundary/
//   7. halfKick        v, L  += F, torque  * dt/2; boundaries' own (R' by eq. 6)
// Forces of step n are those at positions n with the half-step velocities (the usual DEM
// velocity Verlet). Units: any consistent set; the examples use SI.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "boundary/boundary.hpp"
#include "contact/contact_store.hpp"
#include "contact/feature_pair_list.hpp"
#include "contact/handover_blend.hpp"
#include "contact/neighbor_list.hpp"
#include "contact/posed_shape.hpp"
#include "geometry/shape.hpp"
#include "physics/contact_forces.hpp"
#include "physics/force_laws.hpp"
#include "physics/grain_set.hpp"
#include "physics/point_pair_forces.hpp"
#include "simulation/random_insertion.hpp"
#include "simulation/restart_state.hpp"

namespace rdem {

/// A run that cannot go on (non-finite state, overlap beyond the admissible fraction of R).
/// The message names the step, the grain(s) and the likely cause.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Wall-clock seconds spent in each stage since the start (for benchmarks and reports).
struct StageTimes {
  double integration = 0.0, pose = 0.0, broadPhase = 0.0, narrowPhase = 0.0, forces = 0.0;
  double halo = 0.0;  ///< stage 2c: a distributed run's communication and hand-over
  double total() const { return integration + pose + broadPhase + narrowPhase + forces + halo; }
};

class Simulation {
 public:
  // ---- set-up (before initialize) ----
  /// Shapes must be in their principal frame with volume and inertiaPerMass set.
  int addShape(const Shape& shape);
  int addGrain(int shape, const Vec3& position, const Quat& orientation, const Vec3& velocity = Vec3::Zero(),
               const Vec3& angularVelocity = Vec3::Zero());
  /// Adds a boundary (boundary/boundary.hpp); returns its id, the j of its contacts.
  int addBoundary(const Boundary& boundary);
  int addWall(const Wall& wall) { return addBoundary(wall); }
  /// The pressure-controlled membrane of eq. 6 (at most one: a second replaces the first).
  int setPressureSphere(const PressureSphere& sphere);
  void setForceLaw(const ForceLaw& law) { law_ = law; }
  /// Several materials: `pairLaws` holds the law of every pair of the `count` materials
  /// (count x count, symmetric, one law type; entry a * count + b), and setForceLaw is the
  /// pair (0, 0)'s. Shapes and boundaries are of material 0 unless set otherwise. Throws
  /// std::invalid_argument on a table of the wrong size, asymmetric or of mixed law types.
  void setMaterials(int count, const std::vector<ForceLaw>& pairLaws);
  /// The material of a shape, and its density (0: the simulation's density).
  void setShapeMaterial(int shape, int material, double density);
  void setBoundaryMaterial(int boundary, int material);
  /// A pull added to the force law within a cut-off gap (physics/cohesion.hpp).
  void setCohesion(const Cohesion& cohesion) { cohesion_ = cohesion; }
  /// Rolling and twisting resistance added to the force law (physics/rolling_resistance.hpp).
  void setRollingResistance(const RollingResistance& rolling) { rolling_ = rolling; }
  /// How contacts hand over between elementary types (contact/handover_blend.hpp).
  void setContactHandover(ContactHandover handover) { handover_ = handover; }
  void setDensity(double density) { density_ = density; }
  void setGravity(const Vec3& g) { gravity_ = g; }
  void setTimeStep(double dt) { dt_ = dt; }
  void setNeighborSkin(double skin) { skin_ = skin; }
  /// Largest admissible overlap as a fraction of the smaller sweeping radius.
  void setMaxOverlapFraction(double f) { maxOverlapFraction_ = f; }
  /// Background drag rate gamma (1 / time) of physics/viscous_damping; 0 (default): none.
  void setViscousDamping(double rate) { viscousDamping_ = rate; }
  void setTime(double t, long step) {
    time_ = t;
    step_ = step;
  }

  /// The shortest collision time of any contact the system can form: the force law's
  /// binary collision time for the smallest effective mass, taking into account that a
  /// hit at a vertex far from the centre also turns the grain (point effective mass
  /// 1/m_pt = 1/m + r^2/I_min).
  /// With rolling resistance, also the half period of the stiffest rolling or twisting
  /// spring (shortestAngularSpringTime).
  double shortestCollisionTime() const;
  double shortestAngularSpringTime() const;

  /// Build the caches and compute the forces of the initial state. Time step 0 means
  /// "use the default", shortestCollisionTime() / 25.
  void initialize();
  /// After initialize() or restore().
  bool initialized() const { return initialized_; }
  void step();

  /// What a checkpoint saves (simulation/restart_state.hpp); valid after initialize().
  RestartState restartState() const;
  /// Instead of initialize(): continue from a saved state. The shapes, force law, density
  /// and gravity must be set as they were (the set-up of the same case); the grains,
  /// boundaries, contacts, time and step are replaced. Throws std::invalid_argument when
  /// the state does not fit the shapes.
  void restore(const RestartState& state);

  // ---- between two steps (the Python module) ----
  /// A grain given to changeGrains: its shape's index, pose and velocities (world frame).
  struct NewGrain {
    int shape = 0;
    Vec3 position = Vec3::Zero();
    Quat orientation = Quat::Identity();
    Vec3 velocity = Vec3::Zero(), angularVelocity = Vec3::Zero();
  };
  /// Removes the grains `removed` (indices, any order, each once) and appends `added` (unit
  /// quaternions, taken as given), as stage 2b does for outlets and inlets: the grains kept
  /// keep their order, contacts and histories; the neighbour lists are rebuilt before the next
  /// contact search, whose forces include the new grains (their first half kick has no
  /// force). Throws std::invalid_argument, changing nothing, for an index or a shape out of
  /// range or a repeated index.
  void changeGrains(const std::vector<int>& removed, const std::vector<NewGrain>& added);
  // ---- stage 2b's pieces, which a run over ranks shares out (distributed/) ----
  /// The outlet (boundary index) that takes a grain centred at x: the first of them in the
  /// boundaries' order whose region holds x; -1 if none.
  int outletTaking(const Vec3& x) const;
  /// Outlet b has taken a grain of this mass: its counts.
  void countTaken(int outlet, double mass);
  /// Whether a grain centred at x may touch one that inlet b places: within reach of its
  /// region (the new grain's bounding radius plus the largest); along a periodic axis, always.
  bool nearInlet(int inlet, const Vec3& x) const;
  /// The batch inlet b pours at this time (none if none is due), placed among `near` (the
  /// grains nearInlet, in their order): the new grains, in order; the inlet's counts are
  /// updated. The same `near` gives the same grains.
  std::vector<NewGrain> pourBatch(int inlet, std::vector<PlacedGrain> near);
  /// Stage 2b run by a distributed run instead of exchangeGrains() (when the boundaries hold
  /// an inlet or an outlet). Empty: this process's own.
  void setGrainExchange(std::function<void()> exchange) { grainExchange_ = std::move(exchange); }
  /// Stage 2c: called after the drift and stage 2b, before the pose, by a distributed run
  /// (distributed/distributed_simulation.hpp), which overwrites its ghost grains' state there
  /// and may replace the grains (replaceGrains). Empty: no stage 2c.
  void setHaloExchange(std::function<void()> exchange) { haloExchange_ = std::move(exchange); }
  /// How a distributed run shares the boundaries' loads at the end of stage 6. Each rank
  /// counts the boundary contacts of the grains it owns (`owned`, per grain) and the grain
  /// contacts whose grain i it owns; `gather` concatenates every rank's doubles in rank order
  /// (an all-gather). The loads on the boundaries are then summed over every rank's contacts
  /// in the order one process has them (by grain id, `ids`, increasing over the grains), so
  /// that they are one process's bit for bit; a controlled periodic cell's virial is summed
  /// rank by rank instead (its images make that run differ from one process at rounding
  /// level anyway). The vectors must outlive the run. (boundaryLoad(b) stays this rank's own
  /// sum over every contact it holds, its ghosts' included.)
  struct LoadSharing {
    const std::vector<char>* owned = nullptr;
    const std::vector<long>* ids = nullptr;
    std::function<std::vector<double>(const std::vector<double>&)> gather;
  };
  void setLoadSharing(LoadSharing sharing) { loadSharing_ = std::move(sharing); }
  /// The grains replaced by `next` (before initialize(), or within stage 2c): old grain g is
  /// next's newIndex[g], -1 if it is gone; newIndex increases over the grains kept, which
  /// keep their contacts and histories; the grains of `next` no old grain maps to are new.
  /// The neighbour lists are rebuilt before the next contact search. Throws
  /// std::invalid_argument, changing nothing, for a mapping that does not fit or a shape
  /// out of range.
  void replaceGrains(GrainSet next, const std::vector<int>& newIndex);
  /// Histories handed over with grains (a distributed run's migrants): each contact given
  /// (grain indices i < j, or grain i and boundary j) takes its tangential spring, and its
  /// angular springs when the case keeps them (`angular`, one per contact or empty), into the
  /// contact found at the next step with the same i, j, type and features. Call after
  /// replaceGrains, within stage 2c.
  void adoptContactHistories(const std::vector<Contact>& grainContacts, const std::vector<AngularSprings>& grainAngular,
                             const std::vector<Contact>& boundaryContacts,
                             const std::vector<AngularSprings>& boundaryAngular);
  /// The neighbour skin the run uses: set, or the default (half the smallest sweeping radius).
  double effectiveNeighborSkin() const;
  /// Grains moved from outside between two steps (positions set): the next step rebuilds the
  /// neighbour lists (and wraps the grains into a periodic cell) before finding contacts.
  void grainsMoved() { listsStale_ = true; }

  // ---- state ----
  const std::vector<Shape>& shapes() const { return shapes_; }
  const GrainSet& grains() const { return grains_; }
  GrainSet& grains() { return grains_; }
  const std::vector<Boundary>& boundaries() const { return boundaries_; }
  /// Boundaries may be driven between steps (e.g. a wall given a new velocity).
  std::vector<Boundary>& boundaries() { return boundaries_; }
  /// The id of the first boundary of type B, or -1.
  template <class B>
  int firstBoundaryOf() const {
    for (size_t b = 0; b < boundaries_.size(); ++b)
      if (std::holds_alternative<B>(boundaries_[b])) return static_cast<int>(b);
    return -1;
  }
  /// What the grains exerted on boundary b during the last step (boundary/boundary.hpp).
  BoundaryLoad boundaryLoad(int b) const;
  bool hasPressureSphere() const { return firstBoundaryOf<PressureSphere>() >= 0; }
  const PressureSphere& pressureSphere() const { return std::get<PressureSphere>(boundaries_.at(pressureSphereId())); }
  PressureSphere& pressureSphere() { return std::get<PressureSphere>(boundaries_.at(pressureSphereId())); }
  /// Boundary id of the membrane in boundary contacts (Contact::j); -1 without one.
  int pressureSphereId() const { return firstBoundaryOf<PressureSphere>(); }
  /// Grain g's skeleton in the world at the current step (valid after initialize()).
  PosedShape posedGrain(int g) const { return posed_.view(g); }
  /// The lattice of the periodic cell (boundary/periodic_cell.hpp); no periodic axis without one.
  const PeriodicLattice& lattice() const { return lattice_; }
  /// Grain contact c's partner as c sees it: the image of grain c.j it touches (grain c.j
  /// itself but across a periodic cell's face; then a copy of its skeleton, shifted, valid
  /// until the calling thread's next call).
  PosedShape partnerView(const Contact& c) const;
  /// The centre of that image.
  Vec3 partnerCentre(const Contact& c) const;
  /// The grain contacts of the last step, in (i, j) order. When the forces were evaluated per
  /// pair (forcesPerPair()), the records are built at the first ask after the step: not to be
  /// asked from two threads at once.
  const ContactStore& grainContacts() const {
    ensureGrainContactRecords();
    return grainContacts_;
  }
  /// What each grain contact exerted this step (physics/contact_forces.hpp), in the order of
  /// grainContacts(): the force on i, blended contacts' -E grad(weight) included.
  const std::vector<PairWrench>& grainContactWrenches() const {
    ensureGrainContactRecords();
    return grainWrenches_;
  }
  /// Whether the last step evaluated the grain contacts' forces per Verlet pair, without
  /// contact records (physics/point_pair_forces.hpp): point grains only, under a law without
  /// history, with no cohesion and no rolling resistance.
  bool forcesPerPair() const { return forcesPerPair_; }
  /// Whether such systems may take that path (the default); off, they take the contact
  /// records' path as other shapes do (for comparisons and benchmarks: the same forces).
  void allowForcesPerPair(bool allowed) { pairPathAllowed_ = allowed; }
  /// Grain-boundary contacts, grouped by grain; Contact::j is the boundary id.
  const ContactStore& boundaryContacts() const { return boundaryContacts_; }
  const ForceLaw& forceLaw() const { return law_; }
  ContactHandover contactHandover() const { return handover_; }
  const Cohesion& cohesion() const { return cohesion_; }
  const RollingResistance& rollingResistance() const { return rolling_; }
  double density() const { return density_; }
  /// The density of the grains of shape s.
  double shapeDensity(int s) const;
  const MaterialSet& materials() const { return materials_; }
  const Vec3& gravity() const { return gravity_; }
  double timeStep() const { return dt_; }
  double neighborSkin() const { return skin_; }
  double viscousDamping() const { return viscousDamping_; }
  double time() const { return time_; }
  long stepCount() const { return step_; }
  const StageTimes& stageTimes() const { return times_; }
  long neighborListBuilds() const { return listBuildOffset_ + neighbors_.rebuildCount(); }
  size_t neighborPairs() const { return neighbors_.pairs().size(); }
  /// Candidate sub-element pairs over all neighbour pairs (contact/feature_pair_list).
  size_t featurePairs() const { return features_.size(); }
  /// Pass over the candidates that cannot touch yet (the default; CandidateSkips in
  /// contact/narrow_phase.hpp), or examine every candidate every step (off: for tests and
  /// benchmarks; the contacts are the same).
  void setCandidateSkipping(bool on) { features_.setSkipping(on); }

  /// The invariants of the current step, checked from scratch (simulation/validation.cpp):
  /// unit quaternions, the neighbour list and its per-grain index, the contact groups, and
  /// that no touching grain pair, elementary contact or boundary contact is missing. Returns
  /// what is wrong (at most 20 items); empty when all holds. RDEM_VALIDATE builds run it after
  /// every step and stop at the first problem.
  std::vector<std::string> validate() const;
  /// What makes a saved state unusable with this set-up (an index out of range, a value that
  /// is not finite, groups that do not cover the contacts), or nothing.
  std::optional<std::string> restartStateProblem(const RestartState& state) const;

  double kineticEnergy() const;
  double elasticEnergy() const;
  /// R* of a grain contact and of a boundary contact (contact/contact_curvature.hpp).
  double grainContactCurvature(const Contact& c) const;
  double boundaryContactCurvature(const Contact& c) const;
  double potentialEnergy() const;

 private:
  void prepareCaches();
  void refreshLattice();
  PeriodicCell* periodicCell();
  const PeriodicCell* periodicCell() const;
  /// After the boundaries' drift: the grains follow a pressure-controlled cell's change of size.
  void followTheCell(const PeriodicLattice& before);
  void wrapIntoCell();
  /// Stage 2b (simulation/grain_exchange.cpp): the outlets' grains removed, the inlets' due
  /// batches placed; the contacts renumbered (histories kept) and both lists marked stale.
  void exchangeGrains();
  /// Inlet's due batch placed without overlap; returns how many grains it placed.
  /// Grain g's skeleton shifted to its periodic image (a per-thread copy, as partnerView).
  PosedShape imageOf(int g, const LatticeImage& image) const;
  /// Per axis a: the sum over grain contacts of f_a l_a (l from j's image to i) plus the sum
  /// of m v_a^2 (BoundaryLoad::grainVirial).
  Vec3 grainVirial() const;
  /// The same over the grain contacts and grains a distributed run's rank counts.
  Vec3 ownedGrainVirial() const;
  void poseGrains();
  void detectContacts();
  /// Whether a spring carries over steps: a law with friction, or rolling resistance.
  bool lawsKeepHistory() const;
  /// The narrow phase of point grains (spheres): one possible contact per pair.
  void findPointContacts();
  /// The narrow phase of other shapes: each pair's candidate feature pairs.
  void findShapeContacts();
  /// Whether this step's laws let the forces be evaluated per pair (forcesPerPair()).
  bool pairPathApplies() const;
  /// Stage 6 of point grains under such laws (physics/point_pair_forces.hpp).
  void computePointPairForces();
  /// Builds the grain contact records and wrenches from the pair forces when they are stale
  /// (grainContacts()); valid from the pair loop to the next pose (pairForcesMatchPoses_).
  void ensureGrainContactRecords() const;
  void computeForces();
  void takeBoundaryLoads();
  std::optional<std::string> boundaryFailure() const;
  /// Throws SimulationError: "step n (t): <what>. Likely cause: ..." (the placement before
  /// the first step, else the time step or the stiffness).
  [[noreturn]] void fail(const std::string& what) const;
  void checkState() const;
  bool stateLooksSane() const;

  std::vector<Shape> shapes_;
  GrainSet grains_;
  std::vector<Boundary> boundaries_;
  ForceLaw law_{LinearSpringDashpot{}};
  ContactHandover handover_ = ContactHandover::blend;
  MaterialSet materials_;
  std::vector<double> shapeDensity_;  ///< per shape; 0: density_
  Cohesion cohesion_;
  RollingResistance rolling_;
  double density_ = 1.0;
  Vec3 gravity_ = Vec3::Zero();
  double dt_ = 0.0;
  double skin_ = -1.0;  // < 0: default, half the smallest sweeping radius
  double maxOverlapFraction_ = 0.5;
  double viscousDamping_ = 0.0;
  double time_ = 0.0;
  long step_ = 0;

  PeriodicLattice lattice_;   // of the periodic cell among the boundaries, refreshed after each drift
  double imageTravel_ = 0.0;  // added to every grain's travel at the next pose (followTheCell)
  PosedShapeCache posed_;
  NeighborList neighbors_;
  std::vector<double> boundingRadii_;
  std::vector<double> pointRadii_;  // per grain when pointsOnly_: the sweeping radius
  // grainContacts_ and grainWrenches_ are built at the first ask after a step whose forces
  // were evaluated per pair (grainRecordsStale_); hence mutable.
  mutable ContactStore grainContacts_;
  ContactStore boundaryContacts_;
  FeaturePairList features_;
  mutable std::vector<PairWrench> grainWrenches_;  // one per grain contact, this step's
  bool pairPathAllowed_ = true;                    // allowForcesPerPair()
  bool forcesPerPair_ = false;                     // this step's forces were evaluated per pair
  PairForces pairForces_;                          // then, per Verlet pair, this step's
  PeriodicLattice pairLattice_;                    // the lattice they were found in
  bool pairForcesMatchPoses_ = false;              // the poses are still those of pairForces_
  bool pairTooDeep_ = false;                       // a pair overlapped beyond maxOverlapFraction_
  mutable bool grainRecordsStale_ = false;         // grainContacts_ is not yet built from them
  // Grain poses at the last build of the two Verlet lists (for restartState()).
  std::vector<Vec3> positionsAtListBuild_;
  std::vector<Quat> orientationsAtListBuild_;
  long listBuildOffset_ = 0;  // builds before a restore, so that the count survives it
  StageTimes times_;
  bool pointsOnly_ = false;              // every shape isPoint(): the narrow phase skips the candidates
  bool exchanges_ = false;               // an inlet or an outlet among the boundaries: stage 2b runs
  std::vector<int> outlets_;             // the boundaries that are outlets, in order
  std::vector<int> newIndex_;            // stage 2b's renumbering of the grains (grain_exchange.cpp)
  bool listsStale_ = false;              // grains came or went since the last build: rebuild at the next step
  std::function<void()> grainExchange_;  // stage 2b over ranks, or empty
  std::function<void()> haloExchange_;   // stage 2c, or empty
  LoadSharing loadSharing_;              // a distributed run's (gather set), or none
  /// The number a diagnostic gives grain g: its id in the whole system over MPI ranks
  /// (loadSharing_.ids), its index in one process.
  long grainId(int g) const { return loadSharing_.ids ? (*loadSharing_.ids)[g] : g; }
  /// Every boundary's load summed over the contacts of all ranks (LoadSharing).
  std::vector<BoundaryLoad> sharedBoundaryLoads() const;
  bool initialized_ = false;
};

}  // namespace rdem
