// What fuzz_obj and fuzz_stl share: a surface file (OBJ or STL) turned into a ready R-shape
// (merged faces, principal frame, mass properties), as a [[shape]] of that kind is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_target.hpp"
#include "io/input_error.hpp"
#include "io/shape_input.hpp"

namespace rdem::fuzz {

/// Prepares the input, written to a file named *.`kind`, as a [[shape]] of kind `kind` (radius
/// 0.05). An InputError or a ShapeError is a refusal; anything else escaping is a finding.
inline int fuzzSurfaceShape(const std::uint8_t* data, size_t size, const std::string& kind) {
  if (size > kMaxInput) return 0;
  ShapeSpec spec;
  spec.kind = kind;
  spec.file = asFile(data, size, "." + kind);
  spec.radius = 0.05;
  try {
    makePreparedShape(spec);
  } catch (const InputError&) {
  } catch (const ShapeError&) {  // readShapeTable turns it into an InputError at the [[shape]]'s key
  }
  return 0;
}

}  // namespace rdem::fuzz
