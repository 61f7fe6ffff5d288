// A VTK PolyData in memory and its writing as a .vtp file (XML, binary appended data,
// io/vtk_xml_appended): Float32 points, one kind of cell (triangles and other polygons, or
// polylines) as Int32 connectivity and offsets, and named Float32 or Int32 arrays attached
// to the points or to the cells. Written atomically (temp + rename, io/atomic_file).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "geometry/math.hpp"
#include "io/vtk/vtk_xml_appended.hpp"

namespace rdem {

struct VtkArray {
  std::string name;
  int components = 1;
  std::variant<std::vector<float>, std::vector<std::int32_t>> values;  ///< components per tuple, interleaved
};

struct VtkPolyData {
  enum class CellKind { Polygons, Lines };
  CellKind cellKind = CellKind::Polygons;
  std::vector<float> points;                  ///< x, y, z of each point
  std::vector<std::int32_t> connectivity;     ///< point ids of every cell, end to end
  std::vector<std::int32_t> offsets;          ///< end of each cell in connectivity
  std::vector<VtkArray> pointData, cellData;  ///< one tuple per point / per cell

  long pointCount() const { return static_cast<long>(points.size() / 3); }
  long cellCount() const { return static_cast<long>(offsets.size()); }
  /// Append a point; returns its id (throws std::length_error past Int32).
  std::int32_t addPoint(const Vec3& p);
  /// Close the cell made of the connectivity entries added since the previous one.
  void endCell() { offsets.push_back(static_cast<std::int32_t>(connectivity.size())); }
};

/// The whole .vtp file, to a stream or atomically to a path. Consumes the data: each array
/// is freed once encoded, which keeps the peak memory of a large frame down.
void writeVtkPolyData(std::ostream& out, VtkPolyData&& data, VtkCompression compression);
void writeVtkPolyData(const std::string& path, VtkPolyData&& data, VtkCompression compression);

}  // namespace rdem
