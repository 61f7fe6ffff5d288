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
    newIndex_[g] = kept;
    for (int b : outlets_) {
      Outlet& outlet = std::get<Outlet>(boundaries_[b]);
      if (!outlet.takes(grains_.position[g])) continue;
      outlet.removed += 1.0;
      outlet.removedMass += grains_.mass[g];
      newIndex_[g] = -1;
      break;
    }
    if (newIndex_[g] >= 0) ++kept;
  }
  if (kept < before) grains_.keep(newIndex_);
  int poured = 0;
  for (Boundary& b : boundaries_)
    if (Inlet* inlet = std::get_if<Inlet>(&b)) poured += pour(*inlet);
  if (kept == before && poured == 0) return;
  if (outlets_.empty())  // no grain left: the renumbering is the identity
    for (int g = 0; g < before; ++g) newIndex_[g] = g;
  grainContacts_.renumberGrains(newIndex_, true, false, grains_.size());
  boundaryContacts_.renumberGrains(newIndex_, false, true, grains_.size());
  prepareCaches();
  listsStale_ = true;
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
  for (const NewGrain& n : added)
    addGrain(n.shape, n.position, n.orientation.normalized(), n.velocity, n.angularVelocity);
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
  if (!initialized_) return;  // initialize() builds the caches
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

int Simulation::pour(Inlet& inlet) {
  const int asked = inlet.dueAt(time_);
  if (asked == 0) return 0;
  const int shape = static_cast<int>(inlet.shape);
  if (shape < 0 || shape >= static_cast<int>(shapes_.size()))
    throw std::invalid_argument("an inlet pours shape " + std::to_string(shape) + ", but there are " +
                                std::to_string(shapes_.size()) + " shape(s)");
  // The grains that could touch a new one: those within reach of the region (along a
  // periodic axis, all of them: they may touch through the faces).
  double largest = 0.0;
  for (const Shape& s : shapes_) largest = std::max(largest, s.boundingRadius);
  const double reach = shapes_[shape].boundingRadius + largest;
  const Vec3 lo = inlet.region.lowerCorner() - Vec3::Constant(reach);
  const Vec3 hi = inlet.region.upperCorner() + Vec3::Constant(reach);
  std::vector<PlacedGrain> placed;
  for (int g = 0; g < grains_.size(); ++g) {
    const Vec3& x = grains_.position[g];
    bool near = true;
    for (int a = 0; a < 3; ++a) near = near && (lattice_.periodic[a] || (x[a] >= lo[a] && x[a] <= hi[a]));
    if (near) placed.push_back({grains_.shape[g], x, grains_.orientation[g]});
  }
  const size_t first = placed.size();
  std::seed_seq seeds{static_cast<std::uint64_t>(inlet.seed), static_cast<std::uint64_t>(inlet.batches)};
  std::mt19937_64 rng(seeds);
  const int done = insertRandomly(shapes_, shape, asked, inlet.region, boundaries_, static_cast<int>(inlet.maxAttempts),
                                  rng, placed);
  for (size_t k = first; k < placed.size(); ++k) {
    const Vec3 v = inlet.velocity + randomVector(rng, inlet.maxSpeed);
    const Vec3 w = randomVector(rng, inlet.maxAngularSpeed);
    addGrain(shape, placed[k].position, placed[k].orientation, v, w);
  }
  inlet.poured(asked, done);
  return done;
}

}  // namespace rdem
