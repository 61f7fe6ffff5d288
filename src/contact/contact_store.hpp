// The contacts of one step in a contiguous array, in (i, j) order, grouped: a group is a
// Verlet pair for grain-grain contacts, a grain for grain-boundary contacts, and a group's
// contacts are contiguous (groupBegin). Each contact carries the history its force law
// keeps from step to step (the tangential spring; the rolling and twisting springs, when a
// case has them, in a parallel array); a contact keeps its identity (i, j, type, feature
// ids) while it persists, and carryOverHistory() finds it in the previous step's array.
// Filling runs on threads and gives the same array for any thread count.
#pragma once

#include <vector>

#include "contact/contact_geometry.hpp"
#include "support/assert.hpp"
#include "support/parallel.hpp"

namespace rdem {

struct Contact {
  int i = -1;  ///< first grain
  int j = -1;  ///< second grain (or wall id for a grain-wall contact)
  ContactGeometry geometry;
  Vec3 tangentialSpring = Vec3::Zero();  ///< elastic tangential displacement delta_t (eq. 3)
  double normalForce = 0.0;              ///< f_n >= 0 on i along the normal (eq. 1), set by the force loop
  Vec3 tangentialForce = Vec3::Zero();   ///< f_t on i, set by the force loop
};

/// The rolling and twisting springs of a contact (physics/rolling_resistance.hpp) and the
/// torque they exerted on i this step. Kept beside the contacts, only by cases that have them.
struct AngularSprings {
  Vec3 rolling = Vec3::Zero();  ///< theta_r (rad), in the tangent plane
  double twisting = 0.0;        ///< theta_t (rad), about the normal
  Vec3 torque = Vec3::Zero();   ///< M on i (j receives -M)
};

class ContactStore {
 public:
  /// Keep an AngularSprings per contact (angularSprings()[k] is contact k's), carried over
  /// with the tangential spring. Off: the array stays empty.
  void setKeepsAngularSprings(bool on) {
    keepsAngular_ = on;
    angular_.resize(on ? current_.size() : 0);
    previousAngular_.clear();
  }
  bool keepsAngularSprings() const { return keepsAngular_; }

  /// Replace the contacts by this step's: find(group, out) appends the contacts of one
  /// group to `out`, in (i, j) order; groups are examined in contiguous slices, one per
  /// thread, and assembled in group order. The previous contacts are kept for
  /// carryOverHistory().
  template <class FindGroup>
  void fill(int groups, FindGroup find) {
    fill(groups, find, [](long g) { return static_cast<size_t>(g); });
  }

  /// The same, with the slices cut at equal shares of the work: workBefore(g) is the work
  /// of groups [0, g), non-decreasing, for g in [0, groups] (e.g. candidates examined). The
  /// array is the same; only which thread builds which part changes.
  template <class FindGroup, class WorkBefore>
  void fill(int groups, FindGroup find, WorkBefore workBefore);

  /// Give every contact that already existed last step its history. `sameGroups`: the
  /// groups are the same as last step's (no Verlet rebuild), so each group is matched
  /// with its own previous contacts, on threads; otherwise the two (i, j)-sorted arrays
  /// are merged.
  void carryOverHistory(bool sameGroups);

  std::vector<Contact>& contacts() { return current_; }
  const std::vector<Contact>& contacts() const { return current_; }
  std::vector<AngularSprings>& angularSprings() { return angular_; }
  const std::vector<AngularSprings>& angularSprings() const { return angular_; }
  /// Contacts of group g are [groupBegin()[g], groupBegin()[g + 1]).
  const std::vector<size_t>& groupBegin() const { return groupBegin_; }
  size_t size() const { return current_.size(); }
  /// Put back the contacts of a checkpoint (Simulation::restore): `groupBegin` as
  /// groupBegin() was, `angular` as angularSprings() was (or empty: unstretched); the next
  /// fill() then carries their histories over.
  void restore(const std::vector<Contact>& contacts, const std::vector<size_t>& groupBegin,
               const std::vector<AngularSprings>& angular = {}) {
    current_ = contacts;
    groupBegin_ = groupBegin;
    previous_.clear();
    previousGroupBegin_.assign(1, 0);
    previousAngular_.clear();
    angular_.clear();
    if (keepsAngular_) {
      angular_ = angular;
      angular_.resize(current_.size());
    }
  }
  /// After grains were taken away or added between two fills: grain g is now newIndex[g]
  /// (-1: gone); the contacts of the grains gone (and, when `partnerIsGrain`, with them) are
  /// dropped, the others keep their history and their (i, j) order. The groups become one
  /// per grain i over `grainCount` grains when `groupedByGrain` (boundary contacts), else a
  /// single one: the next carryOverHistory() then merges by (i, j).
  void renumberGrains(const std::vector<int>& newIndex, bool partnerIsGrain, bool groupedByGrain, int grainCount);
  /// Histories handed over from elsewhere (another rank's copy of these contacts): each of
  /// `records` (in any order) gives its spring, and angular[k] its angular springs when
  /// they are kept, to the contact of the array with the same identity (i, j, type,
  /// features), which is added when there is none; the next carryOverHistory() passes them
  /// on. Call between two fills, after renumberGrains; the groups become as renumberGrains
  /// makes them.
  void adopt(const std::vector<Contact>& records, const std::vector<AngularSprings>& angular, bool groupedByGrain,
             int grainCount);
  void clear() {
    current_.clear();
    previous_.clear();
    angular_.clear();
    previousAngular_.clear();
    groupBegin_.assign(1, 0);
    previousGroupBegin_.assign(1, 0);
  }

