// Fuzz target: a Wavefront OBJ surface (io/obj_reader) turned into a ready R-shape (merged
// faces, principal frame, mass properties), as a [[shape]] of kind "obj" is.
#include "fuzz_surface_shape.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return rdem::fuzz::fuzzSurfaceShape(data, size, "obj");
}
