#include "distributed/distributed_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "distributed/ghost_image.hpp"
#include "distributed/mpi_exchange.hpp"

namespace rdem {
namespace {

constexpr int kRefreshTag = 71;  ///< the ghosts' refresh messages (one per neighbour per step)

}  // namespace

DistributedSimulation::DistributedSimulation(MPI_Comm comm, Simulation whole, Decomposition how)
    : comm_(comm), sim_(std::move(whole)), how_(how) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  for (const Boundary& b : sim_.boundaries()) hasOutlets_ = hasOutlets_ || std::holds_alternative<Outlet>(b);
  const int cell = sim_.firstBoundaryOf<PeriodicCell>();
  if (cell >= 0) lattice_ = std::get<PeriodicCell>(sim_.boundaries()[cell]).lattice;
  // The domain: the periodic cell along its axes, the box of the centres along the others.
  const GrainSet& all = sim_.grains();
  Vec3 lower = Vec3::Constant(1e300), upper = Vec3::Constant(-1e300);
  for (int g = 0; g < all.size(); ++g) {
    lower = lower.cwiseMin(all.position[g]);
    upper = upper.cwiseMax(all.position[g]);
  }
  if (all.size() == 0) lower = upper = Vec3::Zero();
  std::array<bool, 3> periodic{};
  for (int a = 0; a < 3; ++a) {
    periodic[a] = lattice_.periodic[a];
    if (periodic[a]) {
      lower[a] = lattice_.origin[a];
      upper[a] = lattice_.origin[a] + lattice_.size[a];
    }
  }
  const Vec3 extent = upper - lower;  // 0 along an axis where every centre is alike: any cut
  domainLower_ = lower;
  domainExtent_ = extent;
  periodic_ = periodic;
  // A sheared cell's images above and below slide along x: boxes that span the whole of x
  // are at the same distance from a grain and from all its images.
  cuttable_ = {!lattice_.sheared(), true, true};
  if (how_.bisection) {
    boxes_ = DomainBoxes::bisection(lower, extent, periodic, ranks_, all.position, cuttable_);
  } else {
    std::array<int, 3> counts = how_.counts;
    if (counts == std::array<int, 3>{0, 0, 0}) counts = gridCountsFor(ranks_, extent, cuttable_);
    if (counts[0] * counts[1] * counts[2] != ranks_)
      throw std::invalid_argument("a grid of " + std::to_string(counts[0]) + " x " + std::to_string(counts[1]) + " x " +
                                  std::to_string(counts[2]) + " boxes for " + std::to_string(ranks_) + " ranks");
    if (!cuttable_[0] && counts[0] != 1)
      throw std::invalid_argument("a sheared periodic cell is cut along y and z only, not into " +
                                  std::to_string(counts[0]) + " boxes along x");
    boxes_ = DomainBoxes::grid(lower, extent, counts, periodic);
  }
  followsTheCell_ = cell >= 0 && std::get<PeriodicCell>(sim_.boundaries()[cell]).controlled();
  // The halo of the invariant in the header.
  double largest = 0.0;
  for (const Shape& s : sim_.shapes()) largest = std::max(largest, s.boundingRadius);
  const double skin = sim_.effectiveNeighborSkin();
  sim_.setNeighborSkin(skin);
  halo_ = 2.0 * largest + skin + sim_.cohesion().range;
  // This rank keeps its own grains and those that will be its ghosts (the first hand-over
  // sends them again, exact): a restored state keeps their contacts with its own grains.
  GrainSet mine;
  std::vector<int> newIndex(all.size(), -1);
  for (int g = 0; g < all.size(); ++g) {
    const bool own = boxes_.owner(all.position[g]) == rank_;
    if (!own && boxes_.distance(all.position[g], rank_) > halo_) continue;
    newIndex[g] = mine.size();
    mine.append(all, g);
    ids_.push_back(g);
    owned_.push_back(own ? 1 : 0);
  }
  wholeCount_ = all.size();
  sim_.replaceGrains(std::move(mine), newIndex);
  sim_.setGrainExchange([this] { exchangeStage(); });
  sim_.setHaloExchange([this] { haloStage(); });
  sim_.setLoadSharing({&owned_, &ids_, [this](const std::vector<double>& mine) { return gatherAll(comm_, mine); }});
}

void DistributedSimulation::initialize() {
  handOver();
  if (!sim_.initialized()) sim_.initialize();  // a restored state has its forces
}