 private:
  void mergeHistory();
  void regroup(bool groupedByGrain, int grainCount);
  /// Contact k inherits previous contact q's history.
  void inherit(size_t k, size_t q) {
    current_[k].tangentialSpring = previous_[q].tangentialSpring;
    if (keepsAngular_) angular_[k] = previousAngular_[q];
  }
  /// After a fill: the new contacts' angular springs, unstretched until carried over.
  void resetAngularSprings() {
    if (keepsAngular_) angular_.assign(current_.size(), AngularSprings{});
  }
  std::vector<Contact> current_, previous_;
  bool keepsAngular_ = false;
  std::vector<AngularSprings> angular_, previousAngular_;
  std::vector<size_t> groupBegin_{0}, previousGroupBegin_{0}, groupCount_;
  std::vector<PerThread<std::vector<Contact>>> threadBuffers_;
  std::vector<size_t> threadOffset_;
  std::vector<long> sliceStart_;
};

template <class FindGroup, class WorkBefore>
void ContactStore::fill(int groups, FindGroup find, WorkBefore workBefore) {
  previous_.swap(current_);
  previousGroupBegin_.swap(groupBegin_);
  previousAngular_.swap(angular_);
  groupCount_.resize(groups);
  groupBegin_.resize(groups + 1);
  const int maxThreads = omp_get_max_threads();
  if (static_cast<int>(threadBuffers_.size()) < maxThreads) threadBuffers_.resize(maxThreads);
  threadOffset_.resize(maxThreads + 1);
  sliceStart_.resize(maxThreads + 1);
  // Slice t starts at the first group whose preceding work reaches t / slices of the total.
  auto cutSlices = [&](int slices) {
    const double total = static_cast<double>(workBefore(groups));
    for (int t = 0; t < slices; ++t) {
      const double target = total * t / slices;
      long lo = 0, hi = groups;
      while (lo < hi) {
        const long mid = lo + (hi - lo) / 2;
        if (static_cast<double>(workBefore(mid)) >= target)
          hi = mid;
        else
          lo = mid + 1;
      }
      sliceStart_[t] = lo;
    }
    sliceStart_[slices] = groups;
  };
  const int threads = parallelSlices(groups, [&](int t, int slices) {
#pragma omp single
    cutSlices(slices);  // the single's barrier: every thread sees the cuts
    std::vector<Contact>& mine = threadBuffers_[t].value;
    mine.clear();
    for (long g = sliceStart_[t]; g < sliceStart_[t + 1]; ++g) {
      const size_t before = mine.size();
      find(static_cast<int>(g), mine);
      groupCount_[g] = mine.size() - before;
    }
  });
  if (threads == 1) {  // one buffer holds the whole array: take it instead of copying it
    current_.swap(threadBuffers_[0].value);
    size_t running = 0;
    for (long g = 0; g < groups; ++g) {
      groupBegin_[g] = running;
      running += groupCount_[g];
    }
    groupBegin_[groups] = running;
    RDEM_ASSERT(running == current_.size(), "contact groups do not cover the contacts");
    resetAngularSprings();
    return;
  }
  threadOffset_[0] = 0;
  for (int k = 0; k < threads; ++k) threadOffset_[k + 1] = threadOffset_[k] + threadBuffers_[k].value.size();
  current_.resize(threadOffset_[threads]);
  groupBegin_[groups] = threadOffset_[threads];
  // Thread t copies the buffers t, t + slices, ... (its own when both regions have the
  // same number of threads, as they do).
  parallelSlices(groups, [&](int t, int slices) {
    for (int k = t; k < threads; k += slices) {
      const std::vector<Contact>& built = threadBuffers_[k].value;
      std::copy(built.begin(), built.end(), current_.begin() + static_cast<long>(threadOffset_[k]));
      size_t running = threadOffset_[k];
      for (long g = sliceStart_[k]; g < sliceStart_[k + 1]; ++g) {
        groupBegin_[g] = running;
        running += groupCount_[g];
      }
    }
  });
  resetAngularSprings();
}

}  // namespace rdem
