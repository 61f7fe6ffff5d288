#include "contact/contact_store.hpp"

#include <algorithm>
#include <numeric>

#include "support/parallel.hpp"

namespace rdem {
namespace {

bool sameContact(const Contact& a, const Contact& b) {
  return a.j == b.j && a.geometry.type == b.geometry.type && a.geometry.featureI == b.geometry.featureI &&
         a.geometry.featureJ == b.geometry.featureJ;
}

}  // namespace

void ContactStore::carryOverHistory(bool sameGroups) {
  const long groups = static_cast<long>(groupBegin_.size()) - 1;
  if (!sameGroups || previousGroupBegin_.size() != groupBegin_.size()) {
    mergeHistory();
    return;
  }
  parallelFor(groups, [&](long g) {
    for (size_t k = groupBegin_[g]; k < groupBegin_[g + 1]; ++k)
      for (size_t q = previousGroupBegin_[g]; q < previousGroupBegin_[g + 1]; ++q)
        if (sameContact(current_[k], previous_[q])) {
          inherit(k, q);
          break;
        }
  });
}

void ContactStore::renumberGrains(const std::vector<int>& newIndex, bool partnerIsGrain, bool groupedByGrain,
                                  int grainCount) {
  size_t kept = 0;
  for (size_t k = 0; k < current_.size(); ++k) {
    Contact c = current_[k];
    c.i = newIndex[c.i];
    if (partnerIsGrain) c.j = newIndex[c.j];
    if (c.i < 0 || c.j < 0) continue;
    current_[kept] = c;
    if (keepsAngular_) angular_[kept] = angular_[k];
    ++kept;
  }
  current_.resize(kept);
  if (keepsAngular_) angular_.resize(kept);
  regroup(groupedByGrain, grainCount);
}

void ContactStore::regroup(bool groupedByGrain, int grainCount) {
  if (!groupedByGrain) {
    groupBegin_.assign({0, current_.size()});
    return;
  }
  groupBegin_.assign(static_cast<size_t>(grainCount) + 1, 0);
  for (const Contact& c : current_) ++groupBegin_[c.i + 1];
  for (int g = 0; g < grainCount; ++g) groupBegin_[g + 1] += groupBegin_[g];
}

void ContactStore::adopt(const std::vector<Contact>& records, const std::vector<AngularSprings>& angular,
                         bool groupedByGrain, int grainCount) {
  const auto before = [](const Contact& a, const Contact& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); };
  const size_t existing = current_.size();
  for (size_t r = 0; r < records.size(); ++r) {
    const Contact& record = records[r];
    // The array is sorted by (i, j): the record's pair is one range of it.
    const auto range =
        std::equal_range(current_.begin(), current_.begin() + static_cast<long>(existing), record, before);
    auto same = std::find_if(range.first, range.second, [&](const Contact& c) { return sameContact(c, record); });
    if (same == range.second) {
      current_.push_back(record);
      if (keepsAngular_) angular_.push_back(AngularSprings{});
      same = current_.end() - 1;
    }
    same->tangentialSpring = record.tangentialSpring;
    if (keepsAngular_ && r < angular.size()) angular_[static_cast<size_t>(same - current_.begin())] = angular[r];
  }
  if (current_.size() > existing) {  // the added ones in (i, j) order among the others
    std::vector<size_t> order(current_.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return before(current_[a], current_[b]); });
    std::vector<Contact> sorted;
    std::vector<AngularSprings> sortedAngular;
    for (size_t k : order) {
      sorted.push_back(current_[k]);
      if (keepsAngular_) sortedAngular.push_back(angular_[k]);
    }
    current_.swap(sorted);
    if (keepsAngular_) angular_.swap(sortedAngular);
  }
  regroup(groupedByGrain, grainCount);
}

void ContactStore::mergeHistory() {
  // Both arrays are sorted by (i, j): walk them together, then match the few contacts of
  // one pair by their feature ids.
  size_t p = 0;
  const size_t np = previous_.size();
  size_t c = 0;
  while (c < current_.size()) {
    const int i = current_[c].i, j = current_[c].j;
    size_t cEnd = c;
    while (cEnd < current_.size() && current_[cEnd].i == i && current_[cEnd].j == j) ++cEnd;
    while (p < np && (previous_[p].i < i || (previous_[p].i == i && previous_[p].j < j))) ++p;
    size_t pEnd = p;
    while (pEnd < np && previous_[pEnd].i == i && previous_[pEnd].j == j) ++pEnd;
    for (size_t k = c; k < cEnd; ++k)
      for (size_t q = p; q < pEnd; ++q)
        if (sameContact(current_[k], previous_[q])) {
          inherit(k, q);
          break;
        }
    c = cEnd;
    p = pEnd;
  }
}

}  // namespace rdem