void DistributedSimulation::step() { sim_.step(); }

int DistributedSimulation::ownedCount() const {
  return static_cast<int>(std::count(owned_.begin(), owned_.end(), char{1}));
}

double DistributedSimulation::largestOwnedMove2() const {
  const GrainSet& grains = sim_.grains();
  double largest = 0.0;
  for (int g = 0; g < grains.size(); ++g) {
    if (!owned_[g]) continue;
    Vec3 d = grains.position[g] - positionAtHandOver_[g];
    for (int a = 0; a < 3; ++a) {
      if (lattice_.periodic[a]) d[a] -= lattice_.size[a] * std::round(d[a] / lattice_.size[a]);
      if (!cuttable_[a]) d[a] = 0.0;  // every box spans this axis: a move along it changes no distance
    }
    largest = std::max(largest, d.squaredNorm());
  }
  return largest;
}

void DistributedSimulation::exchangeStage() {
  const GrainSet& grains = sim_.grains();
  const std::vector<Boundary>& boundaries = sim_.boundaries();
  // Outlets: each rank tests the grains it owns; every rank counts every grain taken, in id
  // order (one process's grain order), and drops its copy.
  struct Taken {
    long id;
    int outlet;
    double mass;
  };
  std::vector<Taken> taken;
  if (hasOutlets_) {
    std::vector<Taken> mine;
    for (int g = 0; g < grains.size(); ++g) {
      if (!owned_[g]) continue;
      const int outlet = sim_.outletTaking(grains.position[g]);
      if (outlet >= 0) mine.push_back({ids_[g], outlet, grains.mass[g]});
    }
    taken = gatherAll(comm_, mine);
    std::sort(taken.begin(), taken.end(), [](const Taken& a, const Taken& b) { return a.id < b.id; });
    for (const Taken& t : taken) sim_.countTaken(t.outlet, t.mass);
  }
  bool pours = false;  // alike on every rank: the same time and inlets
  for (const Boundary& b : boundaries)
    if (const Inlet* inlet = std::get_if<Inlet>(&b)) pours = pours || inlet->dueAt(sim_.time()) > 0;
  if (taken.empty() && !pours) return;  // most steps
  std::vector<long> takenIds(taken.size());
  for (size_t k = 0; k < taken.size(); ++k) takenIds[k] = taken[k].id;
  std::vector<int> removed;
  std::vector<char> kept(grains.size(), 1);
  for (int g = 0; g < grains.size(); ++g)
    if (std::binary_search(takenIds.begin(), takenIds.end(), ids_[g])) {
      removed.push_back(g);
      kept[g] = 0;
    }
  // Inlets, in the boundaries' order: every rank places the same batch among the same grains
  // (every rank's own near the region, by id, then those poured before at this step) and
  // keeps those that fall in its box. New grains take the next ids, as one process appends them.
  const long keptCount = wholeCount_ - static_cast<long>(taken.size());
  long nextId = keptCount;
  std::vector<Simulation::NewGrain> arriving;
  std::vector<long> arrivingIds;
  std::vector<PlacedGrain> pouredHere;
  for (int b = 0; b < static_cast<int>(boundaries.size()); ++b) {
    const Inlet* inlet = std::get_if<Inlet>(&boundaries[b]);
    if (!inlet || inlet->dueAt(sim_.time()) == 0) continue;
    std::vector<GrainRecord> mine;
    for (int g = 0; g < grains.size(); ++g)
      if (owned_[g] && kept[g] && sim_.nearInlet(b, grains.position[g])) mine.push_back(recordOf(grains, g, ids_[g]));
    std::vector<GrainRecord> all = gatherAll(comm_, mine);
    std::sort(all.begin(), all.end(), [](const GrainRecord& a, const GrainRecord& c) { return a.id < c.id; });
    std::vector<PlacedGrain> near;
    for (const GrainRecord& r : all)
      near.push_back(
          {r.shape, asVec3(r.position), Quat(r.orientation[3], r.orientation[0], r.orientation[1], r.orientation[2])});
    for (const PlacedGrain& p : pouredHere)
      if (sim_.nearInlet(b, p.position)) near.push_back(p);
    for (const Simulation::NewGrain& n : sim_.pourBatch(b, std::move(near))) {
      pouredHere.push_back({n.shape, n.position, n.orientation});
      if (boxes_.owner(n.position) == rank_) {
        arriving.push_back(n);
        arrivingIds.push_back(nextId);
      }
      ++nextId;
    }
  }
  if (taken.empty() && nextId == keptCount) return;
  // This rank's grains: those kept, renumbered as one process renumbers them (an id less the
  // grains taken before it), then the new ones it owns; the ghosts follow at stage 2c.
  std::vector<long> ids;
  std::vector<char> owned;
  for (int g = 0; g < grains.size(); ++g) {
    if (!kept[g]) continue;
    const long before = std::lower_bound(takenIds.begin(), takenIds.end(), ids_[g]) - takenIds.begin();
    ids.push_back(ids_[g] - before);
    owned.push_back(owned_[g]);
  }
  ids.insert(ids.end(), arrivingIds.begin(), arrivingIds.end());
  owned.insert(owned.end(), arriving.size(), char{1});
  sim_.changeGrains(removed, arriving);
  ids_ = std::move(ids);
  owned_ = std::move(owned);
  wholeCount_ = nextId;
  grainsChanged_ = true;
}

