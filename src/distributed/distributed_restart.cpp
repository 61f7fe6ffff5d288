// DistributedSimulation::restartState(): the whole system's RestartState gathered from the
// ranks, so that a checkpoint of a run on N ranks restarts on M (or in one process). Grains
// come from their owners, in id order; each grain contact from the owner of its grain i (the
// rank that has it with its whole history), each boundary contact from its grain's owner.
// The Verlet lists are those a build at this step makes: the state's list-build poses are
// the current poses, and its contacts are grouped by the pairs of that list.
#include <algorithm>

#include "contact/neighbor_list.hpp"
#include "distributed/distributed_simulation.hpp"
#include "distributed/mpi_exchange.hpp"

namespace rdem {
namespace {

bool byPair(const ContactRecord& a, const ContactRecord& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

}  // namespace

RestartState DistributedSimulation::restartState() const {
  RestartState state;
  state.time = sim_.time();
  state.step = sim_.stepCount();
  state.timeStep = sim_.timeStep();
  state.neighborSkin = sim_.neighborSkin();
  state.boundaries = sim_.boundaries();  // alike on every rank
  for (const GrainRecord& r : gatherOwned()) appendRecord(state.grains, r);
  const int n = state.grains.size();
  // In a periodic cell, the grains wrapped into it, as one process's list build leaves them.
  const PeriodicLattice& lattice = sim_.lattice();
  if (lattice.any())
    for (Vec3& x : state.grains.position) x = lattice.wrap(x);
  for (Boundary& b : state.boundaries)
    if (PeriodicCell* cell = std::get_if<PeriodicCell>(&b)) {
      cell->sizeAtListBuild = cell->lattice.size;
      cell->shearAtListBuild = cell->lattice.shear;
    }
  state.positionsAtListBuild = state.grains.position;
  state.orientationsAtListBuild = state.grains.orientation;
  state.listBuilds = sim_.neighborListBuilds();

  // Every rank's contacts of its own grains (grain i's owner for a pair), gathered.
  std::vector<ContactRecord> pairs, walls;
  const ContactStore& grainStore = sim_.grainContacts();
  for (size_t k = 0; k < grainStore.size(); ++k) {
    const Contact& c = grainStore.contacts()[k];
    if (owned_[c.i])
      pairs.push_back(contactRecordOf(c, ids_, false,
                                      grainStore.keepsAngularSprings() ? &grainStore.angularSprings()[k] : nullptr));
  }
  const ContactStore& boundaryStore = sim_.boundaryContacts();
  for (size_t k = 0; k < boundaryStore.size(); ++k) {
    const Contact& c = boundaryStore.contacts()[k];
    if (owned_[c.i])
      walls.push_back(contactRecordOf(
          c, ids_, true, boundaryStore.keepsAngularSprings() ? &boundaryStore.angularSprings()[k] : nullptr));
  }
  std::vector<ContactRecord> allPairs = gatherAll(comm_, pairs), allWalls = gatherAll(comm_, walls);
  // One process's order: by (i, j), each pair's contacts as its owner found them.
  std::stable_sort(allPairs.begin(), allPairs.end(), byPair);
  std::stable_sort(allWalls.begin(), allWalls.end(), byPair);
  const bool angular = grainStore.keepsAngularSprings();
  for (const ContactRecord& r : allPairs) {
    state.grainContacts.push_back(contactOf(r, static_cast<int>(r.i), static_cast<int>(r.j)));
    if (angular) state.grainAngularSprings.push_back(angularSpringsOf(r));
  }
  for (const ContactRecord& r : allWalls) {
    state.boundaryContacts.push_back(contactOf(r, static_cast<int>(r.i), static_cast<int>(r.j)));
    if (angular) state.boundaryAngularSprings.push_back(angularSpringsOf(r));
  }

  // The groups: grain contacts by the pairs of the list built at these poses (every contact's
  // pair is in it: a contact is closer than the skin), boundary contacts by grain.
  std::vector<double> radii(n);
  for (int g = 0; g < n; ++g) radii[g] = sim_.shapes()[state.grains.shape[g]].boundingRadius;
  NeighborList list;
  list.setSkin(state.neighborSkin, sim_.cohesion().range);
  list.build(state.positionsAtListBuild, radii, lattice);
  state.grainContactGroups.assign(list.pairs().size() + 1, 0);
  size_t k = 0;
  for (size_t p = 0; p < list.pairs().size(); ++p) {
    state.grainContactGroups[p] = k;
    while (k < state.grainContacts.size() && state.grainContacts[k].i == list.pairs()[p].first &&
           state.grainContacts[k].j == list.pairs()[p].second)
      ++k;
  }
  state.grainContactGroups.back() = k;
  if (k != state.grainContacts.size())
    throw std::logic_error("restartState: a grain contact is not in the neighbour list of its poses");
  state.boundaryContactGroups.assign(static_cast<size_t>(n) + 1, 0);
  for (const Contact& c : state.boundaryContacts) ++state.boundaryContactGroups[c.i + 1];
  for (int g = 0; g < n; ++g) state.boundaryContactGroups[g + 1] += state.boundaryContactGroups[g];
  return state;
}

}  // namespace rdem
