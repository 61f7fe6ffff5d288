#include "contact/contact_store.hpp"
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
  if (!groupedByGrain) {
    groupBegin_.assign({0, kept});
    return;
  }
  groupBegin_.assign(static_cast<size_t>(grainCount) + 1, 0);
  for (const Contact& c : current_) ++groupBegin_[c.i + 1];
  for (int g = 0; g < grainCount; ++g) groupBegin_[g + 1] += groupBegin_[g];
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