void DistributedSimulation::haloStage() {
  lattice_ = sim_.lattice();                                           // a sheared cell's offset moves every step
  if (followsTheCell_) boxes_.follow(lattice_.origin, lattice_.size);  // the boxes are cut from the cell as it is now
  if (grainsChanged_) {  // grains came or went at stage 2b (the same step on every rank)
    grainsChanged_ = false;
    handOver();
    return;
  }
  double move2 = largestOwnedMove2();
  MPI_Allreduce(MPI_IN_PLACE, &move2, 1, MPI_DOUBLE, MPI_MAX, comm_);
  const double allowed = 0.5 * sim_.neighborSkin();
  if (move2 > allowed * allowed)
    handOver();
  else
    refreshGhosts();
}

void DistributedSimulation::refreshGhosts() {
  GrainSet& grains = sim_.grains();
  std::vector<std::vector<GhostState>>& outgoing = refreshOut_;
  outgoing.resize(ranks_);
  for (int r = 0; r < ranks_; ++r) {
    outgoing[r].clear();
    for (int g : sendTo_[r]) {
      const Quat& q = grains.orientation[g];
      outgoing[r].push_back({asArray(grains.position[g]),
                             asArray(grains.velocity[g]),
                             asArray(grains.angularMomentum[g]),
                             asArray(grains.angularVelocity[g]),
                             {q.x(), q.y(), q.z(), q.w()}});
    }
  }
  // Point to point with the neighbours only: what each sends and receives is known since the
  // last hand-over (this rank's sendTo_[r] is rank r's receiveFrom_[this rank]).
  std::vector<std::vector<GhostState>>& incoming = refreshIn_;
  incoming.resize(ranks_);
  refreshRequests_.clear();
  for (int r = 0; r < ranks_; ++r) {
    incoming[r].resize(receiveFrom_[r].size());
    if (incoming[r].empty()) continue;
    refreshRequests_.emplace_back();
    MPI_Irecv(static_cast<void*>(incoming[r].data()), static_cast<int>(incoming[r].size() * sizeof(GhostState)),
              MPI_BYTE, r, kRefreshTag, comm_, &refreshRequests_.back());
  }
  for (int r = 0; r < ranks_; ++r) {
    if (outgoing[r].empty()) continue;
    refreshRequests_.emplace_back();
    MPI_Isend(outgoing[r].data(), static_cast<int>(outgoing[r].size() * sizeof(GhostState)), MPI_BYTE, r, kRefreshTag,
              comm_, &refreshRequests_.back());
  }
  refreshStatuses_.resize(refreshRequests_.size());
  MPI_Waitall(static_cast<int>(refreshRequests_.size()), refreshRequests_.data(), refreshStatuses_.data());
  for (size_t m = 0, r = 0; r < incoming.size(); ++r) {  // the receives came first, by rank
    if (incoming[r].empty()) continue;
    int bytes = 0;
    MPI_Get_count(&refreshStatuses_[m++], MPI_BYTE, &bytes);
    if (bytes != static_cast<int>(incoming[r].size() * sizeof(GhostState)))
      throw std::logic_error("rank " + std::to_string(rank_) + ": ghost refresh from rank " + std::to_string(r) +
                             " does not match the last hand-over");
  }
  for (int r = 0; r < ranks_; ++r) {
    for (size_t k = 0; k < incoming[r].size(); ++k) {
      const int g = receiveFrom_[r][k];
      const GhostState& s = incoming[r][k];
      // The owner may have wrapped the grain into the cell at its own list build: keep the
      // copy continuous with the one this rank's lists were built with (its image n, with
      // the velocity of that image across a sheared face).
      Vec3 x = asVec3(s.position), v = asVec3(s.velocity);
      asImageNearestTo(lattice_, grains.position[g], x, v);
      grains.position[g] = x;
      grains.velocity[g] = v;
      grains.angularMomentum[g] = asVec3(s.angularMomentum);
      grains.angularVelocity[g] = asVec3(s.angularVelocity);
      grains.orientation[g] = Quat(s.orientation[3], s.orientation[0], s.orientation[1], s.orientation[2]);
    }
  }
}

