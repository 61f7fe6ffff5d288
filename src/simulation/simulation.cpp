#include "simulation/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>
#include <type_traits>

#include "boundary/wall_box.hpp"
#include "contact/contact_curvature.hpp"
#include "contact/contact_weight.hpp"
#include "contact/narrow_phase.hpp"
#include "physics/contact_forces.hpp"
#include "physics/energy.hpp"
#include "physics/integrator.hpp"
#include "physics/viscous_damping.hpp"
#include "support/assert.hpp"
#include "support/parallel.hpp"

namespace rdem {
namespace {

class StageTimer {
 public:
  explicit StageTimer(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() { sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

int Simulation::addShape(const Shape& shape) {
  if (!(shape.volume > 0.0)) throw std::invalid_argument("shape '" + shape.name + "' has no mass properties");
  shapes_.push_back(shape);
  materials_.shapeMaterial.push_back(0);
  shapeDensity_.push_back(0.0);
  return static_cast<int>(shapes_.size()) - 1;
}

void Simulation::setMaterials(int count, const std::vector<ForceLaw>& pairLaws) {
  if (count < 1 || count > kMaxMaterials)
    throw std::invalid_argument("between 1 and " + std::to_string(kMaxMaterials) + " materials");
  if (static_cast<int>(pairLaws.size()) != count * count)
    throw std::invalid_argument("the pair laws of " + std::to_string(count) + " materials are count^2");
  for (int a = 0; a < count; ++a)
    for (int b = 0; b < count; ++b)
      if (pairLaws[a * count + b].index() != pairLaws[0].index())
        throw std::invalid_argument("every pair of materials must have the same force law");
  materials_.count = count;
  materials_.pairLaws = count > 1 ? pairLaws : std::vector<ForceLaw>{};
  law_ = pairLaws[0];
}

void Simulation::setShapeMaterial(int shape, int material, double density) {
  if (material < 0 || material >= materials_.count) throw std::invalid_argument("no such material");
  materials_.shapeMaterial.at(shape) = material;
  shapeDensity_.at(shape) = density;
}

void Simulation::setBoundaryMaterial(int boundary, int material) {
  if (material < 0 || material >= materials_.count) throw std::invalid_argument("no such material");
  materials_.boundaryMaterial.at(boundary) = material;
}

double Simulation::shapeDensity(int s) const { return shapeDensity_.at(s) > 0.0 ? shapeDensity_[s] : density_; }

int Simulation::addGrain(int shape, const Vec3& position, const Quat& orientation, const Vec3& velocity,
                         const Vec3& angularVelocity) {
  const Shape& s = shapes_.at(shape);
  const double mass = shapeDensity(shape) * s.volume;
  return grains_.add(shape, mass, mass * s.inertiaPerMass, position, orientation, velocity, angularVelocity);
}

int Simulation::addBoundary(const Boundary& boundary) {
  boundaries_.push_back(boundary);
  materials_.boundaryMaterial.push_back(0);
  return static_cast<int>(boundaries_.size()) - 1;
}

int Simulation::setPressureSphere(const PressureSphere& sphere) {
  const int existing = pressureSphereId();
  if (existing < 0) return addBoundary(sphere);
  boundaries_[existing] = sphere;
  return existing;
}

double Simulation::shortestCollisionTime() const {
  double smallest = 1e300;
  for (size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    double reach = 0.0;
    for (const Vec3& v : s.vertices) reach = std::max(reach, v.norm() + s.radius);
    const double pointMassOverMass = 1.0 / (1.0 + reach * reach / s.inertiaPerMass.minCoeff());
    smallest = std::min(smallest, shapeDensity(static_cast<int>(k)) * s.volume * pointMassOverMass);
  }
  // Two such grains meeting: effective mass m/2; for a Hertzian law, at the vertices of the
  // smallest sweeping radius (R* = R/2, the smallest of any contact type but line contacts).
  double smallestRadius = 1e300;
  for (const Shape& s : shapes_) smallestRadius = std::min(smallestRadius, s.radius);
  double shortest =
      std::visit([&](const auto& l) { return l.collisionTime(0.5 * smallest, 0.5 * smallestRadius); }, law_);
  for (const ForceLaw& pair : materials_.pairLaws)
    shortest = std::min(
        shortest,
        std::visit([&](const auto& l) { return l.collisionTime(0.5 * smallest, 0.5 * smallestRadius); }, pair));
  if (rolling_.active()) shortest = std::min(shortest, shortestAngularSpringTime());
  return shortest;
}

double Simulation::shortestAngularSpringTime() const {
  // Half a period, pi sqrt(I / k), of a grain turning on one rolling or twisting spring
  // against a boundary, bounded from below: I by the smallest principal moment (the axis
  // through the contact point only adds to it), the lever by that of the largest R* of the
  // grain's contacts (its radius; ten times it for nearly parallel edges). With k = 2.25 l^2
  // k_n and the law's collision time t_c = pi sqrt(m / k_n): t = t_c sqrt(I / (2.25 l^2 m)).
  double shortest = 1e300;
  for (size_t k = 0; k < shapes_.size(); ++k) {
    const Shape& s = shapes_[k];
    const double mass = shapeDensity(static_cast<int>(k)) * s.volume;
    const double inertia = mass * s.inertiaPerMass.minCoeff();
    const double largestRadius = s.edges.empty() ? s.radius : s.radius / kLineContactSine;
    for (const AngularSpringLaw* spring : {&rolling_.rolling, &rolling_.twisting}) {
      if (!spring->active()) continue;
      if (spring->stiffness > 0.0) {
        shortest = std::min(shortest, kPi * std::sqrt(inertia / spring->stiffness));
        continue;
      }
      const double lever = spring->lever(largestRadius);
      const double collision = std::visit([&](const auto& l) { return l.collisionTime(mass, s.radius); }, law_);
      shortest = std::min(shortest, collision * std::sqrt(inertia / (2.25 * lever * lever * mass)));
    }
  }
  return shortest;
}

void Simulation::initialize() {
  if (dt_ <= 0.0) dt_ = shortestCollisionTime() / 25.0;
  skin_ = effectiveNeighborSkin();
  prepareCaches();
  grains_.updateAngularVelocities();
  poseGrains();
  detectContacts();
  computeForces();  // checks the initial state (fail() then blames the placement)
  initialized_ = true;
}

double Simulation::effectiveNeighborSkin() const {
  if (skin_ >= 0.0) return skin_;
  double smallestRadius = 1e300;
  for (const Shape& s : shapes_) smallestRadius = std::min(smallestRadius, s.radius);
  return 0.5 * smallestRadius;
}

void Simulation::refreshLattice() {
  const int cell = firstBoundaryOf<PeriodicCell>();
  lattice_ = cell >= 0 ? std::get<PeriodicCell>(boundaries_[cell]).lattice : PeriodicLattice{};
}

PosedShape Simulation::partnerView(const Contact& c) const {
  if (isOrigin(c.geometry.image)) return posed_.view(c.j);
  thread_local std::vector<Vec3> buffer;  // touched only across a periodic cell's faces
  return translated(posed_.view(c.j), lattice_.shift(c.geometry.image), buffer);
}

PosedShape Simulation::imageOf(int g, const LatticeImage& image) const {
  thread_local std::vector<Vec3> buffer;
  return translated(posed_.view(g), lattice_.shift(image), buffer);
}

Vec3 Simulation::partnerCentre(const Contact& c) const { return rdem::partnerCentre(c, grains_, lattice_); }

PeriodicCell* Simulation::periodicCell() {
  const int cell = firstBoundaryOf<PeriodicCell>();
  return cell >= 0 ? &std::get<PeriodicCell>(boundaries_[cell]) : nullptr;
}

const PeriodicCell* Simulation::periodicCell() const {
  const int cell = firstBoundaryOf<PeriodicCell>();
  return cell >= 0 ? &std::get<PeriodicCell>(boundaries_[cell]) : nullptr;
}

void Simulation::followTheCell(const PeriodicLattice& before) {
  // A sheared cell's images slide by shearRate Ly dt a step (the offset's jump by a period
  // when it is brought back is a lattice vector, and forces a rebuild: detectContacts).
  imageTravel_ = 0.5 * std::abs(lattice_.shearRate * lattice_.size.y() * dt_);
  if (lattice_.size == before.size) return;
  // The grains follow the cell's homogeneous deformation (boundary/periodic_cell.hpp).
  Vec3 ratio = Vec3::Ones();
  for (int a = 0; a < 3; ++a)
    if (lattice_.periodic[a]) ratio[a] = lattice_.size[a] / before.size[a];
  parallelFor(grains_.size(), [&](long g) {
    grains_.position[g] = lattice_.origin + (grains_.position[g] - lattice_.origin).cwiseProduct(ratio);
  });
  // Images move by up to |the size's change| against their grains: half of it on each
  // grain's travel covers a pair (the candidates' skips, contact/feature_pair_list.hpp).
  imageTravel_ += 0.5 * (lattice_.size - before.size).norm();
}

void Simulation::wrapIntoCell() {
  if (!lattice_.any()) return;
  parallelFor(grains_.size(), [&](long g) {
    const Vec3 wrapped = lattice_.wrap(grains_.position[g]);
    if (wrapped == grains_.position[g]) return;
    grains_.velocity[g] = lattice_.wrapVelocity(grains_.position[g], grains_.velocity[g]);  // Lees–Edwards
    grains_.position[g] = wrapped;
    posed_.update(static_cast<int>(g), wrapped, grains_.orientation[g]);
  });
}

void Simulation::prepareCaches() {
  refreshLattice();
  grainContacts_.setKeepsAngularSprings(rolling_.active());
  boundaryContacts_.setKeepsAngularSprings(rolling_.active());
  neighbors_.setSkin(skin_, cohesion_.range);
  features_.setSkin(skin_, cohesion_.range);
  std::vector<const Shape*> grainShapes;
  boundingRadii_.clear();
  for (int g = 0; g < grains_.size(); ++g) {
    grainShapes.push_back(&shapes_[grains_.shape[g]]);
    boundingRadii_.push_back(shapes_[grains_.shape[g]].boundingRadius);
  }
  posed_.reserve(grainShapes);
  pointsOnly_ = std::all_of(shapes_.begin(), shapes_.end(), [](const Shape& s) { return isPoint(s); });
  exchanges_ =
      std::any_of(boundaries_.begin(), boundaries_.end(), [](const Boundary& b) { return exchangesGrains(b); });
  outlets_.clear();
  for (int b = 0; b < static_cast<int>(boundaries_.size()); ++b)
    if (std::holds_alternative<Outlet>(boundaries_[b])) outlets_.push_back(b);
  pointRadii_.clear();
  if (pointsOnly_)
    for (int g = 0; g < grains_.size(); ++g) pointRadii_.push_back(shapes_[grains_.shape[g]].radius);
}

RestartState Simulation::restartState() const {
  if (!initialized_) throw std::logic_error("Simulation::restartState() before initialize()");
  RestartState s;
  s.time = time_;
  s.step = step_;
  s.timeStep = dt_;
  s.neighborSkin = skin_;
  s.grains = grains_;
  s.boundaries = boundaries_;
  s.grainContacts = grainContacts().contacts();
  s.grainContactGroups = grainContacts().groupBegin();
  s.boundaryContacts = boundaryContacts_.contacts();
  s.boundaryContactGroups = boundaryContacts_.groupBegin();
  s.grainAngularSprings = grainContacts_.angularSprings();
  s.boundaryAngularSprings = boundaryContacts_.angularSprings();
  s.positionsAtListBuild = positionsAtListBuild_;
  s.orientationsAtListBuild = orientationsAtListBuild_;
  s.listBuilds = neighborListBuilds();
  return s;
}

void Simulation::restore(const RestartState& s) {
  const int n = s.grains.size();
  auto fits = [&](size_t size) { return size == static_cast<size_t>(n); };
  if (!fits(s.grains.shape.size()) || !fits(s.grains.position.size()) || !fits(s.grains.orientation.size()) ||
      !fits(s.grains.velocity.size()) || !fits(s.grains.angularMomentum.size()) ||
      !fits(s.grains.angularVelocity.size()) || !fits(s.grains.principalInertia.size()) ||
      !fits(s.grains.force.size()) || !fits(s.grains.torque.size()) || !fits(s.positionsAtListBuild.size()) ||
      !fits(s.orientationsAtListBuild.size()))
    throw std::invalid_argument("restart state: the grain arrays do not have the same length");
  for (int g = 0; g < n; ++g)
    if (s.grains.shape[g] < 0 || s.grains.shape[g] >= static_cast<int>(shapes_.size()))
      throw std::invalid_argument("restart state: grain " + std::to_string(g) + " has shape " +
                                  std::to_string(s.grains.shape[g]) + ", but the case has " +
                                  std::to_string(shapes_.size()) + " shape(s)");
  // The saved masses are kept (they are what the run used); they must be those of the
  // shapes and density up to the last bits, which another build of rdem may round otherwise.
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(b); };
  for (int g = 0; g < n; ++g) {
    const Shape& shape = shapes_[s.grains.shape[g]];
    const double mass = shapeDensity(s.grains.shape[g]) * shape.volume;
    const Vec3 inertia = mass * shape.inertiaPerMass;
    if (!close(s.grains.mass[g], mass) || !close(s.grains.principalInertia[g].x(), inertia.x()) ||
        !close(s.grains.principalInertia[g].y(), inertia.y()) || !close(s.grains.principalInertia[g].z(), inertia.z()))
      throw std::invalid_argument("restart state: the mass of grain " + std::to_string(g) +
                                  " is not that of its shape '" + shape.name +
                                  "' (the shape or the density changed since it was saved)");
  }
  if (const std::optional<std::string> problem = restartStateProblem(s))
    throw std::invalid_argument("restart state: " + *problem);
  bool sameBoundaries = s.boundaries.size() == boundaries_.size();
  for (size_t b = 0; sameBoundaries && b < boundaries_.size(); ++b)
    sameBoundaries = s.boundaries[b].index() == boundaries_[b].index();
  if (!sameBoundaries) throw std::invalid_argument("restart state: its boundaries are not those of the case");
  grains_ = s.grains;
  // The case's boundaries take the checkpoint's archived fields (their pose and state); what
  // archive() does not hold (a mesh wall's skeleton) stays the case's.
  for (size_t b = 0; b < boundaries_.size(); ++b) copyArchivedFields(s.boundaries[b], boundaries_[b]);
  dt_ = s.timeStep;
  skin_ = s.neighborSkin;
  time_ = s.time;
  step_ = s.step;
  prepareCaches();
  // Both Verlet lists as they were built: from the poses of that step.
  for (int g = 0; g < n; ++g) posed_.update(g, s.positionsAtListBuild[g], s.orientationsAtListBuild[g]);
  // The lattice of that build too (a pressure-controlled cell has changed size since).
  PeriodicLattice atBuild = lattice_;
  if (const PeriodicCell* cell = periodicCell()) {
    if (cell->controlled()) atBuild.size = cell->sizeAtListBuild;
    if (lattice_.sheared()) atBuild.shear = cell->shearAtListBuild;
  }
  neighbors_.build(s.positionsAtListBuild, boundingRadii_, atBuild);
  features_.build(neighbors_.pairs(), posed_, neighbors_.images(), atBuild);
  positionsAtListBuild_ = s.positionsAtListBuild;
  orientationsAtListBuild_ = s.orientationsAtListBuild;
  listBuildOffset_ = s.listBuilds - neighbors_.rebuildCount();
  if (s.grainContactGroups.size() != neighbors_.pairs().size() + 1 ||
      s.boundaryContactGroups.size() != static_cast<size_t>(n) + 1 ||
      s.grainContactGroups.back() != s.grainContacts.size() ||
      s.boundaryContactGroups.back() != s.boundaryContacts.size())
    throw std::invalid_argument("restart state: the saved contacts do not match the rebuilt neighbour list");
  grainContacts_.restore(s.grainContacts, s.grainContactGroups, s.grainAngularSprings);
  grainRecordsStale_ = false;
  // Each contact is with the image of j its pair was built with.
  if (lattice_.any())
    for (size_t p = 0; p < neighbors_.pairs().size(); ++p)
      for (size_t k = grainContacts_.groupBegin()[p]; k < grainContacts_.groupBegin()[p + 1]; ++k)
        grainContacts_.contacts()[k].geometry.image = neighbors_.images()[p];
  boundaryContacts_.restore(s.boundaryContacts, s.boundaryContactGroups, s.boundaryAngularSprings);
  initialized_ = true;
  poseGrains();
  // The saved contacts' blend weights, as the narrow phase gave them at these poses.
  if (handover_ == ContactHandover::blend) {
    for (Contact& c : grainContacts_.contacts())
      c.geometry.weight = static_cast<float>(contactWeight(posed_.view(c.i), partnerView(c), c.geometry).weight);
  }
}

void Simulation::poseGrains() {
  StageTimer timer(times_.pose);
  pairForcesMatchPoses_ = false;  // the pair forces' records can no longer be built
  const bool tracksTravel = features_.builtFor(grains_.size());
  // The Verlet criterion's displacements in this pass, while the grains are those of the build.
  const bool recordsDisplacement = tracksTravel && !listsStale_ && features_.builtForLayout(posed_);
  parallelFor(grains_.size(), [&](long g) {
    const double moved2 = posed_.update(static_cast<int>(g), grains_.position[g], grains_.orientation[g]);
    if (tracksTravel) features_.addTravel(static_cast<int>(g), std::sqrt(moved2) + imageTravel_);
    if (recordsDisplacement) features_.recordDisplacement(static_cast<int>(g), posed_);
  });
  features_.setDisplacementsRecorded(recordsDisplacement);
  imageTravel_ = 0.0;
}

void Simulation::detectContacts() {
  bool rebuilt = false;
  {
    StageTimer timer(times_.broadPhase);
    // The feature-pair list's criterion (vertex and centre displacements) implies the
    // neighbour list's (centre displacements, same skin): both are rebuilt together.
    PeriodicCell* cell = periodicCell();
    const double imageShift = cell ? (cell->controlled() ? (lattice_.size - cell->sizeAtListBuild).norm() : 0.0) +
                                         std::abs(lattice_.shear - cell->shearAtListBuild)
                                   : 0.0;
    if (listsStale_ || features_.needsRebuild(posed_, imageShift)) {
      listsStale_ = false;
      wrapIntoCell();  // grains that left the periodic cell come back through the opposite face
      if (cell) {
        cell->sizeAtListBuild = lattice_.size;
        cell->shearAtListBuild = lattice_.shear;
      }
      try {
        neighbors_.build(grains_.position, boundingRadii_, lattice_);
      } catch (const std::domain_error& e) {
        fail(e.what());
      }
      features_.build(neighbors_.pairs(), posed_, neighbors_.images(), lattice_);
      positionsAtListBuild_ = grains_.position;
      orientationsAtListBuild_ = grains_.orientation;
      rebuilt = true;
    }
  }
  StageTimer timer(times_.narrowPhase);
  const bool keepsHistory = lawsKeepHistory();
  forcesPerPair_ = pairPathApplies();
  bool sameGroups = !rebuilt;
  if (grainRecordsStale_ && !forcesPerPair_) {  // the laws changed: last step's records are gone
    grainContacts_.clear();
    grainRecordsStale_ = false;
    sameGroups = false;
  }
  if (forcesPerPair_) {
    // The pairs' contacts are found with their forces (computeForces).
  } else if (pointsOnly_) {
    findPointContacts();
  } else {
    findShapeContacts();
  }
  if (keepsHistory) grainContacts_.carryOverHistory(sameGroups);
  boundaryContacts_.fill(grains_.size(), [&](int g, std::vector<Contact>& out) {
    thread_local std::vector<ContactGeometry> found;
    const PosedShape grain = posed_.view(g);
    for (int b = 0; b < static_cast<int>(boundaries_.size()); ++b) {
      found.clear();
      std::visit([&](const auto& boundary) { boundary.findContacts(grain, cohesion_.range, found); }, boundaries_[b]);
      for (const ContactGeometry& c : found) out.push_back(Contact{g, b, c, Vec3::Zero(), 0.0, Vec3::Zero()});
    }
  });
  if (keepsHistory) boundaryContacts_.carryOverHistory(true);
}

bool Simulation::pairPathApplies() const {
  return pairPathAllowed_ && pointsOnly_ && !lawsKeepHistory() && !cohesion_.active();
}

bool Simulation::lawsKeepHistory() const {
  // A law without tangential history (frictionless) and without rolling resistance leaves
  // every spring at zero: nothing to carry over.
  bool keeps = rolling_.active() || std::visit([](const auto& law) { return law.keepsHistory(); }, law_);
  for (const ForceLaw& pair : materials_.pairLaws)
    keeps = keeps || std::visit([](const auto& law) { return law.keepsHistory(); }, pair);
  return keeps;
}

void Simulation::findPointContacts() {
  // Spheres only: every pair has one possible contact, found without the candidates, from
  // the posed points, centres and radii alone (physics/point_pair_forces.hpp).
  const auto& pairs = neighbors_.pairs();
  const auto& images = neighbors_.images();
  const PointGrains points{posed_.allVertices().data(), posed_.centers().data(), pointRadii_.data()};
  // Instantiated with and without periodic images, so that the plain loop pays nothing.
  const auto pointPairs = [&](auto periodicImages) {
    constexpr bool periodic = decltype(periodicImages)::value;
    grainContacts_.fill(static_cast<int>(pairs.size()), [&](int p, std::vector<Contact>& out) {
      const auto [i, j] = pairs[p];
      constexpr int kAhead = 8;  // the partner's posed point is the loop's random access
      if (p + kAhead < static_cast<int>(pairs.size())) {
        const int ahead = pairs[p + kAhead].second;
        __builtin_prefetch(points.point + ahead);
        __builtin_prefetch(points.radius + ahead);
      }
      ContactGeometry g;
      const Vec3 shift = periodic ? lattice_.shift(images[p]) : Vec3(Vec3::Zero());
      if (!pointPairContact<periodic>(points, i, j, shift, cohesion_.range, g)) return;
      if constexpr (periodic) g.image = images[p];  // j's image across the cell's faces
      out.push_back(Contact{i, j, g, Vec3::Zero(), 0.0, Vec3::Zero()});
    });
  };
  if (lattice_.any())
    pointPairs(std::true_type{});
  else
    pointPairs(std::false_type{});
}

void Simulation::findShapeContacts() {
  const auto& pairs = neighbors_.pairs();
  const auto& images = neighbors_.images();
  const auto shapePairs = [&](auto periodicImages) {
    grainContacts_.fill(
        static_cast<int>(pairs.size()),
        [&](int p, std::vector<Contact>& out) {
          thread_local std::vector<ContactGeometry> found;
          found.clear();
          const auto [i, j] = pairs[p];
          // The partner's vertices are the one random access of the loop: fetch them ahead.
          constexpr int kAhead = 4;
          if (p + kAhead < static_cast<int>(pairs.size())) {
            const auto [iAhead, jAhead] = pairs[p + kAhead];
            if (features_.mayTouch(p + kAhead, iAhead, jAhead)) posed_.prefetch(jAhead);
          }
          if (!features_.mayTouch(p, i, j)) return;  // every candidate is still out of reach
          bool image = false;
          if constexpr (decltype(periodicImages)::value) image = !isOrigin(images[p]);
          const PosedShape b = image ? imageOf(j, images[p]) : posed_.view(j);
          if (!features_.skipping()) {
            findContacts(posed_.view(i), b, cohesion_.range, features_.begin(p), features_.end(p), found, nullptr,
                         handover_);
          } else {
            CandidateSkips skips = features_.skipsOf(p, i, j);
            findContacts(posed_.view(i), b, cohesion_.range, features_.begin(p), features_.end(p), found, &skips,
                         handover_);
            features_.recordSkips(p, skips);
          }
          for (ContactGeometry& g : found) {
            if (image) g.image = images[p];
            out.push_back(Contact{i, j, g, Vec3::Zero(), 0.0, Vec3::Zero()});
          }
        },
        [&](long p) {
          // Work of the pairs before p: their candidates, and a fixed cost per pair. Slices of
          // equal work keep both threads busy to the end (dense and dilute regions differ).
          return static_cast<size_t>(features_.begin(static_cast<size_t>(p)) - features_.begin(0)) +
                 2 * static_cast<size_t>(p);
        });
  };
  if (lattice_.any())
    shapePairs(std::true_type{});
  else
    shapePairs(std::false_type{});
}

void Simulation::computePointPairForces() {
  const PointGrains points{posed_.allVertices().data(), posed_.centers().data(), pointRadii_.data()};
  pairTooDeep_ = std::visit(
      [&](const auto& single) {
        const auto laws = materials_.lawsFor(single, grains_);
        const auto curvature = [&](const Contact& c) { return grainContactCurvature(c); };
        const PointPairInputs<std::decay_t<decltype(single)>, decltype(curvature)> in{
            laws,     neighbors_.pairs(), neighbors_.images(), lattice_, points, grains_, dt_, maxOverlapFraction_,
            curvature};
        const auto& bounds = boundaryContacts_;
        if (lattice_.any())
          return evaluatePointPairForces<true>(in, grains_, gravity_, bounds.contacts(), bounds.groupBegin(),
                                               pairForces_);
        return evaluatePointPairForces<false>(in, grains_, gravity_, bounds.contacts(), bounds.groupBegin(),
                                              pairForces_);
      },
      law_);
  pairLattice_ = lattice_;
  pairForcesMatchPoses_ = true;
  grainRecordsStale_ = true;
}

void Simulation::ensureGrainContactRecords() const {
  if (!grainRecordsStale_) return;
  RDEM_ASSERT(pairForcesMatchPoses_, "the grain contacts were asked for between a pose and the pair loop");
  // The contacts the point narrow phase would have built at these poses, with their forces.
  const auto& pairs = neighbors_.pairs();
  const auto& images = neighbors_.images();
  const PointGrains points{posed_.allVertices().data(), posed_.centers().data(), pointRadii_.data()};
  const bool periodic = pairLattice_.any();
  grainContacts_.fill(static_cast<int>(pairs.size()), [&](int p, std::vector<Contact>& out) {
    if (!pairForces_.touches(p)) return;
    const auto [i, j] = pairs[p];
    Contact c{i, j, ContactGeometry{}, Vec3::Zero(), 0.0, Vec3::Zero()};
    const bool found = periodic ? pointPairContact<true>(points, i, j, pairLattice_.shift(images[p]), 0.0, c.geometry)
                                : pointPairContact<false>(points, i, j, Vec3::Zero(), 0.0, c.geometry);
    if (!found) return;  // only where a -march=native build contracts the two loops apart
    if (periodic) c.geometry.image = images[p];
    c.normalForce = pairForces_.normal[p];
    out.push_back(c);
  });
  grainWrenches_.resize(grainContacts_.size());
  const std::vector<size_t>& begin = grainContacts_.groupBegin();
  parallelFor(static_cast<long>(pairs.size()), [&](long p) {
    for (size_t k = begin[p]; k < begin[p + 1]; ++k)
      grainWrenches_[k] = PairWrench{pairForces_.force[p], Vec3::Zero(), Vec3::Zero()};
  });
  grainRecordsStale_ = false;
}

void Simulation::computeForces() {
  StageTimer timer(times_.forces);
  // The boundary contacts' forces first: the pair loop ends each grain's sum with them.
  evaluateBoundaryContactForces(
      law_, materials_, cohesion_, rolling_, boundaryContacts_.contacts(), boundaryContacts_.angularSprings(), grains_,
      dt_,
      [&](const Contact& c) {
        return std::visit([&](const auto& boundary) { return boundary.velocityAt(c.geometry.point); },
                          boundaries_[c.j]);
      },
      [&](const Contact& c) { return boundaryContactCurvature(c); });
  if (forcesPerPair_) {
    computePointPairForces();  // and every grain's force and torque
  } else {
    evaluateGrainContactForces(
        law_, materials_, cohesion_, rolling_, grainContacts_.contacts(), grainContacts_.angularSprings(), grains_, dt_,
        lattice_, grainWrenches_, pointsOnly_,
        [&](const Contact& c) { return contactWeight(posed_.view(c.i), partnerView(c), c.geometry); },
        [&](const Contact& c) { return grainContactCurvature(c); });
    gatherContactForces(grains_, gravity_, grainWrenches_, grainContacts_.groupBegin(), neighbors_.pairsOfGrainBegin(),
                        neighbors_.pairsOfGrain(), boundaryContacts_.contacts(), boundaryContacts_.groupBegin(),
                        boundaryContacts_.angularSprings(), pointsOnly_);
  }
  applyViscousDamping(grains_, viscousDamping_);
  takeBoundaryLoads();
  checkState();
}

namespace {

using LoadSums = Eigen::Matrix<double, 5, 1>;

/// Boundary contact c's part of its boundary's load: [f_n, the dashpot coefficient of an
/// unclamped contact, force on the boundary]. The contact's effective mass is the grain's.
template <class Laws>
LoadSums loadTerm(const Laws& laws, const Contact& c, double grainMass, double curvature) {
  const auto& law = laws.againstBoundary(c.i, c.j);
  const Vec3 onBoundary = -(c.normalForce * c.geometry.normal + c.tangentialForce);
  const double damping = c.normalForce > 0.0 ? law.normalDamping(grainMass, c.geometry.overlap, curvature) : 0.0;
  LoadSums term;
  term << c.normalForce, damping, onBoundary;
  return term;
}

}  // namespace

BoundaryLoad Simulation::boundaryLoad(int b) const {
  // One pass over the boundary contacts in their order, in fixed blocks (deterministicSum):
  // [sum f_n, sum of the unclamped dashpots, force on the boundary].
  const std::vector<Contact>& contacts = boundaryContacts_.contacts();
  const LoadSums sums = std::visit(
      [&](const auto& single) {
        const auto laws = materials_.lawsFor(single, grains_);
        return deterministicSum(static_cast<long>(contacts.size()), [&](long k) -> LoadSums {
          const Contact& c = contacts[k];
          if (c.j != b) return LoadSums::Zero();
          return loadTerm(laws, c, grains_.mass[c.i], boundaryContactCurvature(c));
        });
      },
      law_);
  return BoundaryLoad{sums.tail<3>(), sums[0], sums[1]};
}

std::vector<BoundaryLoad> Simulation::sharedBoundaryLoads() const {
  // This rank's owned grains' boundary contacts as [id, boundary, term (5)], gathered from
  // every rank and put in one process's order: by grain id, each grain's contacts in the
  // order its owner found them (a stable sort).
  constexpr int kWidth = 7;
  const std::vector<Contact>& contacts = boundaryContacts_.contacts();
  const std::vector<char>& owned = *loadSharing_.owned;
  std::vector<double> mine;
  std::visit(
      [&](const auto& single) {
        const auto laws = materials_.lawsFor(single, grains_);
        for (const Contact& c : contacts) {
          if (!owned[c.i]) continue;
          const LoadSums term = loadTerm(laws, c, grains_.mass[c.i], boundaryContactCurvature(c));
          mine.push_back(static_cast<double>((*loadSharing_.ids)[c.i]));  // exact below 2^53
          mine.push_back(c.j);
          for (int a = 0; a < 5; ++a) mine.push_back(term[a]);
        }
      },
      law_);
  const std::vector<double> all = loadSharing_.gather(mine);
  const long count = static_cast<long>(all.size()) / kWidth;
  std::vector<long> order(count);
  for (long k = 0; k < count; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](long a, long b) { return all[a * kWidth] < all[b * kWidth]; });
  std::vector<BoundaryLoad> loads(boundaries_.size());
  for (size_t b = 0; b < boundaries_.size(); ++b) {
    const LoadSums sums = deterministicSum(count, [&](long k) -> LoadSums {
      const double* row = &all[order[k] * kWidth];
      if (static_cast<size_t>(row[1]) != b) return LoadSums::Zero();
      LoadSums term;
      term << row[2], row[3], row[4], row[5], row[6];
      return term;
    });
    loads[b] = BoundaryLoad{sums.tail<3>(), sums[0], sums[1]};
  }
  return loads;
}

Vec3 Simulation::grainVirial() const {
  const std::vector<Contact>& contacts = grainContacts().contacts();
  const Vec3 contactPart = deterministicSum(static_cast<long>(contacts.size()), [&](long k) {
    const Contact& c = contacts[k];
    return Vec3(grainWrenches_[k].force.cwiseProduct(grains_.position[c.i] - partnerCentre(c)));
  });
  return contactPart + deterministicSum(grains_.size(), [&](long g) {
           return Vec3(grains_.mass[g] * grains_.velocity[g].cwiseAbs2());
         });
}

Vec3 Simulation::ownedGrainVirial() const {
  const std::vector<Contact>& contacts = grainContacts().contacts();
  const std::vector<char>& owned = *loadSharing_.owned;
  const Vec3 contactPart = deterministicSum(static_cast<long>(contacts.size()), [&](long k) {
    const Contact& c = contacts[k];
    return owned[c.i] ? Vec3(grainWrenches_[k].force.cwiseProduct(grains_.position[c.i] - partnerCentre(c)))
                      : Vec3(Vec3::Zero());
  });
  return contactPart + deterministicSum(grains_.size(), [&](long g) {
           return owned[g] ? Vec3(grains_.mass[g] * grains_.velocity[g].cwiseAbs2()) : Vec3(Vec3::Zero());
         });
}

void Simulation::takeBoundaryLoads() {
  const Vec3 boxExtent = wallBoxOf(boundaries_).extent();  // of this step, before any boundary's update
  const PeriodicCell* cell = periodicCell();
  const bool shared = static_cast<bool>(loadSharing_.gather);
  Vec3 virial = Vec3::Zero();
  if (cell && cell->controlled() && !shared) virial = grainVirial();
  if (cell && cell->controlled() && shared) {  // every rank's part, summed in rank order
    const Vec3 mine = ownedGrainVirial();
    const std::vector<double> all = loadSharing_.gather({mine.x(), mine.y(), mine.z()});
    for (size_t k = 0; k + 2 < all.size(); k += 3) virial += Vec3(all[k], all[k + 1], all[k + 2]);
  }
  const bool anyLoaded = std::any_of(boundaries_.begin(), boundaries_.end(), [](const Boundary& b) {
    return std::visit([](const auto& boundary) { return std::decay_t<decltype(boundary)>::takesLoad; }, b);
  });
  const std::vector<BoundaryLoad> sharedLoads =
      shared && anyLoaded ? sharedBoundaryLoads() : std::vector<BoundaryLoad>{};
  for (int b = 0; b < static_cast<int>(boundaries_.size()); ++b)
    std::visit(
        [&](auto& boundary) {
          using B = std::decay_t<decltype(boundary)>;
          if constexpr (B::takesLoad) {
            // A boundary that grains do not touch (the periodic cell) has no contacts to sum.
            BoundaryLoad load = !touchesGrains<B>() ? BoundaryLoad{} : shared ? sharedLoads[b] : boundaryLoad(b);
            load.boxExtent = boxExtent;
            load.grainVirial = virial;
            boundary.takeLoad(load);
          }
        },
        boundaries_[b]);
}

bool Simulation::stateLooksSane() const {
  // The pair loop has tested its contacts (pairTooDeep_): their records are not built for it.
  if (forcesPerPair_ && pairTooDeep_) return false;
  const std::vector<Contact>& grain = grainContacts_.contacts();
  const std::vector<Contact>& boundary = boundaryContacts_.contacts();
  auto tooDeep = [&](const Contact& c, double r) { return !(-c.geometry.overlap <= maxOverlapFraction_ * r); };
  const long ng = forcesPerPair_ ? 0 : static_cast<long>(grain.size()), nb = static_cast<long>(boundary.size());
  // A read-only scan; the flag is written only when something is wrong.
  std::atomic<bool> bad{false};
  parallelSlices(ng + nb + grains_.size(), [&](int t, int slices) {
    char found = 0;
    for (long k = sliceBegin(ng, t, slices); k < sliceBegin(ng, t + 1, slices); ++k)
      found |= tooDeep(grain[k],
                       std::min(shapes_[grains_.shape[grain[k].i]].radius, shapes_[grains_.shape[grain[k].j]].radius));
    for (long k = sliceBegin(nb, t, slices); k < sliceBegin(nb, t + 1, slices); ++k)
      found |= tooDeep(boundary[k], shapes_[grains_.shape[boundary[k].i]].radius);
    const long n = grains_.size();
    for (long g = sliceBegin(n, t, slices); g < sliceBegin(n, t + 1, slices); ++g)
      found |= !(grains_.position[g].allFinite() && grains_.velocity[g].allFinite() && grains_.force[g].allFinite() &&
                 grains_.angularMomentum[g].allFinite() && grains_.orientation[g].coeffs().allFinite());
    if (found) bad.store(true, std::memory_order_relaxed);
  });
  return !bad.load();
}

std::optional<std::string> Simulation::boundaryFailure() const {
  for (const Boundary& b : boundaries_)
    if (auto failure = std::visit([](const auto& boundary) { return boundary.failure(); }, b)) return failure;
  return std::nullopt;
}

void Simulation::fail(const std::string& what) const {
  std::ostringstream msg;
  msg << "step " << step_ << " (t = " << time_ << "): " << what << ". Likely cause: ";
  const double collision = shortestCollisionTime();
  if (!initialized_)  // the state as it was given: no step has moved anything yet
    msg << "the initial placement: the grains were placed overlapping each other or a boundary (behind a wall, "
           "outside the membrane); move the grains named apart, or place fewer or smaller grains.";
  else if (dt_ > 0.1 * collision)
    msg << "the time step " << dt_ << " is too large for the contact stiffness (shortest collision time " << collision
        << "; use at most a tenth of it), or grains were placed overlapping.";
  else  // the step resolves the collisions: the springs are too soft for what they carry
    msg << "the contacts are too soft for the forces they carry (the time step " << dt_ << " is already "
        << dt_ / collision << " of the shortest collision time): raise the normal stiffness (rdem compact: "
        << "--stiffness-level; long grains carry forces of about p x their length squared), or grains were "
        << "placed overlapping.";
  throw SimulationError(msg.str());
}

void Simulation::checkState() const {
  // A parallel scan first; the (rare) failure is then located and described serially.
  const std::optional<std::string> boundaryFailed = boundaryFailure();
  if (!boundaryFailed && stateLooksSane()) return;
  auto checkOverlap = [&](const Contact& c, bool boundary) {
    const double ri = shapes_[grains_.shape[c.i]].radius;
    const double r = boundary ? ri : std::min(ri, shapes_[grains_.shape[c.j]].radius);
    if (-c.geometry.overlap > maxOverlapFraction_ * r) {
      std::ostringstream what;
      what << "grain " << grainId(c.i) << " and "
           << (boundary ? boundaryLabel(boundaries_[c.j], c.j) : "grain " + std::to_string(grainId(c.j)))
           << " overlap by " << -c.geometry.overlap << ", more than " << maxOverlapFraction_
           << " of the sweeping radius " << r;
      if (boundary && initialized_)
        what << std::visit([](const auto& b) { return b.deepOverlapHint(); }, boundaries_[c.j]);
      fail(what.str());
    }
  };
  for (const Contact& c : grainContacts().contacts()) checkOverlap(c, false);
  for (const Contact& c : boundaryContacts_.contacts()) checkOverlap(c, true);
  if (boundaryFailed) fail(*boundaryFailed);
  for (int g = 0; g < grains_.size(); ++g)
    if (!grains_.position[g].allFinite() || !grains_.velocity[g].allFinite() || !grains_.force[g].allFinite() ||
        !grains_.angularMomentum[g].allFinite() || !grains_.orientation[g].coeffs().allFinite())
      fail("grain " + std::to_string(grainId(g)) + " has a non-finite position, velocity, orientation or force");
}

void Simulation::step() {
  if (!initialized_) initialize();
  {
    StageTimer timer(times_.integration);
    kickAndDrift(grains_, dt_);
    for (Boundary& b : boundaries_)
      std::visit(
          [&](auto& boundary) {
            boundary.halfKick(dt_);
            boundary.drift(dt_);
          },
          b);
    const PeriodicLattice before = lattice_;
    refreshLattice();
    followTheCell(before);
  }
  time_ += dt_;
  ++step_;
  if (exchanges_) {
    StageTimer timer(times_.integration);
    if (grainExchange_)
      grainExchange_();
    else
      exchangeGrains();
  }
  if (haloExchange_) {
    StageTimer timer(times_.halo);
    haloExchange_();
  }
  poseGrains();
  detectContacts();
  computeForces();
  StageTimer timer(times_.integration);
  halfKick(grains_, dt_);  // and the grains' angular velocities
  for (Boundary& b : boundaries_) std::visit([&](auto& boundary) { boundary.halfKick(dt_); }, b);
  if constexpr (kValidate) {
    const std::vector<std::string> problems = validate();
    RDEM_ASSERT(problems.empty(), "step " + std::to_string(step_) + ": " + problems.front());
  }
}

double Simulation::kineticEnergy() const {
  return translationalKineticEnergy(grains_) + rotationalKineticEnergy(grains_);
}

double Simulation::elasticEnergy() const {
  return contactElasticEnergy(law_, materials_, grains_, cohesion_, rolling_, grainContacts().contacts(),
                              grainContacts().angularSprings(), false,
                              [&](const Contact& c) { return grainContactCurvature(c); }) +
         contactElasticEnergy(law_, materials_, grains_, cohesion_, rolling_, boundaryContacts_.contacts(),
                              boundaryContacts_.angularSprings(), true,
                              [&](const Contact& c) { return boundaryContactCurvature(c); });
}

double Simulation::grainContactCurvature(const Contact& c) const {
  return contactCurvatureRadius(posed_.view(c.i), partnerView(c), c.geometry);
}

double Simulation::boundaryContactCurvature(const Contact& c) const { return shapes_[grains_.shape[c.i]].radius; }

double Simulation::potentialEnergy() const { return gravitationalPotentialEnergy(grains_, gravity_); }

}  // namespace rdem
