#include "simulation/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <omp.h>

#include "boundary/wall.hpp"
#include "contact/narrow_phase.hpp"
#include "physics/contact_forces.hpp"
#include "physics/energy.hpp"
#include "physics/integrator.hpp"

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
  return static_cast<int>(shapes_.size()) - 1;
}

int Simulation::addGrain(int shape, const Vec3& position, const Quat& orientation, const Vec3& velocity,
                         const Vec3& angularVelocity) {
  const Shape& s = shapes_.at(shape);
  const double mass = density_ * s.volume;
  return grains_.add(shape, mass, mass * s.inertiaPerMass, position, orientation, velocity, angularVelocity);
}

double Simulation::shortestCollisionTime() const {
  double smallest = 1e300;
  for (const Shape& s : shapes_) {
    double reach = 0.0;
    for (const Vec3& v : s.vertices) reach = std::max(reach, v.norm() + s.radius);
    const double pointMassOverMass = 1.0 / (1.0 + reach * reach / s.inertiaPerMass.minCoeff());
    smallest = std::min(smallest, density_ * s.volume * pointMassOverMass);
  }
  // Two such grains meeting: effective mass m/2.
  return std::visit([&](const auto& l) { return l.collisionTime(0.5 * smallest); }, law_);
}

void Simulation::initialize() {
  if (dt_ <= 0.0) dt_ = shortestCollisionTime() / 25.0;
  double smallestRadius = 1e300;
  for (const Shape& s : shapes_) smallestRadius = std::min(smallestRadius, s.radius);
  if (skin_ < 0.0) skin_ = 0.5 * smallestRadius;
  neighbors_.setSkin(skin_);
  std::vector<const Shape*> grainShapes;
  boundingRadii_.clear();
  for (int g = 0; g < grains_.size(); ++g) {
    grainShapes.push_back(&shapes_[grains_.shape[g]]);
    boundingRadii_.push_back(shapes_[grains_.shape[g]].boundingRadius);
  }
  posed_.reserve(grainShapes);
  grains_.updateAngularVelocities();
  initialized_ = true;
  poseGrains();
  neighbors_.build(grains_.position, boundingRadii_);
  detectContacts();
  computeForces();
}

void Simulation::poseGrains() {
  StageTimer timer(times_.pose);
#pragma omp parallel for schedule(static)
  for (int g = 0; g < grains_.size(); ++g) posed_.update(g, grains_.position[g], grains_.orientation[g]);
}

void Simulation::detectContacts() {
  {
    StageTimer timer(times_.broadPhase);
    if (neighbors_.needsRebuild(grains_.position)) neighbors_.build(grains_.position, boundingRadii_);
  }
  StageTimer timer(times_.narrowPhase);
  // Each thread takes one contiguous slice of the (i, j)-sorted pairs into its own buffer;
  // the buffers are then appended in slice order, so the contact array (and everything
  // computed from it) is the same, bit for bit, for any number of threads.
  const auto& pairs = neighbors_.pairs();
  const int maxThreads = omp_get_max_threads();
  if (static_cast<int>(threadContacts_.size()) < maxThreads) threadContacts_.resize(maxThreads);
#pragma omp parallel
  {
    const int t = omp_get_thread_num(), threads = omp_get_num_threads();
    const size_t begin = pairs.size() * t / threads, end = pairs.size() * (t + 1) / threads;
    ThreadContacts& mine = threadContacts_[t];
    mine.found.clear();
    for (size_t k = begin; k < end; ++k) {
      const auto [i, j] = pairs[k];
      mine.scratch.clear();
      findContacts(posed_.view(i), posed_.view(j), 0.0, mine.scratch);
      for (const ContactGeometry& g : mine.scratch) mine.found.push_back({i, j, g});
    }
#pragma omp single
    threadsUsed_ = threads;
  }
  grainContacts_.beginStep();
  for (int t = 0; t < threadsUsed_; ++t)
    for (const FoundContact& f : threadContacts_[t].found) grainContacts_.add(f.i, f.j, f.geometry);
  grainContacts_.carryOverHistory();
  boundaryContacts_.beginStep();
  for (int g = 0; g < grains_.size(); ++g) {
    for (int w = 0; w < static_cast<int>(walls_.size()); ++w) {
      scratch_.clear();
      findWallContacts(walls_[w], w, posed_.view(g), 0.0, scratch_);
      for (const ContactGeometry& c : scratch_) boundaryContacts_.add(g, w, c);
    }
    if (sphere_) {
      scratch_.clear();
      findSphereContacts(*sphere_, pressureSphereId(), posed_.view(g), 0.0, scratch_);
      for (const ContactGeometry& c : scratch_) boundaryContacts_.add(g, pressureSphereId(), c);
    }
  }
  boundaryContacts_.carryOverHistory();
}

