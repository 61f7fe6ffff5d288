// A shared test case: 60 hexapods (alpha = 2, d = 1; or `count` of another alpha) squeezed
// by the pressure sphere of eq. 6, frictional or not: contacts between grains and with the
// membrane within a few hundred steps.
#pragma once

#include <cstdint>

#include "io/shape_input.hpp"
#include "simulation/compaction_case.hpp"

namespace rdem::support {

inline CaseDescription hexapodCompaction(std::uint64_t seed, double friction = 0.0, int count = 60,
                                         double alpha = 2.0) {
  CompactionSettings s;
  ShapeSpec spec;
  spec.kind = "hexapod";
  spec.alpha = alpha;
  spec.diameter = 1.0;
  s.shape = makePreparedShape(spec);
  s.count = count;
  s.friction = friction;
  s.seed = seed;
  return compactionCase(s);
}

}  // namespace rdem::support
