// The contacts of one step in a contiguous array, in (i, j) order as the narrow phase
// produced them, each with the history its force law carries from step to step (the
// tangential spring). A contact keeps its identity (i, j, type, feature ids) while it
// persists; carryOverHistory() matches this step's contacts to the previous step's.
#pragma once

#include <vector>

#include "contact/contact_geometry.hpp"

namespace rdem {

struct Contact {
  int i = -1;  ///< first grain
  int j = -1;  ///< second grain (or wall id for a grain-wall contact)
  ContactGeometry geometry;
  Vec3 tangentialSpring = Vec3::Zero();  ///< elastic tangential displacement delta_t (eq. 3)
  double normalForce = 0.0;              ///< f_n >= 0 on i along the normal (eq. 1), set by the force loop
  Vec3 tangentialForce = Vec3::Zero();   ///< f_t on i, set by the force loop
};

class ContactStore {
 public:
  /// Start a new detection: the current contacts become the previous ones.
  void beginStep() {
    previous_.swap(current_);
    current_.clear();
  }
  /// Append a contact found this step. Calls must come in non-decreasing (i, j) order.
  void add(int i, int j, const ContactGeometry& g) { current_.push_back(Contact{i, j, g, Vec3::Zero(), 0.0, Vec3::Zero()}); }
  /// Give every contact that already existed last step its history.
  void carryOverHistory();

  std::vector<Contact>& contacts() { return current_; }
  const std::vector<Contact>& contacts() const { return current_; }
  size_t size() const { return current_.size(); }
  void clear() {
    current_.clear();
    previous_.clear();
  }

 private:
  std::vector<Contact> current_, previous_;
};

}  // namespace rdem