void DistributedSimulation::rebalanceIfNeeded() {
  if (!how_.bisection || ranks_ == 1) return;
  long load[2] = {ownedCount(), ownedCount()};  // the most, and the sum
  MPI_Allreduce(MPI_IN_PLACE, &load[0], 1, MPI_LONG, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &load[1], 1, MPI_LONG, MPI_SUM, comm_);
  if (!(load[0] > how_.rebalanceAbove * double(load[1]) / ranks_)) return;
  // Every rank's own centres, in id order on every rank: the same cuts everywhere.
  struct Centre {
    long id;
    std::array<double, 3> x;
  };
  std::vector<Centre> mine;
  const GrainSet& grains = sim_.grains();
  for (int g = 0; g < grains.size(); ++g)
    if (owned_[g]) mine.push_back({ids_[g], asArray(grains.position[g])});
  std::vector<Centre> all = gatherAll(comm_, mine);
  std::sort(all.begin(), all.end(), [](const Centre& a, const Centre& b) { return a.id < b.id; });
  std::vector<Vec3> centres(all.size());
  for (size_t k = 0; k < all.size(); ++k) centres[k] = asVec3(all[k].x);
  Vec3 lower = domainLower_, extent = domainExtent_;
  for (int a = 0; a < 3; ++a)
    if (periodic_[a]) {  // the cell as it is now (a pressure-controlled one changes)
      lower[a] = lattice_.origin[a];
      extent[a] = lattice_.size[a];
    }
  boxes_ = DomainBoxes::bisection(lower, extent, periodic_, ranks_, centres, cuttable_);
  ++rebalances_;
}

