// Stage 2b of Simulation::step: grains leave through the outlets and enter from the inlets
// (boundary/outlet.hpp, boundary/inlet.hpp). It runs after the drift, before the pose: the
// grains taken away have pushed their neighbours for the last time in the half kick just
// made, and the new ones are posed, paired and given their forces with the others. The
// grains left keep their order (so do their contacts and histories); new ones are appended.
#include <random>

#include "simulation/random_insertion.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

void Simulation::exchangeGrains() {
  const int before = grains_.size();
  // newIndex_[g]: grain g's index after this stage, -1 if an outlet takes it (a buffer kept
  // between steps: no allocation per step once it has grown).
  newIndex_.resize(before);
  int kept = outlets_.empty() ? before : 0;
  for (int g = 0; g < before && !outlets_.empty(); ++g) {
    const int outlet = outletTaking(grains_.position[g]);
    if (outlet >= 0) countTaken(outlet, grains_.mass[g]);
    newIndex_[g] = outlet >= 0 ? -1 : kept++;
  }
  if (kept < before) grains_.keep(newIndex_);
  int poured = 0;
  for (int b = 0; b < static_cast<int>(boundaries_.size()); ++b) {
    const Inlet* inlet = std::get_if<Inlet>(&boundaries_[b]);
    if (!inlet || inlet->dueAt(time_) == 0) continue;
    std::vector<PlacedGrain> near;
    for (int g = 0; g < grains_.size(); ++g)
      if (nearInlet(b, grains_.position[g]))
        near.push_back({grains_.shape[g], grains_.position[g], grains_.orientation[g]});
    for (const NewGrain& n : pourBatch(b, std::move(near))) {
      addGrain(n.shape, n.position, n.orientation, n.velocity, n.angularVelocity);
      ++poured;
    }
  }
  if (kept == before && poured == 0) return;
  if (outlets_.empty())  // no grain left: the renumbering is the identity
    for (int g = 0; g < before; ++g) newIndex_[g] = g;
  ensureGrainContactRecords();  // from the pair forces, before the lists are rebuilt
  grainContacts_.renumberGrains(newIndex_, true, false, grains_.size());
  boundaryContacts_.renumberGrains(newIndex_, false, true, grains_.size());
  prepareCaches();
  listsStale_ = true;
}

int Simulation::outletTaking(const Vec3& x) const {
  for (int b : outlets_)
    if (std::get<Outlet>(boundaries_[b]).takes(x)) return b;
  return -1;
}

void Simulation::countTaken(int outlet, double mass) {
  Outlet& o = std::get<Outlet>(boundaries_.at(outlet));
  o.removed += 1.0;
  o.removedMass += mass;
}

void Simulation::changeGrains(const std::vector<int>& removed, const std::vector<NewGrain>& added) {
  if (!initialized_) throw std::logic_error("Simulation::changeGrains before initialize()");
  const int before = grains_.size();
  std::vector<char> gone(before, 0);
  for (int g : removed) {
    if (g < 0 || g >= before)
      throw std::invalid_argument("grain " + std::to_string(g) + " does not exist (there are " +
                                  std::to_string(before) + ")");
    if (gone[g]) throw std::invalid_argument("grain " + std::to_string(g) + " is given twice");
    gone[g] = 1;
  }
  for (const NewGrain& n : added)
    if (n.shape < 0 || n.shape >= static_cast<int>(shapes_.size()))
      throw std::invalid_argument("shape " + std::to_string(n.shape) + " does not exist (there are " +
                                  std::to_string(shapes_.size()) + ")");
  newIndex_.resize(before);
  int kept = 0;
  for (int g = 0; g < before; ++g) newIndex_[g] = gone[g] ? -1 : kept++;
  if (kept < before) grains_.keep(newIndex_);
  for (const NewGrain& n : added) addGrain(n.shape, n.position, n.orientation, n.velocity, n.angularVelocity);
  ensureGrainContactRecords();  // from the pair forces, before the lists are rebuilt
  grainContacts_.renumberGrains(newIndex_, true, false, grains_.size());
  boundaryContacts_.renumberGrains(newIndex_, false, true, grains_.size());
  prepareCaches();
  listsStale_ = true;
}

