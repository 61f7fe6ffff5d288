// The force loop of point grains (spheres) under a law without history: each Verlet pair's
// one possible contact is found and its force evaluated in one pass, and kept per pair (32
// bytes) instead of as a contact record (136) and a wrench (72). Simulation builds the
// records from these only when they are asked for (Simulation::grainContacts()). The forces
// are those of the contact loop (contact_forces.hpp) over the records the point narrow phase
// builds, bit for bit: the same calls on the same data, each grain's terms added in the same
// order, on any number of threads.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "contact/contact_store.hpp"
#include "contact/narrow_phase.hpp"
#include "physics/contact_forces.hpp"
#include "physics/grain_set.hpp"
#include "support/parallel.hpp"

namespace rdem {

/// What the Verlet pairs exerted this step, per pair p: force[p] on i (j receives -force[p];
/// zero if the pair does not touch) and normal[p] = f_n >= 0 if it touches, -1 if not. Their
/// torques about either centre are zero: a contact lies on the line of the centres and these
/// laws have no tangential force.
struct PairForces {
  std::vector<Vec3> force;
  std::vector<double> normal;
  std::vector<PerThread<std::vector<int>>> leaving;  // the pair loop's, per thread: its share's leaving pairs
  std::vector<long> leavingCounts;                   // and their counts at the last step, per share
  bool touches(size_t p) const { return normal[p] >= 0.0; }
};

/// Point grains as the pair loop reads them: per grain, its one posed skeleton point, its
/// centre of mass and its sweeping radius (Simulation's posed cache and pointRadii_).
struct PointGrains {
  const Vec3* point = nullptr;
  const Vec3* centre = nullptr;
  const double* radius = nullptr;
};

/// The contact of pair (i, j) up to an overlap of `range`, j's image shifted by `shift` when
/// `Periodic`: pointContact() of the two grains' raw data (the point narrow phase's too).
template <bool Periodic>
inline bool pointPairContact(const PointGrains& grains, int i, int j, const Vec3& shift, double range,
                             ContactGeometry& out) {
  if constexpr (Periodic)
    return pointContact(grains.point[i], grains.radius[i], grains.centre[i], Vec3(grains.point[j] + shift),
                        grains.radius[j], Vec3(grains.centre[j] + shift), range, out);
  return pointContact(grains.point[i], grains.radius[i], grains.centre[i], grains.point[j], grains.radius[j],
                      grains.centre[j], range, out);
}

/// The inputs of the pair loop: the laws, the Verlet pairs (sorted by (i, j); j's image
/// images[p] in `lattice`), the grains' points, the time step, the overlap fraction that
/// counts as too deep, and curvature(c), a contact's R* for laws that use it.
template <class Law, class Curvature>
struct PointPairInputs {
  const PairLaws<Law>& laws;
  const std::vector<std::pair<int, int>>& pairs;
  const std::vector<LatticeImage>& images;
  const PeriodicLattice& lattice;
  const PointGrains& points;
  const GrainSet& grains;
  double dt;
  double deepFraction;
  Curvature curvature;
};

/// The force of pairs [begin, end), in out.force[p] and out.normal[p]. `Scatter`: also adds
/// each touching pair's force to sums[i] and subtracts it from sums[j], in the pairs' order.
/// Returns whether some contact overlaps by more than `deepFraction` of the smaller sweeping
/// radius (Simulation::checkState's test).
template <bool Periodic, bool Scatter, class Law, class Curvature>
bool evaluatePairRange(const PointPairInputs<Law, Curvature>& in, long begin, long end, PairForces& out, Vec3* sums) {
  const auto& pairs = in.pairs;
  const auto& points = in.points;
  const auto& grains = in.grains;
  const long n = static_cast<long>(pairs.size());
  char deep = 0;
  for (long p = begin; p < end; ++p) {
    const auto [i, j] = pairs[p];
    constexpr int kAhead = 8;  // the partner's point is the loop's random access
    if (p + kAhead < n) {
      const int ahead = pairs[p + kAhead].second;
      __builtin_prefetch(points.point + ahead);
      __builtin_prefetch(points.radius + ahead);
      __builtin_prefetch(grains.velocity.data() + ahead);
    }
    Contact c{i, j, ContactGeometry{}, Vec3::Zero(), 0.0, Vec3::Zero()};
    Vec3 shift = Vec3::Zero();
    if constexpr (Periodic) shift = in.lattice.shift(in.images[p]);
    if (!pointPairContact<Periodic>(points, i, j, shift, 0.0, c.geometry)) {
      out.force[p].setZero();
      out.normal[p] = -1.0;
      continue;
    }
    Vec3 centreJ = grains.position[j], velocityJ = grains.velocity[j];
    if constexpr (Periodic) {
      c.geometry.image = in.images[p];
      centreJ = partnerCentre(c, grains, in.lattice);
      velocityJ += in.lattice.shiftVelocity(in.images[p]);
    }
    ContactKinematics kinematics = grainContactKinematics(c, grains, in.dt, centreJ, velocityJ);
    if constexpr (Law::usesCurvature) kinematics.curvatureRadius = in.curvature(c);
    Vec3 spring = Vec3::Zero();
    const ContactForce f = in.laws.betweenGrains(i, j).evaluate(kinematics, spring);
    const Vec3 onI = f.normal * c.geometry.normal + f.tangential;
    out.force[p] = onI;
    out.normal[p] = f.normal;
    if constexpr (Scatter) {
      sums[i] += onI;
      sums[j] -= onI;  // a - b is a + (-b): the gather's side * force with side = -1
    }
    deep |= !(-c.geometry.overlap <= in.deepFraction * std::min(points.radius[i], points.radius[j]));
  }
  return deep != 0;
}

/// Thread t's share of the pair loop: the grains [firstGrain, endGrain) and the pairs whose
/// i they are, [firstPair, endPair). The shares cover every grain and every pair.
struct PairShare {
  int firstGrain = 0, endGrain = 0;
  long firstPair = 0, endPair = 0;
  bool owns(int g) const { return g >= firstGrain && g < endGrain; }
};

/// Share t of `threads` over the pairs (sorted by i) of `grains` grains. The pairs that leave
/// a share (j in a later one) are evaluated apart, in equal slices over all the threads, so
/// the shares are cut for equal pairs besides those: `leaving` holds each share's count at
/// the last step (an even cut when it has another length). The cut changes no bit.
inline PairShare pairShare(const std::vector<std::pair<int, int>>& pairs, int grains, int t, int threads,
                           const std::vector<long>& leaving) {
  const long n = static_cast<long>(pairs.size());
  const bool balanced = static_cast<int>(leaving.size()) == threads;
  long allLeaving = 0;
  if (balanced)
    for (const long x : leaving) allLeaving += x;
  const auto cut = [&](int s) -> long {  // the pair the cut before share s falls on
    if (!balanced) return sliceBegin(n, s, threads);
    long at = 0;
    for (int r = 0; r < s; ++r) at += (n - allLeaving) / threads + leaving[r];
    return std::min(at, n);
  };
  const auto firstGrain = [&](int s) {
    if (s == 0) return 0;
    if (s == threads) return grains;
    const long at = cut(s);
    return at >= n ? grains : pairs[at].first;
  };
  const auto firstPair = [&](int grain) {
    return static_cast<long>(std::lower_bound(pairs.begin(), pairs.end(), grain,
                                              [](const std::pair<int, int>& pair, int g) { return pair.first < g; }) -
                             pairs.begin());
  };
  PairShare share;
  share.firstGrain = firstGrain(t);
  share.endGrain = std::max(share.firstGrain, firstGrain(t + 1));
  share.firstPair = firstPair(share.firstGrain);
  share.endPair = firstPair(share.endGrain);
  return share;
}

/// Every grain's force and torque: its weight, its pairs' forces (every pair's force kept in
/// `out` too), then its boundary contacts (whose forces are already evaluated). Returns
/// whether some contact overlaps too deeply (evaluatePairRange).
///
/// Every sum gets its terms in one order on any number of threads: the weight, its pairs in
/// the pairs' order (that of NeighborList::pairsOfGrain, in which gatherContactForces sums
/// the same contacts), then its boundary contacts. Thread t sums the grains of its share
/// only. A pair whose j lies in a later share ("leaves" the share) comes, in j's sum, before
/// all of j's pairs in that share. So each thread lists its share's leaving pairs; after a
/// barrier all of them are evaluated and kept, in equal slices over the threads; after a
/// second, each thread subtracts the pairs that enter its share, in the pairs' order, then
/// scatters its own pairs between the leaving ones (whose force it only adds to i).
template <bool Periodic, class Law, class Curvature>
bool evaluatePointPairForces(const PointPairInputs<Law, Curvature>& in, GrainSet& grains, const Vec3& gravity,
                             const std::vector<Contact>& boundaryContacts,
                             const std::vector<size_t>& grainBoundaryBegin, PairForces& out) {
  const auto& pairs = in.pairs;
  const long n = static_cast<long>(pairs.size());
  const int grainCount = static_cast<int>(grains.size());
  out.force.resize(pairs.size());
  out.normal.resize(pairs.size());
  out.leaving.resize(static_cast<size_t>(std::max(1, omp_get_max_threads())));
  Vec3* sums = grains.force.data();
  char tooDeep = 0;
  parallelSlices(n, [&](int t, int threads) {
    const PairShare share = pairShare(pairs, grainCount, t, threads, out.leavingCounts);
    std::vector<int>& leaving = out.leaving[t].value;
    leaving.clear();
    bool deep = false;
    for (int g = share.firstGrain; g < share.endGrain; ++g) sums[g] = gravityForce(grains, g, gravity);
    if (threads > 1) {  // on one thread no pair leaves the share
      for (long p = share.firstPair; p < share.endPair; ++p)
        if (!share.owns(pairs[p].second)) leaving.push_back(static_cast<int>(p));
#pragma omp barrier
      // Every share's leaving pairs, one list in the shares' order, evaluated in equal slices.
      long all = 0;
      for (int s = 0; s < threads; ++s) all += static_cast<long>(out.leaving[s].value.size());
      const long first = sliceBegin(all, t, threads), end = sliceBegin(all, t + 1, threads);
      long before = 0;
      for (int s = 0; s < threads && before < end; ++s) {
        const std::vector<int>& list = out.leaving[s].value;
        const long size = static_cast<long>(list.size());
        for (long k = std::max(first - before, 0L); k < std::min(end - before, size); ++k) {
          constexpr long kAhead = 4;  // a leaving pair's partner is far from its share's grains
          if (k + kAhead < size) {
            const int ahead = pairs[list[k + kAhead]].second;
            __builtin_prefetch(in.points.point + ahead);
            __builtin_prefetch(in.points.radius + ahead);
            __builtin_prefetch(grains.velocity.data() + ahead);
            __builtin_prefetch(grains.position.data() + ahead);
          }
          deep |= evaluatePairRange<Periodic, false>(in, list[k], list[k] + 1, out, sums);
        }
        before += size;
      }
#pragma omp barrier
      if (t == 0) {  // for the next step's cut; every thread has cut this step's by now
        out.leavingCounts.resize(static_cast<size_t>(threads));
        for (int s = 0; s < threads; ++s) out.leavingCounts[s] = static_cast<long>(out.leaving[s].value.size());
      }
      for (int s = 0; s < t; ++s)  // the earlier shares' pairs that enter this one, in the pairs' order
        for (const int p : out.leaving[s].value) {
          const int j = pairs[p].second;
          if (share.owns(j) && out.touches(p)) sums[j] -= out.force[p];
        }
    }
    long begin = share.firstPair;
    for (const int p : leaving) {
      deep |= evaluatePairRange<Periodic, true>(in, begin, p, out, sums);
      if (out.touches(p)) sums[pairs[p].first] += out.force[p];
      begin = p + 1;
    }
    deep |= evaluatePairRange<Periodic, true>(in, begin, share.endPair, out, sums);
    for (int g = share.firstGrain; g < share.endGrain; ++g) {
      Vec3 torque = Vec3::Zero();
      addBoundaryContactForces(grains.position[g], boundaryContacts, grainBoundaryBegin[g], grainBoundaryBegin[g + 1],
                               nullptr, true, sums[g], torque);
      grains.torque[g] = torque;
    }
    if (deep) {
#pragma omp atomic write
      tooDeep = 1;
    }
  });
  return tooDeep != 0;
}

}  // namespace rdem