void DistributedSimulation::handOver() {
  if (handOvers_ > 0) rebalanceIfNeeded();  // the first: the constructor's cut of the whole system
  const GrainSet& grains = sim_.grains();
  const int n = grains.size();
  // Round 1: the owned grains that left this rank's box go to their new owner, with the
  // histories of their contacts.
  std::vector<int> destination(n, -1);
  std::vector<std::vector<GrainRecord>> migrants(ranks_);
  for (int g = 0; g < n; ++g) {
    if (!owned_[g]) continue;
    const int owner = boxes_.owner(grains.position[g]);
    if (owner == rank_) continue;
    destination[g] = owner;
    migrants[owner].push_back(recordOf(grains, g, ids_[g]));
  }
  std::vector<std::vector<ContactRecord>> histories(ranks_);
  const ContactStore& pairs = sim_.grainContacts();
  for (size_t k = 0; k < pairs.size(); ++k) {
    const Contact& c = pairs.contacts()[k];
    const int to = destination[c.i], alsoTo = destination[c.j];
    if (to < 0 && alsoTo < 0) continue;
    const AngularSprings* angular = pairs.keepsAngularSprings() ? &pairs.angularSprings()[k] : nullptr;
    const ContactRecord record = contactRecordOf(c, ids_, false, angular);
    if (to >= 0) histories[to].push_back(record);
    if (alsoTo >= 0 && alsoTo != to) histories[alsoTo].push_back(record);
  }
  const ContactStore& walls = sim_.boundaryContacts();
  for (size_t k = 0; k < walls.size(); ++k) {
    const Contact& c = walls.contacts()[k];
    if (destination[c.i] < 0) continue;
    const AngularSprings* angular = walls.keepsAngularSprings() ? &walls.angularSprings()[k] : nullptr;
    histories[destination[c.i]].push_back(contactRecordOf(c, ids_, true, angular));
  }
  const std::vector<std::vector<GrainRecord>> arrived = exchangeAllToAll(comm_, migrants);
  const std::vector<std::vector<ContactRecord>> arrivedHistories = exchangeAllToAll(comm_, histories);

  // This rank's grains now, by id: those it kept and those that arrived.
  std::vector<GrainRecord> owned;
  for (int g = 0; g < n; ++g)
    if (owned_[g] && destination[g] < 0) owned.push_back(recordOf(grains, g, ids_[g]));
  for (const auto& from : arrived) {
    owned.insert(owned.end(), from.begin(), from.end());
    migrantsReceived_ += static_cast<long>(from.size());
  }
  const auto byId = [](const GrainRecord& a, const GrainRecord& b) { return a.id < b.id; };
  std::sort(owned.begin(), owned.end(), byId);

  // Round 2: every owned grain within the halo of another rank's box is a ghost there.
  std::vector<std::vector<GrainRecord>> ghostsOut(ranks_);
  for (const GrainRecord& r : owned)
    for (int to = 0; to < ranks_; ++to)
      if (to != rank_ && boxes_.distance(asVec3(r.position), to) <= halo_) ghostsOut[to].push_back(r);
  const std::vector<std::vector<GrainRecord>> ghostsIn = exchangeAllToAll(comm_, ghostsOut);

  // The new local grains, by id: owned then ghosts merged; a grain already here keeps its
  // contacts (its old index maps to its new one).
  struct Entry {
    const GrainRecord* record;
    bool owned;
  };
  std::vector<Entry> entries;
  for (const GrainRecord& r : owned) entries.push_back({&r, true});
  for (const auto& from : ghostsIn)
    for (const GrainRecord& r : from) entries.push_back({&r, false});
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.record->id < b.record->id; });
  GrainSet next;
  std::vector<long> nextIds;
  std::vector<char> nextOwned;
  std::vector<int> newIndex(n, -1);
  for (const Entry& e : entries) {
    const auto old = std::lower_bound(ids_.begin(), ids_.end(), e.record->id);
    if (old != ids_.end() && *old == e.record->id) newIndex[old - ids_.begin()] = next.size();
    appendRecord(next, *e.record);
    nextIds.push_back(e.record->id);
    nextOwned.push_back(e.owned ? 1 : 0);
  }
  // Who sends this rank's ghosts, and whom it sends, in the order of round 2.
  const auto localOf = [&](long id) {
    const auto at = std::lower_bound(nextIds.begin(), nextIds.end(), id);
    return at != nextIds.end() && *at == id ? static_cast<int>(at - nextIds.begin()) : -1;
  };
  std::vector<std::vector<int>> sendTo(ranks_), receiveFrom(ranks_);
  for (int to = 0; to < ranks_; ++to)
    for (const GrainRecord& r : ghostsOut[to]) sendTo[to].push_back(localOf(r.id));
  for (int from = 0; from < ranks_; ++from)
    for (const GrainRecord& r : ghostsIn[from]) receiveFrom[from].push_back(localOf(r.id));
  // The arrived grains' histories, in local indices (a partner that is not here cannot touch).
  std::vector<Contact> pairHistories, wallHistories;
  std::vector<AngularSprings> pairAngular, wallAngular;
  for (const auto& from : arrivedHistories)
    for (const ContactRecord& r : from) {
      const int i = localOf(r.i), j = r.withBoundary ? static_cast<int>(r.j) : localOf(r.j);
      if (i < 0 || j < 0) continue;
      (r.withBoundary ? wallHistories : pairHistories).push_back(contactOf(r, i, j));
      (r.withBoundary ? wallAngular : pairAngular).push_back(angularSpringsOf(r));
    }
  sim_.replaceGrains(std::move(next), newIndex);
  ids_ = std::move(nextIds);
  owned_ = std::move(nextOwned);
  sendTo_ = std::move(sendTo);
  receiveFrom_ = std::move(receiveFrom);

  sim_.adoptContactHistories(pairHistories, pairAngular, wallHistories, wallAngular);
  positionAtHandOver_ = sim_.grains().position;
  ++handOvers_;
}

std::vector<GrainRecord> DistributedSimulation::gatherOwned() const {
  std::vector<GrainRecord> mine;
  for (int g = 0; g < sim_.grains().size(); ++g)
    if (owned_[g]) mine.push_back(recordOf(sim_.grains(), g, ids_[g]));
  std::vector<GrainRecord> all = gatherAll(comm_, mine);
  std::sort(all.begin(), all.end(), [](const GrainRecord& a, const GrainRecord& b) { return a.id < b.id; });
  return all;
}

}  // namespace rdem
