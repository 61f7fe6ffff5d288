#include "contact/contact_store.hpp"

namespace rdem {

void ContactStore::carryOverHistory() {
  // Both lists are sorted by (i, j): walk them together, then match the few contacts of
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
    for (size_t k = c; k < cEnd; ++k) {
      const ContactGeometry& g = current_[k].geometry;
      for (size_t q = p; q < pEnd; ++q) {
        const ContactGeometry& h = previous_[q].geometry;
        if (h.type == g.type && h.featureI == g.featureI && h.featureJ == g.featureJ) {
          current_[k].tangentialSpring = previous_[q].tangentialSpring;
          break;
        }
      }
    }
    c = cEnd;
    p = pEnd;
  }
}

}  // namespace rdem
