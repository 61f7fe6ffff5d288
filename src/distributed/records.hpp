// What ranks send each other of grains and contacts (distributed/): plain records, copied
// as bytes, with their conversions from and to the engine's types. A record names grains by
// their id in the whole system, never by a rank's local index.
#pragma once

#include <array>
#include <vector>

#include "contact/contact_store.hpp"
#include "physics/grain_set.hpp"

namespace rdem {

/// One grain as ranks send it: its id in the whole system and its whole state (a ghost or a
/// migrant is an exact copy). Plain arrays: the record is copied as bytes.
struct GrainRecord {
  long id = -1;
  int shape = 0;
  double mass = 0.0;
  std::array<double, 3> principalInertia{}, position{}, velocity{}, angularMomentum{}, angularVelocity{};
  std::array<double, 4> orientation{};      ///< x, y, z, w
  std::array<double, 3> force{}, torque{};  ///< of the current step (a checkpoint's next half kick)
};

/// A contact as it travels between ranks (with a migrant, or gathered into a checkpoint):
/// the grains' ids (or the grain and a boundary id), the whole Contact and its springs.
struct ContactRecord {
  long i = -1, j = -1;   ///< ids of the grains i < j; for a boundary contact, j is the boundary's id
  int withBoundary = 0;  ///< 1: a grain-boundary contact
  int type = 0;          ///< ContactType
  int featureI = -1, featureJ = -1;
  std::array<int, 3> image{};  ///< LatticeImage
  float weight = 1.0f;
  std::array<double, 3> normal{}, point{}, tangentialSpring{}, tangentialForce{};
  double overlap = 0.0, normalForce = 0.0;
  std::array<double, 7> angularSprings{};  ///< rolling (3), twisting, torque (3)
};

inline std::array<double, 3> asArray(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 asVec3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

/// Grain g of `grains`, whose id is `id`.
GrainRecord recordOf(const GrainSet& grains, int g, long id);
/// Appends the record's grain (its whole state, force and torque included).
void appendRecord(GrainSet& grains, const GrainRecord& r);
/// Contact c of a rank whose local grains have the ids `ids`; `angular`: its angular
/// springs, or null when the case keeps none.
ContactRecord contactRecordOf(const Contact& c, const std::vector<long>& ids, bool withBoundary,
                              const AngularSprings* angular);
/// The record's contact between local grains i and j (or grain i and boundary j).
Contact contactOf(const ContactRecord& r, int i, int j);
AngularSprings angularSpringsOf(const ContactRecord& r);

}  // namespace rdem
