// What a force law sees of one contact, and what it returns. Signs (paper, section 2.1):
// `normal` points from j to i; overlap = delta_n < 0 when the grains interpenetrate;
// normalVelocity = d(delta_n)/dt, negative while they approach; tangentialVelocity is the
// velocity of i relative to j at the contact point, in the tangent plane. The force is the
// force exerted by j on i: normal component f_n >= 0 along `normal`, plus a tangential part.
#pragma once

#include <string>
#include <vector>

#include "geometry/math.hpp"

namespace rdem {

struct ContactKinematics {
  double overlap = 0.0;
  double normalVelocity = 0.0;
  Vec3 normal = Vec3::UnitZ();
  Vec3 tangentialVelocity = Vec3::Zero();
  double effectiveMass = 0.0;  ///< m_i m_j / (m_i + m_j); m_i against a wall
  /// R*, the contact's effective radius (contact/contact_curvature.hpp); set only for laws
  /// whose `usesCurvature` is true.
  double curvatureRadius = 0.0;
  double timeStep = 0.0;
};

struct ContactForce {
  double normal = 0.0;             ///< f_n >= 0
  Vec3 tangential = Vec3::Zero();  ///< f_t, in the tangent plane
};

/// Parameters of a force law that contradict each other: the key to blame and why.
struct LawProblem {
  const char* key;
  std::string why;
};

/// One scalar parameter of a force law, as the case file names it. The io layer reads
/// and checks laws generically from these descriptions.
template <class Law>
struct LawParameter {
  const char* key;
  const char* unit;
  const char* meaning;
  double defaultValue;
  double minimum;  ///< allowed range [minimum, maximum] (or open, see the flags)
  double maximum;
  bool minimumIncluded;
  bool maximumIncluded;
  double Law::*field;
};

/// A parameter of a force law that takes one of a few named values (e.g. the friction
/// rule), stored in the law as the index of its name in `options`.
template <class Law>
struct LawChoice {
  const char* key;
  const char* meaning;
  std::vector<const char*> options;
  int defaultOption;
  int (*get)(const Law&);
  void (*set)(Law&, int);
};

}  // namespace rdem
