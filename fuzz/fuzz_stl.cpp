// Fuzz target: an STL surface, ASCII or binary (io/stl_reader) turned into a ready R-shape
// (dropped degenerate triangles, merged faces, principal frame, mass properties), as a
// [[shape]] of kind "stl" is.
#include "fuzz_surface_shape.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return rdem::fuzz::fuzzSurfaceShape(data, size, "stl");
}