void Simulation::replaceGrains(GrainSet next, const std::vector<int>& newIndex) {
  const int before = grains_.size();
  if (static_cast<int>(newIndex.size()) != before)
    throw std::invalid_argument("replaceGrains: " + std::to_string(newIndex.size()) + " new indices for " +
                                std::to_string(before) + " grains");
  int last = -1;
  for (int g = 0; g < before; ++g) {
    if (newIndex[g] < 0) continue;
    if (newIndex[g] <= last || newIndex[g] >= next.size())
      throw std::invalid_argument("replaceGrains: the grains kept do not keep their order");
    last = newIndex[g];
  }
  for (int g = 0; g < next.size(); ++g)
    if (next.shape[g] < 0 || next.shape[g] >= static_cast<int>(shapes_.size()))
      throw std::invalid_argument("replaceGrains: grain " + std::to_string(g) + " has shape " +
                                  std::to_string(next.shape[g]) + ", but there are " + std::to_string(shapes_.size()));
  grains_ = std::move(next);
  if (!initialized_) return;    // initialize() builds the caches
  ensureGrainContactRecords();  // from the pair forces, before the lists are rebuilt
  grainContacts_.renumberGrains(newIndex, true, false, grains_.size());
  boundaryContacts_.renumberGrains(newIndex, false, true, grains_.size());
  prepareCaches();
  listsStale_ = true;
}

void Simulation::adoptContactHistories(const std::vector<Contact>& grainContacts,
                                       const std::vector<AngularSprings>& grainAngular,
                                       const std::vector<Contact>& boundaryContacts,
                                       const std::vector<AngularSprings>& boundaryAngular) {
  grainContacts_.adopt(grainContacts, grainAngular, false, grains_.size());
  boundaryContacts_.adopt(boundaryContacts, boundaryAngular, true, grains_.size());
}

bool Simulation::nearInlet(int b, const Vec3& x) const {
  const Inlet& inlet = std::get<Inlet>(boundaries_.at(b));
  const int shape = static_cast<int>(inlet.shape);
  if (shape < 0 || shape >= static_cast<int>(shapes_.size())) return false;  // pourBatch says so
  double largest = 0.0;
  for (const Shape& s : shapes_) largest = std::max(largest, s.boundingRadius);
  const double reach = shapes_[shape].boundingRadius + largest;
  const Vec3 lo = inlet.region.lowerCorner() - Vec3::Constant(reach);
  const Vec3 hi = inlet.region.upperCorner() + Vec3::Constant(reach);
  for (int a = 0; a < 3; ++a)
    if (!lattice_.periodic[a] && !(x[a] >= lo[a] && x[a] <= hi[a])) return false;
  return true;
}

std::vector<Simulation::NewGrain> Simulation::pourBatch(int b, std::vector<PlacedGrain> near) {
  Inlet& inlet = std::get<Inlet>(boundaries_.at(b));
  std::vector<NewGrain> added;
  const int asked = inlet.dueAt(time_);
  if (asked == 0) return added;
  const int shape = static_cast<int>(inlet.shape);
  if (shape < 0 || shape >= static_cast<int>(shapes_.size()))
    throw std::invalid_argument("an inlet pours shape " + std::to_string(shape) + ", but there are " +
                                std::to_string(shapes_.size()) + " shape(s)");
  const size_t first = near.size();
  // Batch b draws from its own generator, seeded by (seed, b): a restart pours the same grains.
  std::seed_seq seeds{static_cast<std::uint64_t>(inlet.seed), static_cast<std::uint64_t>(inlet.batches)};
  std::mt19937_64 rng(seeds);
  const int done =
      insertRandomly(shapes_, shape, asked, inlet.region, boundaries_, static_cast<int>(inlet.maxAttempts), rng, near);
  for (size_t k = first; k < near.size(); ++k) {
    NewGrain n;
    n.shape = shape;
    n.position = near[k].position;
    n.orientation = near[k].orientation;
    n.velocity = inlet.velocity + randomVector(rng, inlet.maxSpeed);
    n.angularVelocity = randomVector(rng, inlet.maxAngularSpeed);
    added.push_back(n);
  }
  inlet.poured(asked, done);
  return added;
}

}  // namespace rdem