void Simulation::computeForces() {
  StageTimer timer(times_.forces);
  for (int g = 0; g < grains_.size(); ++g) {
    grains_.force[g] = grains_.mass[g] * gravity_;
    grains_.torque[g].setZero();
  }
  applyGrainContactForces(law_, grainContacts_.contacts(), grains_, dt_);
  const int sphereId = pressureSphereId();
  applyBoundaryContactForces(law_, boundaryContacts_.contacts(), grains_, dt_, [&](const Contact& c) {
    return c.j == sphereId ? sphere_->surfaceVelocity(c.geometry.point) : walls_[c.j].velocity;
  });
  if (sphere_) {
    // F_out of eq. 6: the grains push the membrane outward with their normal forces (the
    // contact normal points inward, from the membrane to the grain).
    double outward = 0.0;
    for (const Contact& c : boundaryContacts_.contacts())
      if (c.j == sphereId) outward += c.normalForce;
    sphere_->outwardForce = outward;
  }
  checkState();
}

void Simulation::checkState() const {
  auto fail = [&](const std::string& what) {
    std::ostringstream msg;
    msg << "step " << step_ << " (t = " << time_ << "): " << what << ". Likely cause: the time step " << dt_
        << " is too large for the contact stiffness (shortest collision time " << shortestCollisionTime()
        << "; use at most a tenth of it), or grains were placed overlapping.";
    throw SimulationError(msg.str());
  };
  auto checkOverlap = [&](const Contact& c, bool wall) {
    const double ri = shapes_[grains_.shape[c.i]].radius;
    const double r = wall ? ri : std::min(ri, shapes_[grains_.shape[c.j]].radius);
    if (-c.geometry.overlap > maxOverlapFraction_ * r) {
      std::ostringstream what;
      const bool membrane = wall && c.geometry.type == ContactType::VertexSphere;
      what << "grain " << c.i << (membrane ? " and the pressure sphere" : wall ? " and wall " : " and grain ");
      if (!membrane) what << c.j;
      what << " overlap by " << -c.geometry.overlap << ", more than " << maxOverlapFraction_
           << " of the sweeping radius " << r;
      if (membrane)
        what << " (the membrane's fictitious mass " << sphere_->mass << " may be too small for the pressure "
             << sphere_->pressure << ": it drags the grains it meets too hard)";
      fail(what.str());
    }
  };
  for (const Contact& c : grainContacts_.contacts()) checkOverlap(c, false);
  for (const Contact& c : boundaryContacts_.contacts()) checkOverlap(c, true);
  if (sphere_ && !(std::isfinite(sphere_->radius) && sphere_->radius > 0.0 && std::isfinite(sphere_->radialVelocity)))
    fail("the pressure sphere's radius became " + std::to_string(sphere_->radius) +
         " (its fictitious mass may be too small for the pressure)");
  for (int g = 0; g < grains_.size(); ++g)
    if (!grains_.position[g].allFinite() || !grains_.velocity[g].allFinite() || !grains_.force[g].allFinite() ||
        !grains_.angularMomentum[g].allFinite())
      fail("grain " + std::to_string(g) + " has a non-finite position, velocity or force");
}

void Simulation::step() {
  if (!initialized_) initialize();
  {
    StageTimer timer(times_.integration);
    halfKick(grains_, dt_);
    drift(grains_, dt_);
    moveWalls(walls_, dt_);
    if (sphere_) {
      halfKick(*sphere_, dt_);
      drift(*sphere_, dt_);
    }
  }
  time_ += dt_;
  ++step_;
  poseGrains();
  detectContacts();
  computeForces();
  StageTimer timer(times_.integration);
  halfKick(grains_, dt_);
  if (sphere_) halfKick(*sphere_, dt_);
  grains_.updateAngularVelocities();
}

Vec3 Simulation::wallForce(int w) const {
  Vec3 f = Vec3::Zero();
  for (const Contact& c : boundaryContacts_.contacts())
    if (c.j == w && c.geometry.type == ContactType::VertexWall) f -= c.normalForce * c.geometry.normal + c.tangentialForce;
  return f;
}

double Simulation::kineticEnergy() const { return translationalKineticEnergy(grains_) + rotationalKineticEnergy(grains_); }

double Simulation::elasticEnergy() const {
  return contactElasticEnergy(law_, grainContacts_.contacts()) + contactElasticEnergy(law_, boundaryContacts_.contacts());
}

double Simulation::potentialEnergy() const { return gravitationalPotentialEnergy(grains_, gravity_); }

}  // namespace rdem
