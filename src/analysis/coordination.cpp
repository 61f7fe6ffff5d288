#include "analysis/coordination.hpp"

#include <algorithm>
#include <cmath>

namespace rdem {

int frictionlessDegreesOfFreedom(const Shape& shape) {
  const std::vector<Vec3>& v = shape.vertices;
  double extent = 0.0;
  size_t far = 0;
  for (size_t k = 1; k < v.size(); ++k)
    if ((v[k] - v[0]).norm() > extent) {
      extent = (v[k] - v[0]).norm();
      far = k;
    }
  if (extent <= 1e-12 * shape.radius) return 3;  // one point (or coincident vertices)
  const Vec3 axis = (v[far] - v[0]) / extent;
  for (const Vec3& x : v)
    if ((x - v[0]).cross(axis).norm() > 1e-9 * extent) return 6;
  return 5;
}

namespace {
// Unilateral forces can balance only if their directions positively span space, which in
// 3-D takes at least d + 1 = 4 of them (Donev, Torquato & Stillinger, J. Comput. Phys. 197,
// 139 (2004), the usual rattler rule for jammed packings).
constexpr int kMinimumContacts = 4;
}  // namespace

Coordination measureCoordination(const Simulation& sim, const Vec3& center, double coreRadius,
                                 const ClassificationTolerances& tolerances, double forceThreshold) {
  const GrainSet& grains = sim.grains();
  const int n = grains.size();
  const std::vector<Contact>& contacts = sim.grainContacts().contacts();
  Coordination result;

  // Pairs of grains with at least one force-carrying contact, each classified once.
  struct Pair {
    int i, j, weighted;
  };
  std::vector<Pair> pairs;
  double overlapSum = 0.0, coreOverlapSum = 0.0;
  long loadedContacts = 0, coreContacts = 0;
  const auto inCore = [&](int g) { return coreRadius <= 0.0 || (grains.position[g] - center).norm() <= coreRadius; };
  std::vector<const Contact*> loaded;
  for (size_t k = 0; k < contacts.size();) {
    size_t end = k;
    while (end < contacts.size() && contacts[end].i == contacts[k].i && contacts[end].j == contacts[k].j) ++end;
    // A blended handover (contact/handover_blend.hpp) holds two contacts where one stands:
    // the one with weight >= 1/2 counts. A pair whose loaded contacts all weigh less (a
    // corner in the middle of a three-way blend) counts its heaviest.
    std::vector<Contact> pairLoaded;
    const Contact* heaviest = nullptr;
    for (size_t m = k; m < end; ++m) {
      const Contact& c = contacts[m];
      if (!(c.normalForce > forceThreshold)) continue;
      if (c.geometry.weight >= 0.5f) pairLoaded.push_back(c);
      if (!heaviest || c.geometry.weight > heaviest->geometry.weight) heaviest = &c;
    }
    if (pairLoaded.empty() && heaviest) pairLoaded.push_back(*heaviest);
    if (!pairLoaded.empty()) {
      const int i = contacts[k].i, j = contacts[k].j;
      const bool core = inCore(i) && inCore(j);
      for (const Contact& c : pairLoaded) {
        ++result.contactsByKind[static_cast<int>(kindOf(c.geometry.type))];
        overlapSum += -c.geometry.overlap;
        result.maxOverlap = std::max(result.maxOverlap, -c.geometry.overlap);
        ++loadedContacts;
        if (core) {
          coreOverlapSum += -c.geometry.overlap;
          result.maxOverlapCore = std::max(result.maxOverlapCore, -c.geometry.overlap);
          ++coreContacts;
        }
      }
      const PairClassification cls = classifyPair(sim.posedGrain(i), sim.posedGrain(j), pairLoaded.data(),
                                                  static_cast<int>(pairLoaded.size()), tolerances);
      result.simple += cls.simple;
      result.doubles += cls.doubles;
      result.triples += cls.triples;
      pairs.push_back({i, j, cls.weighted()});
    }
    k = end;
  }
  result.meanOverlap = loadedContacts ? overlapSum / loadedContacts : 0.0;
  result.meanOverlapCore = coreContacts ? coreOverlapSum / coreContacts : 0.0;

  std::vector<int> boundaryLoaded(n, 0);
  for (const Contact& c : sim.boundaryContacts().contacts())
    if (c.normalForce > forceThreshold) {
      ++boundaryLoaded[c.i];
      ++result.boundaryContacts;
    }

  // Rattlers, removed until every remaining grain has kMinimumContacts constraints.
  std::vector<char> rattler(n, 0);
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> count(boundaryLoaded);
    for (const Pair& p : pairs)
      if (!rattler[p.i] && !rattler[p.j]) {
        count[p.i] += p.weighted;
        count[p.j] += p.weighted;
      }
    for (int g = 0; g < n; ++g)
      if (!rattler[g] && count[g] < kMinimumContacts) {
        rattler[g] = 1;
        changed = true;
      }
  }
  result.rattlers = std::count(rattler.begin(), rattler.end(), 1);
  result.rattlerFraction = n ? static_cast<double>(result.rattlers) / n : 0.0;

  std::vector<int> neighbours(n, 0), weighted(n, 0);
  for (const Pair& p : pairs)
    if (!rattler[p.i] && !rattler[p.j]) {
      ++neighbours[p.i];
      ++neighbours[p.j];
      weighted[p.i] += p.weighted;
      weighted[p.j] += p.weighted;
    }
  long core = 0, zSum = 0, zcSum = 0;
  for (int g = 0; g < n; ++g) {
    if (rattler[g]) continue;
    if (!inCore(g)) continue;
    ++core;
    zSum += neighbours[g];
    zcSum += weighted[g];
  }
  long constraints = 0, freedoms = 0;
  std::vector<int> freedomsOfShape;
  for (const Shape& s : sim.shapes()) freedomsOfShape.push_back(frictionlessDegreesOfFreedom(s));
  for (const Pair& p : pairs)
    if (!rattler[p.i] && !rattler[p.j]) constraints += p.weighted;
  for (int g = 0; g < n; ++g)
    if (!rattler[g]) {
      constraints += boundaryLoaded[g];
      freedoms += freedomsOfShape[sim.grains().shape[g]];
    }
  if (freedoms > 0) result.constraintsPerDegreeOfFreedom = static_cast<double>(constraints) / freedoms;
  result.coreGrains = core;
  result.Z = core ? static_cast<double>(zSum) / core : 0.0;
  result.Zc = core ? static_cast<double>(zcSum) / core : 0.0;
  if (n > 0) {
    result.ZAllGrains = 2.0 * static_cast<double>(pairs.size()) / n;
    result.ZcAllGrains =
        2.0 * static_cast<double>(result.simple + 2 * result.doubles + 3 * result.triples) / n;  // eq. 8
  }
  return result;
}

}  // namespace rdem
