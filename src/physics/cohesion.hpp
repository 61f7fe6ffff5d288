// Cohesion: a constant pull between surfaces closer than a cut-off distance, added to any
// force law (wet or fine powders; the pull-off force of DMT's model, 2 pi w R*, given
// directly). With delta_n the contact's overlap (< 0: interpenetrating; > 0: the gap):
//   f_cohesion = -force while delta_n < range (along the normal: it pulls i towards j),
//   its potential U = force (delta_n - range), continuous, 0 at the cut-off.
// The force law acts only while delta_n < 0; its friction threshold is mu times its own
// (repulsive) normal force. range = 0 with force > 0: a pull only while touching.
#pragma once

namespace rdem {

struct Cohesion {
  double force = 0.0;  ///< the pull f_c >= 0 (force)
  double range = 0.0;  ///< the cut-off gap >= 0 (length)

  bool active() const { return force > 0.0; }
  /// The normal force the pull adds at overlap delta_n (<= 0).
  double normalForce(double overlap) const { return overlap < range ? -force : 0.0; }
  double potential(double overlap) const { return overlap < range ? force * (overlap - range) : 0.0; }
};

}  // namespace rdem
