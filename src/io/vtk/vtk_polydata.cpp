#include "io/vtk/vtk_polydata.hpp"

#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "io/atomic_file.hpp"

namespace rdem {
namespace {

/// Encodes the arrays and frees each once encoded (a frame of 8 385 grains holds 300 MB).
std::string arrays(std::vector<VtkArray>& list, VtkAppendedData& data) {
  std::string xml;
  for (VtkArray& a : list)
    xml += "        " + std::visit(
                            [&](auto& values) {
                              std::string element = data.dataArray(a.name, values, a.components);
                              std::remove_reference_t<decltype(values)>().swap(values);
                              return element;
                            },
                            a.values);
  return xml;
}

template <class T>
std::string encodeAndFree(VtkAppendedData& data, const char* name, std::vector<T>& values, int components) {
  std::string element = data.dataArray(name, values, components);
  std::vector<T>().swap(values);
  return element;
}

void checkSizes(const std::vector<VtkArray>& list, long tuples, const char* where) {
  for (const VtkArray& a : list) {
    const size_t size = std::visit([](const auto& values) { return values.size(); }, a.values);
    if (size != static_cast<size_t>(tuples) * a.components)
      throw std::logic_error(std::string("VTK ") + where + " array '" + a.name + "' has " + std::to_string(size) +
                             " values for " + std::to_string(tuples) + " tuples");
  }
}

}  // namespace

std::int32_t VtkPolyData::addPoint(const Vec3& p) {
  const long id = pointCount();
  if (id >= std::numeric_limits<std::int32_t>::max()) throw std::length_error("too many points for Int32 VTK ids");
  points.insert(points.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  return static_cast<std::int32_t>(id);
}

void writeVtkPolyData(std::ostream& xml, VtkPolyData&& d, VtkCompression compression) {
  checkSizes(d.pointData, d.pointCount(), "point");
  checkSizes(d.cellData, d.cellCount(), "cell");
  const bool lines = d.cellKind == VtkPolyData::CellKind::Lines;
  VtkAppendedData data(compression);
  xml << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" " << data.fileAttributes() << ">\n  <PolyData>\n"
      << "    <Piece NumberOfPoints=\"" << d.pointCount() << "\" NumberOfVerts=\"0\" NumberOfLines=\""
      << (lines ? d.cellCount() : 0) << "\" NumberOfStrips=\"0\" NumberOfPolys=\"" << (lines ? 0 : d.cellCount())
      << "\">\n";
  xml << "      <PointData>\n" << arrays(d.pointData, data) << "      </PointData>\n";
  xml << "      <CellData>\n" << arrays(d.cellData, data) << "      </CellData>\n";
  xml << "      <Points>\n        " << encodeAndFree(data, "Points", d.points, 3) << "      </Points>\n";
  const char* cells = lines ? "Lines" : "Polys";
  xml << "      <" << cells << ">\n        " << encodeAndFree(data, "connectivity", d.connectivity, 1);
  xml << "        " << encodeAndFree(data, "offsets", d.offsets, 1) << "      </" << cells << ">\n";
  xml << "    </Piece>\n  </PolyData>\n";
  data.writeAppendedSection(xml);
  xml << "</VTKFile>\n";
}

void writeVtkPolyData(const std::string& path, VtkPolyData&& data, VtkCompression compression) {
  AtomicFile file(path);
  writeVtkPolyData(file.stream(), std::move(data), compression);
  file.commit();
}

}  // namespace rdem
