// Rockable's shape library (.shp), read and written, so that Rockable and ExaDEM users can
// bring their shapes. Reference reader: Shape::read in src/Core/Shape.cpp of
// github.com/richefeu/rockable (keyword parser kwParser.hpp of richefeu/toofus).
//
// Format: whitespace-separated tokens (line breaks do not matter), one block per shape:
//   <
//   name NAME                     one token
//   radius R                      > 0
//   preCompDone y|n               y: volume, I/m are given and the vertices are already in the
//                                 principal frame (centre of mass at 0, principal axes x, y, z)
//   volume V                      I/m Ixx Iyy Izz (principal inertia / mass)
//   nv N  then N x y z            ne N then N pairs i j (0-based vertex ids)
//   nf N  then N lines: count id id id ...
//   isSurface                     no value: the faces are a surface even if they close a volume
//   obb.extent / obb.center / obb.e1 / obb.e2 / obb.e3   3 numbers each (read, not used)
//   OBBtreeLevel n, MCnstep n, fibObbOption n            integers (read, not used)
//   position x y z, orientation w x y z   where the original frame was (Rockable's quaternion
//                                 order is scalar first); with preCompDone n they are computed
//   >
// A token starting with '#', '/' or '!' where a keyword is expected comments out the rest of
// its line (as in Rockable). Unlike Rockable, which warns and carries on, anything else that is
// not a known keyword is an error: a silently ignored typo would change the grain.
//
// Every malformed input raises InputError naming the file, the line and the key.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "geometry/math.hpp"
#include "geometry/shape.hpp"

namespace rdem {

/// One block of a library, with what the file says beyond the shape itself.
struct ShapeLibraryEntry {
  Shape shape;                   ///< in its principal frame, volume and inertiaPerMass set
  bool massPrecomputed = false;  ///< preCompDone y: volume and I/m were taken from the file
  /// The shape's original frame: x_original = position + orientation * x_shape. From the file
  /// when preCompDone is y (default 0 and identity), computed when it is n.
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  int line = 0;  ///< line of the block's '<'
};

/// Parse a whole library. fileName is only used in error messages.
std::vector<ShapeLibraryEntry> parseShapeLibraryEntries(std::istream& in, const std::string& fileName);
std::vector<Shape> parseShapeLibrary(std::istream& in, const std::string& fileName);
std::vector<Shape> readShapeLibrary(const std::string& path);

/// The shape called `name`; the error lists the names the library has.
Shape readShapeFromLibrary(const std::string& path, const std::string& name);

/// Write with preCompDone y, so every shape must carry its mass data in its principal frame
/// (moveToPrincipalFrame done; volume > 0). Names must be single tokens, unique, and not a
/// keyword. Numbers are written in the shortest form that reads back to the same double.
/// fileName is only used in error messages.
void writeShapeLibrary(std::ostream& out, const std::vector<Shape>& shapes, const std::string& fileName = "");
/// Atomic: written to a temporary file in the same directory, then renamed over `path`.
void writeShapeLibrary(const std::string& path, const std::vector<Shape>& shapes);

}  // namespace rdem
